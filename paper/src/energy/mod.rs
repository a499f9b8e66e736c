//! Where the drive's energy goes across Fig. 4's sweep (preset `fig45`,
//! Fig. 4's N and A, [`fig45::AMPLITUDES`] and its N values), from the
//! energy ledger (`docs/physics.md` §4b): in steady state (the second half
//! of each run) the injected power of the drive's body force against the
//! power of each dissipation channel, and what that says about the paper's
//! `E_CM = ½ N m (R - rho)² w²`.
//!
//! The argument tested. In the plate frame the drive is a uniform body
//! force `m A w² u(t)`, so its power is `M A w² u · v_cm`: it depends on
//! the CM's motion only. A CM locked to the drive circles at `w` on a
//! radius `r_cm`, `theta` behind it, so `P = M A w³ r_cm sin(theta)`; in
//! steady state `P` equals the dissipation `D`. Then
//! `E_CM = ½ M w² r_cm² = D² / (2 M A² w⁴ sin² theta)` ([`e_balance`]): the
//! CM's energy follows from what the cluster dissipates and its lag. The
//! paper's formula puts the CM at `R - rho`, which needs the dissipation
//! `D_paper = M A w³ (R - rho) sin theta`; the measured `E_CM / E_paper` is
//! `(D / D_paper)²` if the balance holds.

mod render;

use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::fig45::{self, AMPLITUDES, LOCKED};
use crate::report::{interval, window_circular, window_mean};
use crate::{JobKey, Sizes};
use std::path::Path;

/// The dissipation channels, as `ledger.csv` names their works.
pub const DISSIPATION: [&str; 4] = [
    "w_bead_dashpot",
    "w_wall_dashpot",
    "w_wall_friction",
    "w_bottom_friction",
];

/// The ledger columns a job of this section records (cumulative, erg).
pub const LEDGER_COLUMNS: [&str; 8] = [
    "w_drive",
    "w_elastic",
    "w_bead_dashpot",
    "w_wall_dashpot",
    "w_wall_friction",
    "w_bottom_friction",
    "ke_plate",
    "u_elastic",
];

/// How far `E_balance / E_CM` may be from 1 at a phase-locked point and
/// still count as explained: the CM's path is not a perfect circle (at the
/// locked points of Fig. 4 `E_CM` is 1.00-1.07 times `½ M r_cm² w²` from
/// N = 40 on, `docs/reproduction.md`), and `r_cm sin theta` is averaged
/// before it is squared.
pub const EXPLAINED: f64 = 0.1;

/// Fig. 4's grid with the ledger on: every amplitude x N x run (full: 2
/// runs of 4 periods, the power over periods 2-4; quick: Fig. 4's quick
/// N, one run of 2 periods).
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    fig45::grid(
        sizes,
        seed,
        sizes.runs(1, 2),
        sizes.periods(2.0, 4.0),
        JobKey::Energy,
    )
}

/// One run's steady state: powers over the second half (erg/s), the lag
/// and the CM's energy there.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunPower {
    /// Injected power (the drive's).
    pub drive: f64,
    /// Power dissipated by each channel of [`DISSIPATION`] (positive).
    pub dissipated: [f64; 4],
    /// Rate of change of the kinetic plus elastic energy.
    pub storage: f64,
    /// Phase lag `theta` (degrees, circular mean).
    pub theta: f64,
    /// Its resultant length.
    pub resultant: f64,
    /// `E_CM` (erg), window mean.
    pub e_cm: f64,
    /// `r_cm` (cm), window mean.
    pub r_cm: f64,
}

impl RunPower {
    /// Total dissipated power.
    pub fn dissipation(&self) -> f64 {
        self.dissipated.iter().sum()
    }
}

/// The steady state of a run, `None` without two ledger samples in its
/// second half.
pub fn run_power(r: &JobResult) -> Option<RunPower> {
    let t = r.column("t")?;
    let from = 0.5 * t.last()?;
    let i0 = t.iter().position(|&x| x >= from)?;
    let i1 = t.len() - 1;
    let span = t[i1] - t.get(i0)?;
    if span <= 0.0 {
        return None;
    }
    let rate = |name: &str| -> Option<f64> {
        let c = r.column(name)?;
        Some((c.get(i1)? - c.get(i0)?) / span)
    };
    let mut dissipated = [0.0; 4];
    for (d, name) in dissipated.iter_mut().zip(DISSIPATION) {
        *d = -rate(name)?;
    }
    let (theta, resultant) = window_circular(&t, &r.column("theta_deg")?, from);
    Some(RunPower {
        drive: rate("w_drive")?,
        dissipated,
        storage: rate("ke_plate")? + rate("u_elastic")?,
        theta,
        resultant,
        e_cm: window_mean(&t, &r.column("e_cm")?, from),
        r_cm: window_mean(&t, &r.column("r_cm")?, from),
    })
}

/// `E_CM` from the power balance: `D² / (2 M A² w⁴ sin² theta)` (erg), for
/// dissipation `d` (erg/s), total mass `m` (g), amplitude `a` (cm), drive
/// `w` (1/s) and lag `theta` (degrees).
pub fn e_balance(d: f64, m: f64, a: f64, w: f64, theta_deg: f64) -> f64 {
    let s = theta_deg.to_radians().sin();
    d * d / (2.0 * m * a * a * w.powi(4) * s * s)
}

/// One (A, N) point: `(mean, 95 % half-width)` over runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Amplitude (cm).
    pub a: f64,
    /// Beads.
    pub n: usize,
    /// Runs.
    pub runs: usize,
    /// Injected power (erg/s).
    pub drive: (f64, f64),
    /// Dissipated power per channel of [`DISSIPATION`] (erg/s).
    pub dissipated: [(f64, f64); 4],
    /// `(drive - dissipation) / drive`: what is stored or not yet steady.
    pub imbalance: (f64, f64),
    /// The channel of [`DISSIPATION`] that dissipates most.
    pub dominant: usize,
    /// Its share of the dissipation.
    pub dominant_share: f64,
    /// Resultant length of theta (mean over runs).
    pub resultant: f64,
    /// Measured `E_CM` (erg).
    pub e_cm: (f64, f64),
    /// The paper's `½ N m (R - rho)² w²` (erg).
    pub e_paper: f64,
    /// `E_balance / E_CM` per run, as an interval.
    pub balance_ratio: (f64, f64),
    /// `D / D_paper`: measured dissipation over the dissipation the
    /// paper's disk at `R - rho` would need, at the measured lag.
    pub d_over_paper: (f64, f64),
}

/// Whether the power balance explains `E_CM` at the phase-locked points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// No phase-locked point.
    NoLockedPoint,
    /// `E_balance / E_CM` within [`EXPLAINED`] of 1 (or its interval) at
    /// every locked point: between `lo` and `hi`.
    Explained {
        /// Smallest ratio.
        lo: f64,
        /// Largest ratio.
        hi: f64,
    },
    /// Not at some locked point: the ratios span `lo` to `hi`.
    NotExplained {
        /// Smallest ratio.
        lo: f64,
        /// Largest ratio.
        hi: f64,
    },
}

/// The section's numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Every point, by amplitude then N.
    pub points: Vec<Point>,
    /// The channel dominating the summed dissipation over the sweep, and
    /// the number of points where it dominates.
    pub dominant: (usize, usize),
    /// Per amplitude, the exponent of `P ∝ N^x` over the phase-locked
    /// points (least squares in log-log), with its standard error.
    pub n_exponent: Vec<(f64, Option<(f64, f64)>)>,
    /// Per N present at every amplitude, the exponent of `P ∝ A^y`.
    pub a_exponent: Vec<(usize, f64)>,
    /// Largest `|imbalance|` over the sweep.
    pub worst_imbalance: f64,
    /// `E_CM / E_paper` over the sweep: smallest, largest.
    pub paper_ratio: (f64, f64),
    /// Whether the power balance explains `E_CM`.
    pub verdict: Verdict,
}

impl Analysis {
    /// The smallest and largest exponent of `P ∝ A^y` over the N.
    pub fn a_exponent_range(&self) -> (f64, f64) {
        self.a_exponent
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (_, y)| {
                (l.min(*y), h.max(*y))
            })
    }
}

/// The analysis of the sweep's runs.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let (d, m, r, w) = fig45::setup(results, "energy")?;
    let mut keys: Vec<(f64, usize)> = results
        .iter()
        .filter_map(|x| match &x.job.key {
            JobKey::Energy(k) => Some((k.a, k.n)),
            _ => None,
        })
        .collect();
    keys.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    keys.dedup();
    let mut points = Vec::new();
    for (a, n) in keys {
        let runs: Vec<RunPower> = results
            .iter()
            .filter(|x| x.failed.is_none())
            .filter(|x| matches!(&x.job.key, JobKey::Energy(k) if k.a == a && k.n == n))
            .filter_map(run_power)
            .collect();
        if runs.is_empty() {
            continue;
        }
        let of = |f: &dyn Fn(&RunPower) -> f64| interval(&runs.iter().map(f).collect::<Vec<_>>());
        let mass = n as f64 * m;
        let lever = r - fig45::rho(n as f64, d);
        let dissipated = [0, 1, 2, 3].map(|c| of(&|x: &RunPower| x.dissipated[c]));
        let total: f64 = dissipated.iter().map(|x| x.0).sum();
        let dominant = (0..4)
            .max_by(|&i, &j| dissipated[i].0.total_cmp(&dissipated[j].0))
            .unwrap_or(0);
        points.push(Point {
            a,
            n,
            runs: runs.len(),
            drive: of(&|x: &RunPower| x.drive),
            dissipated,
            imbalance: of(&|x: &RunPower| (x.drive - x.dissipation()) / x.drive),
            dominant,
            dominant_share: dissipated[dominant].0 / total,
            resultant: of(&|x: &RunPower| x.resultant).0,
            e_cm: of(&|x: &RunPower| x.e_cm),
            e_paper: 0.5 * mass * lever * lever * w * w,
            balance_ratio: of(&|x: &RunPower| {
                e_balance(x.dissipation(), mass, a, w, x.theta) / x.e_cm
            }),
            d_over_paper: of(&|x: &RunPower| {
                x.dissipation() / (mass * a * w.powi(3) * lever * x.theta.to_radians().sin())
            }),
        });
    }
    Ok(summarise(points))
}

/// The sweep-wide numbers and the verdict from the points.
pub fn summarise(points: Vec<Point>) -> Analysis {
    let mut summed = [0.0; 4];
    for p in &points {
        for (s, x) in summed.iter_mut().zip(&p.dissipated) {
            *s += x.0;
        }
    }
    let top = (0..4)
        .max_by(|&i, &j| summed[i].total_cmp(&summed[j]))
        .unwrap_or(0);
    let dominant = (top, points.iter().filter(|p| p.dominant == top).count());
    let locked = |p: &&Point| p.resultant >= LOCKED;
    let n_exponent = AMPLITUDES
        .iter()
        .map(|&a| {
            let (x, y): (Vec<f64>, Vec<f64>) = points
                .iter()
                .filter(|p| p.a == a && p.drive.0 > 0.0)
                .filter(locked)
                .map(|p| ((p.n as f64).ln(), p.drive.0.ln()))
                .unzip();
            (
                a,
                crate::fit::line(&x, &y, None).map(|l| (l.slope, l.se_slope)),
            )
        })
        .collect();
    let mut a_exponent = Vec::new();
    let ns: Vec<usize> = points
        .iter()
        .filter(|p| p.a == AMPLITUDES[0])
        .map(|p| p.n)
        .collect();
    for n in ns {
        let (x, y): (Vec<f64>, Vec<f64>) = points
            .iter()
            .filter(|p| p.n == n && p.drive.0 > 0.0)
            .map(|p| (p.a.ln(), p.drive.0.ln()))
            .unzip();
        if x.len() == AMPLITUDES.len()
            && let Some(l) = crate::fit::line(&x, &y, None)
        {
            a_exponent.push((n, l.slope));
        }
    }
    let worst_imbalance = points
        .iter()
        .map(|p| p.imbalance.0.abs())
        .fold(0.0, f64::max);
    let range = |f: &dyn Fn(&Point) -> f64, only: &dyn Fn(&&Point) -> bool| {
        points
            .iter()
            .filter(only)
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
                (l.min(x), h.max(x))
            })
    };
    let paper_ratio = range(&|p: &Point| p.e_cm.0 / p.e_paper, &|_: &&Point| true);
    let (lo, hi) = range(&|p: &Point| p.balance_ratio.0, &locked);
    let verdict = if !lo.is_finite() {
        Verdict::NoLockedPoint
    } else if points
        .iter()
        .filter(locked)
        .all(|p| (p.balance_ratio.0 - 1.0).abs() <= EXPLAINED.max(p.balance_ratio.1))
    {
        Verdict::Explained { lo, hi }
    } else {
        Verdict::NotExplained { lo, hi }
    };
    Analysis {
        points,
        dominant,
        n_exponent,
        a_exponent,
        worst_imbalance,
        paper_ratio,
        verdict,
    }
}

/// The section's files (`energy.csv`, two charts) and its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, results, dir)
}

#[cfg(test)]
mod tests;
