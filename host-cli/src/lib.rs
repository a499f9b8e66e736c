//! Host-side tooling for swirl: scenarios, runs, outputs.
