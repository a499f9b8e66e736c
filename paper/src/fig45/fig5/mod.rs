//! Fig. 5: `theta(N)` against Eq. (4), `w_s(N)` against Eqs. (3) + (5),
//! the sign changes of `w_s` ([`super::crossing`]) and our own `c1`, `c2`.

mod data;
mod render;

use super::crossing::{
    Crossing, Direction, MeasuredCrossing, measured_down, model_crossings, n_full, threshold,
};
use super::{AMPLITUDES, PAPER_C, Point, critical, curve, points, setup, theta_eq4, w_s_model};
use crate::ensemble::JobResult;
use crate::fit::{Nonlinear, levenberg_marquardt};
use crate::{PaperError, Sizes};
use std::path::Path;

/// Points whose Eq. (4) `theta` is above this (degrees) sit at its
/// threshold and stay out of the `c1`, `c2` fit: there `sin(theta) < 0.5`,
/// `d theta / d N` grows without bound and Eqs. (3) + (5) hardly depend on
/// `c1`, `c2`, so a point says more about the compact-disk `rho` than
/// about `mu_eff`.
pub const AT_THRESHOLD_DEG: f64 = 150.0;

/// The sensitivity fit uses only `N >= FAR_N`, where Eq. (4) is below
/// 131° at every amplitude of the sweep.
pub const FAR_N: usize = 100;

/// Least squares of `c1`, `c2` over `fit`, `theta` from Eq. (4) or measured.
fn fit_c(fit: &[&Point], d: f64, r: f64, w: f64, measured: bool) -> Option<Nonlinear> {
    if fit.len() < 3 {
        return None;
    }
    levenberg_marquardt(&[PAPER_C.0, PAPER_C.1], false, |c, out| {
        out.clear();
        for p in fit {
            let th = if measured {
                p.theta.0
            } else {
                theta_eq4(p.n as f64, d, r, p.a).unwrap_or(0.0)
            };
            out.push(w_s_model(p.n as f64, d, r, w, th, (c[0], c[1])) - p.w_s.0);
        }
    })
}

/// One point with the paper's model there.
#[derive(Clone, Debug)]
pub struct Row {
    /// The point.
    pub point: Point,
    /// Eq. (4)'s `theta` (degrees; `None` below its threshold).
    pub eq4: Option<f64>,
    /// Eqs. (3) + (5) with the paper's `c` and Eq. (4)'s `theta` (1/s).
    pub paper: Option<f64>,
}

/// One amplitude's model curves over `(0, nmax]` (N, value).
#[derive(Clone, Debug)]
pub struct Curves {
    /// Amplitude (cm).
    pub a: f64,
    /// Eq. (4) (degrees).
    pub theta: Vec<(f64, f64)>,
    /// Eqs. (3) + (5), the paper's `c` (1/s).
    pub paper: Vec<(f64, f64)>,
    /// Eqs. (3) + (5), our fitted `c` (1/s), with the fit.
    pub fitted: Option<Vec<(f64, f64)>>,
}

/// One amplitude's `theta` over its phase-locked points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThetaSpan {
    /// Amplitude (cm).
    pub a: f64,
    /// The measured range `(lo, hi)` (degrees) over the phase-locked N
    /// `(first, last)`; `None` without a phase-locked point.
    pub measured: Option<((f64, f64), (usize, usize))>,
    /// Eq. (4)'s range `(lo, hi)` over the phase-locked N `(first, last)`
    /// where it has a solution.
    pub eq4: Option<((f64, f64), (usize, usize))>,
}

/// The measured `theta` against Eq. (4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Agreement {
    /// More than half the points differ beyond their interval.
    Disagrees,
    /// At most half do.
    AgreesAtMost,
}

/// `theta` against Eq. (4) over the phase-locked points.
#[derive(Clone, Debug, PartialEq)]
pub struct ThetaCheck {
    /// Per amplitude.
    pub spans: Vec<ThetaSpan>,
    /// The largest change of the measured lag over one amplitude (degrees).
    pub flat: f64,
    /// The smallest fall of Eq. (4) over one amplitude (degrees).
    pub steep: f64,
    /// Points differing from Eq. (4) by more than their interval.
    pub off: usize,
    /// Points where both exist.
    pub both: usize,
    /// The largest difference (degrees).
    pub worst: f64,
    /// The verdict.
    pub verdict: Agreement,
}

/// The fits of `c1`, `c2`.
#[derive(Clone, Debug)]
pub struct Fits {
    /// Points fitted.
    pub points: usize,
    /// Phase-locked points left out at Eq. (4)'s threshold.
    pub at_threshold: usize,
    /// `theta` from Eq. (4).
    pub own: Option<Nonlinear>,
    /// The measured `theta`.
    pub own_measured: Option<Nonlinear>,
    /// `theta` from Eq. (4), `N >= FAR_N` only.
    pub own_far: Option<Nonlinear>,
}

/// The measured downward crossing against the model's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Downward {
    /// Measured minus model within the measured interval.
    Agrees {
        /// Measured minus model (N).
        diff: f64,
        /// The measured 95 % half-width.
        half_width: f64,
    },
    /// Beyond it.
    Disagrees {
        /// Measured minus model (N).
        diff: f64,
        /// The measured 95 % half-width.
        half_width: f64,
    },
    /// The measured slope is not significant.
    Undecided,
    /// No downward crossing of the model or of the measurement.
    Nothing,
}

/// One amplitude's sign changes of `w_s`.
#[derive(Clone, Debug, PartialEq)]
pub struct Crossings {
    /// Amplitude (cm).
    pub a: f64,
    /// Eq. (4)'s threshold N.
    pub threshold: Option<f64>,
    /// The model's crossings (paper's `c`).
    pub model: Vec<Crossing>,
    /// The measured downward crossing.
    pub measured: Option<MeasuredCrossing>,
    /// The two compared.
    pub verdict: Downward,
}

/// The section's numbers.
#[derive(Clone, Debug)]
pub struct Analysis {
    /// The largest N whose compact disk fits the plate.
    pub n_full: f64,
    /// The `w_s` chart's y range: the measured points with their intervals
    /// and a margin (1/s).
    pub w_s_limits: (f64, f64),
    /// Every point, by amplitude then N.
    pub rows: Vec<Row>,
    /// Per amplitude.
    pub curves: Vec<Curves>,
    /// `theta` against Eq. (4).
    pub theta: ThetaCheck,
    /// `c1`, `c2`.
    pub fits: Fits,
    /// Per amplitude.
    pub crossings: Vec<Crossings>,
}

/// The analysis of the sweep for Fig. 5.
pub fn analyse(results: &[JobResult]) -> Result<Analysis, PaperError> {
    let (d, _, r, w) = setup(results, "fig4/5")?;
    let pts = points(results);
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    let collective = |p: &Point| critical(&pts, p.a).is_some_and(|nc| p.n >= nc);
    let eq4 = |p: &Point| theta_eq4(p.n as f64, d, r, p.a);
    let fit_pts: Vec<&Point> = pts
        .iter()
        .filter(|p| collective(p) && eq4(p).is_some_and(|t| t <= AT_THRESHOLD_DEG))
        .collect();
    let at_threshold = pts
        .iter()
        .filter(|p| collective(p) && eq4(p).is_some_and(|t| t > AT_THRESHOLD_DEG))
        .count();
    // The same fit without the points nearest Eq. (4)'s threshold: how much
    // the constants depend on them.
    let far: Vec<&Point> = fit_pts.iter().copied().filter(|p| p.n >= FAR_N).collect();
    let fits = Fits {
        points: fit_pts.len(),
        at_threshold,
        own: fit_c(&fit_pts, d, r, w, false),
        own_measured: fit_c(&fit_pts, d, r, w, true),
        own_far: fit_c(&far, d, r, w, false),
    };
    // The model curves dive to -w (R - rho) / rho at Eq. (4)'s threshold
    // and would squeeze the data to a line.
    let (lo, hi) = pts.iter().fold((0.0f64, 0.0f64), |(l, h), p| {
        (l.min(p.w_s.0 - p.w_s.1), h.max(p.w_s.0 + p.w_s.1))
    });
    let margin = 0.25 * (hi - lo).max(0.1);
    let model = |a: f64, c: (f64, f64)| {
        curve(nmax, |n| {
            Some(w_s_model(n, d, r, w, theta_eq4(n, d, r, a)?, c))
        })
    };
    let curves = AMPLITUDES
        .iter()
        .map(|&a| Curves {
            a,
            theta: curve(nmax, |n| theta_eq4(n, d, r, a)),
            paper: model(a, PAPER_C),
            fitted: fits
                .own
                .as_ref()
                .map(|f| model(a, (f.params[0], f.params[1]))),
        })
        .collect();
    let rows = pts
        .iter()
        .map(|p| Row {
            point: p.clone(),
            eq4: eq4(p),
            paper: eq4(p).map(|t| w_s_model(p.n as f64, d, r, w, t, PAPER_C)),
        })
        .collect();
    Ok(Analysis {
        n_full: n_full(d, r),
        w_s_limits: (lo - margin, hi + margin),
        rows,
        curves,
        theta: theta_check(&pts, d, r, &collective),
        fits,
        crossings: AMPLITUDES
            .iter()
            .map(|&a| crossings(&pts, d, r, w, a))
            .collect(),
    })
}

/// theta against Eq. (4), over the phase-locked points where it is defined.
fn theta_check(pts: &[Point], d: f64, r: f64, collective: &dyn Fn(&Point) -> bool) -> ThetaCheck {
    let mut spans = Vec::new();
    let (mut off, mut both) = (0, 0);
    let (mut flat, mut steep, mut worst) = (0.0f64, f64::MAX, 0.0f64);
    for a in AMPLITUDES {
        let mine: Vec<(&Point, f64)> = pts
            .iter()
            .filter(|p| p.a == a && collective(p))
            .filter_map(|p| Some((p, theta_eq4(p.n as f64, d, r, a)?)))
            .collect();
        let locked: Vec<&Point> = pts.iter().filter(|p| p.a == a && collective(p)).collect();
        let span = |v: &mut dyn Iterator<Item = f64>| {
            v.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)))
        };
        let measured = span(&mut locked.iter().map(|p| p.theta.0));
        let model = span(&mut mine.iter().map(|(_, t)| *t));
        off += mine
            .iter()
            .filter(|(p, t)| (p.theta.0 - t).abs() > p.theta.1)
            .count();
        worst = mine
            .iter()
            .map(|(p, t)| (p.theta.0 - t).abs())
            .fold(worst, f64::max);
        flat = flat.max(measured.1 - measured.0);
        if !mine.is_empty() {
            steep = steep.min(model.1 - model.0);
        }
        both += mine.len();
        spans.push(ThetaSpan {
            a,
            measured: (!locked.is_empty())
                .then(|| (measured, (locked[0].n, locked[locked.len() - 1].n))),
            eq4: (!mine.is_empty()).then(|| (model, (mine[0].0.n, mine[mine.len() - 1].0.n))),
        });
    }
    ThetaCheck {
        spans,
        flat,
        steep,
        off,
        both,
        worst,
        verdict: if both > 0 && 2 * off > both {
            Agreement::Disagrees
        } else {
            Agreement::AgreesAtMost
        },
    }
}

/// Amplitude `a`'s sign changes of the model and the measured downward one.
fn crossings(pts: &[Point], d: f64, r: f64, w: f64, a: f64) -> Crossings {
    let model = model_crossings(d, r, w, a, PAPER_C);
    let down = model.iter().find(|c| c.direction == Direction::Down);
    let series: Vec<(usize, Vec<f64>)> = pts
        .iter()
        .filter(|p| p.a == a)
        .map(|p| (p.n, p.w_s_runs.clone()))
        .collect();
    let measured = measured_down(&series);
    let verdict = match (down, &measured) {
        (Some(m), Some(x)) if x.half_width.is_finite() => {
            let diff = x.n - m.n;
            if diff.abs() <= x.half_width {
                Downward::Agrees {
                    diff,
                    half_width: x.half_width,
                }
            } else {
                Downward::Disagrees {
                    diff,
                    half_width: x.half_width,
                }
            }
        }
        (Some(_), Some(_)) => Downward::Undecided,
        _ => Downward::Nothing,
    };
    Crossings {
        a,
        threshold: threshold(d, r, a),
        model,
        measured,
        verdict,
    }
}

/// The section's files (`fig5.csv`, `fig5_theta.csv`, `fig5_fits.csv`,
/// `fig5_crossings.csv`, `fig5_summary.csv`, two charts) and its markdown.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render::render(&analyse(results)?, sizes, dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fig45::synthetic::{Values, constants, sweep};

    /// A locked sweep whose spin follows Eqs. (3) + (5) with the paper's
    /// `c` and whose lag is Eq. (4)'s plus `offset` (170° where Eq. (4) has
    /// no solution).
    fn runs(offset: f64) -> Vec<JobResult> {
        let (d, _, r, w) = constants();
        sweep(|a, n| {
            let eq4 = theta_eq4(n as f64, d, r, a);
            let w_s = eq4.map_or(0.5, |t| w_s_model(n as f64, d, r, w, t, PAPER_C));
            Values {
                v: [
                    0.0,
                    0.2,
                    1.0,
                    w_s,
                    1.0,
                    0.1,
                    0.01,
                    eq4.map_or(170.0, |t| t + offset),
                ],
            }
        })
    }

    /// The fit gives the paper's `c` back from its own model, and the lag
    /// agrees with Eq. (4) where it is Eq. (4)'s.
    #[test]
    fn the_fit_returns_the_papers_constants_from_its_model() {
        let an = analyse(&runs(0.0)).unwrap();
        assert_eq!(an.rows.len(), 9);
        // Eq. (4) has no solution at N = 40 for A = 1 and 1.5 cm.
        assert_eq!(an.rows.iter().filter(|x| x.eq4.is_none()).count(), 2);
        assert_eq!((an.fits.points, an.fits.at_threshold), (7, 0));
        for f in [&an.fits.own, &an.fits.own_measured] {
            let f = f.as_ref().unwrap();
            assert!((f.params[0] - PAPER_C.0).abs() < 1e-6, "{f:?}");
            assert!((f.params[1] - PAPER_C.1).abs() < 1e-6, "{f:?}");
        }
        assert!(an.curves.iter().all(|c| c.fitted.is_some()));
        let t = &an.theta;
        // The circular mean returns Eq. (4)'s lag to rounding; a single
        // run's interval is 0, so a point may count as off by 1e-14°.
        assert_eq!((t.both, t.verdict), (7, Agreement::AgreesAtMost));
        assert!(t.worst < 1e-9, "{}", t.worst);
        assert_eq!(an.crossings.len(), 3);
        let off = analyse(&runs(20.0)).unwrap().theta;
        assert_eq!((off.off, off.verdict), (7, Agreement::Disagrees));
        assert!((off.worst - 20.0).abs() < 1e-9, "{}", off.worst);
    }
}
