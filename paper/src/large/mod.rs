//! Fig. 6's large intruders: why a D = 2.5 d intruder with p < 1 drifts
//! away from the CM in the Fig. 6 set-up (R = 6.9 cm, A = 1.8 cm,
//! f = 1.2 Hz). Controlled ensembles that change one thing at a time from
//! the Fig. 6 case `D/d = 2.5, p = 0.5` (started at R/2 opposite the
//! initial drive direction, 70 % coverage): the starting radius, the
//! coverage, and (at the same p) the intruder's size; every run is 16 periods
//! (Fig. 6's: 12), and the drift is measured in three windows
//! so the run length is varied within the same runs.
//!
//! Drift: per run, the slope of a straight line through `|r_i - r_cm|(t)`
//! over a window (cm per drive period); per case and window, the ensemble
//! mean with its 95 % t interval over seeds.

use super::ensemble::{Job, JobResult};
use super::fit::line;
use super::report::interval;
use crate::PaperError;
mod render;

use super::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::scenario::Override;
use swirl_kernel::scenes;

const D: f64 = scenes::BEAD_RADIUS;
const M: f64 = scenes::BEAD_MASS;
const R: f64 = scenes::FIG1_PLATE.plate_radius;

/// One controlled case.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// Short name (job labels, CSV).
    pub name: &'static str,
    /// What differs from the base case.
    pub change: &'static str,
    /// `D/d`.
    pub size: f64,
    /// `p = (1 + D/d) / (1 + M/m)`.
    pub p: f64,
    /// Starting distance from the plate centre (cm).
    pub r0: f64,
    /// Area fraction covered by the beads, intruder included.
    pub coverage: f64,
}

impl Case {
    /// `M/m` from `p`.
    pub fn mass_ratio(&self) -> f64 {
        (1.0 + self.size) / self.p - 1.0
    }

    /// Background beads for the coverage.
    pub fn beads(&self) -> usize {
        let radius = self.size * D;
        ((self.coverage * R * R - radius * radius) / (D * D)).round() as usize
    }

    /// The `fig1` preset's overrides for the case: N, the intruder's
    /// size, mass and start (angle 180°).
    pub fn sets(&self) -> Vec<Override> {
        vec![
            Override::int("N", self.beads() as i64),
            Override::float("intruder[0].D", self.size * D),
            Override::float("intruder[0].M", self.mass_ratio() * M),
            Override::float("intruder[0].r0", self.r0),
            Override::float("intruder[0].angle_deg", 180.0),
        ]
    }
}

/// The base case and the one-change variants.
pub const CASES: [Case; 4] = [
    Case {
        name: "base",
        change: "none (the Fig. 6 case D/d = 2.5, p = 0.5)",
        size: 2.5,
        p: 0.5,
        r0: 0.5 * R,
        coverage: 0.7,
    },
    Case {
        name: "rim",
        change: "started at the rim, r0 = R - D - 0.1 d",
        size: 2.5,
        p: 0.5,
        r0: R - 2.5 * D - 0.1 * D,
        coverage: 0.7,
    },
    Case {
        name: "cov50",
        change: "50 % coverage",
        size: 2.5,
        p: 0.5,
        r0: 0.5 * R,
        coverage: 0.5,
    },
    Case {
        name: "small",
        change: "smaller intruder at the same p: D/d = 1.5, M/m = 4",
        size: 1.5,
        p: 0.5,
        r0: 0.5 * R,
        coverage: 0.7,
    },
];

/// A job of the large-intruder claim: the case (index into [`CASES`])
/// and the run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Index of the case in [`CASES`].
    pub case: usize,
    /// Run of the ensemble.
    pub run: usize,
}

impl Key {
    /// Whether the job is one of `case`'s.
    fn of(&self, case: Case) -> bool {
        CASES.get(self.case) == Some(&case)
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = CASES.get(self.case).map_or("unknown case", |c| c.name);
        write!(f, "{name} run {}", self.run)
    }
}

/// Ensembles per case.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 12);
    let periods = sizes.periods(1.5, 16.0);
    let mut v = Vec::new();
    for (case, c) in CASES.iter().enumerate() {
        for k in 0..runs {
            let index = v.len();
            v.push(Job {
                key: JobKey::Large(Key { case, run: k }),
                index,
                preset: "fig1".into(),
                sets: c.sets(),
                seed: seed + index as u64,
                periods,
                sample_every: 0.1,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// A drift's direction from its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Away from the CM (interval above 0).
    Outward,
    /// Towards the CM (interval below 0).
    Inward,
    /// Interval contains 0.
    Undecided,
}

impl Direction {
    /// From a mean and its 95 % half-width.
    pub fn of(mean: f64, half: f64) -> Self {
        if !(mean.is_finite() && half.is_finite()) || (mean - half <= 0.0 && mean + half >= 0.0) {
            Self::Undecided
        } else if mean > 0.0 {
            Self::Outward
        } else {
            Self::Inward
        }
    }

    /// `outward`, `inward`, `undecided`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Outward => "outward",
            Self::Inward => "inward",
            Self::Undecided => "undecided",
        }
    }
}

/// Window edges (periods): thirds of the run after the first period.
pub fn windows(periods: f64) -> [f64; 4] {
    let start = if periods >= 6.0 { 1.0 } else { 0.0 };
    let w = (periods - start) / 3.0;
    [start, start + w, start + 2.0 * w, periods]
}

/// One case's results.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The case.
    pub case: Case,
    /// Runs that finished.
    pub runs: usize,
    /// Drift (cm per period) over the whole run after the first window
    /// edge: mean, 95 % half-width.
    pub drift: (f64, f64),
    /// Drift per window: mean, 95 % half-width.
    pub by_window: [(f64, f64); 3],
    /// Distance to the CM at the first window edge and at the end (cm):
    /// mean, 95 % half-width.
    pub start: (f64, f64),
    /// At the end.
    pub end: (f64, f64),
    /// Per run, the distance to the CM at the end (cm).
    pub ends: Vec<f64>,
}

impl Outcome {
    /// Direction over the whole run.
    pub fn direction(&self) -> Direction {
        Direction::of(self.drift.0, self.drift.1)
    }

    /// Whether the direction is settled: decided over the whole run and
    /// not reversed (decided the other way) in any window.
    pub fn settled(&self) -> bool {
        let d = self.direction();
        d != Direction::Undecided
            && self.by_window.iter().all(|w| {
                let x = Direction::of(w.0, w.1);
                x == d || x == Direction::Undecided
            })
    }
}

/// The variants whose direction differs from the base case's (the
/// changes that account for the base direction), by name.
pub fn reversing(outcomes: &[Outcome]) -> Vec<&'static str> {
    let Some(base) = outcomes.first() else {
        return Vec::new();
    };
    outcomes[1..]
        .iter()
        .filter(|o| o.direction() != base.direction())
        .map(|o| o.case.name)
        .collect()
}

fn slope(t: &[f64], y: &[f64], from: f64, to: f64, period: f64) -> Option<f64> {
    let (ft, fy): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(y)
        .filter(|(t, _)| **t >= from - 1e-9 && **t <= to + 1e-9)
        .map(|(a, b)| (*a, *b))
        .unzip();
    line(&ft, &fy, None).map(|f| f.slope * period)
}

fn outcome(results: &[JobResult], case: Case) -> Result<Option<Outcome>, PaperError> {
    let runs: Vec<&JobResult> = results
        .iter()
        .filter(|r| r.failed.is_none() && matches!(&r.job.key, JobKey::Large(k) if k.of(case)))
        .collect();
    outcome_of(&runs, case)
}

/// `case`'s outcome over its finished `runs` (`None` without any).
pub(crate) fn outcome_of(runs: &[&JobResult], case: Case) -> Result<Option<Outcome>, PaperError> {
    let Some(first) = runs.first() else {
        return Ok(None);
    };
    let period = first.job.scenario()?.period();
    let e = windows(first.job.periods).map(|x| x * period);
    let mut whole = Vec::new();
    let mut parts: [Vec<f64>; 3] = Default::default();
    let (mut d0, mut d1) = (Vec::new(), Vec::new());
    for r in runs {
        let (t, y) = (r.column_or_empty("t"), r.column_or_empty("dist_0"));
        if let Some(s) = slope(&t, &y, e[0], e[3], period) {
            whole.push(s);
        }
        for (k, part) in parts.iter_mut().enumerate() {
            if let Some(s) = slope(&t, &y, e[k], e[k + 1], period) {
                part.push(s);
            }
        }
        if let Some(i) = t.iter().position(|&x| x >= e[0] - 1e-9) {
            d0.push(y[i]);
        }
        if let Some(&last) = y.last() {
            d1.push(last);
        }
    }
    if whole.is_empty() {
        return Ok(None);
    }
    Ok(Some(Outcome {
        case,
        runs: whole.len(),
        drift: interval(&whole),
        by_window: [
            interval(&parts[0]),
            interval(&parts[1]),
            interval(&parts[2]),
        ],
        start: interval(&d0),
        end: interval(&d1),
        ends: d1,
    }))
}

/// Mean distance to the CM over the runs of `case`, per sample.
fn mean_path(results: &[JobResult], case: Case) -> Vec<(f64, f64)> {
    let runs: Vec<&JobResult> = results
        .iter()
        .filter(|r| r.failed.is_none() && matches!(&r.job.key, JobKey::Large(k) if k.of(case)))
        .collect();
    mean_path_of(&runs)
}

/// Mean distance to the CM (cm) over `runs`, per sample time (s).
pub(crate) fn mean_path_of(runs: &[&JobResult]) -> Vec<(f64, f64)> {
    let Some(first) = runs.first() else {
        return Vec::new();
    };
    let t = first.column_or_empty("t");
    let paths: Vec<Vec<f64>> = runs.iter().map(|r| r.column_or_empty("dist_0")).collect();
    let n = paths.iter().map(Vec::len).min().unwrap_or(0).min(t.len());
    (0..n)
        .map(|i| {
            let m = paths.iter().map(|p| p[i]).sum::<f64>() / paths.len() as f64;
            (t[i], m)
        })
        .collect()
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Per case that has finished runs, in [`CASES`] order.
    pub outcomes: Vec<Outcome>,
    /// Per outcome, the mean distance to the CM (cm) against time (s).
    pub paths: Vec<Vec<(f64, f64)>>,
    /// The variants whose direction differs from the base case's.
    pub reversing: Vec<&'static str>,
    /// Drive periods per run.
    pub periods: f64,
}

/// Drift per case and window, and the cases that reverse the base
/// case's direction.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let mut outcomes = Vec::new();
    let mut paths = Vec::new();
    for c in CASES {
        if let Some(o) = outcome(results, c)? {
            outcomes.push(o);
            paths.push(mean_path(results, c));
        }
    }
    Ok(Analysis {
        reversing: reversing(&outcomes).to_vec(),
        outcomes,
        paths,
        periods: results.first().map_or(0.0, |r| r.job.periods),
    })
}

/// The claim's files (`large.csv`, two charts) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Synthetic runs: `r(case, t)` (cm) with a small wobble per run.
    fn synthetic(sizes: &Sizes, path: impl Fn(&str, f64) -> f64) -> Vec<JobResult> {
        jobs(sizes, 1)
            .into_iter()
            .map(|job| {
                let JobKey::Large(key) = job.key else {
                    panic!("not a large job: {}", job.label());
                };
                let name = CASES[key.case].name;
                let k = job.index as f64;
                let period = job.scenario().unwrap().period();
                let rows = (0..=120)
                    .map(|i| {
                        let t = 0.1 * f64::from(i) * period;
                        vec![t, path(name, t) + 0.02 * (5.0 * t + k).sin()]
                    })
                    .collect();
                JobResult::synthetic(job, vec!["t".into(), "dist_0".into()], rows)
            })
            .collect()
    }

    #[test]
    fn analysis_writes_its_files_and_names_the_change_that_reverses() {
        let sizes = Sizes {
            quick: false,
            runs: Some(3),
            periods: Some(12.0),
        };
        let dir = std::env::temp_dir().join(format!("swirl-large-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = |name: &str, t: f64| match name {
            "rim" => 6.0 - 0.2 * t,
            // Out, then back in: decided outward overall, inward at the end.
            "cov50" => 3.0 + 0.3 * t.min(8.0) - 0.2 * (t - 8.0).max(0.0),
            _ => 3.0 + 0.1 * t,
        };
        let a = analyse(&synthetic(&sizes, path)).unwrap();
        let direction = |name: &str| {
            let o = a.outcomes.iter().find(|o| o.case.name == name).unwrap();
            (o.direction(), o.settled())
        };
        assert_eq!(direction("base"), (Direction::Outward, true));
        assert_eq!(direction("rim"), (Direction::Inward, true));
        assert_eq!(direction("cov50"), (Direction::Outward, false));
        assert_eq!(a.reversing, ["rim"]);
        // 0.1 cm/s at 1.2 Hz: 0.0833 cm per period, up to the wobble.
        let base = &a.outcomes[0];
        assert!((base.drift.0 - 0.1 / 1.2).abs() < 0.005, "{:?}", base.drift);
        render::render(&a, &sizes, &dir).unwrap();
        for f in [
            "large.csv",
            "repro-large-paths.svg",
            "repro-large-drift.svg",
        ] {
            assert!(dir.join(f).exists(), "{f} missing");
        }
        let same = analyse(&synthetic(&sizes, |_, t| 3.0 + 0.1 * t)).unwrap();
        assert!(same.reversing.is_empty(), "{:?}", same.reversing);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn directions_from_intervals() {
        assert_eq!(Direction::of(0.2, 0.1), Direction::Outward);
        assert_eq!(Direction::of(-0.2, 0.1), Direction::Inward);
        assert_eq!(Direction::of(0.05, 0.1), Direction::Undecided);
        assert_eq!(Direction::of(f64::NAN, 0.1), Direction::Undecided);
        let expected = [1.0, 26.0 / 3.0, 49.0 / 3.0, 24.0];
        for (w, e) in windows(24.0).iter().zip(expected) {
            assert!((w - e).abs() < 1e-12, "{w} vs {e}");
        }
        // Short runs keep their first period.
        assert_eq!(windows(3.0), [0.0, 1.0, 2.0, 3.0]);
    }
}
