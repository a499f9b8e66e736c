//! Scenario files: a flat TOML table whose keys follow the paper's symbols
//! (`N`, `d`, `m`, `R`, `A`, `f` or `w`, `eps`, ...), plus run settings and
//! an array of `[[intruder]]` tables.
//!
//! Loading goes text → [`toml::Table`] ([`parse_table`]) → optional `--set`
//! overrides on the table ([`apply_override`]) → [`Scenario`]
//! ([`Scenario::from_table`]). Every problem is a [`ScenarioError`] that
//! names the key. The keys and their defaults are listed once, in [`KEYS`]
//! and [`INTRUDER_KEYS`].
//!
//! - `keys`: the documented keys, defaults and meanings.
//! - `parse`: text and tables to a validated [`Scenario`].
//! - `set`: `--set KEY=VALUE` overrides.
//! - `error`: [`ScenarioError`] and the kernel-error-to-key map.
//! - `write`: [`Scenario::to_toml`].
//! - `file`: [`read_file`], size-capped before parsing.
//! - [`presets`]: the paper's set-ups as built-in scenarios.

mod error;
mod file;
mod keys;
mod parse;
pub mod presets;
mod set;
mod write;

pub use error::ScenarioError;
pub use file::{FileError, MAX_FILE_BYTES, read_file};
pub use keys::{INTRUDER_KEYS, KEYS, KeyDefault, KeyDoc};
pub use parse::{closest, parse_table};
pub use set::{Override, Setting, apply_override};

use crate::units::UnitSystem;
use serde::Deserialize;
use std::f64::consts::PI;
use swirl_kernel::{IntruderAt, Params, Resolved, Stiffness, TimeStep};

/// The largest world the host builds: `N` plus intruders may not exceed it.
/// The kernel's own bound: bead indices are `u16`.
pub(crate) const MAX_BEADS: usize = 65_535;

/// The most `[[intruder]]` tables a scenario may hold, counted before any
/// is read (the paper's scenes have one or two).
pub(crate) const MAX_INTRUDERS: usize = 8192;

/// Kernel scalar type of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ScalarKind {
    /// `f32`.
    F32,
    /// `f64`.
    F64,
    /// Fixed point, `swirl_kernel::Fixed` (I16F48).
    Fixed,
}

impl ScalarKind {
    /// `"f32"`, `"f64"` or `"fixed"`.
    pub const fn name(self) -> &'static str {
        match self {
            ScalarKind::F32 => "f32",
            ScalarKind::F64 => "f64",
            ScalarKind::Fixed => "fixed",
        }
    }
}

/// Which kernel world steps a run. All step to the same bits and write
/// the same checkpoint bytes, so a run's outputs do not depend on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum WorldKind {
    /// `PairListWorld` (a neighbour list with a skin, 16 B more per
    /// bead): the faster one, the default.
    #[default]
    Pairs,
    /// The plain `World` (the cell list alone).
    Plain,
    /// `SpreadWorld`: the pair list's work cut into jobs for every core
    /// (`run::threads`; 4 pairs per bead, 89 B more per bead in f32).
    Threads,
}

impl WorldKind {
    /// `"pairs"` or `"plain"`.
    pub(crate) const fn name(self) -> &'static str {
        match self {
            WorldKind::Pairs => "pairs",
            WorldKind::Plain => "plain",
            WorldKind::Threads => "threads",
        }
    }
}

/// The drive frequency as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Frequency {
    /// `f` (cycles per time unit).
    Hz(f64),
    /// `w` (rad per time unit).
    Angular(f64),
}

impl From<swirl_kernel::scenes::Frequency> for Frequency {
    fn from(f: swirl_kernel::scenes::Frequency) -> Self {
        match f {
            swirl_kernel::scenes::Frequency::Hz(f) => Frequency::Hz(f),
            swirl_kernel::scenes::Frequency::Angular(w) => Frequency::Angular(w),
        }
    }
}

impl Frequency {
    /// Angular frequency `w` (rad per time unit).
    pub fn omega(self) -> f64 {
        match self {
            Frequency::Hz(f) => 2.0 * PI * f,
            Frequency::Angular(w) => w,
        }
    }

    fn key(self) -> &'static str {
        match self {
            Frequency::Hz(_) => "f",
            Frequency::Angular(_) => "w",
        }
    }
}

/// An intruder as the scenario gives it (scenario units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intruder {
    /// Radius `D`.
    pub radius: f64,
    /// Mass `M`.
    pub mass: f64,
    /// Initial distance of its centre from the plate centre.
    pub r0: f64,
    /// Initial direction, degrees counter-clockwise from `+x` (the drive
    /// direction at `t = 0`).
    pub angle_deg: f64,
}

impl Intruder {
    /// The direction an intruder starts in when `angle_deg` is left out:
    /// the drive direction at `t = 0` (degrees).
    pub(crate) const DEFAULT_ANGLE_DEG: f64 = 0.0;

    /// The migration parameter `p = (1 + D/d) / (1 + M/m)` of the paper:
    /// `p < 1` migrates towards the CM, `p > 1` away from it.
    pub fn p(&self, d: f64, m: f64) -> f64 {
        (1.0 + self.radius / d) / (1.0 + self.mass / m)
    }
}

/// How long to run and what to record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    /// Run length in drive periods (`> 0`).
    pub periods: f64,
    /// Sampling interval in drive periods (`> 0`).
    pub sample_every: f64,
    /// Start of the time means (time units, `>= 0`, before the end);
    /// `None`: half the run.
    pub(crate) average_from: Option<f64>,
    /// Placement seed (at most `i64::MAX`, the TOML integer range).
    pub seed: u64,
    /// Kernel scalar type.
    pub scalar: ScalarKind,
    /// The world that steps it (same bits either way).
    pub(crate) world: WorldKind,
}

impl RunSettings {
    /// The run settings a scenario may leave out: 10 periods, a sample
    /// every 0.05 periods, means over the second half, seed 1, `f32`.
    pub(crate) const DEFAULT: RunSettings = RunSettings {
        periods: 10.0,
        sample_every: 0.05,
        average_from: None,
        seed: 1,
        scalar: ScalarKind::F32,
        world: WorldKind::Pairs,
    };
}

/// A validated scenario: the physics, the beads and the run settings, as
/// given (so that [`Scenario::to_toml`] round-trips exactly).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Label (`name` key), if given.
    pub name: Option<String>,
    /// One-line description, if given.
    pub(crate) description: Option<String>,
    /// Background beads `N` (`>= 1`).
    pub n_beads: usize,
    /// Background bead radius `d`.
    pub bead_radius: f64,
    /// Background bead mass `m`.
    pub bead_mass: f64,
    /// Plate radius `R`.
    pub plate_radius: f64,
    /// Drive amplitude `A`.
    pub amplitude: f64,
    /// Drive frequency, `f` or `w`.
    pub frequency: Frequency,
    /// Restitution coefficient.
    pub eps: f64,
    /// Viscous wall friction `mu_k` (1/time).
    pub mu_k: f64,
    /// Coulomb wall friction `mu_c`.
    pub(crate) mu_c: f64,
    /// Bottom friction `mu_b` (1/time): viscous drag relative to the plate.
    pub mu_b: f64,
    /// `k` or `max_overlap`.
    pub stiffness: Stiffness,
    /// `dt` or `steps_per_contact`.
    pub time_step: TimeStep,
    /// Intruders, placed first (bead indices `0..intruders.len()`).
    pub intruders: Vec<Intruder>,
    /// Run settings.
    pub run: RunSettings,
    /// The unit system the values are in (labels only).
    pub units: UnitSystem,
}

impl Scenario {
    /// The kernel parameters.
    pub fn params(&self) -> Params {
        Params {
            bead_radius: self.bead_radius,
            bead_mass: self.bead_mass,
            plate_radius: self.plate_radius,
            amplitude: self.amplitude,
            omega: self.frequency.omega(),
            eps: self.eps,
            mu_k: self.mu_k,
            mu_c: self.mu_c,
            mu_b: self.mu_b,
            stiffness: self.stiffness,
            time_step: self.time_step,
        }
    }

    /// The kernel's validation of [`Scenario::params`], its error mapped
    /// to the scenario key.
    pub fn resolved(&self) -> Result<Resolved, ScenarioError> {
        self.params().validate().map_err(|e| self.kernel_error(e))
    }

    /// The intruders as the kernel's placement wants them (angle in rad).
    pub(crate) fn intruder_placements(&self) -> Vec<IntruderAt> {
        self.intruders
            .iter()
            .map(|b| IntruderAt {
                radius: b.radius,
                mass: b.mass,
                distance: b.r0,
                angle: b.angle_deg.to_radians(),
            })
            .collect()
    }

    /// Background beads plus intruders.
    pub fn total_beads(&self) -> usize {
        self.n_beads + self.intruders.len()
    }

    /// Drive period `2 pi / w` (time units).
    pub fn period(&self) -> f64 {
        2.0 * PI / self.frequency.omega()
    }

    /// Run length `periods * 2 pi / w` (time units).
    pub(crate) fn duration(&self) -> f64 {
        self.run.periods * self.period()
    }

    /// Start of the time means: `average_from`, or half the run.
    pub fn average_from(&self) -> f64 {
        self.run.average_from.unwrap_or(0.5 * self.duration())
    }
}
