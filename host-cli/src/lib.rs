//! Host-side tooling for swirl (the `swirl` binary): scenarios, runs and
//! their outputs, validation against an independent reference, and the
//! paper's figures. The whole map, one line per module; dependencies point
//! down this list (a module uses only those above it, `cli` and the
//! commands use everything):
//!
//! - [`stats`]: Student-t intervals, Welch's test, circular means, line fits.
//! - [`stats::mean`]: time means of sampled series, plain and circular.
//! - [`scenario`]: scenario TOML ↔ [`scenario::Scenario`], key-named errors.
//! - `scenario::keys`: every key, its default and meaning, listed once.
//! - `scenario::parse`: text → table → validated scenario.
//! - `scenario::set`: `--set KEY=VALUE` overrides on the table.
//! - `scenario::error`: [`scenario::ScenarioError`], kernel errors → keys.
//! - `scenario::write`: a scenario as commented TOML.
//! - [`scenario::presets`]: the paper's set-ups as built-in scenarios.
//! - [`run`]: a scenario's world stepped through its plan, with outputs.
//! - [`run::world`]: the kernel world of a scenario behind
//!   [`run::Simulation`]; the one scalar × capacity dispatch.
//! - [`run::plan`]: a run's step count and sampling steps.
//! - [`run::driver`]: the one run loop; samples, frames, checkpoints,
//!   progress are its hooks, a stop flag (SIGINT/SIGTERM) ends it.
//! - [`run::pool`]: many runs on a rayon pool under one progress bar.
//! - [`run::record`]: a run directory written as the run goes.
//! - [`run::checkpoint`]: the checkpoint file (encode, decode, atomic save).
//! - [`run::dump`]: extended XYZ trajectory frames (OVITO, ParaView).
//! - [`run::output`]: `timeseries.csv`, `summary.json`, the time means.
//! - [`run::staging`]: output directories that appear whole or not at all.
//! - [`reference`]: the independent f64 reference integrator.
//! - [`validate`]: `swirl validate`, the kernel against the reference.
//! - [`reproduce`]: `swirl reproduce` and `swirl merge`, the paper's figures.
//! - [`sweep`]: `swirl sweep`, a scenario over a grid of values and seeds,
//!   its tables and plots.
//! - [`cli`]: exit codes, one-line errors, `swirl run` (its flags, the
//!   run, the closing report, signals), `swirl presets`, `swirl
//!   completions`, `swirl man`.
//! - [`cli::progress`]: the stderr progress bar of a run.
//! - [`cli::shard`]: `--shard K/N` and `swirl merge` for reproduce and
//!   sweep.

pub mod cli;
pub mod reference;
pub mod reproduce;
pub mod run;
pub mod scenario;
pub mod stats;
pub mod sweep;
pub mod validate;
