//! Fig. 6's large intruder (D/d = 2.5, p < 1) and its ring: at 70 %
//! coverage the `large` section's intruder from R/2 and from the rim end
//! at one distance from the CM, about 4.3 cm, instead of at the CM. This
//! section asks the same of Fig. 6's other large-intruder p, 0.7 and 0.9
//! (70 % coverage), and scans the coverage at p = 0.5 to place where the
//! ring appears. Every point is two ensembles of the [`large`] set-up
//! that differ only in the start: r0 = R/2 and r0 = R - D - 0.1 d, both
//! at angle 180°.
//!
//! The ring criterion ([`Ring::of`]): the two starts' final distances to
//! the CM agree (Welch's 95 % interval of their difference contains 0 and
//! is narrower than ±[`RESOLUTION`]) at a distance whose 95 % upper bound
//! is beyond [`CENTRE`] from the CM. The coverage at which the ring
//! appears ([`Onset`]): the lowest scanned coverage from which on every
//! scanned coverage up to the highest has a ring.

pub(super) mod render;

use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::large::{self, Case, Outcome};
use crate::report::LEVEL;
use crate::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::stats::welch;
use swirl_kernel::scenes;

const D: f64 = scenes::BEAD_RADIUS;
const R: f64 = scenes::FIG1_PLATE.plate_radius;
/// The intruder's size, D/d.
pub const SIZE: f64 = 2.5;
/// Widest 95 % half-width (cm) of the two starts' end difference that
/// still counts as meeting: the intruder's radius (2.5 x 0.3 cm), so a
/// ring is placed to within about its own size.
pub const RESOLUTION: f64 = 0.75;
/// A meeting point whose 95 % upper bound is within this distance of
/// the CM (cm) is the centre, not a ring: the intruder's diameter.
pub const CENTRE: f64 = 2.0 * SIZE * D;
/// Coverage of the p scan.
pub const P_COVERAGE: f64 = 0.7;
/// p of the coverage scan (the `large` base case).
pub const SCAN_P: f64 = 0.5;

/// Fig. 6's other large-intruder p (at [`P_COVERAGE`]).
pub fn p_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.9]
    } else {
        vec![0.7, 0.9]
    }
}

/// The scanned coverages (area fraction, at [`SCAN_P`]).
pub fn coverages(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.5, 0.7]
    } else {
        vec![0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7]
    }
}

/// Where the intruder starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Start {
    /// r0 = R/2 (Fig. 6's start).
    Half,
    /// r0 = R - D - 0.1 d, at the rim.
    Rim,
}

impl Start {
    /// Starting distance from the plate centre (cm).
    pub fn r0(self) -> f64 {
        match self {
            Start::Half => 0.5 * R,
            Start::Rim => R - SIZE * D - 0.1 * D,
        }
    }
}

/// A job: p, coverage, start, run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// `p = (1 + D/d) / (1 + M/m)`.
    pub p: f64,
    /// Area fraction covered by the beads, intruder included.
    pub coverage: f64,
    /// Where the intruder starts.
    pub start: Start,
    /// Run of the ensemble.
    pub run: usize,
}

impl Key {
    /// The [`large`] case the job runs.
    pub fn case(&self) -> Case {
        case(self.p, self.coverage, self.start)
    }
}

/// The [`large`] case at `p`, `coverage`, `start`.
fn case(p: f64, coverage: f64, start: Start) -> Case {
    Case {
        name: match start {
            Start::Half => "R/2",
            Start::Rim => "rim",
        },
        change: "",
        size: SIZE,
        p,
        r0: start.r0(),
        coverage,
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let from = match self.start {
            Start::Half => "R/2",
            Start::Rim => "rim",
        };
        write!(
            f,
            "ring p={} coverage={} from {from} run {}",
            self.p, self.coverage, self.run
        )
    }
}

/// The points: `(p, coverage)`, the p scan first.
pub fn points(sizes: &Sizes) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = p_values(sizes)
        .into_iter()
        .map(|p| (p, P_COVERAGE))
        .collect();
    v.extend(coverages(sizes).into_iter().map(|c| (SCAN_P, c)));
    v
}

/// Every point x start x run (8 runs of 16 periods in full mode).
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 8);
    let periods = sizes.periods(1.5, 16.0);
    let mut v = Vec::new();
    for (p, coverage) in points(sizes) {
        for start in [Start::Half, Start::Rim] {
            for run in 0..runs {
                let key = Key {
                    p,
                    coverage,
                    start,
                    run,
                };
                let index = v.len();
                v.push(Job {
                    sets: key.case().sets(),
                    key: JobKey::Ring(key),
                    index,
                    preset: "fig1".into(),
                    seed: seed + index as u64,
                    periods,
                    sample_every: 0.1,
                    tracked: Vec::new(),
                });
            }
        }
    }
    v
}

/// A point's verdict by the ring criterion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ring {
    /// Both starts end at one distance: the pooled mean and its 95 %
    /// half-width (cm).
    At(f64, f64),
    /// Both starts end at one distance within [`CENTRE`] of the CM.
    Centre,
    /// The starts end at different distances (Welch 95 %).
    Apart,
    /// Fewer than 2 runs per start, or the difference's interval wider
    /// than ±[`RESOLUTION`].
    Unresolved,
}

impl Ring {
    /// The verdict from the two starts' per-run final distances (cm).
    pub fn of(half: &[f64], rim: &[f64]) -> Self {
        if half.len() < 2 || rim.len() < 2 {
            return Ring::Unresolved;
        }
        let d = welch(rim, half, LEVEL);
        if !d.consistent() {
            return Ring::Apart;
        }
        if d.half_width > RESOLUTION {
            return Ring::Unresolved;
        }
        let all: Vec<f64> = half.iter().chain(rim).copied().collect();
        let (m, h) = crate::report::interval(&all);
        if m + h < CENTRE {
            Ring::Centre
        } else {
            Ring::At(m, h)
        }
    }

    /// `ring`, `centre`, `apart`, `unresolved`.
    pub fn name(self) -> &'static str {
        match self {
            Ring::At(..) => "ring",
            Ring::Centre => "centre",
            Ring::Apart => "apart",
            Ring::Unresolved => "unresolved",
        }
    }
}

/// Where along the coverage scan the ring appears.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Onset {
    /// A ring at every scanned coverage from `above` up, none at `below`
    /// (the next lower one, decided).
    Between {
        /// Highest scanned coverage without a ring.
        below: f64,
        /// Lowest scanned coverage from which on there is a ring.
        above: f64,
    },
    /// A ring at every scanned coverage, this lowest one included.
    AtOrBelow(f64),
    /// No ring at the highest scanned coverage.
    Absent,
    /// The first point below the ring's run (or the highest) is
    /// unresolved: its coverage.
    Unresolved(f64),
}

/// The onset from the scan's `(coverage, verdict)` in rising coverage.
pub fn onset(scan: &[(f64, Ring)]) -> Onset {
    let mut above = None;
    for &(c, v) in scan.iter().rev() {
        match v {
            Ring::At(..) => above = Some(c),
            Ring::Unresolved => return Onset::Unresolved(c),
            Ring::Apart | Ring::Centre => {
                return above.map_or(Onset::Absent, |above| Onset::Between { below: c, above });
            }
        }
    }
    above.map_or(Onset::Absent, Onset::AtOrBelow)
}

/// One point: its two starts' outcomes and its verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// `p`.
    pub p: f64,
    /// Coverage (area fraction).
    pub coverage: f64,
    /// From R/2 and from the rim (`None` without finished runs).
    pub half: Option<Outcome>,
    /// From the rim.
    pub rim: Option<Outcome>,
    /// Welch's 95 % difference of the final distances, rim minus R/2
    /// (cm): difference, half-width.
    pub gap: (f64, f64),
    /// The ring criterion's verdict.
    pub ring: Ring,
}

/// The measurements of the section, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The points of the p scan (at [`P_COVERAGE`]).
    pub by_p: Vec<Point>,
    /// The points of the coverage scan (at [`SCAN_P`]), rising coverage.
    pub by_coverage: Vec<Point>,
    /// Where the ring appears along the coverage scan.
    pub onset: Onset,
    /// Drive periods per run.
    pub periods: f64,
}

fn point(results: &[JobResult], p: f64, coverage: f64) -> Result<Point, PaperError> {
    let of = |start: Start| -> Result<Option<Outcome>, PaperError> {
        let runs: Vec<&JobResult> = results
            .iter()
            .filter(|r| {
                r.failed.is_none()
                    && matches!(&r.job.key, JobKey::Ring(k)
                        if k.p == p && k.coverage == coverage && k.start == start)
            })
            .collect();
        large::outcome_of(&runs, case(p, coverage, start))
    };
    let (half, rim) = (of(Start::Half)?, of(Start::Rim)?);
    let ends = |o: &Option<Outcome>| o.as_ref().map_or(Vec::new(), |o| o.ends.clone());
    let (h, r) = (ends(&half), ends(&rim));
    let gap = if h.len() >= 2 && r.len() >= 2 {
        let d = welch(&r, &h, LEVEL);
        (d.diff, d.half_width)
    } else {
        (f64::NAN, f64::NAN)
    };
    Ok(Point {
        p,
        coverage,
        ring: Ring::of(&h, &r),
        half,
        rim,
        gap,
    })
}

/// Per point the two starts and the verdict; the onset along coverage.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let by_p = p_values(sizes)
        .into_iter()
        .map(|p| point(results, p, P_COVERAGE))
        .collect::<Result<Vec<_>, _>>()?;
    let by_coverage = coverages(sizes)
        .into_iter()
        .map(|c| point(results, SCAN_P, c))
        .collect::<Result<Vec<_>, _>>()?;
    let scan: Vec<(f64, Ring)> = by_coverage.iter().map(|p| (p.coverage, p.ring)).collect();
    Ok(Analysis {
        onset: onset(&scan),
        by_p,
        by_coverage,
        periods: results.first().map_or(0.0, |r| r.job.periods),
    })
}

/// The section's files (`ring.csv`, one chart) and its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results, sizes)?, sizes, dir)
}

#[cfg(test)]
mod tests;
