//! Fig. 1: the 375-bead set-up with the steel intruder (p ≈ 0.12): the
//! intruder's path in the plate frame and relative to the CM (the cyclic
//! spiral), one background bead's path, and the intruder's distance to
//! the CM against time (docs/physics.md §4: `|r_intruder - r_cm|`).

mod render;

use super::ensemble::{Job, JobResult};
use super::fit::{Line, line};
use super::report::t95;
use super::{JobKey, Sizes};
use crate::PaperError;
use std::path::Path;

/// Index of the recorded background bead (intruder is 0).
const BEAD: usize = 188;

/// The single run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    vec![Job {
        key: JobKey::Fig1,
        index: 0,
        preset: "fig1".into(),
        sets: Vec::new(),
        seed,
        periods: sizes.periods(2.0, 30.0),
        sample_every: 0.02,
        tracked: vec![0, BEAD],
    }]
}

/// The run's set-up, as the report states it.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// Background beads.
    pub n_beads: usize,
    /// Plate radius `R` (cm).
    pub plate_radius: f64,
    /// Drive amplitude `A` (cm).
    pub amplitude: f64,
    /// The intruder's radius (cm; NaN without one).
    pub intruder_radius: f64,
    /// The intruder's mass (g; NaN without one).
    pub intruder_mass: f64,
    /// Its `p = (1 + D/d) / (1 + M/m)`.
    pub p: f64,
    /// Drive periods run.
    pub periods: f64,
    /// The run's seed.
    pub seed: u64,
}

/// The sampled paths (plate frame, cm) at times `t` (s).
#[derive(Clone, Debug, PartialEq)]
pub struct Paths {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// The intruder's position.
    pub intruder: Vec<(f64, f64)>,
    /// The background's centre of mass.
    pub cm: Vec<(f64, f64)>,
    /// The tracked background bead's position.
    pub bead: Vec<(f64, f64)>,
    /// `|r_intruder - r_cm|` (cm).
    pub distance: Vec<f64>,
}

/// Which way the intruder drifts, from the 95 % interval of the slope.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Drift {
    /// The whole interval is below zero: inward, as the paper says for p < 1.
    Inward,
    /// The interval reaches zero or above.
    NotSignificant,
}

/// The section's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The set-up.
    pub setup: Setup,
    /// The paths.
    pub paths: Paths,
    /// The times of the fit window (s): from one period on.
    pub fit_t: Vec<f64>,
    /// The straight line through the distance over the fit window (cm, s).
    pub fit: Option<Line>,
    /// 95 % half-width of the slope (cm/s).
    pub slope_ci: f64,
    /// The distance at the start of the fit window and at the end (cm).
    pub distance: (f64, f64),
    /// The drift's direction (with the fit).
    pub drift: Option<Drift>,
    /// Why the run stopped early, if it did.
    pub failed: Option<String>,
}

/// The analysis of the run.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let r = results.first().ok_or(PaperError::NoRuns("fig1"))?;
    let column = |name: &str| r.column_or_empty(name);
    let (t, cx, cy) = (column("t"), column("cm_x"), column("cm_y"));
    let (ix, iy) = (column("x_0"), column("y_0"));
    let (bx, by) = (column(&format!("x_{BEAD}")), column(&format!("y_{BEAD}")));
    let dist = column("dist_0");
    let s = r.job.scenario()?;
    let n = t.len();
    let pairs = |x: &[f64], y: &[f64]| (0..n).map(|i| (x[i], y[i])).collect::<Vec<_>>();
    // Distance after the first period (the cluster forms from the lattice).
    let from = s.period();
    let (fit_t, fd): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(&dist)
        .filter(|(t, _)| **t >= from)
        .map(|(a, b)| (*a, *b))
        .unzip();
    let fit = line(&fit_t, &fd, None);
    let slope_ci = fit.map_or(f64::NAN, |f| t95(f.dof) * f.se_slope);
    let drift = fit.map(|f| {
        if f.slope + slope_ci < 0.0 {
            Drift::Inward
        } else {
            Drift::NotSignificant
        }
    });
    let intruder = s.intruders.first();
    Ok(Analysis {
        setup: Setup {
            n_beads: s.n_beads,
            plate_radius: s.plate_radius,
            amplitude: s.amplitude,
            intruder_radius: intruder.map_or(f64::NAN, |b| b.radius),
            intruder_mass: intruder.map_or(f64::NAN, |b| b.mass),
            p: intruder.map_or(f64::NAN, |b| b.p(s.bead_radius, s.bead_mass)),
            periods: r.job.periods,
            seed: r.job.seed,
        },
        paths: Paths {
            intruder: pairs(&ix, &iy),
            cm: pairs(&cx, &cy),
            bead: pairs(&bx, &by),
            distance: dist[..n].to_vec(),
            t,
        },
        fit_t,
        fit,
        slope_ci,
        distance: (
            fd.first().copied().unwrap_or(f64::NAN),
            dist.last().copied().unwrap_or(f64::NAN),
        ),
        drift,
        failed: r.failed.clone(),
    })
}

/// The section's files (`fig1.csv`, `fig1_summary.csv`, three charts) and its
/// markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    const QUICK: Sizes = Sizes {
        quick: true,
        runs: None,
        periods: None,
    };

    /// A run whose intruder sits at distance `d0 + v t` (cm) from the CM,
    /// with an alternating wobble of 0.001 cm.
    fn run(d0: f64, v: f64) -> JobResult {
        let job = jobs(&QUICK, 1).remove(0);
        let columns = [
            "t", "cm_x", "cm_y", "x_0", "y_0", "x_188", "y_188", "dist_0",
        ]
        .map(str::to_owned)
        .to_vec();
        let rows = (0..=100)
            .map(|i| {
                let t = 0.02 * f64::from(i);
                let d = d0 + v * t + if i % 2 == 0 { 1e-3 } else { -1e-3 };
                vec![t, 0.5, 0.0, 0.5 + d, 0.0, 1.0, 2.0, d]
            })
            .collect();
        JobResult::synthetic(job, columns, rows)
    }

    /// An intruder closing in on the CM drifts inward at the line's slope;
    /// one moving out does not.
    #[test]
    fn the_drift_is_the_slope_of_the_distance_after_one_period() {
        let a = analyse(&[run(3.0, -0.5)]).unwrap();
        let f = a.fit.unwrap();
        assert!((f.slope + 0.5).abs() < 1e-2, "{f:?}");
        assert!(a.slope_ci > 0.0 && a.slope_ci < 0.05, "{}", a.slope_ci);
        assert_eq!(a.drift, Some(Drift::Inward));
        let period = 1.0 / 1.2;
        assert!(a.fit_t.iter().all(|&t| t >= period - 1e-12));
        assert!((a.distance.1 - (3.0 - 0.5 * 2.0 + 1e-3)).abs() < 1e-9);
        assert_eq!(a.paths.t.len(), 101);
        assert_eq!(a.paths.intruder[0], (3.5 + 1e-3, 0.0));
        assert_eq!(a.setup.n_beads, 375);
        assert!((a.setup.p - 0.12).abs() < 0.01, "{}", a.setup.p);
        // The summary file holds the same numbers.
        let dir = tempfile::tempdir().unwrap();
        render::render(&a, &QUICK, dir.path()).unwrap();
        let csv = std::fs::read_to_string(dir.path().join("fig1_summary.csv")).unwrap();
        let row: Vec<f64> = csv
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(
            row,
            [
                a.setup.p,
                a.distance.0,
                a.distance.1,
                f.slope,
                a.slope_ci,
                1.0
            ]
        );
        let out = analyse(&[run(3.0, 0.5)]).unwrap();
        assert_eq!(out.drift, Some(Drift::NotSignificant));
        assert!(matches!(analyse(&[]), Err(PaperError::NoRuns("fig1"))));
    }
}
