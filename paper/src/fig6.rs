//! Fig. 6: migration direction against `p = (1 + D/d) / (1 + M/m)`
//! (docs/physics.md §3) at A = 1.8 cm, R = 6.9 cm, about 70 % coverage: per p
//! an ensemble of runs, each run's radial drift velocity the slope of a
//! straight line through `|r_intruder - r_cm|(t)` after the first period;
//! the ensemble mean with its 95 % t interval; its sign against
//! `sign(1 - p)` (p < 1 inward, p > 1 outward).

use super::ensemble::{Job, JobResult};
use super::fit::line;
use super::report::{col, interval, pm, table, write_csv};
use super::{JobKey, Sizes};
use crate::PaperError;
use crate::claims::Verdict;
use crate::columns;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};
use swirl_host::scenario::Override;
use swirl_kernel::scenes;

const D: f64 = scenes::BEAD_RADIUS;
const R: f64 = scenes::FIG1_PLATE.plate_radius;

/// The p values: 8 below 1 and 8 above (full), 2 and 2 (quick).
pub fn p_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.4, 0.8, 1.4, 2.0]
    } else {
        vec![
            0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.1, 1.2, 1.35, 1.5, 1.7, 1.9, 2.1, 2.3,
        ]
    }
}

/// `(D/d, M/m)` of the k-th p: sizes alternate 1.5 d and 2.5 d, the mass
/// follows from p.
pub fn ratios(k: usize, p: f64) -> (f64, f64) {
    let size = if k.is_multiple_of(2) { 1.5 } else { 2.5 };
    (size, (1.0 + size) / p - 1.0)
}

/// The `--set` overrides of the Fig. 1 preset for an intruder of radius
/// `radius` and mass `mass` (cm, g): N for about 70 % of the plate area
/// covered, intruder included; the intruder at r0 = R/2 opposite the
/// initial drive direction.
pub fn set_up(radius: f64, mass: f64) -> Vec<Override> {
    let n = ((0.7 * R * R - radius * radius) / (D * D)).round() as i64;
    vec![
        Override::int("N", n),
        Override::float("intruder[0].D", radius),
        Override::float("intruder[0].M", mass),
        Override::float("intruder[0].r0", 0.5 * R),
        Override::float("intruder[0].angle_deg", 180.0),
    ]
}

/// A run's radial drift velocity (cm/s): the slope of a straight line
/// through `|r_intruder - r_cm|(t)` after the first period (`None` if
/// too few samples).
pub fn drift(r: &JobResult) -> Result<Option<f64>, PaperError> {
    let s = r.job.scenario()?;
    let (t, dist) = (r.column_or_empty("t"), r.column_or_empty("dist_0"));
    let (ft, fd): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(&dist)
        .filter(|(t, _)| **t >= s.period())
        .map(|(a, b)| (*a, *b))
        .unzip();
    Ok(line(&ft, &fd, None).map(|f| f.slope))
}

/// A job of Fig. 6: p, the intruder's `D/d` and `M/m`, run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// `p = (1 + D/d) / (1 + M/m)`.
    pub p: f64,
    /// `D/d`.
    pub size_ratio: f64,
    /// `M/m`.
    pub mass_ratio: f64,
    /// Run of the ensemble.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "p={} D/d={} M/m={:.4} run {}",
            self.p, self.size_ratio, self.mass_ratio, self.run
        )
    }
}

/// Ensembles per p.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 10);
    let periods = sizes.periods(1.5, 12.0);
    let mut v = Vec::new();
    for (k, p) in p_values(sizes).into_iter().enumerate() {
        let (dd, mm) = ratios(k, p);
        for j in 0..runs {
            let index = v.len();
            v.push(Job {
                key: JobKey::Fig6(Key {
                    p,
                    size_ratio: dd,
                    mass_ratio: mm,
                    run: j,
                }),
                index,
                preset: "fig1".into(),
                sets: set_up(dd * D, mm * scenes::BEAD_MASS),
                seed: seed + index as u64,
                periods,
                sample_every: 0.1,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// One p's ensemble.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// `p`.
    pub p: f64,
    /// `D/d`.
    pub size_ratio: f64,
    /// `M/m`.
    pub mass_ratio: f64,
    /// Runs with a drift.
    pub runs: usize,
    /// Drift (cm/s): ensemble mean and 95 % half-width.
    pub drift: (f64, f64),
    /// Its sign against the paper's `sign(p - 1)`.
    pub verdict: Verdict,
}

/// The measurements of Fig. 6, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Per p with runs.
    pub points: Vec<Point>,
    /// Drive periods per run.
    pub periods: f64,
}

/// Drift velocities per p and their verdicts.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let mut points = Vec::new();
    for (k, p) in p_values(sizes).into_iter().enumerate() {
        let runs: Vec<&JobResult> = results
            .iter()
            .filter(|r| r.failed.is_none() && matches!(&r.job.key, JobKey::Fig6(k) if k.p == p))
            .collect();
        let mut slopes = Vec::new();
        for r in &runs {
            slopes.extend(drift(r)?);
        }
        if slopes.is_empty() {
            continue;
        }
        let (m, h) = interval(&slopes);
        let found = if slopes.len() < 2 || (m - h <= 0.0 && m + h >= 0.0) {
            0.0
        } else {
            m.signum()
        };
        let verdict = if found == 0.0 {
            Verdict::Undecided
        } else if found == (p - 1.0).signum() {
            Verdict::Agrees
        } else {
            Verdict::Disagrees
        };
        let (size_ratio, mass_ratio) = ratios(k, p);
        points.push(Point {
            p,
            size_ratio,
            mass_ratio,
            runs: slopes.len(),
            drift: (m, h),
            verdict,
        });
    }
    Ok(Analysis {
        points,
        periods: results.first().map_or(0.0, |r| r.job.periods),
    })
}

/// Fig. 6's files (`fig6.csv`, the chart) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render(&analyse(results, sizes)?, sizes, dir)
}

/// Writes `fig6.csv` and the chart into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let mut rows = Vec::new();
    let mut cells = Vec::new();
    let mut pts = Vec::new();
    let count = |v: Verdict| a.points.iter().filter(|q| q.verdict == v).count();
    let (agree, disagree, undecided) = (
        count(Verdict::Agrees),
        count(Verdict::Disagrees),
        count(Verdict::Undecided),
    );
    for q in &a.points {
        let (p, dd, mm, (m, h)) = (q.p, q.size_ratio, q.mass_ratio, q.drift);
        rows.push(vec![p, dd, mm, q.runs as f64, m, h]);
        cells.push(vec![
            format!("{p}"),
            format!("{dd}"),
            format!("{mm:.3}"),
            q.runs.to_string(),
            pm(m, h),
            if p < 1.0 {
                "inward".into()
            } else {
                "outward".into()
            },
            match q.verdict {
                Verdict::Undecided => "CI contains 0",
                Verdict::Agrees => "agrees",
                Verdict::Disagrees => "disagrees",
            }
            .to_owned(),
        ]);
        pts.push((p, m, h));
    }
    write_csv(
        dir,
        "fig6.csv",
        &[
            col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
            col("D_over_d", "1", "intruder diameter over bead diameter"),
            col("M_over_m", "1", "intruder mass over bead mass"),
            columns::runs(),
            col(
                "drift_cm_per_s",
                "cm/s",
                "mean radial drift velocity of the intruder relative to the centre of mass",
            ),
            col("ci95", "cm/s", "95 % interval half-width of the drift"),
        ],
        &rows,
    )?;
    let mut c = Chart::new(
        "Fig. 6: radial drift of the intruder against p",
        "p = (1 + D/d) / (1 + M/m)",
        "d|r_i - r_cm|/dt (cm/s)",
    );
    let (lo, hi) = pts.iter().fold((0.0f64, 0.0f64), |(a, b), p| {
        (a.min(p.1 - p.2), b.max(p.1 + p.2))
    });
    let pmax = pts.iter().map(|p| p.0).fold(1.0, f64::max);
    c.p_guides(pmax + 0.1, (lo, hi));
    c.add(
        Series::new(
            "ensemble mean, 95 % CI",
            pts.iter().map(|p| (p.0, p.1)).collect(),
            colour::BLUE,
            Style::Markers(4),
        )
        .with_errors(pts.iter().map(|p| p.2).collect()),
    );
    c.save(dir, "repro-fig6")?;
    let periods = a.periods;
    let mut md = String::from("## Fig. 6: migration direction against p\n\n");
    let _ = writeln!(
        md,
        "Set-up: the Fig. 1 plate (R = 6.9 cm, A = 1.8 cm, f = 1.2 Hz) with N chosen for 70 % area coverage including the intruder, intruder started at r0 = R/2 opposite the initial drive direction; D/d alternates 1.5 and 2.5, M/m = (1 + D/d)/p - 1. {periods} periods per run; drift = slope of |r_i - r_cm| after the first period, mean over the ensemble with its 95 % t interval. {}.\n",
        sizes.describe()
    );
    let _ = writeln!(md, "![drift against p](fig6/repro-fig6.png)\n");
    md += &table(
        &["p", "D/d", "M/m", "runs", "drift (cm/s)", "paper", "sign"],
        &cells,
    );
    let _ = writeln!(
        md,
        "\nSummary: {agree} of {} p values agree with sign(1 - p) → inward for p < 1, outward for p > 1; {disagree} disagree; {undecided} have an interval containing 0 (need more runs or longer runs).",
        agree + disagree + undecided
    );
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs whose distance to the CM is `3 + v(p) t` (cm) with a small
    /// per-run scatter of the speed.
    fn runs(sizes: &Sizes, v: impl Fn(f64) -> f64) -> Vec<JobResult> {
        jobs(sizes, 1)
            .into_iter()
            .map(|job| {
                let JobKey::Fig6(key) = job.key else {
                    panic!("not a Fig. 6 job: {}", job.label());
                };
                let speed = v(key.p) * (1.0 + 0.05 * key.run as f64);
                let rows = (0..=40)
                    .map(|i| {
                        let t = 0.1 * f64::from(i);
                        vec![t, 3.0 + speed * t]
                    })
                    .collect();
                JobResult::synthetic(job, vec!["t".into(), "dist_0".into()], rows)
            })
            .collect()
    }

    #[test]
    fn the_direction_verdict_follows_the_sign_of_the_drift() {
        let sizes = Sizes {
            quick: true,
            runs: Some(3),
            periods: None,
        };
        let paper = analyse(&runs(&sizes, |p| 0.1 * (p - 1.0).signum()), &sizes).unwrap();
        assert_eq!(paper.points.len(), 4);
        for q in &paper.points {
            assert_eq!(q.verdict, Verdict::Agrees, "p = {}", q.p);
            // 0.1 cm/s times the mean of 1, 1.05, 1.1.
            assert!((q.drift.0.abs() - 0.105).abs() < 1e-9, "{:?}", q.drift);
        }
        let reversed = analyse(&runs(&sizes, |p| -0.1 * (p - 1.0).signum()), &sizes).unwrap();
        assert!(
            reversed
                .points
                .iter()
                .all(|q| q.verdict == Verdict::Disagrees)
        );
        let still = analyse(&runs(&sizes, |_| 0.0), &sizes).unwrap();
        assert!(still.points.iter().all(|q| q.verdict == Verdict::Undecided));
        let dir = tempfile::tempdir().unwrap();
        render(&paper, &sizes, dir.path()).unwrap();
        assert!(
            dir.path().join("fig6.csv").is_file() && dir.path().join("repro-fig6.svg").is_file()
        );
    }
}
