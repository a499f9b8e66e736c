//! Host-side library of swirl: scenarios, runs and their outputs, the
//! independent f64 reference, validation against it, sweeps, statistics,
//! shard files and charts. The `swirl` binary (`swirl-cli`), the paper's
//! reproduction (`swirl-paper`), the bench, the fuzz targets and the
//! Python package build on it; an item is `pub` only when one of them
//! needs it, the rest is `pub(crate)` or private.
//!
//! The top-level modules, one line each. Outside its tests, a module uses
//! only those above it in this list:
//!
//! - [`text`]: numbers, counts and echoed input in messages.
//! - [`units`]: unit systems, column units, the `*.units.json` sidecars.
//! - [`stats`]: Student-t intervals, Welch's test, circular means, line
//!   fits; [`stats::mean`] time means of sampled series, `stats::bounded`
//!   intervals inside their quantity's range.
//! - [`scenario`]: scenario TOML ↔ [`scenario::Scenario`], key-named errors,
//!   typed [`scenario::Override`]s, [`scenario::presets`] (the paper's
//!   set-ups as built-in scenarios). Inside it `keys` (every key, its
//!   default and meaning, listed once), `parse`, `set`, `error`, `write`.
//! - [`run`]: a scenario's world stepped through its plan, with outputs:
//!   [`run::world`] (the one scalar × capacity dispatch behind
//!   [`run::Simulation`]), `plan`, `driver` (the one run loop; samples,
//!   frames, checkpoints and progress are its hooks), `error`
//!   ([`run::RunError`], [`run::StateError`]), [`run::pool`],
//!   [`run::record`], [`run::checkpoint`], [`run::resume`],
//!   [`run::dump`], [`run::output`], [`run::staging`], [`run::atomic`],
//!   [`run::lock`], [`run::threads`], [`run::ledger`].
//!   Its submodules are one layer and use each other (the run's errors
//!   wrap those of the recorder and the ledger, whose hooks return them).
//! - `reference` (crate-private): the independent f64 reference integrator
//!   and its energy ledger.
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
pub(crate) mod reference;
pub mod run;
pub mod scenario;
pub mod shard;
pub mod stats;
pub mod sweep;
pub mod text;
pub mod units;
pub mod validate;
