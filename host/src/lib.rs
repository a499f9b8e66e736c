//! Host-side library of swirl: scenarios, runs and their outputs, the
//! independent f64 reference, validation against it, sweeps, statistics,
//! shard files and charts. The `swirl` binary (`swirl-cli`) and the
//! paper's reproduction (`swirl-paper`) build on it. The whole map, one
//! line per module; a module uses only those above it in this list:
//!
//! - [`text`]: numbers, counts and echoed input in messages.
//! - [`units`]: unit systems, column units, the `*.units.json` sidecars.
//! - [`stats`]: Student-t intervals, Welch's test, circular means, line fits.
//! - [`stats::mean`]: time means of sampled series, plain and circular.
//! - [`stats::bounded`]: intervals inside their quantity's range.
//! - [`scenario`]: scenario TOML ↔ [`scenario::Scenario`], key-named errors.
//! - `scenario::keys`: every key, its default and meaning, listed once.
//! - `scenario::parse`: text → table → validated scenario.
//! - `scenario::set`: `--set KEY=VALUE` overrides on the table, and typed
//!   [`scenario::Override`]s.
//! - `scenario::error`: [`scenario::ScenarioError`], kernel errors → keys.
//! - `scenario::write`: a scenario as commented TOML, or as a table.
//! - [`scenario::presets`]: the paper's set-ups as built-in scenarios.
//! - [`run`]: a scenario's world stepped through its plan, with outputs.
//! - [`run::world`]: the kernel world of a scenario behind
//!   [`run::Simulation`]; the one scalar × capacity dispatch.
//! - [`run::plan`]: a run's step count and sampling steps.
//! - [`run::driver`]: the one run loop; samples, frames, checkpoints,
//!   progress are its hooks, a stop flag (SIGINT/SIGTERM) ends it.
//! - [`run::error`]: the run layer's errors ([`run::RunError`],
//!   [`run::StateError`]); it wraps the errors of `record` and `ledger`
//!   below, which return it from their hooks (the one cycle in this list).
//! - [`run::pool`]: many runs on a rayon pool under one progress bar.
//! - [`run::record`]: a run directory written as the run goes.
//! - [`run::checkpoint`]: the checkpoint file (encode, decode, atomic save).
//! - [`run::damage`]: why `--resume` refuses a file of a run directory.
//! - [`run::dump`]: extended XYZ trajectory frames (OVITO, ParaView).
//! - [`run::output`]: `timeseries.csv`, `summary.json`, the time means.
//! - [`run::staging`]: output directories that appear whole or not at all.
//! - [`reference`]: the independent f64 reference integrator.
//! - [`chart`]: the one chart type (plotters SVG; PNG with feature `png`).
//! - [`fields`]: coarse-grained fields (Lucy kernel): radial profiles about
//!   the plate centre and the CM, a map of the plate (`--fields-every`).
//! - [`shard`]: shard files of a job list (`--shard K/N`, `swirl merge`):
//!   their format, digest and checks, and the merge.
//! - [`validate`]: the kernel against the reference (`swirl validate`).
//! - [`sweep`]: a scenario over a grid of values and seeds, its tables and
//!   plots (`swirl sweep`).

pub mod chart;
pub mod fields;
pub mod reference;
pub mod run;
pub mod scenario;
pub mod shard;
pub mod stats;
pub mod sweep;
pub mod text;
pub mod units;
pub mod validate;
