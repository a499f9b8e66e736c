//! Fig. 2: a background bead's plate-frame path decomposed as
//! `(R - rho_eff) e^{i w1 t} + r' e^{i w2 t}` (docs/physics.md §3, §5) by a
//! least-squares fit of both angular velocities; the curve is named from
//! their signs (same sign: epitrochoid, opposite: hypotrochoid).

mod render;

use super::ensemble::{Job, JobResult};
use super::fit::{Trochoid, trochoid};
use super::report::window_mean;
use super::{JobKey, Sizes};
use crate::PaperError;
use std::path::Path;

/// Background beads recorded (swirl375 has no intruder).
pub const TRACKED: [usize; 8] = [0, 47, 94, 141, 188, 235, 282, 329];

/// Transient skipped before the fit, periods.
fn transient(sizes: &Sizes) -> f64 {
    if sizes.quick { 1.0 } else { 4.0 }
}

/// The single run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    vec![Job {
        key: JobKey::Fig2,
        index: 0,
        preset: "swirl375".into(),
        sets: Vec::new(),
        seed,
        periods: sizes.periods(3.0, 12.0),
        sample_every: 0.02,
        tracked: TRACKED.to_vec(),
    }]
}

/// One tracked bead's fit.
#[derive(Clone, Debug, PartialEq)]
pub struct BeadFit {
    /// The bead's index.
    pub bead: usize,
    /// Its trochoid.
    pub fit: Trochoid,
}

/// The best-fitted bead's path over the fit window.
#[derive(Clone, Debug, PartialEq)]
pub struct Best {
    /// Its fit.
    pub bead: BeadFit,
    /// Its plate-frame path (cm) at [`Analysis::times`].
    pub path: Vec<[f64; 2]>,
    /// The fitted trochoid at the same times (cm).
    pub fitted: Vec<[f64; 2]>,
}

/// The section's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Drive periods run.
    pub periods: f64,
    /// The run's seed.
    pub seed: u64,
    /// Start of the fit window (s).
    pub from: f64,
    /// The drive's angular frequency `w` (1/s).
    pub w: f64,
    /// The cluster spin `w_s` over the window (1/s).
    pub w_s: f64,
    /// The compact disk's radius `rho = d sqrt(N eta)` (cm).
    pub rho: f64,
    /// The plate radius `R` (cm).
    pub plate_radius: f64,
    /// The sample times of the fit window (s).
    pub times: Vec<f64>,
    /// Every tracked bead whose path could be fitted, in [`TRACKED`] order.
    pub fits: Vec<BeadFit>,
    /// The one with the smallest relative residual.
    pub best: Option<Best>,
}

/// Fits every tracked bead.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let r = results.first().ok_or(PaperError::NoRuns("fig2"))?;
    let s = r.job.scenario()?;
    let w = s.frequency.omega();
    let from = transient(sizes).min(0.5 * r.job.periods) * s.period();
    let t = r.column_or_empty("t");
    let keep: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= from).collect();
    let times: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
    let mut fits = Vec::new();
    let mut best: Option<(BeadFit, Vec<[f64; 2]>)> = None;
    for &bead in &TRACKED {
        let (x, y) = (
            r.column_or_empty(&format!("x_{bead}")),
            r.column_or_empty(&format!("y_{bead}")),
        );
        let z: Vec<[f64; 2]> = keep.iter().map(|&i| [x[i], y[i]]).collect();
        let Some(fit) = trochoid(&times, &z, w, 3.0 * w) else {
            continue;
        };
        let this = BeadFit { bead, fit };
        if best
            .as_ref()
            .is_none_or(|(g, _)| this.fit.relative_rms < g.fit.relative_rms)
        {
            best = Some((this.clone(), z));
        }
        fits.push(this);
    }
    let t0 = times.first().copied().unwrap_or(0.0);
    let best = best.map(|(bead, path)| Best {
        fitted: times.iter().map(|&t| bead.fit.at(t - t0)).collect(),
        bead,
        path,
    });
    Ok(Analysis {
        periods: r.job.periods,
        seed: r.job.seed,
        from,
        w,
        w_s: window_mean(&t, &r.column_or_empty("w_s"), from),
        rho: s.bead_radius * (s.n_beads as f64 * 2.0 * 3f64.sqrt() / std::f64::consts::PI).sqrt(),
        plate_radius: s.plate_radius,
        times,
        fits,
        best,
    })
}

/// The section's files (`fig2_fits.csv`, `fig2_path.csv`, the chart) and
/// its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results, sizes)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::Roulette;

    const QUICK: Sizes = Sizes {
        quick: true,
        runs: None,
        periods: None,
    };

    /// Every tracked bead on `2 e^{i w t} + 0.4 e^{i w2 t}` (cm), all but
    /// bead 141 with an alternating wobble of 0.01 cm.
    fn run(w2: f64) -> JobResult {
        let job = jobs(&QUICK, 1).remove(0);
        let w = job.scenario().unwrap().frequency.omega();
        let mut columns = vec!["t".to_owned(), "w_s".to_owned()];
        for b in TRACKED {
            columns.extend([format!("x_{b}"), format!("y_{b}")]);
        }
        let rows = (0..=125)
            .map(|i| {
                let t = 0.02 * f64::from(i);
                let mut row = vec![t, 0.25];
                for b in TRACKED {
                    let e = if b == 141 || i % 2 == 0 { 0.0 } else { 0.01 };
                    row.push(2.0 * (w * t).cos() + 0.4 * (w2 * t).cos() + e);
                    row.push(2.0 * (w * t).sin() + 0.4 * (w2 * t).sin());
                }
                row
            })
            .collect();
        JobResult::synthetic(job, columns, rows)
    }

    /// The fit finds both circles and names the curve from their signs;
    /// the exact path is the best-fitted one.
    #[test]
    fn the_fit_finds_both_circles_of_the_path() {
        let w = 2.4 * std::f64::consts::PI;
        for (w2, kind) in [
            (2.5 * w, Roulette::Epitrochoid),
            (-1.5 * w, Roulette::Hypotrochoid),
        ] {
            let a = analyse(&[run(w2)], &QUICK).unwrap();
            assert_eq!(a.fits.len(), TRACKED.len());
            let best = a.best.as_ref().unwrap();
            assert_eq!(best.bead.bead, 141);
            let f = &best.bead.fit;
            assert!((f.w1 - w).abs() < 1e-6 && (f.w2 - w2).abs() < 1e-6, "{f:?}");
            assert!((f.radius1() - 2.0).abs() < 1e-6 && (f.radius2() - 0.4).abs() < 1e-6);
            assert_eq!(f.kind, kind);
            assert!(
                best.path
                    .iter()
                    .zip(&best.fitted)
                    .all(|(p, q)| (p[0] - q[0]).abs() < 1e-6)
            );
            assert!((a.w_s - 0.25).abs() < 1e-12);
            assert!((a.from - 1.0 / 1.2).abs() < 1e-12, "{}", a.from);
            assert!(a.times.iter().all(|&t| t >= a.from));
        }
    }
}
