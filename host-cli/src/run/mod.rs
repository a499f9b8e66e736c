//! Running a scenario: build its world, step it through the plan with the
//! samples, checkpoints and dumps it asks for, and write its outputs.
//!
//! Dependencies point one way: `plan` and `world` know only the scenario,
//! `driver` steps a `world` through a `plan`, `checkpoint`, `dump` and
//! `output` build on `driver`'s samples, `record` writes a run directory
//! from `driver`'s hooks, `pool` runs many at once under one progress bar,
//! `staging` needs nothing but the file names.

pub mod checkpoint;
pub mod driver;
pub mod dump;
pub mod output;
pub mod plan;
pub mod pool;
pub mod record;
pub mod staging;
pub mod world;

pub use driver::{Ended, Hooks, RunFailure, Sample, Schedule, drive};
pub use plan::Plan;
pub use world::{Simulation, build};
