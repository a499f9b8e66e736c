//! `swirl sweep`: a scenario run over a grid of parameter values and
//! seeds ([`grid`]), every run reduced to time means and drifts
//! ([`runs`]), tidy and aggregated tables ([`tables`]), default plots
//! ([`plots`]), the runs' coarse-grained fields aggregated ([`fields`]),
//! the `[sweep]` table of a scenario file ([`file`]), and shards for
//! clusters that `swirl merge` combines into the same bytes ([`crate::shard`]). See `docs/sweep.md`.

mod error;
pub mod fields;
pub mod file;
pub mod grid;
pub mod plots;
pub mod runs;
pub mod tables;

pub use error::{OutputError, ResultError, RunFailure, SweepError};
