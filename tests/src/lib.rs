//! Shared helpers of the physics and integration tests in `tests/tests/`:
//! a seeded RNG, uniform draws, angle wrapping and linear interpolation of
//! zero crossings between two time steps; [`tree`], the repository's own
//! files for the tests of rules over the tree; [`quoted`], the numbers a
//! doc quotes read against the data files they come from; [`written`], the
//! data files the ignored generators write.

pub mod quoted;
pub mod tree;
pub mod written;

use rand_core::{Rng, SeedableRng};
pub use rand_pcg::Pcg64Mcg;

/// The tests' RNG, seeded: the same seed gives the same sequence everywhere.
pub fn rng(seed: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(seed)
}

/// Uniform in `[0, 1)` from 53 random bits.
pub fn uniform<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// Uniform in `[lo, hi)`.
pub fn uniform_in<R: Rng + ?Sized>(rng: &mut R, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * uniform(rng)
}

/// An angle in radians wrapped to `(-pi, pi]`.
pub fn wrap(angle: f64) -> f64 {
    use core::f64::consts::{PI, TAU};
    let a = angle - TAU * (angle / TAU).round();
    if a <= -PI { a + TAU } else { a }
}

/// The time at which the straight line through `(t0, y0)` and `(t1, y1)`
/// crosses zero (`y0` and `y1` of opposite signs, or one of them zero).
///
/// ```
/// assert_eq!(swirl_tests::zero_crossing(1.0, -1.0, 2.0, 3.0), 1.25);
/// ```
pub fn zero_crossing(t0: f64, y0: f64, t1: f64, y1: f64) -> f64 {
    t0 + (t1 - t0) * y0 / (y0 - y1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_range() {
        use core::f64::consts::PI;
        for a in [-7.0, -PI, -1.0, 0.0, 1.0, PI, 7.0, 100.0] {
            let w = wrap(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            assert!((w.cos() - a.cos()).abs() < 1e-12 && (w.sin() - a.sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn seeded_rng_repeats() {
        let (mut a, mut b) = (rng(7), rng(7));
        assert_eq!(a.next_u64(), b.next_u64());
        let u = uniform(&mut a);
        assert!((0.0..1.0).contains(&u));
    }
}
