//! `swirl man [COMMAND]` (clap_mangen): generated from the command
//! definitions themselves.

use crate::exit::{CliError, print};
use clap::Args;

/// `swirl man [COMMAND]`.
#[derive(Args, Debug, Clone)]
pub struct ManArgs {
    /// The page of this subcommand (run, validate, ...) instead of swirl's.
    pub command: Option<String>,
}

/// Prints the man page (roff) of `cmd` or of one of its subcommands.
pub fn man(args: ManArgs, cmd: clap::Command) -> Result<(), CliError> {
    let page = match &args.command {
        None => cmd,
        Some(name) => {
            let names: Vec<String> = cmd
                .get_subcommands()
                .map(|s| s.get_name().to_owned())
                .collect();
            let sub = cmd.find_subcommand(name).ok_or_else(|| {
                CliError::bad_input(format!(
                    "no command `{name}` (commands: {})",
                    names.join(", ")
                ))
            })?;
            sub.clone().name(format!("swirl-{name}"))
        }
    };
    let mut out = Vec::new();
    clap_mangen::Man::new(page)
        .render(&mut out)
        .map_err(|e| CliError::failure(format!("cannot render the man page: {e}")))?;
    print(&String::from_utf8_lossy(&out))
}
