//! `swirl completions SHELL` (clap_complete): generated from the command
//! definitions themselves.

use crate::exit::{CliError, print};
use clap::Args;
use clap_complete::Shell;

/// `swirl completions SHELL`.
#[derive(Args, Debug, Clone)]
pub struct CompletionsArgs {
    /// bash, zsh, fish, elvish or powershell.
    pub shell: Shell,
}

/// Prints the completion script of `cmd` for the shell asked for.
pub fn completions(args: CompletionsArgs, mut cmd: clap::Command) -> Result<(), CliError> {
    let mut out = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "swirl", &mut out);
    print(&String::from_utf8_lossy(&out))
}
