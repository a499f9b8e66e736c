//! The two-circle (trochoid) decomposition of a planar path,
//! `z(t) = a1 e^{i w1 t} + a2 e^{i w2 t}`, and the roulette its signs name.

use super::{levenberg_marquardt, solve};
use serde::{Deserialize, Serialize};

/// Which roulette a two-circle path is, from the signs of its angular
/// velocities (docs/physics.md §3, §5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Roulette {
    /// `w1 w2 > 0`.
    Epitrochoid,
    /// `w1 w2 < 0`.
    Hypotrochoid,
}

impl Roulette {
    /// The curve named by the signs of `w1` and `w2`.
    pub fn of(w1: f64, w2: f64) -> Self {
        if w1 * w2 > 0.0 {
            Roulette::Epitrochoid
        } else {
            Roulette::Hypotrochoid
        }
    }

    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Roulette::Epitrochoid => "epitrochoid",
            Roulette::Hypotrochoid => "hypotrochoid",
        }
    }
}

/// `z(t) = a1 e^{i w1 t} + a2 e^{i w2 t}` fitted to a planar path (time
/// measured from the first sample): the dominant circle's frequency from
/// a scan, the second's from a scan with the first fixed, then all six
/// parameters by Levenberg-Marquardt; term 1 is the one nearer `w1_guess`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trochoid {
    /// First angular velocity (the one started at the guess).
    pub w1: f64,
    /// Second angular velocity.
    pub w2: f64,
    /// Standard error of `w1`.
    pub se_w1: f64,
    /// Standard error of `w2`.
    pub se_w2: f64,
    /// `a1` as `[re, im]`.
    pub a1: [f64; 2],
    /// `a2` as `[re, im]`.
    pub a2: [f64; 2],
    /// RMS distance of the path from the fit.
    pub rms: f64,
    /// `rms` over the RMS of `|z|`.
    pub relative_rms: f64,
    /// The curve the signs name.
    pub kind: Roulette,
}

impl Trochoid {
    /// `|a1|` (the circle of the first term: `R - rho_eff` for a bead).
    pub fn radius1(&self) -> f64 {
        self.a1[0].hypot(self.a1[1])
    }

    /// `|a2|` (`r'` for a bead).
    pub fn radius2(&self) -> f64 {
        self.a2[0].hypot(self.a2[1])
    }

    /// The fitted position at time `t` (from the first sample).
    pub fn at(&self, t: f64) -> [f64; 2] {
        let term = |a: [f64; 2], w: f64| {
            let (s, c) = (w * t).sin_cos();
            [a[0] * c - a[1] * s, a[0] * s + a[1] * c]
        };
        let (p, q) = (term(self.a1, self.w1), term(self.a2, self.w2));
        [p[0] + q[0], p[1] + q[1]]
    }
}

/// Complex amplitudes `a1, a2` of the best fit for fixed `w1, w2` and its
/// sum of squared distances.
fn amplitudes(ts: &[f64], z: &[[f64; 2]], w1: f64, w2: f64) -> Option<([f64; 4], f64)> {
    // Basis of 4 real unknowns (a1re, a1im, a2re, a2im); residual 2 n.
    let mut a = vec![vec![0.0; 4]; 4];
    let mut b = vec![0.0; 4];
    for (t, p) in ts.iter().zip(z) {
        let (s1, c1) = (w1 * t).sin_cos();
        let (s2, c2) = (w2 * t).sin_cos();
        // x = a1re c1 - a1im s1 + a2re c2 - a2im s2; y = a1re s1 + a1im c1 + ...
        let gx = [c1, -s1, c2, -s2];
        let gy = [s1, c1, s2, c2];
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] += gx[i] * gx[j] + gy[i] * gy[j];
            }
            b[i] += gx[i] * p[0] + gy[i] * p[1];
        }
    }
    let x = solve(a, b)?;
    let amp = [x[0], x[1], x[2], x[3]];
    let cost = ts
        .iter()
        .zip(z)
        .map(|(&t, p)| {
            let f = model(&[w1, w2, amp[0], amp[1], amp[2], amp[3]], t);
            (f[0] - p[0]).powi(2) + (f[1] - p[1]).powi(2)
        })
        .sum();
    Some((amp, cost))
}

fn model(p: &[f64], t: f64) -> [f64; 2] {
    let (s1, c1) = (p[0] * t).sin_cos();
    let (s2, c2) = (p[1] * t).sin_cos();
    [
        p[2] * c1 - p[3] * s1 + p[4] * c2 - p[5] * s2,
        p[2] * s1 + p[3] * c1 + p[4] * s2 + p[5] * c2,
    ]
}

/// Fits the two-circle decomposition to the path `(ts, z)`: the dominant
/// circle's frequency from a scan of `±max(w2_span, 1.5 |w1_guess|)` at a
/// quarter of the resolution `2 pi / duration`, the other's from a scan
/// with the first fixed (skipping one resolution about it), then all six
/// parameters by Levenberg-Marquardt; term 1 is the one nearer `w1_guess`.
/// `None` for fewer than 8 samples or a singular fit.
pub fn trochoid(ts: &[f64], z: &[[f64; 2]], w1_guess: f64, w2_span: f64) -> Option<Trochoid> {
    if ts.len() < 8 || z.len() != ts.len() {
        return None;
    }
    let t0 = ts[0];
    let ts: Vec<f64> = ts.iter().map(|t| t - t0).collect();
    let duration = ts.last().copied().unwrap_or(0.0);
    if duration <= 0.0 {
        return None;
    }
    let resolution = std::f64::consts::TAU / duration;
    let step = 0.25 * resolution;
    let n = (w2_span.max(w1_guess.abs() * 1.5) / step).ceil() as i64;
    let grid: Vec<f64> = (-n..=n).map(|i| i as f64 * step).collect();
    // The dominant circle alone (second amplitude forced to a far, tiny
    // term by scanning the first frequency with the second at zero).
    let single = |w: f64| -> f64 {
        let (mut c, mut s) = (0.0, 0.0);
        for (t, p) in ts.iter().zip(z) {
            let (sn, cs) = (w * t).sin_cos();
            c += p[0] * cs + p[1] * sn;
            s += p[1] * cs - p[0] * sn;
        }
        -(c * c + s * s)
    };
    let wa = grid
        .iter()
        .copied()
        .min_by(|a, b| single(*a).total_cmp(&single(*b)))?;
    let mut best: Option<(f64, [f64; 4], f64)> = None;
    for &wb in &grid {
        if (wb - wa).abs() < resolution {
            continue;
        }
        if let Some((amp, cost)) = amplitudes(&ts, z, wa, wb)
            && best.is_none_or(|b| cost < b.2)
        {
            best = Some((wb, amp, cost));
        }
    }
    let (w2, amp, _) = best?;
    let p0 = [wa, w2, amp[0], amp[1], amp[2], amp[3]];
    let fit = levenberg_marquardt(&p0, false, |p, out| {
        out.clear();
        for (&t, q) in ts.iter().zip(z) {
            let f = model(p, t);
            out.push(f[0] - q[0]);
            out.push(f[1] - q[1]);
        }
    })?;
    // Term 1 is the one nearer the guess.
    let p: Vec<f64> = if (fit.params[1] - w1_guess).abs() < (fit.params[0] - w1_guess).abs() {
        let q = &fit.params;
        vec![q[1], q[0], q[4], q[5], q[2], q[3]]
    } else {
        fit.params.clone()
    };
    let se = if p[0] == fit.params[0] {
        [fit.se[0], fit.se[1]]
    } else {
        [fit.se[1], fit.se[0]]
    };
    let rms = (fit.chi2 / ts.len() as f64).sqrt();
    let scale = (z.iter().map(|q| q[0] * q[0] + q[1] * q[1]).sum::<f64>() / z.len() as f64).sqrt();
    Some(Trochoid {
        w1: p[0],
        w2: p[1],
        se_w1: se[0],
        se_w2: se[1],
        a1: [p[2], p[3]],
        a2: [p[4], p[5]],
        rms,
        relative_rms: rms / scale.max(1e-300),
        kind: Roulette::of(p[0], p[1]),
    })
}
