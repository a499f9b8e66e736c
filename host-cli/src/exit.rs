//! Exit codes and one-line errors of the `swirl` commands, and the small
//! helpers every command shares.
//!
//! Exit codes: 0 success, 1 runtime failure (a step error, an output that
//! could not be written), 2 bad input (arguments, scenario, output path).

use clap::error::ErrorKind;
use std::io::{self, Write};
use std::process::ExitCode;
use swirl_host::scenario::ScenarioError;

/// Exit code of bad input.
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code of a runtime failure.
pub const EXIT_FAILURE: u8 = 1;

/// A failed command: exit code and a one-line message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CliError {
    /// Process exit code.
    pub code: u8,
    /// One line, without the `swirl:` prefix.
    pub message: String,
}

impl CliError {
    /// Bad input (exit 2): `message` is a text or a typed error.
    pub fn bad_input(message: impl std::fmt::Display) -> Self {
        Self {
            code: EXIT_BAD_INPUT,
            message: message.to_string(),
        }
    }

    /// Runtime failure (exit 1): `message` is a text or a typed error.
    pub fn failure(message: impl std::fmt::Display) -> Self {
        Self {
            code: EXIT_FAILURE,
            message: message.to_string(),
        }
    }
}

impl From<ScenarioError> for CliError {
    fn from(e: ScenarioError) -> Self {
        Self::bad_input(e.to_string())
    }
}

/// Parses the command line; clap's errors become one line on stderr (with
/// clap's suggestion of a similar flag, if any) and exit code 2 (`--help` and `--version` print as usual and exit 0).
pub fn parse_args<C: clap::Parser>() -> Result<C, ExitCode> {
    C::try_parse().map_err(|e| match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(if e.use_stderr() { EXIT_BAD_INPUT } else { 0 })
        }
        _ => {
            let text = e.render().to_string();
            let lines = text.lines().map(str::trim);
            let mut first: Vec<&str> = lines.clone().take_while(|l| !l.is_empty()).collect();
            // clap's own "tip: a similar argument exists: '--periods'".
            first.extend(lines.filter(|l| l.starts_with("tip:")));
            let line = first.join("; ");
            let line = line.strip_prefix("error: ").unwrap_or(&line);
            eprintln!("swirl: {line} (see swirl --help)");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    })
}

/// Prints the error (one line, `swirl: ...`) and turns the result into
/// the exit code.
pub fn exit(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!(
                "swirl: {}",
                swirl_host::text::clip_to(&e.message, swirl_host::text::MESSAGE)
            );
            ExitCode::from(e.code)
        }
    }
}

/// Writes to stdout; a closed pipe (`| head`) is not an error.
pub fn print(text: &str) -> Result<(), CliError> {
    match io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            Err(CliError::failure(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Refuses a flag's value that is not a positive finite number.
pub(crate) fn positive(flag: &str, value: Option<f64>) -> Result<(), CliError> {
    match value {
        Some(p) if !(p.is_finite() && p > 0.0) => {
            Err(CliError::bad_input(format!("{flag} {p}: must be positive")))
        }
        _ => Ok(()),
    }
}
