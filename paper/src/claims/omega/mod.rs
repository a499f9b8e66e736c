//! "Increasing w_p will increase the energy at equilibrium but will not
//! change N_c": an N sweep at several drive frequencies `w` at the fixed
//! amplitude A = 1.5 cm of the `fig45` preset, with the stiffness held at
//! that preset's `k` at w = 7.54 1/s, so that the beads stay the same and
//! only the drive changes. N_c at each `w` by the two criteria of the
//! Figs. 4/5 analysis ([`fig45::critical_by`]: phase lock, and the CM's
//! radial velocity below a fraction of `A w`), each with an interval from
//! the ensemble's; `E_CM` against `w` at the phase-locked N as the exponent
//! of a power law (the compact disk's `½ N m (R - rho)^2 w^2` has 2).
//!
//! With the default `max_overlap` instead of a fixed `k` the stiffness
//! grows as `w^2`, and the model (no bottom friction) would differ from a
//! rescaling of time only through the viscous branch `mu_k m |v_t|` of the
//! wall friction: the claim would be nearly built in.

mod render;

use super::Verdict;
use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::fig45::{self, LOCKED, Point, STILL, critical_by};
use crate::fit::line;
use crate::report::t95;
use crate::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::Path;
use swirl_host::chart::colour;
use swirl_host::scenario::Override;
use swirl_host::scenario::Scenario;

/// The amplitude of the sweep (cm), the `fig45` preset's.
pub const A: f64 = 1.5;
/// The paper's drive (1/s) of Figs. 4 and 5.
pub const W_PAPER: f64 = 7.54;
/// One colour per drive frequency.
const COLOURS: [(u8, u8, u8); 4] = [colour::BLUE, colour::ORANGE, colour::GREEN, colour::RED];

/// The drive frequencies (1/s): 0.5 to 2 times the paper's (full).
pub fn w_values(sizes: &Sizes) -> Vec<f64> {
    let k: &[f64] = if sizes.quick {
        &[1.0, 2.0]
    } else {
        &[0.5, 1.0, 1.5, 2.0]
    };
    k.iter().map(|k| k * W_PAPER).collect()
}

/// The N values: steps of 5 up to 30 (where the phase lock sets in), of
/// 20 above (where the CM's radial velocity falls below the thresholds).
pub fn n_values(sizes: &Sizes) -> Vec<usize> {
    if sizes.quick {
        vec![20, 60]
    } else {
        (1..=6)
            .map(|k| 5 * k)
            .chain((2..=8).map(|k| 20 * k))
            .collect()
    }
}

/// The `fig45` preset's stiffness at A = 1.5 cm, w = 7.54 1/s (g/s²).
pub fn stiffness() -> Result<f64, PaperError> {
    let s = Scenario::preset("fig45").ok_or_else(|| PaperError::UnknownPreset("fig45".into()))?;
    let resolved = s.resolved().map_err(|source| PaperError::Scenario {
        label: "fig45 preset".into(),
        source,
    })?;
    Ok(resolved.stiffness)
}

/// A job of the frequency claim: drive (1/s), beads, run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Drive angular frequency `w` (1/s).
    pub w: f64,
    /// Background beads.
    pub n: usize,
    /// Run of the point.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "w={} N={} run {}", self.w, self.n, self.run)
    }
}

/// Every w x N x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(1, 3);
    let periods = sizes.periods(2.0, 12.0);
    let Ok(k) = stiffness() else {
        return Vec::new();
    };
    let mut v = Vec::new();
    for w in w_values(sizes) {
        for n in n_values(sizes) {
            for j in 0..runs {
                let index = v.len();
                v.push(Job {
                    key: JobKey::Omega(Key { w, n, run: j }),
                    index,
                    preset: "fig45".into(),
                    sets: vec![
                        Override::float("A", A),
                        Override::float("w", w),
                        Override::float("k", k),
                        Override::int("N", n as i64),
                    ],
                    seed: seed + index as u64,
                    periods,
                    sample_every: 0.05,
                    tracked: Vec::new(),
                });
            }
        }
    }
    v
}

/// N_c of one `w` by one criterion: the smallest swept N from which on it
/// holds for the ensemble means (`at`), for the optimistic end of every
/// interval (`lo`) and for the pessimistic end (`hi`). `None`: beyond the
/// largest swept N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Critical {
    /// From the means.
    pub at: Option<usize>,
    /// Lower end of its interval.
    pub lo: Option<usize>,
    /// Upper end of its interval.
    pub hi: Option<usize>,
}

impl Critical {
    /// By `margin(point) >= 0` holding, with `(value, half-width)` of the
    /// margin per point.
    fn of(points: &[Point], margin: impl Fn(&Point) -> (f64, f64)) -> Self {
        Self {
            at: critical_by(points, A, |p| margin(p).0 >= 0.0),
            lo: critical_by(points, A, |p| margin(p).0 + margin(p).1 >= 0.0),
            hi: critical_by(points, A, |p| margin(p).0 - margin(p).1 >= 0.0),
        }
    }

    /// `"20 [15, 25]"`; `"> 160"` beyond the sweep.
    pub fn describe(&self, nmax: usize) -> String {
        let n = |x: Option<usize>| x.map_or(format!("> {nmax}"), |n| n.to_string());
        format!("{} [{}, {}]", n(self.at), n(self.lo), n(self.hi))
    }
}

/// Whether one N_c fits every `w`: agrees if the intervals have an N in
/// common, disagrees if two are disjoint, undecided if no `w` reaches it.
pub fn same_nc(ncs: &[Critical]) -> Verdict {
    if ncs.iter().all(|c| c.lo.is_none()) {
        return Verdict::Undecided;
    }
    let beyond = |x: Option<usize>| x.unwrap_or(usize::MAX);
    let lo = ncs.iter().map(|c| beyond(c.lo)).max().unwrap_or(0);
    let hi = ncs.iter().map(|c| beyond(c.hi)).min().unwrap_or(0);
    if lo <= hi {
        Verdict::Agrees
    } else {
        Verdict::Disagrees
    }
}

/// `E_CM ∝ w^x` at one N: `(x, 95 % half-width, runs)` from a straight
/// line through `(ln w, ln E_CM)` of every run.
pub fn exponent(points: &[&Point]) -> Option<(f64, f64, usize)> {
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for p in points {
        for e in p.e_cm_runs.iter().filter(|e| **e > 0.0) {
            xs.push(p.w.ln());
            ys.push(e.ln());
        }
    }
    let f = line(&xs, &ys, None)?;
    Some((f.slope, t95(f.dof) * f.se_slope, xs.len()))
}

/// Whether `E_CM` rises with `w`: agrees if every exponent is above 0
/// beyond its interval, disagrees if one is below 0 beyond it.
pub fn energy_rises(exponents: &[(f64, f64, usize)]) -> Verdict {
    if exponents.is_empty() {
        Verdict::Undecided
    } else if exponents.iter().all(|(x, h, _)| x - h > 0.0) {
        Verdict::Agrees
    } else if exponents.iter().any(|(x, h, _)| x + h < 0.0) {
        Verdict::Disagrees
    } else {
        Verdict::Undecided
    }
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// Bead radius (cm), bead mass (g), plate radius (cm) of the runs.
    pub beads: (f64, f64, f64),
    /// The stiffness held at every `w` (g/s²).
    pub stiffness: f64,
    /// The sweep's points, by `w`, then N.
    pub points: Vec<Point>,
    /// The drive frequencies (1/s).
    pub ws: Vec<f64>,
    /// The largest swept N.
    pub nmax: usize,
    /// N_c of the phase lock per `w`.
    pub lock: Vec<Critical>,
    /// N_c of the CM at rest per threshold of [`STILL`], per `w`.
    pub still: Vec<Vec<Critical>>,
    /// The smallest N phase-locked at every `w`, if any.
    pub locked_from: Option<usize>,
    /// `(N, (x, 95 % half-width, runs))` of `E_CM ∝ w^x` per N locked at
    /// every `w`.
    pub exponents: Vec<(usize, (f64, f64, usize))>,
    /// "Will not change N_c", by the phase lock.
    pub lock_verdict: Verdict,
    /// The same per threshold of [`STILL`].
    pub still_verdicts: Vec<Verdict>,
    /// "Will increase the energy at equilibrium".
    pub energy_verdict: Verdict,
    /// Drive periods per run.
    pub periods: f64,
}

/// N_c per drive frequency by each criterion, the energy's exponent, and
/// the verdicts.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let s = results
        .first()
        .ok_or(PaperError::NoRuns("omega"))?
        .job
        .scenario()?;
    let (d, m, r, k) = (s.bead_radius, s.bead_mass, s.plate_radius, stiffness()?);
    let pts = fig45::points(results);
    let mut ws: Vec<f64> = pts.iter().map(|p| p.w).collect();
    ws.dedup();
    let of_w = |w: f64| -> Vec<Point> { pts.iter().filter(|p| p.w == w).cloned().collect() };
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(0);

    // N_c per w: phase lock, and the CM's radial RMS below each threshold.
    let lock: Vec<Critical> = ws
        .iter()
        .map(|&w| Critical::of(&of_w(w), |p| (p.resultant - LOCKED, p.resultant_ci)))
        .collect();
    let still: Vec<Vec<Critical>> = STILL
        .iter()
        .map(|&f| {
            ws.iter()
                .map(|&w| Critical::of(&of_w(w), |p| (f * A * w - p.v_cm_r.0, p.v_cm_r.1)))
                .collect()
        })
        .collect();

    // E_CM against w at every N phase-locked at every w.
    let locked_from = lock
        .iter()
        .map(|c| c.at.unwrap_or(usize::MAX))
        .max()
        .unwrap_or(usize::MAX);
    let mut ns: Vec<usize> = pts.iter().map(|p| p.n).collect();
    ns.sort_unstable();
    ns.dedup();
    let exps: Vec<(usize, (f64, f64, usize))> = ns
        .iter()
        .filter(|n| **n >= locked_from)
        .filter_map(|&n| {
            let at: Vec<&Point> = pts.iter().filter(|p| p.n == n).collect();
            (at.len() == ws.len())
                .then(|| exponent(&at))
                .flatten()
                .map(|e| (n, e))
        })
        .collect();

    let exps_only: Vec<(f64, f64, usize)> = exps.iter().map(|e| e.1).collect();
    Ok(Analysis {
        beads: (d, m, r),
        stiffness: k,
        nmax,
        lock_verdict: same_nc(&lock),
        still_verdicts: still.iter().map(|s| same_nc(s)).collect(),
        energy_verdict: energy_rises(&exps_only),
        lock,
        still,
        locked_from: (locked_from != usize::MAX).then_some(locked_from),
        exponents: exps,
        ws,
        points: pts,
        periods: results.first().map_or(0.0, |x| x.job.periods),
    })
}

/// The claim's files and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(at: usize, lo: usize, hi: Option<usize>) -> Critical {
        Critical {
            at: Some(at),
            lo: Some(lo),
            hi,
        }
    }

    #[test]
    fn one_nc_fits_when_the_intervals_overlap_and_not_when_they_are_disjoint() {
        assert_eq!(
            same_nc(&[c(20, 15, Some(25)), c(25, 20, Some(30))]),
            Verdict::Agrees
        );
        assert_eq!(
            same_nc(&[c(20, 15, Some(20)), c(40, 30, Some(50))]),
            Verdict::Disagrees
        );
        // Beyond the sweep is an open upper end.
        assert_eq!(
            same_nc(&[c(150, 140, None), c(160, 160, None)]),
            Verdict::Agrees
        );
        let none = Critical {
            at: None,
            lo: None,
            hi: None,
        };
        assert_eq!(same_nc(&[none, none]), Verdict::Undecided);
        assert_eq!(same_nc(&[c(20, 20, Some(20)), none]), Verdict::Disagrees);
    }

    #[test]
    fn the_energy_verdict_follows_the_exponents_intervals() {
        assert_eq!(
            energy_rises(&[(2.0, 0.1, 9), (1.8, 0.3, 9)]),
            Verdict::Agrees
        );
        assert_eq!(
            energy_rises(&[(2.0, 0.1, 9), (0.1, 0.3, 9)]),
            Verdict::Undecided
        );
        assert_eq!(energy_rises(&[(-1.0, 0.3, 9)]), Verdict::Disagrees);
        assert_eq!(energy_rises(&[]), Verdict::Undecided);
    }
}
