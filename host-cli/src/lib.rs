//! Host-side tooling for swirl: scenarios, runs, outputs.
//!
//! - [`scenario`]: scenario TOML ↔ [`scenario::Scenario`] (kernel
//!   parameters, beads, run settings), `--set` overrides, key-named errors.
//! - [`presets`]: the paper's set-ups as built-in scenarios.
//! - [`world`]: a kernel world for a scenario and seed, any scalar and
//!   capacity, behind [`world::Simulation`].
//! - [`run`]: stepping a world through a run and sampling it.
//! - [`mean`]: time means and circular means.
//! - [`output`]: `timeseries.csv`, `summary.json`, staged output
//!   directories.
//! - [`progress`]: the stderr progress bar.
//! - [`cli`]: the `swirl` subcommands, exit codes, one-line errors.

pub mod checkpoint;
pub mod cli;
pub mod mean;
pub mod output;
pub mod presets;
pub mod progress;
pub mod reference;
pub mod reproduce;
pub mod run;
pub mod scenario;
pub mod stats;
pub mod validate;
pub mod world;
pub mod xyz;
