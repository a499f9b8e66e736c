//! Least-squares fits with uncertainties: a weighted straight line, a
//! general Levenberg-Marquardt, the inward-migration law
//! `r(t) = r0 / sqrt(1 - beta t)` and ([`trochoid`]) the two-circle
//! decomposition `z(t) = a1 e^{i w1 t} + a2 e^{i w2 t}` of a planar path.
//!
//! Standard errors: with `sigma` given they are the covariance
//! `(J^T W J)^-1` of the stated errors (check `chi2 / dof` ≈ 1); without,
//! that covariance scaled by the residual variance `chi2 / dof`.

pub mod trochoid;

pub use trochoid::{Roulette, Trochoid, trochoid};

use serde::{Deserialize, Serialize};

/// Solves `a x = b` (Gaussian elimination, partial pivoting); `None` if
/// singular.
pub(crate) fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c].abs() < 1e-300 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        let pivot = a[c].clone();
        for r in c + 1..n {
            let f = a[r][c] / pivot[c];
            for (x, y) in a[r].iter_mut().zip(&pivot).skip(c) {
                *x -= f * y;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// Inverse of a small square matrix; `None` if singular.
fn invert(a: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = a.len();
    let mut cols = Vec::with_capacity(n);
    for c in 0..n {
        let e: Vec<f64> = (0..n).map(|r| f64::from(u8::from(r == c))).collect();
        cols.push(solve(a.to_vec(), e)?);
    }
    Some(
        (0..n)
            .map(|r| (0..n).map(|c| cols[c][r]).collect())
            .collect(),
    )
}

/// A weighted straight line `y = intercept + slope x`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Line {
    /// Intercept.
    pub intercept: f64,
    /// Slope.
    pub slope: f64,
    /// Standard error of the intercept.
    pub se_intercept: f64,
    /// Standard error of the slope.
    pub se_slope: f64,
    /// Weighted sum of squared residuals.
    pub chi2: f64,
    /// Degrees of freedom `n - 2`.
    pub dof: f64,
    /// Coefficient of determination.
    pub r2: f64,
}

/// Least-squares line through `(xs, ys)`, weights `1 / sigma^2` if given.
/// `None` with fewer than 3 points or all `x` equal.
pub fn line(xs: &[f64], ys: &[f64], sigma: Option<&[f64]>) -> Option<Line> {
    let n = xs.len().min(ys.len());
    if n < 3 {
        return None;
    }
    let w: Vec<f64> = (0..n)
        .map(|i| sigma.map_or(1.0, |s| 1.0 / (s[i] * s[i]).max(1e-300)))
        .collect();
    let sw: f64 = w.iter().sum();
    let mx = (0..n).map(|i| w[i] * xs[i]).sum::<f64>() / sw;
    let my = (0..n).map(|i| w[i] * ys[i]).sum::<f64>() / sw;
    let sxx: f64 = (0..n).map(|i| w[i] * (xs[i] - mx).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let sxy: f64 = (0..n).map(|i| w[i] * (xs[i] - mx) * (ys[i] - my)).sum();
    let slope = sxy / sxx;
    let intercept = my - slope * mx;
    let chi2: f64 = (0..n)
        .map(|i| w[i] * (ys[i] - intercept - slope * xs[i]).powi(2))
        .sum();
    let syy: f64 = (0..n).map(|i| w[i] * (ys[i] - my).powi(2)).sum();
    let dof = (n - 2) as f64;
    let scale = if sigma.is_some() { 1.0 } else { chi2 / dof };
    Some(Line {
        intercept,
        slope,
        se_intercept: (scale * (1.0 / sw + mx * mx / sxx)).sqrt(),
        se_slope: (scale / sxx).sqrt(),
        chi2,
        dof,
        r2: if syy > 0.0 { 1.0 - chi2 / syy } else { 1.0 },
    })
}

/// A nonlinear least-squares result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Nonlinear {
    /// Best parameters.
    pub params: Vec<f64>,
    /// Standard errors (see the module doc for the scaling).
    pub se: Vec<f64>,
    /// Sum of squared (weighted) residuals.
    pub chi2: f64,
    /// Residuals minus parameters.
    pub dof: f64,
}

/// Levenberg-Marquardt on `residuals(params, out)` (weighted residuals
/// already divided by their sigma when `weighted`), numerical Jacobian.
/// `None` if the normal matrix is singular at the optimum.
pub fn levenberg_marquardt(
    p0: &[f64],
    weighted: bool,
    residuals: impl Fn(&[f64], &mut Vec<f64>),
) -> Option<Nonlinear> {
    let k = p0.len();
    let mut p = p0.to_vec();
    let mut r = Vec::new();
    residuals(&p, &mut r);
    let sq = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut chi2 = sq(&r);
    let mut lambda = 1e-3;
    let jacobian = |p: &[f64], r: &[f64]| -> Vec<Vec<f64>> {
        let mut cols = Vec::with_capacity(k);
        let mut rp = Vec::new();
        for j in 0..k {
            let h = 1e-7 * p[j].abs().max(1e-7);
            let mut q = p.to_vec();
            q[j] += h;
            residuals(&q, &mut rp);
            cols.push(
                rp.iter()
                    .zip(r)
                    .map(|(a, b)| (a - b) / h)
                    .collect::<Vec<f64>>(),
            );
        }
        cols
    };
    let normal = |cols: &[Vec<f64>], r: &[f64]| {
        let a: Vec<Vec<f64>> = (0..k)
            .map(|i| {
                (0..k)
                    .map(|j| cols[i].iter().zip(&cols[j]).map(|(x, y)| x * y).sum())
                    .collect()
            })
            .collect();
        let g: Vec<f64> = (0..k)
            .map(|i| -cols[i].iter().zip(r).map(|(x, y)| x * y).sum::<f64>())
            .collect();
        (a, g)
    };
    for _ in 0..200 {
        let cols = jacobian(&p, &r);
        let (a, g) = normal(&cols, &r);
        let mut improved = false;
        for _ in 0..30 {
            let mut damped = a.clone();
            for (i, row) in damped.iter_mut().enumerate() {
                row[i] += lambda * a[i][i].max(1e-300);
            }
            let Some(delta) = solve(damped, g.clone()) else {
                lambda *= 10.0;
                continue;
            };
            let q: Vec<f64> = p.iter().zip(&delta).map(|(a, b)| a + b).collect();
            let mut rq = Vec::new();
            residuals(&q, &mut rq);
            let c = sq(&rq);
            if c.is_finite() && c <= chi2 {
                let small = chi2 - c <= 1e-12 * chi2.max(1e-300);
                p = q;
                r = rq;
                chi2 = c;
                lambda = (lambda * 0.3).max(1e-12);
                improved = !small;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    let cols = jacobian(&p, &r);
    let (a, _) = normal(&cols, &r);
    let cov = invert(&a)?;
    let dof = (r.len() as f64 - k as f64).max(1.0);
    let scale = if weighted { 1.0 } else { chi2 / dof };
    Some(Nonlinear {
        se: (0..k)
            .map(|i| (scale * cov[i][i]).max(0.0).sqrt())
            .collect(),
        params: p,
        chi2,
        dof,
    })
}

/// `r(t) = r0 / sqrt(1 - beta t)` fitted to a path, and the straight line
/// of `1 / r^2` against `t` that gives its starting point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InverseSqrt {
    /// `r0`.
    pub r0: f64,
    /// `beta` (1/time; `< 0` for inward migration).
    pub beta: f64,
    /// Standard error of `r0`.
    pub se_r0: f64,
    /// Standard error of `beta`.
    pub se_beta: f64,
    /// Sum of squared (weighted) residuals of `r`.
    pub chi2: f64,
    /// Degrees of freedom.
    pub dof: f64,
    /// `1 / r^2 = 1 / r0^2 - (beta / r0^2) t`.
    pub inverse_square: Line,
}

impl InverseSqrt {
    /// The fitted curve at `t` (NaN where `1 - beta t <= 0`).
    pub fn at(&self, t: f64) -> f64 {
        self.r0 / (1.0 - self.beta * t).sqrt()
    }
}

/// Fits `r0 / sqrt(1 - beta t)` to `(ts, rs)` (all `r > 0`), errors `sigma`
/// if given, starting from the straight line of `1 / r^2` (or, where that
/// line's intercept is not positive, from the law through the first and
/// last points). `None` if the data cannot start or finish the fit.
pub fn inverse_sqrt(ts: &[f64], rs: &[f64], sigma: Option<&[f64]>) -> Option<InverseSqrt> {
    if rs.iter().any(|&r| r <= 0.0) {
        return None;
    }
    let inv: Vec<f64> = rs.iter().map(|r| 1.0 / (r * r)).collect();
    // sigma(1/r^2) = 2 sigma(r) / r^3.
    let inv_sigma: Option<Vec<f64>> =
        sigma.map(|s| s.iter().zip(rs).map(|(s, r)| 2.0 * s / r.powi(3)).collect());
    let lin = line(ts, &inv, inv_sigma.as_deref())?;
    let p0 = if lin.intercept > 0.0 {
        [1.0 / lin.intercept.sqrt(), -lin.slope / lin.intercept]
    } else {
        // 1/r^2 curves up (a path falling faster than the law near its
        // end): start from the law through the first and last points.
        let (ta, ra) = (*ts.first()?, *rs.first()?);
        let (tb, rb) = (*ts.last()?, *rs.last()?);
        let beta = (rb * rb - ra * ra) / (rb * rb * tb - ra * ra * ta);
        let base = 1.0 - beta * ta;
        if !(beta.is_finite() && base > 0.0 && 1.0 - beta * tb > 0.0) {
            return None;
        }
        [ra * base.sqrt(), beta]
    };
    let fit = levenberg_marquardt(&p0, sigma.is_some(), |p, out| {
        out.clear();
        out.extend(ts.iter().zip(rs).enumerate().map(|(i, (&t, &r))| {
            let s = sigma.map_or(1.0, |s| s[i]);
            let base = (1.0 - p[1] * t).max(1e-12);
            (p[0] / base.sqrt() - r) / s
        }));
    })?;
    Some(InverseSqrt {
        r0: fit.params[0],
        beta: fit.params[1],
        se_r0: fit.se[0],
        se_beta: fit.se[1],
        chi2: fit.chi2,
        dof: fit.dof,
        inverse_square: lin,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_sqrt_fits_a_path_whose_inverse_square_curves_up() {
        // A straight fall from 15 to 4.2: 1/r^2 is convex, its line's
        // intercept negative, and the law still fits with beta < 0.
        let ts: Vec<f64> = (4..=96).map(|i| 0.25 * f64::from(i)).collect();
        let rs: Vec<f64> = ts.iter().map(|t| 15.0 - 0.45 * t).collect();
        let inv: Vec<f64> = rs.iter().map(|r| 1.0 / (r * r)).collect();
        assert!(line(&ts, &inv, None).unwrap().intercept < 0.0);
        let f = inverse_sqrt(&ts, &rs, None).unwrap();
        assert!(f.beta < 0.0 && f.r0 > rs[0] && f.r0 < 1.3 * rs[0], "{f:?}");
    }
}
