//! `swirl`: run the horizontal Brazil nut effect kernel from the command
//! line. One file per subcommand (its arguments and body); add a
//! subcommand by adding its file, a variant here and a line to the
//! `match`.
//!
//! - `run`: `swirl run`, from its arguments to the run directory, with
//!   `args` (its flags and the scenario table they make), `signals`
//!   (SIGINT/SIGTERM stop a run with its checkpoint), `report`
//!   (`summary.json`'s contents and the closing report) and `progress`
//!   (the stderr progress bar).
//! - `presets`, `validate`, `reproduce`, `sweep`, `merge`, `completions`,
//!   `man`: the other subcommands.
//! - `exit`: exit codes, one-line errors.

mod args;
mod completions;
mod exit;
mod man;
mod merge;
mod presets;
mod progress;
mod report;
mod reproduce;
mod run;
mod signals;
mod sweep;
mod validate;

use clap::{CommandFactory, Parser, Subcommand};
use std::process::ExitCode;

/// Simulate beads in a swirled circular plate (the horizontal Brazil nut
/// effect).
#[derive(Parser, Debug)]
#[command(name = "swirl", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scenario file or preset; writes timeseries.csv, summary.json
    /// and scenario.toml into the output directory.
    Run(args::RunArgs),
    /// List the presets, or print one as a scenario TOML (--show NAME).
    Presets(presets::PresetsArgs),
    /// Check the kernel against the independent f64 reference: forces,
    /// short-horizon divergence, ensemble statistics (exit 1 if any fails).
    Validate(validate::ValidateArgs),
    /// Reproduce the paper's figures: runs, fits, plots and report.md
    /// (fig1, fig2, fig4, fig5, fig6, fig7 = Figs. 7 and 8; the claims
    /// omega, wall, bottom, speed, large, ring, energy; all).
    Reproduce(reproduce::ReproduceArgs),
    /// Run a scenario over a grid of parameter values and seeds: tidy and
    /// aggregated tables, plots (--grid KEY=VALUES, --seeds K).
    Sweep(sweep::SweepArgs),
    /// Combine the shard files of `swirl reproduce` or `swirl sweep`
    /// runs with --shard K/N.
    Merge(merge::MergeArgs),
    /// Print a shell completion script: swirl completions bash >
    /// ~/.local/share/bash-completion/completions/swirl
    Completions(completions::CompletionsArgs),
    /// Print the man page (roff): swirl man | man -l -, swirl man run
    Man(man::ManArgs),
}

fn main() -> ExitCode {
    let args = match exit::parse_args::<Cli>() {
        Ok(args) => args,
        Err(code) => return code,
    };
    // Every rayon thread gets a stack for the largest world; `swirl run`
    // sizes the pool with --threads (default: every core).
    let threads = match &args.command {
        Command::Run(a) => a.threads,
        _ => None,
    };
    if let Err(e) = swirl_host::run::threads::init_global(threads) {
        return exit::exit(Err(exit::CliError::bad_input(e.to_string())));
    }
    exit::exit(match args.command {
        Command::Run(a) => run::run(a),
        Command::Presets(a) => presets::presets(a),
        Command::Validate(a) => validate::command(a),
        Command::Reproduce(a) => reproduce::command(a),
        Command::Sweep(a) => sweep::command(a),
        Command::Merge(a) => merge::command(a),
        Command::Completions(a) => completions::completions(a, Cli::command()),
        Command::Man(a) => man::man(a, Cli::command()),
    })
}
