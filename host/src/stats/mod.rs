//! Small statistics for validation and the reports: means with Student-t
//! intervals, Welch's two-sample interval of a difference, circular means,
//! a least-squares line; [`mean`] holds the time means of sampled series.
//! The t distribution is statrs'; the rest is a few lines each that no
//! crate does more simply (Welch's degrees of freedom, circular means).

pub(crate) mod bounded;
pub mod mean;

use statrs::distribution::{ContinuousCDF, StudentsT};
use std::f64::consts::PI;

/// Student-t quantile: `t` whose CDF with `df` degrees of freedom is `p`, `0 < p < 1` (statrs).
pub fn t_quantile(p: f64, df: f64) -> f64 {
    student(df).inverse_cdf(p)
}

/// The standard Student-t distribution with `df > 0` degrees of freedom
/// (a non-positive or NaN `df` is taken as 1, the widest).
fn student(df: f64) -> StudentsT {
    let df = if df > 0.0 { df } else { 1.0 };
    StudentsT::new(0.0, 1.0, df)
        .or_else(|_| StudentsT::new(0.0, 1.0, 1.0))
        .expect("the t distribution with 1 degree of freedom exists")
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
    pub(crate) df: f64,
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
pub(crate) fn circular_mean(angles: &[f64]) -> f64 {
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

/// [`line_fit`]'s slope accumulated one point at a time, so that a run's
/// drift needs no stored series: plain sums of the points shifted by the
/// first one (which keeps the cancellation in `Sxx - Sx^2 / n` to a
/// couple of bits for points spread from the first on); equal to the
/// two-pass sums to rounding, not bit for bit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct LineSums {
    origin: Option<(f64, f64)>,
    n: f64,
    sx: f64,
    sy: f64,
    sxx: f64,
    sxy: f64,
}

impl LineSums {
    /// Adds the point `(x, y)`.
    pub(crate) fn add(&mut self, x: f64, y: f64) {
        let (x0, y0) = *self.origin.get_or_insert((x, y));
        let (dx, dy) = (x - x0, y - y0);
        self.n += 1.0;
        self.sx += dx;
        self.sy += dy;
        self.sxx += dx * dx;
        self.sxy += dx * dy;
    }

    /// Points added.
    pub(crate) fn len(&self) -> usize {
        self.n as usize
    }

    /// The least-squares slope (0 if all `x` are equal, as [`line_fit`]).
    pub(crate) fn slope(&self) -> f64 {
        let sxx = self.sxx - self.sx * self.sx / self.n;
        let sxy = self.sxy - self.sx * self.sy / self.n;
        if sxx > 0.0 { sxy / sxx } else { 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streamed_slope_is_the_two_pass_one() {
        // A drift of -0.04 on an offset of 3 with periodic wiggles, at
        // times far from 0 (where unshifted one-pass sums lose digits).
        let xs: Vec<f64> = (0..5000).map(|i| 1e4 + 0.01 * f64::from(i)).collect();
        let ys: Vec<f64> = xs
            .iter()
            .map(|x| 3.0 - 0.04 * (x - 1e4) + 0.3 * (7.0 * x).sin())
            .collect();
        let mut l = LineSums::default();
        xs.iter().zip(&ys).for_each(|(x, y)| l.add(*x, *y));
        let b = line_fit(&xs, &ys).1;
        // Measured against the exact slope (rational arithmetic): 4e-14
        // relative for these sums, 2e-15 for the two-pass ones. 2e-13 is a
        // few times that, and fails a mean-updating (Welford) form, off by
        // 2e-11 here.
        assert!(
            (l.slope() - b).abs() <= 2e-13 * b.abs(),
            "{} vs {b}",
            l.slope()
        );
        assert_eq!(l.len(), 5000);
        let mut flat = LineSums::default();
        flat.add(1.0, 2.0);
        assert_eq!(flat.slope(), 0.0);
    }

    #[test]
    fn t_quantiles_match_tables() {
        // Two-sided 99 % critical values.
        for (df, want) in [(1.0, 63.657), (7.0, 3.499), (14.0, 2.977), (1e6, 2.576)] {
            let t = t_quantile(0.995, df);
            assert!((t - want).abs() < 1e-3 * want, "df {df}: {t}");
        }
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
