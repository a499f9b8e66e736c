//! The aggregation: what was measured per case, its medians, the fastest
//! LAMMPS deck that passed the trajectory check, and the ratio columns.

use super::{Plan, SAME_TRAJECTORY};
use crate::cases::Case;
use crate::check::Deviation;
use crate::lammps::{self, Drive};
use crate::sample::Sample;
use crate::table::median;
use crate::worker::Precision;

/// End-state distances to swirl f64 (`d`).
#[derive(Clone)]
pub struct Agreement {
    /// Every other swirl scalar of the plan against f64 (round-off, not
    /// checked), in plan order.
    pub swirl: Vec<(Precision, Deviation)>,
    /// Every LAMMPS deck against f64 (held to [`SAME_TRAJECTORY`]).
    pub lammps: Vec<(Drive, Deviation)>,
}

impl Agreement {
    /// The deviation of `precision` from f64, if it ran.
    pub fn of(&self, precision: Precision) -> Option<Deviation> {
        self.swirl
            .iter()
            .find(|(p, _)| *p == precision)
            .map(|(_, d)| *d)
    }

    /// The deviation of LAMMPS deck `drive` from f64, if it ran.
    pub fn deck(&self, drive: Drive) -> Option<Deviation> {
        self.lammps
            .iter()
            .find(|(d, _)| *d == drive)
            .map(|(_, d)| *d)
    }
}

/// All measurements of one case.
pub struct Measured {
    pub case: Case,
    /// The timed runs of each scalar of the plan, in plan order.
    pub swirl: Vec<(Precision, Vec<Sample>)>,
    /// The timed runs of each LAMMPS deck, in plan order.
    pub lammps: Vec<(Drive, Vec<lammps::Outcome>)>,
    /// After the check steps from the kicked state.
    pub early: Agreement,
    /// At the end of the first timed window.
    pub late: Agreement,
}

/// Which clock a table uses.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Clock {
    /// Time on a CPU (does not count time other processes held the core).
    Cpu,
    /// Wall time.
    Wall,
}

/// The sides of a comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Swirl(Precision),
    Lammps(Drive),
    /// The LAMMPS deck of the case's lowest median CPU cost among those
    /// that passed the trajectory check ([`Measured::fastest`]).
    Fastest,
}

impl Side {
    /// `"swirl f32"`, ..., `"LAMMPS gravity"`, `"LAMMPS fastest"`.
    pub fn label(self) -> String {
        format!("{} {}", self.owner(), self.short())
    }

    /// `"swirl"` or `"LAMMPS"`.
    fn owner(self) -> &'static str {
        match self {
            Side::Swirl(_) => "swirl",
            Side::Lammps(_) | Side::Fastest => "LAMMPS",
        }
    }

    /// `"f32"`, ..., `"addforce"`, `"fastest"`.
    pub fn short(self) -> &'static str {
        match self {
            Side::Swirl(p) => p.label(),
            Side::Lammps(d) => d.fix(),
            Side::Fastest => "fastest",
        }
    }
}

/// A ratio column: steps per second of `faster` over those of `slower`,
/// i.e. the cost per bead-step of `slower` over that of `faster`.
pub struct Ratio {
    pub header: String,
    pub faster: Side,
    pub slower: Side,
    /// Decimals shown.
    pub digits: usize,
}

/// The ratio columns that the plan's sides allow: each swirl scalar
/// against LAMMPS's fastest deck (speed, > 1 = swirl faster), f32 against
/// f64 (speed), and fixed against f32 as a cost (> 1 = fixed slower; the
/// goal is at most 2, docs/performance.md).
pub fn ratios(plan: &Plan<'_>) -> Vec<Ratio> {
    let has = |p| plan.scalars.contains(&p);
    let mut out = Vec::new();
    if plan.lmp.is_some() && !plan.drives.is_empty() {
        for &p in plan
            .scalars
            .iter()
            .filter(|p| !matches!(p, Precision::Fixed | Precision::FixedPairs))
        {
            out.push(Ratio {
                header: format!("{} / LAMMPS", p.label()),
                faster: Side::Swirl(p),
                slower: Side::Fastest,
                digits: 1,
            });
        }
    }
    if has(Precision::F32) && has(Precision::F64) {
        out.push(Ratio {
            header: "f32 / f64".into(),
            faster: Side::Swirl(Precision::F32),
            slower: Side::Swirl(Precision::F64),
            digits: 2,
        });
    }
    for (f32, fixed) in [
        (Precision::F32, Precision::Fixed),
        (Precision::F32Pairs, Precision::FixedPairs),
    ] {
        if has(f32) && has(fixed) {
            out.push(Ratio {
                header: format!("{} cost / {} cost", fixed.label(), f32.label()),
                faster: Side::Swirl(f32),
                slower: Side::Swirl(fixed),
                digits: 2,
            });
        }
    }
    out
}

/// The sides of the plan: its swirl scalars, then each LAMMPS deck.
pub fn sides(plan: &Plan<'_>) -> Vec<Side> {
    let mut sides: Vec<Side> = plan.scalars.iter().map(|&p| Side::Swirl(p)).collect();
    if plan.lmp.is_some() {
        sides.extend(plan.drives.iter().map(|&d| Side::Lammps(d)));
    }
    sides
}

/// The median of `values`, NaN when empty.
pub fn med(values: impl Iterator<Item = f64>) -> f64 {
    median(&values.collect::<Vec<_>>()).unwrap_or(f64::NAN)
}

impl Measured {
    /// The timed runs of `precision` (empty if it did not run).
    pub fn samples(&self, precision: Precision) -> &[Sample] {
        self.swirl
            .iter()
            .find(|(p, _)| *p == precision)
            .map_or(&[], |(_, v)| v.as_slice())
    }

    /// The timed runs of LAMMPS deck `drive` (empty if it did not run).
    pub fn outcomes(&self, drive: Drive) -> &[lammps::Outcome] {
        self.lammps
            .iter()
            .find(|(d, _)| *d == drive)
            .map_or(&[], |(_, v)| v.as_slice())
    }

    /// The LAMMPS deck of the lowest median CPU time among those whose
    /// check stayed within [`SAME_TRAJECTORY`]; `None` if none did.
    pub fn fastest(&self) -> Option<Drive> {
        self.lammps
            .iter()
            .filter(|(d, _)| {
                self.early
                    .deck(*d)
                    .is_some_and(|dev| dev.max <= SAME_TRAJECTORY)
            })
            .map(|(d, _)| {
                (
                    *d,
                    med(self.seconds(Side::Lammps(*d), Clock::Cpu).into_iter()),
                )
            })
            .filter(|(_, s)| s.is_finite())
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(d, _)| d)
    }

    /// Seconds of each timed run of `side` on `clock`.
    pub fn seconds(&self, side: Side, clock: Clock) -> Vec<f64> {
        match side {
            Side::Swirl(p) => self
                .samples(p)
                .iter()
                .map(|s| match clock {
                    Clock::Cpu => s.cpu_seconds,
                    Clock::Wall => s.seconds,
                })
                .collect(),
            Side::Lammps(d) => self
                .outcomes(d)
                .iter()
                .map(|o| match clock {
                    Clock::Cpu => o.cpu_seconds,
                    Clock::Wall => o.seconds,
                })
                .collect(),
            Side::Fastest => self
                .fastest()
                .map_or_else(Vec::new, |d| self.seconds(Side::Lammps(d), clock)),
        }
    }

    /// Median steps per second of `side` on `clock` (NaN if it did not
    /// run).
    pub fn steps_per_second(&self, side: Side, clock: Clock, steps: u64) -> f64 {
        med(self
            .seconds(side, clock)
            .into_iter()
            .map(|s| steps as f64 / s))
    }

    /// Median nanoseconds per bead-step of `side` on `clock`.
    pub fn ns_per_bead_step(&self, side: Side, clock: Clock, steps: u64) -> f64 {
        1e9 / (self.steps_per_second(side, clock, steps) * self.case.beads as f64)
    }

    /// The value of ratio `r` on `clock`.
    pub fn ratio(&self, r: &Ratio, clock: Clock, steps: u64) -> f64 {
        self.steps_per_second(r.faster, clock, steps)
            / self.steps_per_second(r.slower, clock, steps)
    }
}
