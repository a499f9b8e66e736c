//! `swirl presets`: list the built-in scenarios or print one as TOML.

use crate::exit::{CliError, print};
use clap::Args;
use std::fmt::Write as _;
use swirl_host::scenario::Scenario;
use swirl_host::scenario::presets::PRESETS;

/// `swirl presets [--show NAME]`.
#[derive(Args, Debug, Clone)]
pub struct PresetsArgs {
    /// Print this preset as a complete scenario TOML (a starting point for
    /// a file of your own: `swirl presets --show fig1 > my.toml`).
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
}

pub(super) fn unknown_preset(name: &str) -> CliError {
    CliError::bad_input(swirl_host::scenario::presets::unknown(name))
}

/// Lists the presets, or prints one as TOML.
pub fn presets(args: PresetsArgs) -> Result<(), CliError> {
    match args.show {
        Some(name) => {
            let s = Scenario::preset(&name).ok_or_else(|| unknown_preset(&name))?;
            print(&s.to_toml())
        }
        None => {
            let mut text = String::new();
            for p in PRESETS {
                let _ = writeln!(text, "{:<9} {}", p.name, p.summary());
            }
            text.push_str(
                "\nrun one: swirl run --preset NAME; see one: swirl presets --show NAME\n",
            );
            print(&text)
        }
    }
}
