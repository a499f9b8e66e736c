//! Figs. 4 and 5: one sweep of N for A in {1, 1.5, 2} cm (R = 4.5 cm,
//! d = 0.3 cm, w = 7.54 1/s, preset `fig45`): the sweep's jobs, its
//! per-(A, N) points, the paper's relations (docs/physics.md §3) and the
//! two criteria for N_c. Fig. 4 ([`fig4`]): radial velocities and `E_CM`
//! against N with `½ N m (R - rho)^2 w^2`; Fig. 5 ([`fig5`]): `theta(N)`
//! with Eq. (4) and `w_s(N)` with Eqs. (3) + (5), its sign changes
//! ([`crossing`]) and our own `c1`, `c2`.
//!
//! Every run's means are taken over its second half. `<v_r>` as the paper
//! writes it (mean of the signed radial velocity over beads) is ~0 by
//! symmetry whenever the cluster does not expand or shrink. The paper's
//! argument ("the whole group of beads is constantly hit by the border
//! but its CM gains no radial velocity") needs velocities that vanish for
//! a rigid cluster: the radial speed of the beads relative to the CM,
//! `<|v_r'|>`, and the CM's own radial velocity (its RMS).

pub mod crossing;
pub mod fig4;
pub mod fig5;

pub use fig4::report as report_fig4;
pub use fig5::report as report_fig5;

use super::ensemble::{Job, JobResult};
use super::report::{interval, window_circular, window_mean};
use super::{JobKey, Sizes};
use crate::PaperError;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;
use swirl_host::scenario::Override;

/// The amplitudes (cm).
pub const AMPLITUDES: [f64; 3] = [1.0, 1.5, 2.0];
/// Paper's `c1`, `c2` of Eq. (5).
pub const PAPER_C: (f64, f64) = (0.228, 0.024);
/// Resultant length of `e^{i theta}` above which the cluster is
/// phase-locked to the drive (the collective state).
pub const LOCKED: f64 = 0.9;
/// The CM's radial velocity (RMS) below these fractions of the drive
/// speed `A w` counts as "goes to zero" for the paper's criterion (two
/// thresholds, to show how much N_c depends on the choice).
pub const STILL: [f64; 2] = [0.05, 0.1];

/// Fig. 4's N values (quick: three of them).
pub(crate) fn n_values(sizes: &Sizes) -> Vec<usize> {
    if sizes.quick {
        vec![40, 100, 160]
    } else {
        // Below 20 too: the phase lock sets in at N <= 20 for every A;
        // steps of 10 above, to place the sign change of w_s.
        [5, 10, 15]
            .into_iter()
            .chain((2..=16).map(|k| 10 * k))
            .collect()
    }
}

/// A job of the sweep (and of the energy section's): amplitude (cm),
/// beads, run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// Amplitude `A` (cm).
    pub a: f64,
    /// Background beads.
    pub n: usize,
    /// Run of the point.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "A={} N={} run {}", self.a, self.n, self.run)
    }
}

/// The sweep: every amplitude x N x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    grid(
        sizes,
        seed,
        sizes.runs(1, 3),
        sizes.periods(2.0, 12.0),
        JobKey::Fig45,
    )
}

/// Every amplitude x N (of `sizes`) x run of preset `fig45`, `runs` runs
/// of `periods` each, keyed by `key`.
pub(crate) fn grid(
    sizes: &Sizes,
    seed: u64,
    runs: usize,
    periods: f64,
    key: impl Fn(Key) -> JobKey,
) -> Vec<Job> {
    let mut v = Vec::new();
    for a in AMPLITUDES {
        for n in n_values(sizes) {
            for k in 0..runs {
                let index = v.len();
                v.push(Job {
                    key: key(Key { a, n, run: k }),
                    index,
                    preset: "fig45".into(),
                    sets: vec![Override::float("A", a), Override::int("N", n as i64)],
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

/// One (A, w, N) point: run means and their spread.
#[derive(Clone, Debug)]
pub struct Point {
    /// Amplitude.
    pub a: f64,
    /// Drive angular frequency.
    pub w: f64,
    /// Beads.
    pub n: usize,
    /// `(mean, 95 % half-width)` over runs of each run's window mean.
    pub v_r: (f64, f64),
    /// `<|v_r|>`.
    pub v_r_abs: (f64, f64),
    /// `<|v_r'|>`: radial speed of the beads relative to the CM.
    pub v_rel: (f64, f64),
    /// RMS over time of the CM's radial velocity about the plate centre.
    pub v_cm_r: (f64, f64),
    /// `E_CM`.
    pub e_cm: (f64, f64),
    /// Each run's `E_CM` window mean.
    pub e_cm_runs: Vec<f64>,
    /// `theta` (degrees, circular per run).
    pub theta: (f64, f64),
    /// Each run's circular mean `theta` (degrees).
    pub theta_runs: Vec<f64>,
    /// Mean resultant length of theta (mean over runs).
    pub resultant: f64,
    /// 95 % half-width of `resultant` over runs.
    pub resultant_ci: f64,
    /// `w_s`.
    pub w_s: (f64, f64),
    /// Each run's `w_s` window mean.
    pub w_s_runs: Vec<f64>,
    /// `r_cm`.
    pub r_cm: (f64, f64),
    /// Runs.
    pub runs: usize,
}

/// `rho = d sqrt(N eta)`.
pub fn rho(n: f64, d: f64) -> f64 {
    d * (n * 2.0 * 3f64.sqrt() / PI).sqrt()
}

/// Eq. (4): `theta` in degrees, `None` where `|cos| > 1`.
pub fn theta_eq4(n: f64, d: f64, r: f64, a: f64) -> Option<f64> {
    let p = rho(n, d);
    let c = p / r - (r - p) / a;
    (c.abs() <= 1.0).then(|| c.acos().to_degrees())
}

/// Eqs. (3) + (5): `w_s = w [R sin(theta) / (c1 e^{c2 N}) - (R - rho)] / rho`.
pub fn w_s_model(n: f64, d: f64, r: f64, w: f64, theta_deg: f64, c: (f64, f64)) -> f64 {
    let p = rho(n, d);
    w * (r * theta_deg.to_radians().sin() / (c.0 * (c.1 * n).exp()) - (r - p)) / p
}

/// `(A, w, N)` of a point.
type PointKey = (f64, f64, usize);

/// The sweep's points, by amplitude, then drive frequency, then N (one
/// point per `(A, w, N)` among `results`).
pub fn points(results: &[JobResult]) -> Vec<Point> {
    let key = |r: &JobResult| {
        r.job
            .scenario()
            .ok()
            .map(|s| (s.amplitude, s.frequency.omega(), s.n_beads))
    };
    let keyed: Vec<(Option<PointKey>, &JobResult)> = results.iter().map(|r| (key(r), r)).collect();
    let mut keys: Vec<PointKey> = keyed.iter().filter_map(|k| k.0).collect();
    keys.sort_by(|x, y| {
        x.0.total_cmp(&y.0)
            .then(x.1.total_cmp(&y.1))
            .then(x.2.cmp(&y.2))
    });
    keys.dedup();
    let mut out: Vec<Point> = Vec::new();
    for (a, w, n) in keys {
        let runs: Vec<&JobResult> = keyed
            .iter()
            .filter(|(k, r)| r.failed.is_none() && *k == Some((a, w, n)))
            .map(|(_, r)| *r)
            .collect();
        if runs.is_empty() {
            continue;
        }
        let mut m: [Vec<f64>; 8] = Default::default();
        let mut res = Vec::new();
        for r in &runs {
            let t = r.column_or_empty("t");
            let from = 0.5 * t.last().copied().unwrap_or(0.0);
            let cols = ["v_r", "v_r_abs", "e_cm", "w_s", "r_cm", "v_rel_abs"];
            for (k, c) in cols.iter().enumerate() {
                m[k].push(window_mean(&t, &r.column_or_empty(c), from));
            }
            let sq: Vec<f64> = r.column_or_empty("v_cm_r").iter().map(|v| v * v).collect();
            m[6].push(window_mean(&t, &sq, from).sqrt());
            let (th, rl) = window_circular(&t, &r.column_or_empty("theta_deg"), from);
            m[7].push(th);
            res.push(rl);
        }
        out.push(Point {
            a,
            w,
            n,
            v_r: interval(&m[0]),
            v_r_abs: interval(&m[1]),
            e_cm: interval(&m[2]),
            e_cm_runs: m[2].clone(),
            w_s: interval(&m[3]),
            w_s_runs: m[3].clone(),
            r_cm: interval(&m[4]),
            v_rel: interval(&m[5]),
            v_cm_r: interval(&m[6]),
            theta: interval(&m[7]),
            theta_runs: m[7].clone(),
            resultant: interval(&res).0,
            resultant_ci: interval(&res).1,
            runs: runs.len(),
        });
    }
    out
}

/// The smallest swept N of amplitude `a` from which on `holds` is true
/// for it and every larger swept N (`None` if not at the largest).
pub fn critical_by(points: &[Point], a: f64, holds: impl Fn(&Point) -> bool) -> Option<usize> {
    let mut nc = None;
    for p in points.iter().filter(|p| p.a == a).rev() {
        if holds(p) {
            nc = Some(p.n)
        } else {
            break;
        }
    }
    nc
}

/// N_c per amplitude: the smallest swept N from which on (for it and every
/// larger swept N) the cluster is phase-locked (`resultant >= LOCKED`).
pub fn critical(points: &[Point], a: f64) -> Option<usize> {
    critical_by(points, a, |p| p.resultant >= LOCKED)
}

/// N_c per amplitude by the paper's criterion, the radial velocity going
/// to zero: the smallest swept N from which on `speed(point)` stays below
/// `fraction A w`.
pub fn critical_still(
    points: &[Point],
    a: f64,
    w: f64,
    fraction: f64,
    speed: impl Fn(&Point) -> f64,
) -> Option<usize> {
    critical_by(points, a, |p| speed(p) < fraction * a * w)
}

/// `(d, m, R, w)` of the sweep (of `section`'s runs).
pub(crate) fn setup(
    results: &[JobResult],
    section: &'static str,
) -> Result<(f64, f64, f64, f64), PaperError> {
    let s = results
        .first()
        .ok_or(PaperError::NoRuns(section))?
        .job
        .scenario()?;
    Ok((
        s.bead_radius,
        s.bead_mass,
        s.plate_radius,
        s.frequency.omega(),
    ))
}

/// The curve of `f(N)` over `(0, nmax]` where it is defined.
pub(super) fn curve(nmax: f64, f: impl Fn(f64) -> Option<f64>) -> Vec<(f64, f64)> {
    (1..=200)
        .map(|i| nmax * f64::from(i) / 200.0)
        .filter_map(|n| Some((n, f(n)?)))
        .collect()
}

/// Synthetic runs of the quick sweep for the analyses' tests.
#[cfg(test)]
pub(crate) mod synthetic {
    use super::*;

    /// The quick sizes.
    pub const QUICK: Sizes = Sizes {
        quick: true,
        runs: None,
        periods: None,
    };

    /// The observables a point's run holds constant over time.
    pub struct Values {
        /// `v_r`, `v_r_abs`, `e_cm`, `w_s`, `r_cm`, `v_rel_abs`, `v_cm_r`
        /// (cm/s, erg, 1/s, cm) and `theta_deg`.
        pub v: [f64; 8],
    }

    /// The quick sweep's runs, each with `values(A, N)` at every sample.
    pub fn sweep(values: impl Fn(f64, usize) -> Values) -> Vec<JobResult> {
        let columns = [
            "t",
            "v_r",
            "v_r_abs",
            "e_cm",
            "w_s",
            "r_cm",
            "v_rel_abs",
            "v_cm_r",
            "theta_deg",
        ]
        .map(str::to_owned)
        .to_vec();
        jobs(&QUICK, 1)
            .into_iter()
            .map(|job| {
                let JobKey::Fig45(k) = job.key else {
                    unreachable!()
                };
                let v = values(k.a, k.n).v;
                let rows = (0..=20)
                    .map(|i| {
                        let mut row = vec![0.1 * f64::from(i)];
                        row.extend(v);
                        row
                    })
                    .collect();
                JobResult::synthetic(job, columns.clone(), rows)
            })
            .collect()
    }

    /// `(d, m, R, w)` of the sweep.
    pub fn constants() -> (f64, f64, f64, f64) {
        let s = jobs(&QUICK, 1)[0].scenario().unwrap();
        (
            s.bead_radius,
            s.bead_mass,
            s.plate_radius,
            s.frequency.omega(),
        )
    }
}
