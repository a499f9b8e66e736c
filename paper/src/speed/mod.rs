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

use super::ensemble::{Job, JobResult};
use super::fig7::jackknife;
use super::fit::{inverse_sqrt, line};
use super::report::interval;
use crate::PaperError;
mod render;

use super::{JobKey, Sizes};
use crate::claims::Verdict;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::scenario::Override;
use swirl_kernel::scenes;

const D: f64 = scenes::BEAD_RADIUS;
const M: f64 = scenes::BEAD_MASS;
/// Intruder radius over bead radius, the same for every `p`.
pub const SIZE: f64 = 2.0;

/// The p values: inward and outward.
pub fn p_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.43, 0.8, 1.5, 2.0]
    } else {
        vec![0.3, 0.5, 0.75, 1.25, 1.6, 2.0]
    }
}

/// `M/m` of `p` at D = 2 d.
pub fn mass_ratio(p: f64) -> f64 {
    (1.0 + SIZE) / p - 1.0
}

/// A job of the speed claim: p, the intruder's `M/m`, run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// `p = (1 + D/d) / (1 + M/m)`.
    pub p: f64,
    /// `M/m`.
    pub mass_ratio: f64,
    /// Run of the ensemble.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "p={} M/m={:.4} run {}",
            self.p, self.mass_ratio, self.run
        )
    }
}

/// Ensembles per p.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 6);
    let periods = sizes.periods(2.0, 24.0);
    let plate = 17.0 * D;
    let radius = SIZE * D;
    let mut v = Vec::new();
    for p in p_values(sizes) {
        let mm = mass_ratio(p);
        let r0 = if p < 1.0 { plate - radius - 0.1 * D } else { D };
        for k in 0..runs {
            let index = v.len();
            v.push(Job {
                key: JobKey::Speed(Key {
                    p,
                    mass_ratio: mm,
                    run: k,
                }),
                index,
                preset: "fig7".into(),
                sets: vec![
                    Override::float("intruder[0].D", radius),
                    Override::float("intruder[0].M", mm * M),
                    Override::float("intruder[0].r0", r0),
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

/// A straight-line trend of a quantity against `p` over one side of
/// `p = 1`: the slope with its 95 % interval (errors of the points as
/// stated, normal quantile), and what it says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trend {
    /// Slope (unit of the quantity per unit p).
    pub slope: f64,
    /// 95 % half-width of the slope.
    pub half: f64,
}

impl Trend {
    /// Weighted straight line through `(p, value, 95 % half-width)`,
    /// `None` with fewer than 3 points.
    pub fn fit(points: &[(f64, f64, f64)]) -> Option<Self> {
        let xs: Vec<f64> = points.iter().map(|p| p.0).collect();
        let ys: Vec<f64> = points.iter().map(|p| p.1).collect();
        // The points' half-widths are 95 % t intervals of ensembles of 6
        // runs (t quantile 2.57 at 5 dof): sigma = half / 1.96 is 1.3
        // standard errors, so the trend's interval is conservative.
        let sigma: Vec<f64> = points.iter().map(|p| (p.2 / 1.96).max(1e-12)).collect();
        let f = line(&xs, &ys, Some(&sigma))?;
        Some(Self {
            slope: f.slope,
            half: 1.96 * f.se_slope,
        })
    }

    /// Whether the quantity rises or falls with p beyond the interval.
    pub fn verdict(&self) -> Tendency {
        if self.slope - self.half > 0.0 {
            Tendency::Rises
        } else if self.slope + self.half < 0.0 {
            Tendency::Falls
        } else {
            Tendency::Unresolved
        }
    }
}

/// What a [`Trend`] says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tendency {
    /// Slope above 0 beyond its interval.
    Rises,
    /// Slope below 0 beyond its interval.
    Falls,
    /// The interval contains 0.
    Unresolved,
}

impl Tendency {
    /// The words of the report.
    pub fn word(self) -> &'static str {
        match self {
            Tendency::Rises => "rises with p",
            Tendency::Falls => "falls with p",
            Tendency::Unresolved => "no trend resolved",
        }
    }
}

/// The drift's sign against the paper's `sign(p - 1)` (undecided: the
/// interval contains 0).
pub fn direction_verdict(p: f64, mean: f64, half: f64) -> Verdict {
    if mean - half <= 0.0 && mean + half >= 0.0 {
        Verdict::Undecided
    } else if mean.signum() == (p - 1.0).signum() {
        Verdict::Agrees
    } else {
        Verdict::Disagrees
    }
}

/// One p's results.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// `p`.
    pub p: f64,
    /// Runs that finished.
    pub runs: usize,
    /// Starting distance from the plate centre (cm).
    pub r0: f64,
    /// Drift (cm per period): mean, 95 % half-width.
    pub speed: (f64, f64),
    /// Mean distance at the end (d).
    pub end: f64,
    /// Straight line through the mean path: R².
    pub line_r2: f64,
    /// Inward law on the mean path: beta (1/period) LS, jackknife mean and
    /// half-width; R² of the law.
    pub beta: Option<(f64, f64, f64, f64)>,
}

fn r_squared(y: &[f64], f: impl Fn(usize) -> f64) -> f64 {
    let m = y.iter().sum::<f64>() / y.len().max(1) as f64;
    let ss: f64 = y.iter().map(|v| (v - m).powi(2)).sum();
    let res: f64 = y.iter().enumerate().map(|(i, v)| (v - f(i)).powi(2)).sum();
    1.0 - res / ss.max(1e-300)
}

fn point(results: &[JobResult], p: f64) -> Result<Option<Point>, PaperError> {
    let runs: Vec<&JobResult> = results
        .iter()
        .filter(|r| r.failed.is_none() && matches!(&r.job.key, JobKey::Speed(k) if k.p == p))
        .collect();
    let Some(first) = runs.first() else {
        return Ok(None);
    };
    let s = first.job.scenario()?;
    let period = s.period();
    let d = s.bead_radius;
    let t = first.column_or_empty("t");
    let paths: Vec<Vec<f64>> = runs.iter().map(|r| r.column_or_empty("dist_0")).collect();
    let n = paths.iter().map(Vec::len).min().unwrap_or(0).min(t.len());
    let keep: Vec<usize> = (0..n).filter(|&i| t[i] >= period).collect();
    let ft: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
    let slopes: Vec<f64> = paths
        .iter()
        .filter_map(|path| {
            let y: Vec<f64> = keep.iter().map(|&i| path[i]).collect();
            line(&ft, &y, None).map(|f| f.slope * period)
        })
        .collect();
    if slopes.is_empty() {
        return Ok(None);
    }
    // The mean path in d, as the Figs. 7/8 fits use it.
    let in_d: Vec<Vec<f64>> = paths
        .iter()
        .map(|p| p.iter().map(|x| x / d).collect())
        .collect();
    let mean: Vec<f64> = (0..n)
        .map(|i| in_d.iter().map(|p| p[i]).sum::<f64>() / in_d.len() as f64)
        .collect();
    let fm: Vec<f64> = keep.iter().map(|&i| mean[i]).collect();
    let line_r2 = line(&ft, &fm, None).map_or(f64::NAN, |f| f.r2);
    let beta = if p < 1.0 {
        inverse_sqrt(&ft, &fm, None).map(|f| {
            let (jm, jh) = jackknife(&in_d, &keep, &ft);
            let r2 = r_squared(&fm, |i| f.at(ft[i]));
            (f.beta * period, jm * period, jh * period, r2)
        })
    } else {
        None
    };
    let r0 = s.intruders.first().map_or(f64::NAN, |b| b.r0);
    Ok(Some(Point {
        p,
        runs: slopes.len(),
        r0,
        speed: interval(&slopes),
        end: mean.last().copied().unwrap_or(f64::NAN),
        line_r2,
        beta,
    }))
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Per p with finished runs.
    pub points: Vec<Point>,
    /// Per point, its drift's sign against `sign(p - 1)`.
    pub directions: Vec<Verdict>,
    /// The speed's trend against p: `[p < 1, p > 1]` (`None`: fewer than
    /// 3 p values).
    pub speed_trends: [Option<Trend>; 2],
    /// beta's trend against p for p < 1.
    pub beta_trend: Option<Trend>,
    /// `(p, beta, 95 % half-width)` of the inward points with a finite
    /// beta (1/period).
    pub inward: Vec<(f64, f64, f64)>,
    /// Drive periods per run.
    pub periods: f64,
}

/// Speed and beta per p, the direction verdicts and the trends.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let mut pts = Vec::new();
    for p in p_values(sizes) {
        if let Some(pt) = point(results, p)? {
            pts.push(pt);
        }
    }
    let side = |inward: bool| -> Vec<(f64, f64, f64)> {
        pts.iter()
            .filter(|q| (q.p < 1.0) == inward)
            .map(|q| (q.p, q.speed.0, q.speed.1))
            .collect()
    };
    let inward: Vec<(f64, f64, f64)> = pts
        .iter()
        .filter_map(|q| q.beta.map(|b| (q.p, b.1, b.2)))
        .filter(|b| b.1.is_finite() && b.2.is_finite())
        .collect();
    Ok(Analysis {
        directions: pts
            .iter()
            .map(|q| direction_verdict(q.p, q.speed.0, q.speed.1))
            .collect(),
        speed_trends: [Trend::fit(&side(true)), Trend::fit(&side(false))],
        beta_trend: Trend::fit(&inward),
        inward,
        points: pts,
        periods: results.first().map_or(0.0, |r| r.job.periods),
    })
}

/// The claim's files (`speed.csv`, two charts) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results, sizes)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Synthetic runs: `r(t)` per p (cm), a small deterministic wobble per
    /// run so that the ensembles have a spread.
    fn synthetic(sizes: &Sizes, path: impl Fn(f64, f64) -> f64) -> Vec<JobResult> {
        jobs(sizes, 1)
            .into_iter()
            .map(|job| {
                let JobKey::Speed(Key { p, .. }) = job.key else {
                    panic!("not a speed job: {}", job.label());
                };
                let k = job.index as f64;
                let rows = (0..=24)
                    .map(|i| {
                        let t = 0.25 * f64::from(i);
                        vec![t, path(p, t) * (1.0 + 0.01 * (7.0 * t + k).sin())]
                    })
                    .collect();
                JobResult::synthetic(job, vec!["t".into(), "dist_0".into()], rows)
            })
            .collect()
    }

    /// The paper's laws: inward `r0 / sqrt(1 - beta t)` with `beta < 0`
    /// growing in size as p falls, outward linear.
    fn paper(p: f64, t: f64) -> f64 {
        if p < 1.0 {
            4.0 / (1.0 + 0.2 * (1.0 - p) * t).sqrt()
        } else {
            0.3 + 0.1 * (p - 1.0) * t
        }
    }

    #[test]
    fn analysis_writes_its_files_and_its_verdicts_can_fail() {
        let sizes = Sizes {
            quick: false,
            runs: Some(3),
            periods: Some(6.0),
        };
        let dir = std::env::temp_dir().join(format!("swirl-speed-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let a = analyse(&synthetic(&sizes, paper), &sizes).unwrap();
        assert_eq!(a.directions, [Verdict::Agrees; 6]);
        // |speed| grows away from p = 1 on both sides: rises with p.
        let tendency = |t: Option<Trend>| t.map(|t| t.verdict());
        assert_eq!(tendency(a.speed_trends[0]), Some(Tendency::Rises));
        assert_eq!(tendency(a.speed_trends[1]), Some(Tendency::Rises));
        assert_eq!(tendency(a.beta_trend), Some(Tendency::Rises));
        // Outward: 0.1 (p - 1) cm/s at T = 1 s, up to the 1 % wobble.
        let outward = a.points.iter().find(|q| q.p == 2.0).unwrap();
        assert!((outward.speed.0 - 0.1).abs() < 0.01, "{:?}", outward.speed);
        render::render(&a, &sizes, &dir).unwrap();
        for f in [
            "speed.csv",
            "speed_trends.csv",
            "repro-speed.svg",
            "repro-speed-beta.svg",
        ] {
            assert!(dir.join(f).exists(), "{f} missing");
        }
        // Outward intruders that move inward, all at the same speed.
        let wrong = |p: f64, t: f64| {
            if p < 1.0 { paper(p, t) } else { 4.0 - 0.1 * t }
        };
        let a = analyse(&synthetic(&sizes, wrong), &sizes).unwrap();
        let count = |v: Verdict| a.directions.iter().filter(|x| **x == v).count();
        assert_eq!((count(Verdict::Agrees), count(Verdict::Disagrees)), (3, 3));
        assert_eq!(tendency(a.speed_trends[1]), Some(Tendency::Unresolved));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn direction_and_trend_verdicts() {
        assert_eq!(direction_verdict(0.5, -0.2, 0.1), Verdict::Agrees);
        assert_eq!(direction_verdict(0.5, 0.2, 0.1), Verdict::Disagrees);
        assert_eq!(direction_verdict(1.5, 0.05, 0.1), Verdict::Undecided);
        let flat = Trend::fit(&[(1.2, 0.1, 0.05), (1.6, 0.11, 0.05), (2.0, 0.09, 0.05)]).unwrap();
        assert_eq!(flat.verdict(), Tendency::Unresolved);
        let falling = Trend::fit(&[(0.3, 0.3, 0.01), (0.5, 0.2, 0.01), (0.7, 0.1, 0.01)]).unwrap();
        assert_eq!(falling.verdict(), Tendency::Falls);
        assert!((falling.slope + 0.5).abs() < 1e-9);
    }
}
