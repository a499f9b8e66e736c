//! "The friction with the plate bottom is not essential in the sense that
//! for any value of this friction from 0 to a certain value, the general
//! behavior of the beads are qualitatively the same": the optional bottom
//! drag `-mu_b m v` (plate frame, scenario key `mu_b`, 1/s) swept from 0,
//! with two measurements per value: the swirl of the `fig45` preset
//! (N = 100, A = 1.5 cm: `w_s`, `theta`, phase lock, via
//! [`fig45::points`]) and the migration of Fig. 1's steel intruder in the
//! Fig. 6 set-up ([`fig6::set_up`], [`fig6::drift`]). Each quantity at
//! each `mu_b` is compared with `mu_b = 0` by Welch's interval; "a certain
//! value" is bracketed by the largest swept `mu_b` with no change and the
//! smallest with one.

pub(super) mod render;

use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::fig6;
use crate::fig45::{self, LOCKED};
use crate::report::LEVEL;
use crate::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::scenario::Override;
use swirl_host::stats::welch;
use swirl_kernel::scenes;

/// Background beads of the swirl runs.
pub const SWIRL_N: usize = 100;
/// The steel intruder of Fig. 1 (cm, g): p = 0.12, inward.
const STEEL: (f64, f64) = (scenes::STEEL.radius, scenes::STEEL.mass);

/// The bottom drag values (1/s), 0 first; the drive is 7.54 1/s.
pub fn mu_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.0, 3.0]
    } else {
        vec![0.0, 0.3, 1.0, 3.0, 10.0]
    }
}

/// The two measurements at each `mu_b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Measurement {
    /// The `fig45` swirl: `w_s`, `theta`, the phase lock.
    Swirl,
    /// The steel intruder's drift in the Fig. 6 set-up.
    Migration,
}

/// A job of the bottom-friction claim: what it measures, `mu_b` (1/s),
/// run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// What the run measures.
    pub measurement: Measurement,
    /// Bottom drag `mu_b` (1/s).
    pub mu_b: f64,
    /// Run of the ensemble.
    pub run: usize,
}

impl Key {
    /// Whether the job measures `what` at `mu_b`.
    fn is(&self, what: Measurement, mu_b: f64) -> bool {
        self.measurement == what && self.mu_b == mu_b
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.measurement {
            Measurement::Swirl => "swirl",
            Measurement::Migration => "migration",
        };
        write!(f, "{what} mu_b={} run {}", self.mu_b, self.run)
    }
}

/// Every `mu_b` x (swirl, migration) x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(1, 3);
    let mut v = Vec::new();
    for mu in mu_values(sizes) {
        for j in 0..runs {
            let index = v.len();
            v.push(Job {
                key: JobKey::Bottom(Key {
                    measurement: Measurement::Swirl,
                    mu_b: mu,
                    run: j,
                }),
                index,
                preset: "fig45".into(),
                sets: vec![
                    Override::int("N", SWIRL_N as i64),
                    Override::float("mu_b", mu),
                ],
                seed: seed + index as u64,
                periods: sizes.periods(2.0, 12.0),
                sample_every: 0.05,
                tracked: Vec::new(),
            });
        }
        for j in 0..runs {
            let index = v.len();
            let mut sets = fig6::set_up(STEEL.0, STEEL.1);
            sets.push(Override::float("mu_b", mu));
            v.push(Job {
                key: JobKey::Bottom(Key {
                    measurement: Measurement::Migration,
                    mu_b: mu,
                    run: j,
                }),
                index,
                preset: "fig1".into(),
                sets,
                seed: seed + index as u64,
                periods: sizes.periods(1.5, 12.0),
                sample_every: 0.1,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// The measured quantities at one `mu_b`: per-run values.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Measured {
    /// Intruder drift (cm/s).
    pub drift: Vec<f64>,
    /// Cluster spin `w_s` (1/s).
    pub w_s: Vec<f64>,
    /// Phase lag `theta` (degrees).
    pub theta: Vec<f64>,
    /// Mean resultant length of `theta`.
    pub resultant: f64,
}

impl Measured {
    /// The quantities in report order: name, unit, values.
    fn quantities(&self) -> [(&'static str, &'static str, &Vec<f64>); 3] {
        [
            ("drift", "cm/s", &self.drift),
            ("w_s", "1/s", &self.w_s),
            ("theta", "°", &self.theta),
        ]
    }
}

/// Bonferroni level for the quantities compared at one `mu_b`.
fn level() -> f64 {
    1.0 - (1.0 - LEVEL) / 3.0
}

/// Whether any quantity at `m` differs from `base` beyond its interval
/// (Welch, Bonferroni over the three quantities).
pub fn changed(base: &Measured, m: &Measured) -> bool {
    base.quantities()
        .iter()
        .zip(m.quantities())
        .any(|((_, _, a), (_, _, b))| {
            a.len() >= 2 && b.len() >= 2 && !welch(b, a, level()).consistent()
        })
}

/// Where "a certain value" is: `(largest swept mu_b with no change from 0
/// up to it, smallest with one)`; the second is `None` if nothing changes.
pub fn certain_value(mus: &[f64], measured: &[Measured]) -> (f64, Option<f64>) {
    let Some(base) = measured.first() else {
        return (0.0, None);
    };
    let mut last = mus.first().copied().unwrap_or(0.0);
    for (mu, m) in mus.iter().zip(measured).skip(1) {
        if changed(base, m) {
            return (last, Some(*mu));
        }
        last = *mu;
    }
    (last, None)
}

/// Where "a certain value" of `mu_b` lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bracket {
    /// Fewer than 2 runs per value: no intervals.
    Undecided,
    /// No change up to `below` (1/s), a change at `above`.
    Between {
        /// Largest swept `mu_b` with no change from 0 up to it.
        below: f64,
        /// Smallest swept `mu_b` with a change.
        above: f64,
    },
    /// No change anywhere up to this largest swept `mu_b` (1/s).
    Above(f64),
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The swept `mu_b` values (1/s), 0 first.
    pub mus: Vec<f64>,
    /// Per `mu_b`, the per-run values.
    pub measured: Vec<Measured>,
    /// Where the behaviour first changes.
    pub bracket: Bracket,
    /// The `mu_b` values (1/s) where the phase lock is lost.
    pub unlocked: Vec<f64>,
    /// Runs per value (the smaller of the two measurements at 0).
    pub runs: usize,
}

/// The measurements per `mu_b` and where "a certain value" lies.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let mus = mu_values(sizes);
    let mut measured = Vec::new();
    for mu in &mus {
        let swirl: Vec<JobResult> = results
            .iter()
            .filter(|r| matches!(&r.job.key, JobKey::Bottom(k) if k.is(Measurement::Swirl, *mu)))
            .cloned()
            .collect();
        let mut m = Measured::default();
        if let Some(p) = fig45::points(&swirl).first() {
            m.w_s = p.w_s_runs.clone();
            m.theta = p.theta_runs.clone();
            m.resultant = p.resultant;
        }
        for r in results.iter().filter(|r| {
            r.failed.is_none()
                && matches!(&r.job.key, JobKey::Bottom(k) if k.is(Measurement::Migration, *mu))
        }) {
            m.drift.extend(fig6::drift(r)?);
        }
        measured.push(m);
    }
    let base = measured.first().cloned().unwrap_or_default();
    let runs = base.drift.len().min(base.w_s.len());
    let (ok, first) = certain_value(&mus, &measured);
    let bracket = match first {
        _ if runs < 2 => Bracket::Undecided,
        Some(above) => Bracket::Between { below: ok, above },
        None => Bracket::Above(ok),
    };
    let unlocked = mus
        .iter()
        .zip(&measured)
        .filter(|(_, m)| m.resultant < LOCKED)
        .map(|(mu, _)| *mu)
        .collect();
    Ok(Analysis {
        mus,
        measured,
        bracket,
        unlocked,
        runs,
    })
}

/// The claim's files (`bottom.csv`, three charts) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results, sizes)?, sizes, dir)
}
