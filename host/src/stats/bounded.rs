//! Intervals that stay inside their quantity's range: the mean of a few
//! runs' values with its two-sided Student-t interval, intersected with
//! the range (a distance or an energy is never negative, a resultant
//! length lies in [0, 1]; intersecting with the set the true mean is known
//! to lie in keeps the coverage), and for angles the circular mean with a
//! t interval of the deviations from it, its ends wrapped into
//! (-180°, 180°].

use super::mean::circular_mean_deg;
use super::t_quantile;
use serde::Serialize;

/// The range of a quantity, which picks its interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Range {
    /// Any real number (a velocity, a spin, a drift).
    Real,
    /// `[0, inf)`: a distance, an energy.
    NonNegative,
    /// `[0, 1]`: a resultant length.
    Unit,
    /// An angle in degrees, (-180, 180].
    AngleDeg,
}

/// A mean and its interval, `lo` and `hi` inside the quantity's range.
/// For [`Range::AngleDeg`] the ends are wrapped into (-180, 180]: `lo >
/// hi` is an interval across ±180°, `lo == hi` the whole circle (the
/// deviations are too wide to tell a direction).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub(crate) struct Interval {
    /// The mean (circular for angles); NaN without values.
    pub(crate) mean: f64,
    /// Lower end; NaN with fewer than 2 values.
    pub(crate) lo: f64,
    /// Upper end; NaN with fewer than 2 values.
    pub(crate) hi: f64,
}

/// Wraps an angle in degrees into (-180, 180].
pub(crate) fn wrap_deg(a: f64) -> f64 {
    let r = a.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}

/// Mean and t half-width (`t_{n-1} s / sqrt(n)`) of `xs`, `n >= 2`.
fn t_interval(xs: &[f64], level: f64) -> (f64, f64) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let t = t_quantile(0.5 + 0.5 * level, n - 1.0);
    (mean, t * (var / n).sqrt())
}

impl Range {
    /// The mean of `xs` and its two-sided `level` interval in this range.
    pub(crate) fn interval(self, xs: &[f64], level: f64) -> Interval {
        let none = Interval {
            mean: f64::NAN,
            lo: f64::NAN,
            hi: f64::NAN,
        };
        if xs.is_empty() {
            return none;
        }
        if self == Self::AngleDeg {
            let Some(mean) = circular_mean_deg(xs) else {
                return none;
            };
            if xs.len() < 2 {
                return Interval { mean, ..none };
            }
            let dev: Vec<f64> = xs.iter().map(|x| wrap_deg(x - mean)).collect();
            let (centre, h) = t_interval(&dev, level);
            let (lo, hi) = if h.is_nan() {
                (f64::NAN, f64::NAN)
            } else if h + centre.abs() >= 180.0 {
                (wrap_deg(mean + 180.0), wrap_deg(mean + 180.0))
            } else {
                (wrap_deg(mean + centre - h), wrap_deg(mean + centre + h))
            };
            return Interval { mean, lo, hi };
        }
        if xs.len() < 2 {
            return Interval {
                mean: xs[0],
                ..none
            };
        }
        let (mean, h) = t_interval(xs, level);
        let (min, max) = match self {
            Self::NonNegative => (0.0, f64::INFINITY),
            Self::Unit => (0.0, 1.0),
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        };
        Interval {
            mean,
            lo: (mean - h).clamp(min, max),
            hi: (mean + h).clamp(min, max),
        }
    }

    /// Which interval [`Range::interval`] gives, for file headers.
    pub(crate) fn describe(self, level: f64) -> String {
        let pct = level * 100.0;
        match self {
            Self::Real => format!("{pct} % Student-t interval of the mean over the seeds"),
            Self::NonNegative => format!(
                "{pct} % Student-t interval of the mean over the seeds, cut at 0 (the quantity is not negative)"
            ),
            Self::Unit => format!(
                "{pct} % Student-t interval of the mean over the seeds, cut to [0, 1] (a resultant length)"
            ),
            Self::AngleDeg => format!(
                "circular mean over the seeds with the {pct} % Student-t interval of the deviations from it; ends wrapped into (-180, 180] degrees, lo > hi: across 180, lo = hi: the whole circle"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_across_the_cut_stay_in_range() {
        // Per-seed phase lags on both sides of 180 degrees: the plain t
        // interval is centred near 0 and reaches past 180; the circular
        // one is centred on 180 and wraps.
        let xs = [170.0, -175.0, 178.0, -172.0, 175.0, -179.0];
        let i = Range::AngleDeg.interval(&xs, 0.95);
        assert!(wrap_deg(i.mean - 179.5).abs() < 1.0, "{i:?}");
        assert!(i.lo > 0.0 && i.hi < 0.0, "crosses the cut: {i:?}");
        for v in [i.mean, i.lo, i.hi] {
            assert!(v > -180.0 && v <= 180.0, "{i:?}");
        }
        // Two seeds far apart near 100 degrees: the plain t interval
        // (12.7 x 7.5) reaches past 180.
        let i = Range::AngleDeg.interval(&[95.0, 110.0], 0.95);
        assert!(Range::Real.interval(&[95.0, 110.0], 0.95).hi > 180.0);
        assert!((i.mean - 102.5).abs() < 1e-9);
        assert!(i.lo > i.hi, "across the cut: {i:?}");
        assert!((i.hi - (-162.2)).abs() < 0.1, "{i:?}");
        // Deviations wider than half the circle: the whole circle.
        let i = Range::AngleDeg.interval(&[0.0, 150.0, 20.0], 0.95);
        assert_eq!(i.lo, i.hi, "the whole circle: {i:?}");
        let i = Range::AngleDeg.interval(&[100.0, 101.0, 99.0], 0.95);
        assert!(i.lo < 100.0 && i.hi > 100.0 && i.hi < 104.0, "{i:?}");
        assert!(wrap_deg(-180.0) == 180.0 && wrap_deg(540.0) == 180.0 && wrap_deg(-1e-20) == 0.0);
    }

    #[test]
    fn bounded_quantities_keep_their_bounds() {
        let r = [0.999, 0.95, 1.0];
        let i = Range::Unit.interval(&r, 0.95);
        assert!(i.lo >= 0.0 && i.hi <= 1.0 && i.lo < i.mean, "{i:?}");
        let plain = Range::Real.interval(&r, 0.95);
        assert!(
            plain.hi > 1.0,
            "the unbounded interval does exceed 1: {plain:?}"
        );
        let e = [0.01, 0.5, 0.02];
        let i = Range::NonNegative.interval(&e, 0.95);
        assert_eq!(i.lo, 0.0);
        assert_eq!(i.hi, Range::Real.interval(&e, 0.95).hi);
        assert!(Range::Real.interval(&[-3.0, 1.0], 0.95).lo < -3.0);
    }

    #[test]
    fn few_values_give_no_interval() {
        let i = Range::NonNegative.interval(&[2.0], 0.95);
        assert_eq!(i.mean, 2.0);
        assert!(i.lo.is_nan() && i.hi.is_nan());
        assert!(Range::AngleDeg.interval(&[], 0.95).mean.is_nan());
        assert_eq!(Range::AngleDeg.interval(&[-180.0], 0.95).mean, 180.0);
    }
}
