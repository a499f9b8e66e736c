//! Fig. 4: radial velocities and `E_CM` against N, with the compact-disk
//! energy `½ N m (R - rho)^2 w^2` and N_c by two criteria: the paper's
//! (radial velocity to zero, relative to the CM) and the phase lock.

mod data;
mod render;

use super::{AMPLITUDES, Point, STILL, critical, critical_still, points, rho, setup};
use crate::PaperError;
use crate::Sizes;
use crate::ensemble::JobResult;
use std::path::Path;

/// One point of the sweep with the compact-disk comparison.
#[derive(Clone, Debug)]
pub struct Row {
    /// The point.
    pub point: Point,
    /// `½ N m (R - rho)² w²`: a rigid disk circling at the rim (erg).
    pub e_disk: f64,
    /// `½ N m r_cm² w²`: the CM on a circle of the measured radius at the
    /// drive's speed (erg).
    pub e_ring: f64,
    /// `R - rho` (cm).
    pub r_minus_rho: f64,
}

/// How N_c changes with A over the amplitudes that reach it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trend {
    /// Fewer than two amplitudes reach it.
    TooFew,
    /// Every amplitude reaches it and it does not grow with A.
    NotGrowing,
    /// Otherwise.
    NotFalling,
}

impl Trend {
    /// The trend of N_c per amplitude (in [`AMPLITUDES`] order).
    pub fn of(ncs: &[Option<usize>]) -> Self {
        let known: Vec<usize> = ncs.iter().flatten().copied().collect();
        if known.len() < 2 {
            Trend::TooFew
        } else if known.len() == ncs.len() && known.windows(2).all(|w| w[1] <= w[0]) {
            Trend::NotGrowing
        } else {
            Trend::NotFalling
        }
    }
}

/// A smallest and a largest value.
pub type Range = (f64, f64);

/// The section's numbers.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// Bead radius `d` (cm).
    pub d: f64,
    /// Plate radius `R` (cm).
    pub r: f64,
    /// Drive angular frequency `w` (1/s).
    pub w: f64,
    /// Runs per point.
    pub runs: usize,
    /// Periods per run.
    pub periods: f64,
    /// The largest swept N.
    pub nmax: f64,
    /// Every point, by amplitude then N.
    pub rows: Vec<Row>,
    /// `½ N m (R - rho)² w²` over `(0, nmax]` (N, erg).
    pub disk_curve: Vec<(f64, f64)>,
    /// N_c by the phase lock, per amplitude.
    pub locked: Vec<Option<usize>>,
    /// N_c by the CM's radial RMS below each fraction of [`STILL`] times
    /// `A w`, per amplitude.
    pub cm_still: Vec<Vec<Option<usize>>>,
    /// N_c by `<|v_r'|>` below `STILL[0] A w`, per amplitude.
    pub bead_still: Vec<Option<usize>>,
    /// The smallest `<|v_r'|> / (A w)` of the sweep.
    pub rel_min: f64,
    /// `E_CM / e_disk` over the sweep.
    pub disk_ratio: Range,
    /// `E_CM / e_ring` over the sweep.
    pub ring_ratio: Range,
    /// `E_CM / e_ring` over the phase-locked points.
    pub locked_ring_ratio: Range,
    /// Points with `r_cm < R - rho`.
    pub inside: usize,
    /// Points whose `E_CM` is above `e_disk` beyond their interval.
    pub above: usize,
    /// Points whose `E_CM` is below `e_disk` beyond their interval.
    pub below: usize,
}

/// The smallest and largest of `xs` (`(MAX, MIN)` when empty).
fn range(xs: impl Iterator<Item = f64>) -> Range {
    xs.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)))
}

/// The analysis of the sweep for Fig. 4.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let (d, m, r, w) = setup(results, "fig4/5")?;
    let pts = points(results);
    let e_disk = |n: f64| 0.5 * n * m * (r - rho(n, d)).powi(2) * w * w;
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    let disk_curve = (1..=100)
        .map(|k| {
            let n = nmax * f64::from(k) / 100.0;
            (n, e_disk(n))
        })
        .collect();
    let per_amplitude = |nc: &dyn Fn(f64) -> Option<usize>| AMPLITUDES.map(nc).to_vec();
    let locked = per_amplitude(&|a| critical(&pts, a));
    let cm_still = STILL
        .iter()
        .map(|&fraction| per_amplitude(&|a| critical_still(&pts, a, w, fraction, |p| p.v_cm_r.0)))
        .collect();
    let bead_still = per_amplitude(&|a| critical_still(&pts, a, w, STILL[0], |p| p.v_rel.0));
    let rel_min = pts
        .iter()
        .map(|p| p.v_rel.0 / (p.a * w))
        .fold(f64::MAX, f64::min);
    let rows: Vec<Row> = pts
        .iter()
        .map(|p| Row {
            point: p.clone(),
            e_disk: e_disk(p.n as f64),
            e_ring: 0.5 * p.n as f64 * m * p.r_cm.0.powi(2) * w * w,
            r_minus_rho: r - rho(p.n as f64, d),
        })
        .collect();
    let is_locked = |x: &&Row| critical(&pts, x.point.a).is_some_and(|nc| x.point.n >= nc);
    let e_cm = |x: &Row| x.point.e_cm;
    Ok(Analysis {
        d,
        r,
        w,
        runs: pts.first().map_or(0, |p| p.runs),
        periods: results.first().map_or(0.0, |x| x.job.periods),
        nmax,
        disk_curve,
        locked,
        cm_still,
        bead_still,
        rel_min,
        disk_ratio: range(rows.iter().map(|x| e_cm(x).0 / x.e_disk)),
        ring_ratio: range(rows.iter().map(|x| e_cm(x).0 / x.e_ring)),
        locked_ring_ratio: range(rows.iter().filter(is_locked).map(|x| e_cm(x).0 / x.e_ring)),
        inside: rows
            .iter()
            .filter(|x| x.point.r_cm.0 < x.r_minus_rho)
            .count(),
        above: rows
            .iter()
            .filter(|x| e_cm(x).0 - e_cm(x).1 > x.e_disk)
            .count(),
        below: rows
            .iter()
            .filter(|x| e_cm(x).0 + e_cm(x).1 < x.e_disk)
            .count(),
        rows,
    })
}

/// The section's files (`fig4.csv`, `fig4_nc.csv`, `fig4_summary.csv`,
/// three charts) and its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fig45::synthetic::{Values, constants, sweep};

    /// A phase-locked sweep whose CM circles at half of `R - rho` with
    /// 0.8 of the compact disk's energy, its radial RMS small from N = 100
    /// on (5 cm/s at N = 40), the beads moving against the CM at half the drive speed.
    #[test]
    fn n_c_and_the_energy_ratios_come_from_the_points() {
        let (d, m, r, w) = constants();
        let e_disk = |n: f64| 0.5 * n * m * (r - rho(n, d)).powi(2) * w * w;
        let results = sweep(|a, n| Values {
            v: [
                0.0,
                0.2,
                0.8 * e_disk(n as f64),
                0.1,
                0.5 * (r - rho(n as f64, d)),
                0.5 * a * w,
                if n == 40 { 5.0 } else { 0.01 },
                100.0,
            ],
        });
        let an = analyse(&results).unwrap();
        assert_eq!((an.rows.len(), an.runs, an.nmax), (9, 1, 160.0));
        assert_eq!(an.locked, vec![Some(40); 3]);
        assert_eq!(Trend::of(&an.locked), Trend::NotGrowing);
        assert_eq!(an.cm_still, vec![vec![Some(100); 3]; 2]);
        assert_eq!(an.bead_still, vec![None; 3]);
        assert!((an.rel_min - 0.5).abs() < 1e-12, "{}", an.rel_min);
        let near =
            |x: (f64, f64), want: f64| (x.0 - want).abs() < 1e-9 && (x.1 - want).abs() < 1e-9;
        assert!(near(an.disk_ratio, 0.8), "{:?}", an.disk_ratio);
        // E_ring at r_cm = (R - rho) / 2: a quarter of E_disk.
        assert!(near(an.ring_ratio, 3.2), "{:?}", an.ring_ratio);
        assert!(
            near(an.locked_ring_ratio, 3.2),
            "{:?}",
            an.locked_ring_ratio
        );
        assert_eq!((an.inside, an.above, an.below), (9, 0, 9));
        assert_eq!(an.disk_curve.len(), 100);
        assert!((an.disk_curve[99].1 - e_disk(160.0)).abs() < 1e-9);
    }

    /// N_c's trend with A.
    #[test]
    fn the_trend_needs_two_amplitudes_and_every_one_for_not_growing() {
        assert_eq!(Trend::of(&[Some(40), None, None]), Trend::TooFew);
        assert_eq!(
            Trend::of(&[Some(40), Some(40), Some(20)]),
            Trend::NotGrowing
        );
        assert_eq!(
            Trend::of(&[Some(20), Some(40), Some(40)]),
            Trend::NotFalling
        );
        assert_eq!(Trend::of(&[Some(40), Some(20), None]), Trend::NotFalling);
    }
}
