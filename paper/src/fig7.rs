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

use super::ensemble::{Job, JobResult};
use super::fit::{InverseSqrt, inverse_sqrt, line};
use super::report::{col, count, interval, pm, t95, write_csv};
use super::{JobKey, Sizes};
use crate::PaperError;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};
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

struct Ensemble {
    t: Vec<f64>,
    paths: Vec<Vec<f64>>,
    p: f64,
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
    Ok(Some(Ensemble {
        t: first.column_or_empty("t"),
        paths: runs
            .iter()
            .map(|r| {
                r.column_or_empty("dist_0")
                    .iter()
                    .map(|x| x / s.bead_radius)
                    .collect()
            })
            .collect(),
        p,
    }))
}

/// Plots, fits and the section.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let mut md = String::from("## Figs. 7 and 8: radial trajectories and migration speed\n\n");
    let runs = results.len() / 2;
    let periods = results.first().map_or(0.0, |r| r.job.periods);
    let _ = writeln!(
        md,
        "Set-up: preset `fig7` (N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96), {} per case ({periods} periods each; the paper: 60 runs), seeds base + index. Outward: D = 2 d, M = m (p = 1.5) from r0 = d. Inward: D = 2 d, M = 6 m (p = 0.43) from r0 = R - D - 0.1 d. Assumed, not in the paper: the bead size and mass (d = 0.3 cm, m = 0.39 g, those of Fig. 1) and both intruders' D and M (the paper gives only p > 1 and p < 1). Distances are |r_i - r_cm| in units of d; fits use t ≥ 1 period (the cluster first settles from the lattice). {}.\n",
        count(runs, "run"),
        sizes.describe()
    );
    for case in Case::ALL {
        let name = case.name();
        let Some(c) = ensemble(results, case)? else {
            continue;
        };
        let (mean, sem) = mean_path(&c.paths);
        let n = mean.len();
        let t = &c.t[..n];
        let mut rows: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let mut r = vec![t[i], mean[i], sem[i]];
                r.extend(c.paths.iter().map(|p| p[i]));
                r
            })
            .collect();
        rows.truncate(n);
        let mut header = vec![
            col("t", "s", "simulated time"),
            col(
                "mean_d",
                "d",
                "mean intruder distance |r_i - r_cm| over runs, in bead diameters",
            ),
            col("sem_d", "d", "standard error of mean_d"),
        ];
        header.extend((0..c.paths.len()).map(|k| {
            col(
                format!("run_{k}"),
                "d",
                format!("|r_i - r_cm| of run {k}, in bead diameters"),
            )
        }));
        write_csv(dir, &format!("fig7_{name}.csv"), &header, &rows)?;
        let from = 1.0;
        let keep: Vec<usize> = (0..n).filter(|&i| t[i] >= from).collect();
        let ft: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
        let fm: Vec<f64> = keep.iter().map(|&i| mean[i]).collect();
        let fs: Vec<f64> = keep.iter().map(|&i| sem[i].max(1e-9)).collect();
        let mut chart = Chart::new(
            &format!("Figs. 7/8: {name} (p = {:.2})", c.p),
            "t (s)",
            "|r_i - r_cm| / d",
        );
        for p in &c.paths {
            chart.add(
                Series::new(
                    "",
                    t.iter().copied().zip(p.iter().copied()).collect(),
                    colour::GREY,
                    Style::Line(1),
                )
                .alpha(0.35),
            );
        }
        let step = (n / 40).max(1);
        chart.add(Series::new(
            "mean",
            (0..n).step_by(step).map(|i| (t[i], mean[i])).collect(),
            colour::BLACK,
            Style::Markers(3),
        ));
        let _ = writeln!(md, "### {name} (p = {:.2})\n", c.p);
        let lin = line(&ft, &fm, None);
        let slopes: Vec<f64> = c
            .paths
            .iter()
            .filter_map(|p| {
                line(&ft, &keep.iter().map(|&i| p[i]).collect::<Vec<_>>(), None).map(|f| f.slope)
            })
            .collect();
        let (vm, vh) = interval(&slopes);
        let _ = writeln!(
            md,
            "| fit to the mean | parameters (95 % CI) | goodness of fit |\n|---|---|---|"
        );
        if let Some(f) = &lin {
            chart.add(Series::new(
                "linear fit",
                ft.iter().map(|&x| (x, f.intercept + f.slope * x)).collect(),
                colour::BLUE,
                Style::Dashed,
            ));
            let chi = chi2_red(&ft, &fm, &fs, |x| f.intercept + f.slope * x, 2);
            let _ = writeln!(
                md,
                "| r = r0 + v t | v = {} d/s (LS on the mean); v = {} d/s (t interval of the slopes of {}) | R² = {:.3}, χ²/dof (SEM as σ) = {chi:.2} |",
                pm(f.slope, t95(f.dof) * f.se_slope),
                pm(vm, vh),
                count(slopes.len(), "run"),
                f.r2
            );
        }
        if case == Case::Inward {
            if let Some(f) = inverse_sqrt(&ft, &fm, None) {
                chart.add(Series::new(
                    "r0/sqrt(1 - beta t)",
                    ft.iter().map(|&x| (x, f.at(x))).collect(),
                    colour::RED,
                    Style::Line(2),
                ));
                let (jm, jh) = jackknife(&c.paths, &keep, &ft);
                let chi = chi2_red(&ft, &fm, &fs, |x| f.at(x), 2);
                let r2 = r_squared(&fm, &ft, |x| f.at(x));
                let _ = writeln!(
                    md,
                    "| r = r0 / sqrt(1 - beta t) | r0 = {} d, beta = {} 1/s (LS); beta = {} 1/s (jackknife over runs) | R² = {r2:.3}, χ²/dof (SEM as σ) = {chi:.2} |",
                    pm(f.r0, t95(f.dof) * f.se_r0),
                    pm(f.beta, t95(f.dof) * f.se_beta),
                    pm(jm, jh)
                );
                let _ = writeln!(
                    md,
                    "| 1/r² = a + b t | b = {} 1/(d² s) | R² = {:.3} |",
                    pm(
                        f.inverse_square.slope,
                        t95(f.inverse_square.dof) * f.inverse_square.se_slope
                    ),
                    f.inverse_square.r2
                );
                let sign = if jm + jh < 0.0 {
                    "beta < 0 as the inward law needs"
                } else if jm - jh > 0.0 {
                    "beta > 0: not the inward law"
                } else {
                    "beta's interval contains 0"
                };
                let _ = writeln!(
                    md,
                    "\nInward verdict: {sign}; mean distance {:.2} d → {:.2} d.",
                    fm.first().copied().unwrap_or(f64::NAN),
                    fm.last().copied().unwrap_or(f64::NAN)
                );
            } else {
                let _ = writeln!(
                    md,
                    "\nThe r0/sqrt(1 - beta t) fit failed (1/r² line has no positive intercept)."
                );
            }
        } else {
            let sign = if vm - vh > 0.0 {
                "outward speed > 0 (significant)"
            } else {
                "outward speed not significant"
            };
            let _ = writeln!(
                md,
                "\nOutward verdict: {sign}; mean distance {:.2} d → {:.2} d.",
                fm.first().copied().unwrap_or(f64::NAN),
                fm.last().copied().unwrap_or(f64::NAN)
            );
        }
        chart.save(dir, &format!("repro-fig7-{name}"))?;
        let _ = writeln!(md, "\n![{name}](fig7/repro-fig7-{name}.png)\n");
    }
    Ok(md)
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
