//! Where `w_s(N)` changes sign: every crossing of the model of Eqs.
//! (3) + (4) + (5), with its direction, and the measured downward crossing
//! with a 95 % interval.
//!
//! The model has up to three crossings below `rho = R` for the paper's
//! set-up: upward just above the threshold of Eq. (4), where `theta` comes
//! down from 180° and `sin(theta)` from 0; downward, where the growing
//! `mu_eff = c1 e^{c2 N} w A / R` wins ("the angular velocity becomes
//! negative" at a critical packing, the effect the paper describes); and
//! upward again near `rho = R`, beyond the largest `N` that fits.

use super::{rho, theta_eq4, w_s_model};
use crate::fit::line;
use crate::report::t95;

/// Direction of a sign change of `w_s` with increasing `N`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// From negative to positive.
    Up,
    /// From positive to negative (the paper's "becomes negative").
    Down,
}

impl Direction {
    /// `up` or `down`.
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "upward",
            Direction::Down => "downward",
        }
    }
}

/// One crossing of the model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// `N` at the crossing (to 0.1).
    pub n: f64,
    /// Direction.
    pub direction: Direction,
    /// Eq. (4)'s `theta` there (degrees).
    pub theta_deg: f64,
}

/// The largest `N` with `rho <= R` (the compact disk fills the plate).
pub fn n_full(d: f64, r: f64) -> f64 {
    let eta = 2.0 * 3f64.sqrt() / std::f64::consts::PI;
    (r / d).powi(2) / eta
}

/// The threshold of Eq. (4): the smallest `N` (to 0.1) with a solution.
pub fn threshold(d: f64, r: f64, a: f64) -> Option<f64> {
    (1..=(n_full(d, r) * 10.0) as u32)
        .map(|i| f64::from(i) * 0.1)
        .find(|&n| theta_eq4(n, d, r, a).is_some())
}

/// Every sign change of Eqs. (3) + (5) with `theta` from Eq. (4), scanned
/// in steps of 0.1 up to `rho = R`.
pub fn model_crossings(d: f64, r: f64, w: f64, a: f64, c: (f64, f64)) -> Vec<Crossing> {
    let mut out = Vec::new();
    let mut prev: Option<f64> = None;
    for i in 1..=(n_full(d, r) * 10.0) as u32 {
        let n = f64::from(i) * 0.1;
        let Some(t) = theta_eq4(n, d, r, a) else {
            prev = None;
            continue;
        };
        let v = w_s_model(n, d, r, w, t, c);
        if let Some(p) = prev
            && p * v < 0.0
        {
            out.push(Crossing {
                n,
                direction: if v > 0.0 {
                    Direction::Up
                } else {
                    Direction::Down
                },
                theta_deg: t,
            });
        }
        prev = Some(v);
    }
    debug_assert!(rho(n_full(d, r), d) <= r * (1.0 + 1e-9));
    out
}

/// The measured downward crossing.
#[derive(Clone, Debug, PartialEq)]
pub struct MeasuredCrossing {
    /// `N` where the fitted line crosses zero.
    pub n: f64,
    /// 95 % half-width (delta method, Student t on the line's residual
    /// degrees of freedom); infinite when the slope is not significant.
    pub half_width: f64,
    /// The swept `N` the line was fitted over.
    pub window: Vec<usize>,
    /// Every sign change of the point means, `(N between, direction)`.
    pub raw: Vec<(f64, Direction)>,
}

/// The downward crossing of measured `w_s(N)`: `points` are `(N, run
/// values)` in increasing `N`. The crossing is bracketed by the last point
/// with a positive mean that has a negative one after it; a straight line
/// through every run value of the two swept `N` either side of it (so a
/// single noisy point near zero cannot move it to another place) gives the
/// crossing and its interval. `None` without a positive-to-negative change.
pub fn measured_down(points: &[(usize, Vec<f64>)]) -> Option<MeasuredCrossing> {
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
    let means: Vec<f64> = points.iter().map(|(_, v)| mean(v)).collect();
    let mut raw = Vec::new();
    for (k, w) in means.windows(2).enumerate() {
        if w[0] * w[1] < 0.0 {
            let (n0, n1) = (points[k].0 as f64, points[k + 1].0 as f64);
            let at = n0 + (n1 - n0) * w[0] / (w[0] - w[1]);
            let dir = if w[1] > 0.0 {
                Direction::Up
            } else {
                Direction::Down
            };
            raw.push((at, dir));
        }
    }
    let last_pos = (0..means.len())
        .rev()
        .find(|&k| means[k] > 0.0 && means[k + 1..].iter().any(|&m| m < 0.0))?;
    let lo = last_pos.saturating_sub(1);
    let hi = (last_pos + 2).min(points.len() - 1);
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for (n, v) in &points[lo..=hi] {
        for &y in v {
            xs.push(*n as f64);
            ys.push(y);
        }
    }
    let fit = line(&xs, &ys, None)?;
    let n0 = -fit.intercept / fit.slope;
    // Var(N0) by the delta method, with x centred at its mean so that the
    // centred intercept and the slope are uncorrelated.
    let mx = xs.iter().sum::<f64>() / xs.len() as f64;
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    let s2 = fit.chi2 / fit.dof;
    let var = s2 * (1.0 / xs.len() as f64 + (n0 - mx).powi(2) / sxx) / (fit.slope * fit.slope);
    let significant = fit.slope.abs() > t95(fit.dof) * fit.se_slope;
    Some(MeasuredCrossing {
        n: n0,
        half_width: if significant {
            t95(fit.dof) * var.sqrt()
        } else {
            f64::INFINITY
        },
        window: points[lo..=hi].iter().map(|(n, _)| *n).collect(),
        raw,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's set-up (R = 4.5 cm, d = 0.3 cm, w = 7.54 1/s, paper c):
    /// upward just above the threshold, downward near N = 122-125 for every
    /// amplitude.
    #[test]
    fn model_has_the_downward_crossing_near_120_for_every_amplitude() {
        for (a, down) in [(1.0, 122.5), (1.5, 124.7), (2.0, 121.9)] {
            let c = model_crossings(0.3, 4.5, 7.54, a, (0.228, 0.024));
            let d: Vec<&Crossing> = c
                .iter()
                .filter(|c| c.direction == Direction::Down)
                .collect();
            assert_eq!(d.len(), 1, "A = {a}: {c:?}");
            assert!((d[0].n - down).abs() < 0.15, "A = {a}: {c:?}");
            assert_eq!(c[0].direction, Direction::Up);
        }
    }

    /// A noisy linear w_s(N) with one point far above the zero dipping
    /// below it: the first sign change of the means is at that point, the
    /// downward crossing is still found at the true zero.
    #[test]
    fn measured_crossing_survives_a_noisy_point() {
        let truth = |n: f64| 0.02 * (115.0 - n);
        let noise = [0.05, -0.04, 0.03, -0.02];
        let pts: Vec<(usize, Vec<f64>)> = (6..=16)
            .map(|k| {
                let n = 10 * k;
                let mut v: Vec<f64> = noise.iter().map(|e| truth(n as f64) + e).collect();
                if n == 70 {
                    v.iter_mut().for_each(|x| *x -= 1.2);
                }
                (n, v)
            })
            .collect();
        let m = measured_down(&pts).unwrap();
        assert_eq!(m.raw.len(), 3, "{m:?}");
        assert!((m.raw[0].0 - 65.0).abs() < 5.0, "{m:?}");
        assert_eq!(m.window, vec![100, 110, 120, 130]);
        assert!(
            (m.n - 115.0).abs() < m.half_width && m.half_width < 5.0,
            "{m:?}"
        );
    }
}
