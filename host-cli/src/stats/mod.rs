//! Small statistics for validation and the reports: means with Student-t
//! intervals, Welch's two-sample interval of a difference, circular means,
//! a least-squares line; [`mean`] holds the time means of sampled series.

pub mod mean;

use std::f64::consts::PI;

/// `ln Gamma(x)` for `x > 0` (Lanczos, g = 7, 9 terms; ~1e-15 relative).
fn ln_gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let s = G
        .iter()
        .enumerate()
        .skip(1)
        .fold(G[0], |s, (i, g)| s + g / (x + i as f64));
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + s.ln()
}

/// Continued fraction of the incomplete beta function (modified Lentz).
fn beta_fraction(a: f64, b: f64, x: f64) -> f64 {
    const TINY: f64 = 1e-300;
    let (qab, qap, qam) = (a + b, a + 1.0, a - 1.0);
    let mut c = 1.0;
    let mut d = 1.0 - qab * x / qap;
    d = if d.abs() < TINY { TINY } else { d };
    d = 1.0 / d;
    let mut h = d;
    for m in 1..300 {
        let m = f64::from(m);
        let m2 = 2.0 * m;
        for aa in [
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ] {
            d = 1.0 + aa * d;
            d = if d.abs() < TINY { TINY } else { d };
            c = 1.0 + aa / c;
            c = if c.abs() < TINY { TINY } else { c };
            d = 1.0 / d;
            h *= d * c;
        }
        if (d * c - 1.0).abs() < 1e-15 {
            break;
        }
    }
    h
}

/// Regularised incomplete beta `I_x(a, b)`.
fn incomplete_beta(a: f64, b: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front =
        (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x < (a + 1.0) / (a + b + 2.0) {
        front * beta_fraction(a, b, x) / a
    } else {
        1.0 - front * beta_fraction(b, a, 1.0 - x) / b
    }
}

/// Student-t CDF with `df` degrees of freedom.
pub fn t_cdf(t: f64, df: f64) -> f64 {
    let tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
    if t >= 0.0 { 1.0 - tail } else { tail }
}

/// Student-t quantile: `t` with `t_cdf(t, df) = p`, `0.5 <= p < 1`
/// (bisection to 1e-12).
pub fn t_quantile(p: f64, df: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    while t_cdf(hi, df) < p {
        hi *= 2.0;
    }
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if t_cdf(mid, df) < p {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Sample mean and its standard error (`s / sqrt(n)`).
pub fn mean_sem(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    if xs.len() < 2 {
        return (mean, 0.0);
    }
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// A mean with its two-sided `level` Student-t interval half-width.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Estimate {
    /// Sample mean.
    pub mean: f64,
    /// Half-width of the interval.
    pub half_width: f64,
}

/// The mean of `xs` with its `level` (e.g. 0.99) t interval.
pub fn estimate(xs: &[f64], level: f64) -> Estimate {
    let (mean, sem) = mean_sem(xs);
    let df = xs.len().saturating_sub(1).max(1) as f64;
    Estimate {
        mean,
        half_width: t_quantile(0.5 + 0.5 * level, df) * sem,
    }
}

/// Welch's interval for the difference of two means.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Difference {
    /// `mean(a) - mean(b)`.
    pub diff: f64,
    /// Half-width of the two-sided interval at the chosen level.
    pub half_width: f64,
    /// Welch-Satterthwaite degrees of freedom.
    pub df: f64,
}

impl Difference {
    /// The interval contains zero: no significant difference.
    pub fn consistent(&self) -> bool {
        self.diff.abs() <= self.half_width
    }
}

/// Welch's two-sample t interval of `mean(a) - mean(b)` at `level`.
/// With both standard errors zero the half-width is zero.
pub fn welch(a: &[f64], b: &[f64], level: f64) -> Difference {
    let ((ma, sa), (mb, sb)) = (mean_sem(a), mean_sem(b));
    let (va, vb) = (sa * sa, sb * sb);
    let se = (va + vb).sqrt();
    let (na, nb) = (a.len() as f64, b.len() as f64);
    let df = if se > 0.0 {
        (va + vb).powi(2) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0))
    } else {
        na + nb - 2.0
    };
    Difference {
        diff: ma - mb,
        half_width: if se > 0.0 {
            t_quantile(0.5 + 0.5 * level, df) * se
        } else {
            0.0
        },
        df,
    }
}

/// Wraps an angle (radians) into (-pi, pi].
pub fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(2.0 * PI);
    if a > PI { a - 2.0 * PI } else { a }
}

/// Circular mean `arg(mean(e^{i a}))` of angles in radians.
pub fn circular_mean(angles: &[f64]) -> f64 {
    let (s, c) = angles
        .iter()
        .fold((0.0, 0.0), |(s, c), a| (s + a.sin(), c + a.cos()));
    s.atan2(c)
}

/// Least-squares line `y = a + b x`: returns `(a, b)`.
pub fn line_fit(xs: &[f64], ys: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    (my - b * mx, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_tables() {
        // Two-sided 99 % critical values.
        for (df, want) in [(1.0, 63.657), (7.0, 3.499), (14.0, 2.977), (1e6, 2.576)] {
            let t = t_quantile(0.995, df);
            assert!((t - want).abs() < 1e-3 * want, "df {df}: {t}");
        }
        assert!((t_cdf(0.0, 5.0) - 0.5).abs() < 1e-15);
        assert!((t_cdf(2.015, 5.0) - 0.95).abs() < 1e-4);
    }

    #[test]
    fn welch_sees_a_shift_and_not_noise() {
        let a = [1.0, 1.2, 0.9, 1.1, 1.05, 0.95, 1.0, 1.15];
        let same: Vec<f64> = a.iter().map(|x| x + 0.01).collect();
        let shifted: Vec<f64> = a.iter().map(|x| x + 1.0).collect();
        assert!(welch(&a, &same, 0.99).consistent());
        let d = welch(&a, &shifted, 0.99);
        assert!(!d.consistent() && (d.diff + 1.0).abs() < 1e-12);
        // Equal variances: df = 2 (n - 1).
        assert!((d.df - 14.0).abs() < 1e-9);
    }

    #[test]
    fn circular_mean_across_the_cut() {
        let m = circular_mean(&[PI - 0.1, -PI + 0.1]);
        assert!((wrap(m - PI)).abs() < 1e-12);
        assert!((wrap(3.0 * PI) - PI).abs() < 1e-12);
    }

    #[test]
    fn line_fit_is_exact_on_a_line() {
        let xs = [0.0, 1.0, 2.0, 3.0];
        let ys: Vec<f64> = xs.iter().map(|x| 2.0 - 0.5 * x).collect();
        let (a, b) = line_fit(&xs, &ys);
        assert!((a - 2.0).abs() < 1e-14 && (b + 0.5).abs() < 1e-14);
    }
}
