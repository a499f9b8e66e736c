//! Host-side tooling for swirl: scenarios, runs, outputs.
pub mod reference;
pub mod stats;
