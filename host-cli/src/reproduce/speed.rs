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
use super::plot::{BLUE_, Chart, GREY_, RED_, Series, Style};
use super::report::{count, interval, pm, table, write_csv};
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
        vec![0.3, 0.5, 0.75, 1.25, 1.6, 2.0]
    }
}

/// `M/m` of `p` at D = 2 d.
pub fn mass_ratio(p: f64) -> f64 {
    (1.0 + SIZE) / p - 1.0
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

    /// `rises with p`, `falls with p` or `no trend resolved`.
    pub fn verdict(&self) -> &'static str {
        if self.slope - self.half > 0.0 {
            "rises with p"
        } else if self.slope + self.half < 0.0 {
            "falls with p"
        } else {
            "no trend resolved"
        }
    }
}

/// The drift's sign against the paper's `sign(p - 1)`: `agrees`,
/// `disagrees` or `undecided` (interval contains 0).
pub fn direction_verdict(p: f64, mean: f64, half: f64) -> &'static str {
    if mean - half <= 0.0 && mean + half >= 0.0 {
        "undecided"
    } else if mean.signum() == (p - 1.0).signum() {
        "agrees"
    } else {
        "disagrees"
    }
}

/// One p's results.
struct Point {
    p: f64,
    runs: usize,
    r0: f64,
    /// Drift (cm per period): mean, 95 % half-width.
    speed: (f64, f64),
    /// Mean distance at the end (d).
    end: f64,
    /// Straight line through the mean path: R².
    line_r2: f64,
    /// Inward law on the mean path: beta (1/period) LS, jackknife mean and
    /// half-width; R² of the law.
    beta: Option<(f64, f64, f64, f64)>,
}

fn r_squared(y: &[f64], f: impl Fn(usize) -> f64) -> f64 {
    let m = y.iter().sum::<f64>() / y.len().max(1) as f64;
    let ss: f64 = y.iter().map(|v| (v - m).powi(2)).sum();
    let res: f64 = y.iter().enumerate().map(|(i, v)| (v - f(i)).powi(2)).sum();
    1.0 - res / ss.max(1e-300)
}

fn point(results: &[JobResult], p: f64) -> Result<Option<Point>, String> {
    let runs: Vec<&JobResult> = results
        .iter()
        .filter(|r| r.failed.is_none() && r.job.label.starts_with(&format!("p={p} ")))
        .collect();
    let Some(first) = runs.first() else {
        return Ok(None);
    };
    let s = first.job.scenario()?;
    let period = s.period();
    let d = s.bead_radius;
    let t = first.col("t");
    let paths: Vec<Vec<f64>> = runs.iter().map(|r| r.col("dist_0")).collect();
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

/// Speeds and betas per p, the plots, the section.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, String> {
    let mut pts = Vec::new();
    for p in p_values(sizes) {
        if let Some(pt) = point(results, p)? {
            pts.push(pt);
        }
    }
    let nan = f64::NAN;
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|q| {
            let b = q.beta.unwrap_or((nan, nan, nan, nan));
            vec![
                q.p,
                mass_ratio(q.p),
                q.runs as f64,
                q.r0,
                q.speed.0,
                q.speed.1,
                q.speed.0 / D,
                q.end,
                q.line_r2,
                b.0,
                b.1,
                b.2,
                b.3,
            ]
        })
        .collect();
    write_csv(
        dir,
        "speed.csv",
        &[
            "p",
            "M_over_m",
            "runs",
            "r0_cm",
            "speed_cm_per_period",
            "speed_ci95",
            "speed_d_per_period",
            "end_mean_d",
            "line_r2",
            "beta_ls_per_period",
            "beta_jackknife_per_period",
            "beta_ci95",
            "inverse_sqrt_r2",
        ],
        &rows,
    )?;
    let pmax = pts.iter().map(|q| q.p).fold(1.0, f64::max);
    let (lo, hi) = pts.iter().fold((0.0f64, 0.0f64), |(a, b), q| {
        (a.min(q.speed.0 - q.speed.1), b.max(q.speed.0 + q.speed.1))
    });
    let mut c = Chart::new(
        "Migration speed against p (D = 2 d, Figs. 7/8 set-up)",
        "p = (1 + D/d) / (1 + M/m)",
        "d|r_i - r_cm|/dt (cm per drive period)",
    );
    c.p_guides(pmax + 0.1, (lo, hi));
    c.add(
        Series::new(
            "mean over runs, 95 % CI",
            pts.iter().map(|q| (q.p, q.speed.0)).collect(),
            BLUE_,
            Style::Markers(4),
        )
        .with_errors(pts.iter().map(|q| q.speed.1).collect()),
    );
    c.save(dir, "repro-speed")?;
    let inward: Vec<(f64, f64, f64)> = pts
        .iter()
        .filter_map(|q| q.beta.map(|b| (q.p, b.1, b.2)))
        .filter(|b| b.1.is_finite() && b.2.is_finite())
        .collect();
    let mut cb = Chart::new(
        "Inward law r0 / sqrt(1 - beta t): beta against p",
        "p = (1 + D/d) / (1 + M/m)",
        "beta (1 per drive period)",
    );
    if let (Some(a), Some(b)) = (inward.first(), inward.last()) {
        cb.add(Series::new(
            "",
            vec![(a.0 - 0.05, 0.0), (b.0 + 0.05, 0.0)],
            GREY_,
            Style::Line(1),
        ));
    }
    cb.add(
        Series::new(
            "jackknife over runs, 95 % CI",
            inward.iter().map(|b| (b.0, b.1)).collect(),
            RED_,
            Style::Markers(4),
        )
        .with_errors(inward.iter().map(|b| b.2).collect()),
    );
    cb.save(dir, "repro-speed-beta")?;

    let runs = pts.first().map_or(0, |q| q.runs);
    let periods = results.first().map_or(0.0, |r| r.job.periods);
    let mut md = String::from("## Migration speed against p\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `fig7` (N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96; d = 0.3 cm, m = 0.39 g assumed as in Figs. 7/8), intruder D = 2 d with M/m = 3/p - 1; p < 1 started at the border (r0 = R - D - 0.1 d), p > 1 near the centre (r0 = d), as in the paper's Fig. 7. {} per p, {periods} periods each. Speed = slope of |r_i - r_cm| over t ≥ 1 period, per run, in cm per drive period (= cm/s here); mean over runs with its 95 % t interval. beta: the paper's inward law r0/sqrt(1 - beta t) fitted to the mean path (in d) over t ≥ 1 period, jackknife interval over runs; beta < 0 is inward. {}.\n",
        count(runs, "run"),
        sizes.describe()
    );
    let _ = writeln!(md, "![migration speed against p](speed/repro-speed.png)\n");
    let _ = writeln!(md, "![beta against p](speed/repro-speed-beta.png)\n");
    let cells: Vec<Vec<String>> = pts
        .iter()
        .map(|q| {
            vec![
                format!("{}", q.p),
                format!("{:.3}", mass_ratio(q.p)),
                q.runs.to_string(),
                pm(q.speed.0, q.speed.1),
                direction_verdict(q.p, q.speed.0, q.speed.1).to_owned(),
                format!("{:.2}", q.end),
                format!("{:.3}", q.line_r2),
                q.beta.map_or("-".into(), |b| pm(b.1, b.2)),
                q.beta.map_or("-".into(), |b| format!("{:.3}", b.3)),
            ]
        })
        .collect();
    md += &table(
        &[
            "p",
            "M/m",
            "runs",
            "speed (cm/period)",
            "sign vs paper",
            "end (d)",
            "line R²",
            "beta (1/period)",
            "law R²",
        ],
        &cells,
    );
    let side = |inward: bool| -> Vec<(f64, f64, f64)> {
        pts.iter()
            .filter(|q| (q.p < 1.0) == inward)
            .map(|q| (q.p, q.speed.0, q.speed.1))
            .collect()
    };
    let agree = pts
        .iter()
        .filter(|q| direction_verdict(q.p, q.speed.0, q.speed.1) == "agrees")
        .count();
    let _ = writeln!(
        md,
        "\nDirection: {agree} of {} p values drift as sign(p - 1) says, beyond their intervals.",
        pts.len()
    );
    for (name, pts) in [("p < 1", side(true)), ("p > 1", side(false))] {
        match Trend::fit(&pts) {
            Some(t) => {
                let _ = writeln!(
                    md,
                    "- Speed, {name}: slope against p {} cm per period per unit p (weighted line, 95 %): {}.",
                    pm(t.slope, t.half),
                    t.verdict()
                );
            }
            None => {
                let _ = writeln!(md, "- Speed, {name}: fewer than 3 p values, no trend.");
            }
        }
    }
    match Trend::fit(&inward) {
        Some(t) => {
            let _ = writeln!(
                md,
                "- beta, p < 1: slope against p {} 1/period per unit p: {}.",
                pm(t.slope, t.half),
                t.verdict()
            );
        }
        None => {
            let _ = writeln!(md, "- beta, p < 1: fewer than 3 p values, no trend.");
        }
    }
    let _ = writeln!(
        md,
        "\nThe paper gives no speed or beta values: it says the outward speed is \"a constant depending on the value of p only\" and beta \"a constant depending on p\" (Figs. 7/8 show one p on each side)."
    );
    Ok(md)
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
                let p: f64 = job.label[2..job.label.find(' ').unwrap()].parse().unwrap();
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
        let md = analyse(&synthetic(&sizes, paper), &sizes, &dir).unwrap();
        for f in ["speed.csv", "repro-speed.svg", "repro-speed-beta.svg"] {
            assert!(dir.join(f).exists(), "{f} missing");
        }
        assert!(md.contains("6 of 6 p values drift as sign(p - 1)"), "{md}");
        // |speed| grows away from p = 1 on both sides: rises with p.
        assert!(md.contains("- Speed, p < 1: slope") && md.contains("- beta, p < 1"));
        assert_eq!(md.matches("rises with p").count(), 3, "{md}");
        assert!(!md.contains("disagrees"));
        // Outward intruders that move inward, all at the same speed.
        let wrong = |p: f64, t: f64| {
            if p < 1.0 { paper(p, t) } else { 4.0 - 0.1 * t }
        };
        let md = analyse(&synthetic(&sizes, wrong), &sizes, &dir).unwrap();
        assert!(md.contains("3 of 6 p values drift as sign(p - 1)"), "{md}");
        assert_eq!(md.matches("| disagrees |").count(), 3, "{md}");
        assert!(md.contains("- Speed, p > 1: slope") && md.contains("no trend resolved"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn direction_and_trend_verdicts() {
        assert_eq!(direction_verdict(0.5, -0.2, 0.1), "agrees");
        assert_eq!(direction_verdict(0.5, 0.2, 0.1), "disagrees");
        assert_eq!(direction_verdict(1.5, 0.05, 0.1), "undecided");
        let flat = Trend::fit(&[(1.2, 0.1, 0.05), (1.6, 0.11, 0.05), (2.0, 0.09, 0.05)]).unwrap();
        assert_eq!(flat.verdict(), "no trend resolved");
        let falling = Trend::fit(&[(0.3, 0.3, 0.01), (0.5, 0.2, 0.01), (0.7, 0.1, 0.01)]).unwrap();
        assert_eq!(falling.verdict(), "falls with p");
        assert!((falling.slope + 0.5).abs() < 1e-9);
    }
}
