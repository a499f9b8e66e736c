//! What the statistics check can see: the smallest difference of the
//! ensemble means it detects, and the ensemble size that resolves an
//! observable to a given relative error.
//!
//! The check rejects when `|diff|` exceeds the 99 % Welch half-width
//! `t_{0.995} SE`. A true difference `delta` is caught with probability
//! 80 % when `delta >= (t_{0.995} + t_{0.80}) SE`: that is the smallest
//! detectable difference. `SE` falls as `1 / sqrt(seeds)`, so resolving
//! to `rel |mean|` takes `seeds (detectable / (rel |mean|))^2` seeds.

use crate::stats::{Difference, t_quantile};

/// Power at which a difference counts as detectable.
pub(crate) const POWER: f64 = 0.8;

/// Smallest difference the 99 % check detects with probability
/// `POWER`, in the observable's unit.
pub fn detectable(d: &Difference) -> f64 {
    let df = d.df.max(1.0);
    let t = t_quantile(0.995, df);
    (t + t_quantile(POWER, df)) * d.half_width / t
}

/// Seeds per ensemble for [`detectable`] to fall to `rel |mean|`, from a
/// pilot of `seeds` (at least `seeds`; `None` for a zero mean).
pub(crate) fn seeds_needed(d: &Difference, mean: f64, seeds: usize, rel: f64) -> Option<usize> {
    let target = rel * mean.abs();
    if target.is_nan() || target <= 0.0 {
        return None;
    }
    let ratio = detectable(d) / target;
    Some(((seeds as f64) * ratio * ratio).ceil().max(seeds as f64) as usize)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::welch;

    /// Two samples of 8 with unit spread: the detectable difference is
    /// about 3.4 standard errors of the difference (0.5 for SE = 0.5).
    #[test]
    fn detectable_is_a_few_standard_errors() {
        let a = [-1.5, -1.0, -0.5, 0.0, 0.0, 0.5, 1.0, 1.5];
        let d = welch(&a, &a, 0.99);
        let se = d.half_width / t_quantile(0.995, d.df);
        let k = detectable(&d) / se;
        assert!(k > 3.4 && k < 4.0, "{k}");
        // Halving the detectable difference takes four times the seeds.
        let n = seeds_needed(&d, detectable(&d) / 0.05 / 2.0, 8, 0.05).unwrap();
        assert!((32..=33).contains(&n), "{n}");
    }
}
