//! Running a scenario: build its world, step it through the plan with the
//! samples, checkpoints and dumps it asks for, and write its outputs.
//!
//! Dependencies point one way: `plan` and `world` know only the scenario,
//! `driver` steps a `world` through a `plan`, `checkpoint`, `dump` and
//! `output` build on `driver`'s samples, `record` writes a run directory
//! from `driver`'s hooks after `resume` checked the directory it
//! continues, `pool` runs many at once under one progress bar, `staging`
//! needs nothing but the file names, `ledger` steps a `world` with the
//! kernel's energy ledger and writes its file from `driver`'s hooks;
//! `atomic` (whole files) and `lock` (one writer per directory) need
//! nothing at all.

pub mod atomic;
pub mod checkpoint;
pub(crate) mod damage;
pub(crate) mod driver;
pub mod dump;
pub(crate) mod error;
pub mod ledger;
pub mod lock;
pub mod output;
pub(crate) mod plan;
pub mod pool;
pub mod record;
pub mod resume;
pub mod staging;
pub mod threads;
pub mod world;

pub use driver::{Ended, Hooks, RunFailure, Sample, Schedule, drive};
pub use error::{RunError, StateError};
pub use plan::Plan;
pub use world::{Simulation, build};
