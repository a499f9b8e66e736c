//! Figs. 7 and 8: ensembles of runs from different initial bead
//! placements (N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96, preset
//! `fig7`): an intruder with p > 1 started near the centre and one with
//! p < 1 started near the border. Radial trajectories `|r_i - r_cm| / d`,
//! their mean, a straight line for the outward mean and
//! `r0 / sqrt(1 - beta t)` for the inward mean (docs/physics.md §3: `beta < 0`).
//!
//! Confidence intervals come from the ensemble: the outward speed's from
//! the runs' own slopes (t interval), the inward beta's from a jackknife
//! over runs of the fit to the mean (both honest about the serial
//! correlation within a run that the least-squares errors ignore).

mod render;

use super::ensemble::{Job, JobResult};
use super::fit::{InverseSqrt, Line, inverse_sqrt, line};
use super::report::{interval, t95};
use super::{JobKey, Sizes};
use crate::PaperError;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::scenario::Override;
use swirl_kernel::scenes;

const D: f64 = scenes::BEAD_RADIUS;
/// Inward intruder: D = 2 d, M = 6 m, p = 3/7.
pub const INWARD: (f64, f64) = (2.0, 6.0);

/// The two ensembles of Figs. 7 and 8.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Case {
    /// p > 1 from the centre: Fig. 7.
    Outward,
    /// p < 1 from the rim: Fig. 8.
    Inward,
}

impl Case {
    /// Both, in report order.
    pub const ALL: [Case; 2] = [Case::Outward, Case::Inward];

    /// Its name in labels, files and the report.
    pub fn name(self) -> &'static str {
        match self {
            Case::Outward => "outward",
            Case::Inward => "inward",
        }
    }
}

/// A job of Figs. 7 and 8: the ensemble and the run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Which ensemble.
    pub case: Case,
    /// Run of the ensemble.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} run {}", self.case.name(), self.run)
    }
}

/// The two ensembles.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(3, 60);
    let periods = sizes.periods(2.0, 30.0);
    let mut v = Vec::new();
    let r = 17.0 * D;
    for case in Case::ALL {
        for k in 0..runs {
            let index = v.len();
            let sets = if case == Case::Outward {
                Vec::new()
            } else {
                let radius = INWARD.0 * D;
                vec![
                    Override::float("intruder[0].D", radius),
                    Override::float("intruder[0].M", INWARD.1 * scenes::BEAD_MASS),
                    Override::float("intruder[0].r0", r - radius - 0.1 * D),
                ]
            };
            v.push(Job {
                key: JobKey::Fig7(Key { case, run: k }),
                index,
                preset: "fig7".into(),
                sets,
                seed: seed + index as u64,
                periods,
                sample_every: 0.25,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// Mean and SEM per sample time of `runs` (rows: runs; common times).
fn mean_path(paths: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
    let n = paths.iter().map(Vec::len).min().unwrap_or(0);
    (0..n)
        .map(|i| {
            let v: Vec<f64> = paths.iter().map(|p| p[i]).collect();
            let (m, sem) = swirl_host::stats::mean_sem(&v);
            (m, sem)
        })
        .unzip()
}

/// The sign of a quantity from its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sign {
    /// The whole interval above zero.
    Positive,
    /// The whole interval below zero.
    Negative,
    /// The interval contains zero (or is not finite).
    Undecided,
}

impl Sign {
    /// The sign of `mean ± half`.
    pub fn of(mean: f64, half: f64) -> Self {
        if mean + half < 0.0 {
            Sign::Negative
        } else if mean - half > 0.0 {
            Sign::Positive
        } else {
            Sign::Undecided
        }
    }
}

/// The inward law `r0 / sqrt(1 - beta t)` fitted to the mean path.
#[derive(Clone, Debug, PartialEq)]
pub struct InwardLaw {
    /// The least-squares fit (distances in d, times in s).
    pub fit: InverseSqrt,
    /// `beta` from a jackknife over runs: `(estimate, 95 % half-width)` (1/s).
    pub jackknife: (f64, f64),
    /// Reduced χ² with the SEM as σ.
    pub chi2: f64,
    /// R² of the fit to the mean.
    pub r2: f64,
}

/// The straight line `r0 + v t` fitted to the mean path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Straight {
    /// The least-squares line.
    pub fit: Line,
    /// Reduced χ² with the SEM as σ.
    pub chi2: f64,
}

/// One ensemble's numbers (distances `|r_i - r_cm| / d`).
#[derive(Clone, Debug, PartialEq)]
pub struct Ensemble {
    /// Which ensemble.
    pub case: Case,
    /// The intruder's `p`.
    pub p: f64,
    /// Sample times common to every run (s).
    pub t: Vec<f64>,
    /// Each run's distance at `t` (d).
    pub paths: Vec<Vec<f64>>,
    /// Mean over runs at `t` (d).
    pub mean: Vec<f64>,
    /// Its standard error (d).
    pub sem: Vec<f64>,
    /// The times of the fit window, t ≥ 1 period (s).
    pub fit_t: Vec<f64>,
    /// The mean over the fit window (d).
    pub fit_mean: Vec<f64>,
    /// The straight line through the mean.
    pub line: Option<Straight>,
    /// Runs whose own straight line could be fitted.
    pub slopes: usize,
    /// The speed from the runs' slopes: `(mean, 95 % t half-width)` (d/s).
    pub speed: (f64, f64),
    /// The inward law (the inward ensemble only; `None` if it failed).
    pub law: Option<InwardLaw>,
    /// The verdict's sign: of the speed (outward) or of the jackknife
    /// `beta` (inward; `Undecided` without the law).
    pub sign: Sign,
}

/// The section's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Runs per case.
    pub runs: usize,
    /// Periods per run.
    pub periods: f64,
    /// The ensembles found, in [`Case::ALL`] order.
    pub ensembles: Vec<Ensemble>,
}

fn ensemble(results: &[JobResult], case: Case) -> Result<Option<Ensemble>, PaperError> {
    let runs: Vec<&JobResult> = results
        .iter()
        .filter(|r| r.failed.is_none() && matches!(&r.job.key, JobKey::Fig7(k) if k.case == case))
        .collect();
    let Some(first) = runs.first() else {
        return Ok(None);
    };
    let s = first.job.scenario()?;
    let p = s
        .intruders
        .first()
        .map_or(f64::NAN, |b| b.p(s.bead_radius, s.bead_mass));
    let paths: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| {
            r.column_or_empty("dist_0")
                .iter()
                .map(|x| x / s.bead_radius)
                .collect()
        })
        .collect();
    let (mean, sem) = mean_path(&paths);
    let n = mean.len();
    let t = first.column_or_empty("t")[..n].to_vec();
    let from = 1.0;
    let keep: Vec<usize> = (0..n).filter(|&i| t[i] >= from).collect();
    let fit_t: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
    let fit_mean: Vec<f64> = keep.iter().map(|&i| mean[i]).collect();
    let fs: Vec<f64> = keep.iter().map(|&i| sem[i].max(1e-9)).collect();
    let straight = line(&fit_t, &fit_mean, None).map(|f| Straight {
        chi2: chi2_red(&fit_t, &fit_mean, &fs, |x| f.intercept + f.slope * x, 2),
        fit: f,
    });
    let slopes: Vec<f64> = paths
        .iter()
        .filter_map(|p| {
            line(
                &fit_t,
                &keep.iter().map(|&i| p[i]).collect::<Vec<_>>(),
                None,
            )
            .map(|f| f.slope)
        })
        .collect();
    let speed = interval(&slopes);
    let law = (case == Case::Inward)
        .then(|| inverse_sqrt(&fit_t, &fit_mean, None))
        .flatten()
        .map(|f| InwardLaw {
            jackknife: jackknife(&paths, &keep, &fit_t),
            chi2: chi2_red(&fit_t, &fit_mean, &fs, |x| f.at(x), 2),
            r2: r_squared(&fit_mean, &fit_t, |x| f.at(x)),
            fit: f,
        });
    let sign = match (case, &law) {
        (Case::Outward, _) => Sign::of(speed.0, speed.1),
        (Case::Inward, Some(l)) => Sign::of(l.jackknife.0, l.jackknife.1),
        (Case::Inward, None) => Sign::Undecided,
    };
    Ok(Some(Ensemble {
        case,
        p,
        t,
        paths,
        mean,
        sem,
        fit_t,
        fit_mean,
        line: straight,
        slopes: slopes.len(),
        speed,
        law,
        sign,
    }))
}

/// The fits of both ensembles.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let mut ensembles = Vec::new();
    for case in Case::ALL {
        ensembles.extend(ensemble(results, case)?);
    }
    Ok(Analysis {
        runs: results.len() / 2,
        periods: results.first().map_or(0.0, |r| r.job.periods),
        ensembles,
    })
}

/// The section's files (`fig7_outward.csv`, `fig7_inward.csv`, a chart
/// each) and its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

fn chi2_red(t: &[f64], y: &[f64], s: &[f64], f: impl Fn(f64) -> f64, k: usize) -> f64 {
    let c: f64 = t
        .iter()
        .zip(y)
        .zip(s)
        .map(|((t, y), s)| ((y - f(*t)) / s).powi(2))
        .sum();
    c / (t.len().saturating_sub(k).max(1)) as f64
}

fn r_squared(y: &[f64], t: &[f64], f: impl Fn(f64) -> f64) -> f64 {
    let m = y.iter().sum::<f64>() / y.len().max(1) as f64;
    let ss: f64 = y.iter().map(|v| (v - m).powi(2)).sum();
    let res: f64 = y.iter().zip(t).map(|(v, t)| (v - f(*t)).powi(2)).sum();
    1.0 - res / ss.max(1e-300)
}

/// Jackknife over runs of the inverse-sqrt fit's beta: `(estimate, 95 %
/// half-width)`.
pub(crate) fn jackknife(paths: &[Vec<f64>], keep: &[usize], ft: &[f64]) -> (f64, f64) {
    let n = paths.len();
    if n < 3 {
        return (f64::NAN, f64::NAN);
    }
    let fit_without = |skip: usize| -> Option<InverseSqrt> {
        let m: Vec<f64> = keep
            .iter()
            .map(|&i| {
                let v: Vec<f64> = paths
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| *k != skip)
                    .map(|(_, p)| p[i])
                    .collect();
                v.iter().sum::<f64>() / v.len() as f64
            })
            .collect();
        inverse_sqrt(ft, &m, None)
    };
    let betas: Vec<f64> = (0..n)
        .filter_map(|k| fit_without(k).map(|f| f.beta))
        .collect();
    let k = betas.len() as f64;
    if betas.len() < 2 {
        return (f64::NAN, f64::NAN);
    }
    let mb = betas.iter().sum::<f64>() / k;
    let var = (k - 1.0) / k * betas.iter().map(|b| (b - mb).powi(2)).sum::<f64>();
    (mb, t95(k - 1.0) * var.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUICK: Sizes = Sizes {
        quick: true,
        runs: None,
        periods: None,
    };

    /// Every run of both ensembles: the outward intruder at `1 + v_k t` d
    /// (run k's speed `v + spread (k - 1)`), the inward one at
    /// `12 / sqrt(1 - beta t)` d, each run off by a small factor of its own.
    fn runs(v: f64, spread: f64, beta: f64) -> Vec<JobResult> {
        jobs(&QUICK, 1)
            .into_iter()
            .map(|job| {
                let JobKey::Fig7(k) = job.key else {
                    unreachable!()
                };
                let wobble = 1.0 + 0.01 * (k.run as f64 - 1.0);
                let rows = (0..=40)
                    .map(|i| {
                        let t = 0.1 * f64::from(i);
                        let r = match k.case {
                            Case::Outward => 1.0 + (v + spread * (k.run as f64 - 1.0)) * t,
                            Case::Inward => 12.0 / (1.0 - beta * t).sqrt(),
                        };
                        vec![t, wobble * r * D]
                    })
                    .collect();
                JobResult::synthetic(job, vec!["t".into(), "dist_0".into()], rows)
            })
            .collect()
    }

    /// The outward speed and the inward beta come back from the paths,
    /// with their signs; a cluster standing still is undecided.
    #[test]
    fn speed_and_beta_come_back_with_their_signs() {
        let a = analyse(&runs(0.5, 0.0, -0.1)).unwrap();
        assert_eq!((a.runs, a.ensembles.len()), (3, 2));
        let (out, inw) = (&a.ensembles[0], &a.ensembles[1]);
        assert_eq!((out.case, inw.case), (Case::Outward, Case::Inward));
        assert!((out.p - 1.5).abs() < 1e-12 && (inw.p - 3.0 / 7.0).abs() < 1e-12);
        assert_eq!(out.slopes, 3);
        assert!((out.speed.0 - 0.5).abs() < 1e-9, "{:?}", out.speed);
        assert!((out.line.unwrap().fit.slope - 0.5).abs() < 1e-9);
        assert_eq!(out.sign, Sign::Positive);
        assert!(out.law.is_none());
        let law = inw.law.as_ref().unwrap();
        assert!((law.fit.beta + 0.1).abs() < 1e-6, "{:?}", law.fit);
        assert!((law.jackknife.0 + 0.1).abs() < 1e-6, "{:?}", law.jackknife);
        assert!(law.r2 > 0.999_999);
        assert_eq!(inw.sign, Sign::Negative);
        assert!(inw.fit_t.iter().all(|&t| t >= 1.0) && inw.fit_t.len() == 31);
        let still = analyse(&runs(0.0, 0.3, -0.1)).unwrap();
        assert_eq!(still.ensembles[0].sign, Sign::Undecided);
    }
}
