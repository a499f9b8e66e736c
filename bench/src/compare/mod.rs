//! swirl against LAMMPS: each case run as the swirl scalars of
//! [`Plan::scalars`] and as LAMMPS with each drive deck of
//! [`Plan::drives`], interleaved, `runs` times, every child pinned to core
//! 0. The jobs, one file each: [`run`] measures, [`measured`] aggregates
//! (medians, the fastest LAMMPS deck, ratios), [`render`] and
//! [`render_check`] write markdown, [`data`] writes the CSV files the docs
//! quote.

mod data;
mod measured;
mod render;
mod render_check;
mod run;

use crate::cases::Case;
use crate::lammps::Drive;
use crate::worker::Precision;
use std::path::Path;

pub use data::write as write_data;
pub use measured::Measured;
pub use run::run;

/// What to compare.
pub struct Plan<'a> {
    /// The systems.
    pub cases: &'a [Case],
    /// The swirl scalars, in run order, without repeats; must hold
    /// `Precision::F64`, the reference of the trajectory check.
    pub scalars: &'a [Precision],
    /// Repetitions of each measurement (the median is reported).
    pub runs: usize,
    /// Timed steps per run.
    pub steps: u64,
    /// Steps of the trajectory check, from the placed beads with random
    /// velocities.
    pub check_steps: u64,
    /// `lmp`, if installed.
    pub lmp: Option<&'a Path>,
    /// LAMMPS neighbour skin (cm).
    pub skin: f64,
    /// The LAMMPS drive decks to run, each checked and timed; the ratios
    /// are taken against the cheapest of those that pass the check.
    pub drives: &'a [Drive],
}

/// Largest per-bead distance (in `d`) between LAMMPS and swirl f64 after
/// the check steps that still counts as round-off. Measured (swirl375,
/// 2000 steps): 2e-10 d; swirl f32 against f64 1e-1 d; LAMMPS with the
/// bead-wall `gamma_n` 1 % off 2e-4 d, with `mu_C` 2 % off 1e-3 d, with
/// the bead-bead `gamma_n` of the wall 2e-1 d.
pub const SAME_TRAJECTORY: f64 = 1e-6;

/// The result of a comparison.
pub struct Report {
    /// Markdown.
    pub markdown: String,
    /// `false` if a LAMMPS deck and swirl f64 parted by more than
    /// [`SAME_TRAJECTORY`] in some case.
    pub same_physics: bool,
    /// The measurements, for [`write_data`].
    pub measured: Vec<Measured>,
}
