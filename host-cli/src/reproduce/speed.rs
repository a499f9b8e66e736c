//! Migration speed against `p` (docs/physics.md §3), on both sides of
//! `p = 1`, in the Figs. 7/8 set-up (preset `fig7`: N = 185, R = 17 d,
//! A = 1 cm, T = 1 s, eps = 0.96) with the intruder's size fixed at
//! D = 2 d and its mass setting `p`: for `p < 1` started at the border, for
//! `p > 1` near the centre, as the paper's Fig. 7.
//!
//! Per `p`, an ensemble of runs: each run's drift speed is the slope of a
//! straight line through `|r_i - r_cm|(t)` after the first period (cm per
//! drive period); the ensemble mean with its 95 % t interval over seeds.
//! For `p < 1` the paper's inward law `r0 / sqrt(1 - beta t)` is fitted to
//! the ensemble's mean path, `beta` with a jackknife interval over runs
//! (the Figs. 7/8 code). The verdicts: the drift's sign against
//! `sign(p - 1)` per `p`, and whether the speed depends on `p` (the paper:
//! "a constant depending on the value of p only", and beta "a constant
//! depending on p"), judged by the straight-line trend of speed and of
//! beta against `p` on each side, with its 95 % interval.

use super::Sizes;
use super::ensemble::{Job, JobResult};
use super::fig7::jackknife;
use super::fit::{inverse_sqrt, line};
use super::plot::{BLACK_, BLUE_, Chart, GREY_, RED_, Series, Style};
use super::report::{count, interval, pm, t95, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;

const D: f64 = 0.3;
const M: f64 = 0.39;
/// Intruder radius over bead radius, the same for every `p`.
pub const SIZE: f64 = 2.0;

/// The p values: inward and outward.
pub fn p_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.43, 0.8, 1.5, 2.0]
    } else {
        vec![0.3, 0.43, 0.6, 0.8, 1.25, 1.5, 2.0]
    }
}

/// `M/m` of `p` at D = 2 d.
pub fn mass_ratio(p: f64) -> f64 {
    (1.0 + SIZE) / p - 1.0
}

/// Ensembles per p.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 20);
    let periods = sizes.periods(2.0, 30.0);
    let plate = 17.0 * D;
    let radius = SIZE * D;
    let mut v = Vec::new();
    for p in p_values(sizes) {
        let mm = mass_ratio(p);
        let r0 = if p < 1.0 { plate - radius - 0.1 * D } else { D };
        for k in 0..runs {
            let index = v.len();
            v.push(Job {
                group: "speed".into(),
                index,
                label: format!("p={p} M/m={mm:.4} run {k}"),
                preset: "fig7".into(),
                sets: vec![
                    format!("intruder[0].D={radius}"),
                    format!("intruder[0].M={}", mm * M),
                    format!("intruder[0].r0={r0}"),
                ],
                seed: seed + index as u64,
                periods,
                sample_every: 0.25,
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
