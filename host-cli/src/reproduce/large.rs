//! Fig. 6's large intruders: why a D = 2.5 d intruder with p < 1 drifts
//! away from the CM in the Fig. 6 set-up (R = 6.9 cm, A = 1.8 cm,
//! f = 1.2 Hz). Controlled ensembles that change one thing at a time from
//! the Fig. 6 case `D/d = 2.5, p = 0.7` (started at R/2 opposite the
//! initial drive direction, 70 % coverage): the starting radius, the
//! coverage, and (at the same p) the intruder's size; every run is three
//! times as long as Fig. 6's, and the drift is measured in three windows
//! so the run length is varied within the same runs.
//!
//! Drift: per run, the slope of a straight line through `|r_i - r_cm|(t)`
//! over a window (cm per drive period); per case and window, the ensemble
//! mean with its 95 % t interval over seeds.

use super::Sizes;
use super::ensemble::{Job, JobResult};
use super::fit::line;
use super::plot::{BLACK_, BLUE_, Chart, GREEN_, GREY_, ORANGE_, RED_, Series, Style};
use super::report::{count, interval, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;

const D: f64 = 0.3;
const M: f64 = 0.39;
const R: f64 = 6.9;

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
}

/// The base case and the one-change variants.
pub const CASES: [Case; 5] = [
    Case {
        name: "base",
        change: "none (the Fig. 6 case D/d = 2.5, p = 0.7)",
        size: 2.5,
        p: 0.7,
        r0: 0.5 * R,
        coverage: 0.7,
    },
    Case {
        name: "rim",
        change: "started at the rim, r0 = R - D - 0.1 d",
        size: 2.5,
        p: 0.7,
        r0: R - 2.5 * D - 0.1 * D,
        coverage: 0.7,
    },
    Case {
        name: "cov60",
        change: "60 % coverage",
        size: 2.5,
        p: 0.7,
        r0: 0.5 * R,
        coverage: 0.6,
    },
    Case {
        name: "cov50",
        change: "50 % coverage",
        size: 2.5,
        p: 0.7,
        r0: 0.5 * R,
        coverage: 0.5,
    },
    Case {
        name: "small",
        change: "smaller intruder at the same p: D/d = 1.5, M/m = 2.57",
        size: 1.5,
        p: 0.7,
        r0: 0.5 * R,
        coverage: 0.7,
    },
];

/// Ensembles per case.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 8);
    let periods = sizes.periods(1.5, 36.0);
    let mut v = Vec::new();
    for c in CASES {
        for k in 0..runs {
            let index = v.len();
            v.push(Job {
                group: "large".into(),
                index,
                label: format!("{} run {k}", c.name),
                preset: "fig1".into(),
                sets: vec![
                    format!("N={}", c.beads()),
                    format!("intruder[0].D={}", c.size * D),
                    format!("intruder[0].M={}", c.mass_ratio() * M),
                    format!("intruder[0].r0={}", c.r0),
                    "intruder[0].angle_deg=180.0".into(),
                ],
                seed: seed + index as u64,
                periods,
                sample_every: 0.1,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// Placeholder.
pub fn analyse(_results: &[JobResult], _sizes: &Sizes, _dir: &Path) -> Result<String, String> {
    Ok(String::new())
}
