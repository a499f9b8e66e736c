//! `swirl`: run the horizontal Brazil nut effect kernel from the command
//! line. Each subcommand's arguments and body live in `swirl_host::cli`;
//! add a subcommand by adding a variant here and a line to the `match`.

use clap::{CommandFactory, Parser, Subcommand};
use std::process::ExitCode;
use swirl_host::cli;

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
    Run(cli::RunArgs),
    /// List the presets, or print one as a scenario TOML (--show NAME).
    Presets(cli::PresetsArgs),
    /// Check the kernel against the independent f64 reference: forces,
    /// short-horizon divergence, ensemble statistics (exit 1 if any fails).
    Validate(swirl_host::validate::cli::ValidateArgs),
    /// Reproduce the paper's figures: runs, fits, plots and report.md
    /// (fig1, fig2, fig4, fig5, fig6, fig7 = Figs. 7 and 8; the claims
    /// omega, wall, bottom, speed, large; all).
    Reproduce(swirl_host::reproduce::cli::ReproduceArgs),
    /// Run a scenario over a grid of parameter values and seeds: tidy and
    /// aggregated tables, plots (--grid KEY=VALUES, --seeds K).
    Sweep(swirl_host::sweep::cli::SweepArgs),
    /// Combine the shard files of `swirl reproduce` or `swirl sweep`
    /// runs with --shard K/N.
    Merge(cli::shard::MergeArgs),
    /// Print a shell completion script: swirl completions bash >
    /// ~/.local/share/bash-completion/completions/swirl
    Completions(cli::CompletionsArgs),
    /// Print the man page (roff): swirl man | man -l -, swirl man run
    Man(cli::ManArgs),
}

fn main() -> ExitCode {
    let args = match cli::parse_args::<Cli>() {
        Ok(args) => args,
        Err(code) => return code,
    };
    cli::exit(match args.command {
        Command::Run(a) => cli::run(a),
        Command::Presets(a) => cli::presets(a),
        Command::Validate(a) => swirl_host::validate::cli::command(a),
        Command::Reproduce(a) => swirl_host::reproduce::cli::command(a),
        Command::Sweep(a) => swirl_host::sweep::cli::command(a),
        Command::Merge(a) if cli::shard::holds::<swirl_host::sweep::runs::Definition>(&a.dirs) => {
            swirl_host::sweep::cli::merge(a)
        }
        Command::Merge(a) => swirl_host::reproduce::cli::merge(a),
        Command::Completions(a) => cli::completions(a, Cli::command()),
        Command::Man(a) => cli::man(a, Cli::command()),
    })
}
