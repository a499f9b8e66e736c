//! Contact overlaps without the cancellation of the naive differences
//! (floats): the wall's `|p| - (R - r)` and a pair's `(r_i + r_j) - |p_i -
//! p_j|`.
//!
//! Rounded naively, `|p|` and `f = R - r` each carry an absolute error of
//! up to half an ulp of `R` and their difference keeps it: in `f32` at
//! `R = 23 d` that is `1e-6 d`, `1e-4` of a typical overlap of `0.01 d`
//! (a pair at `|p_i - p_j| = 2 d` keeps `2e-7 d`, `2e-5` of it). Here the
//! overlap is `(x² + y² - f²) / (|p| + f)` with every square and every
//! sum split exactly into a sum of two floats (Dekker's product, Knuth's
//! two-sum): the numerator then cancels exactly (Sterbenz: `f² <= x² + y²
//! <= 2 f²` for a touching bead) and the leftover terms are of order `u
//! f²`, summed with an error of order `u² f²`.
//!
//! Maximum error, `u` the unit roundoff (`2^-24` for `f32`, `2^-53` for
//! `f64`), `f` the free radius (wall) or the reach `r_i + r_j` (pair):
//! `|error| <= 6 u |overlap| + 8 u² f` for touching bodies (`overlap <=
//! 0.29 f`), as long as no square overflows (positions up to `1e18` in
//! `f32`; the kernel checks the plate's `(2 R / d)²` at set-up). The test
//! tables below hold it against exact arithmetic.
//!
//! No fused multiply-add: `libm::fmaf` is software where the target has no
//! FMA, and Dekker's split gives the same exact products everywhere.
//!
//! Cost: the wall form runs only for beads touching the wall, in `f32` and
//! `f64`. The pair form runs for every touching pair, in `f32` only: `f64`
//! keeps `reach - dist`, whose error (`~u`, measured `3e-13` of the force)
//! is inside its own tolerance (`1e-12`), and the step stays cheaper.

use crate::Vec2;

/// Exact `a = hi + lo`, `hi` holding the upper half of the significand.
macro_rules! split {
    ($a:expr, $split:expr) => {{
        let a = $a;
        let c = $split * a;
        let hi = c - (c - a);
        (hi, a - hi)
    }};
}

/// Exact `a² = sq + err` (Dekker).
macro_rules! square {
    ($a:expr, $split:expr) => {{
        let a = $a;
        let sq = a * a;
        let (hi, lo) = split!(a, $split);
        (sq, ((hi * hi - sq) + 2.0 * hi * lo) + lo * lo)
    }};
}

/// Exact `a + b = s + err` (Knuth's two-sum, any order of magnitude).
macro_rules! two_sum {
    ($a:expr, $b:expr) => {{
        let (a, b) = ($a, $b);
        let s = a + b;
        let t = s - a;
        (s, (a - (s - t)) + (b - t))
    }};
}

/// `(x² + y² - (plate - radius)²) / (dist + plate - radius)`: the wall
/// overlap of a bead of `radius` at `(x, y)` whose rounded distance from the
/// centre is `dist`, for one float type; `$split` is Dekker's constant
/// `2^ceil(p / 2) + 1` of its `p`-bit significand.
macro_rules! wall_overlap {
    ($name:ident, $t:ty, $split:expr) => {
        /// The wall overlap `sqrt(x² + y²) - (plate - radius)` without
        /// cancellation (see the module docs for its maximum error).
        #[inline]
        pub(crate) fn $name(x: $t, y: $t, dist: $t, radius: $t, plate: $t) -> $t {
            // plate - radius = free + free_err exactly.
            let (free, free_err) = two_sum!(plate, -radius);
            let (xx, xx_err) = square!(x, $split);
            let (yy, yy_err) = square!(y, $split);
            let (ff, ff_err) = square!(free, $split);
            let (s, s_err) = two_sum!(xx, yy);
            // (free + free_err)² = ff + ff_err + 2 free free_err + free_err².
            let tail = ((s_err + xx_err + yy_err) - ff_err) - free_err * (2.0 * free + free_err);
            ((s - ff) + tail) / (dist + (free + free_err))
        }
    };
}

wall_overlap!(wall_overlap_f32, f32, 4097.0);
wall_overlap!(wall_overlap_f64, f64, 134_217_729.0);

/// The pair overlap `(reach + reach_err) - |p_i - p_j|` without
/// cancellation (`f32`; see the module docs for its maximum error), given
/// the rounded `delta = p_i - p_j` and `dist = |delta|`. Swapping the two
/// beads negates every difference and error term exactly, so the overlap is
/// the same bits either way (Newton's third law stays exact).
#[inline]
pub(crate) fn pair_overlap_f32(
    p_i: Vec2<f32>,
    p_j: Vec2<f32>,
    delta: Vec2<f32>,
    dist: f32,
    reach: f32,
    reach_err: f32,
) -> f32 {
    const SPLIT: f32 = 4097.0;
    // p_i - p_j = delta + delta_err exactly (two-sum of p_i and -p_j).
    let err = |a: f32, b: f32, s: f32| {
        let t = s - a;
        (a - (s - t)) + (-b - t)
    };
    let (ex, ey) = (err(p_i.x, p_j.x, delta.x), err(p_i.y, p_j.y, delta.y));
    let (xx, xx_err) = square!(delta.x, SPLIT);
    let (yy, yy_err) = square!(delta.y, SPLIT);
    let (s, s_err) = two_sum!(xx, yy);
    let (rr, rr_err) = square!(reach, SPLIT);
    // |p_i - p_j|² = s + s_err + xx_err + yy_err + ex (2 dx + ex) + ey (2 dy + ey);
    // (reach + reach_err)² = rr + rr_err + reach_err (2 reach + reach_err).
    let dist_tail =
        ((s_err + xx_err) + yy_err) + (ex * (2.0 * delta.x + ex) + ey * (2.0 * delta.y + ey));
    let reach_tail = rr_err + reach_err * (2.0 * reach + reach_err);
    ((rr - s) + (reach_tail - dist_tail)) / (dist + (reach + reach_err))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The exact overlap of an `f32` case, in `f64` arithmetic: the
    /// squares of `f32` values are exact in `f64`, their sums round once
    /// (relative `2^-53`), far below the `f32` error being measured.
    fn exact_f32(x: f32, y: f32, radius: f32, plate: f32) -> f64 {
        let (x, y) = (f64::from(x), f64::from(y));
        let free = f64::from(plate) - f64::from(radius);
        let s = x * x + y * y;
        (s - free * free) / (libm::sqrt(s) + free)
    }

    /// Bound of the module docs.
    fn bound(u: f64, overlap: f64, free: f64) -> f64 {
        6.0 * u * overlap.abs() + 8.0 * u * u * free
    }

    #[test]
    fn f32_holds_its_error_bound() {
        // (plate, radius, distance beyond free as a fraction of d, angle)
        let table: [(f32, f32, f64, f64); 10] = [
            (23.0, 1.0, 1e-2, 0.3),
            (23.0, 1.0, 1e-6, 1.1),
            (23.0, 1.0, 0.2, 2.0),
            (22.999_998, 1.0, 3e-3, 0.0),
            (34.0, 1.0, 5e-3, 0.785),
            (23.0, 2.718_281_7, 1e-2, 4.0),
            (46.0, 3.333_333_3, 1e-4, 5.5),
            (23.0, 1.0, 1e-2, core::f64::consts::FRAC_PI_2),
            (1000.0, 1.0, 2e-2, 1.0),
            (23.0, 0.5, 4.0, 3.0),
        ];
        for (plate, radius, beyond, angle) in table {
            let free = f64::from(plate) - f64::from(radius);
            let r = free + beyond;
            let (x, y) = ((r * libm::cos(angle)) as f32, (r * libm::sin(angle)) as f32);
            let dist = libm::sqrtf(x * x + y * y);
            let got = f64::from(wall_overlap_f32(x, y, dist, radius, plate));
            let want = exact_f32(x, y, radius, plate);
            let u = f64::from(f32::EPSILON) / 2.0;
            let err = (got - want).abs();
            assert!(
                err <= bound(u, want, free),
                "plate {plate} radius {radius} beyond {beyond}: error {err:e} > bound"
            );
            // The naive difference, for contrast: its error is ~u R.
            let naive = f64::from(dist - (plate - radius));
            assert!((naive - want).abs() < 2.0 * u * f64::from(plate) + err);
        }
    }

    #[test]
    fn f64_is_exact_on_representable_cases() {
        // Pythagorean positions: the exact distance is an integer, and so
        // is the overlap; every intermediate is exact or exactly repaired.
        let table: [(f64, f64, f64, f64, f64); 4] = [
            (3.0, 4.0, 1.0, 5.5, 0.5),
            (20.0, 21.0, 1.0, 29.75, 0.25),
            (-119.0, 120.0, 0.5, 169.0, 0.5),
            (0.0, -23.0, 0.75, 23.5, 0.25),
        ];
        for (x, y, radius, plate, want) in table {
            let dist = libm::sqrt(x * x + y * y);
            assert_eq!(wall_overlap_f64(x, y, dist, radius, plate), want);
        }
    }

    /// `a * 2^52` as an integer (exact for the test's values: multiples of
    /// `2^-52` below 32).
    fn fixed52(a: f64) -> i128 {
        let scaled = a * 4_503_599_627_370_496.0;
        assert_eq!(
            scaled,
            libm::trunc(scaled),
            "{a} is not a multiple of 2^-52"
        );
        scaled as i128
    }

    #[test]
    fn f64_holds_its_error_bound_near_touching() {
        let u = f64::EPSILON / 2.0;
        let (plate, radius) = (23.000_000_000_000_004, 1.0);
        let free = plate - radius;
        let mut naive_worst = 0.0_f64;
        for (k, beyond) in [1e-2, 1e-5, 1e-9, 3e-3, 0.3].into_iter().enumerate() {
            let angle = 0.7 + k as f64;
            let (x, y) = (
                (free + beyond) * libm::cos(angle),
                (free + beyond) * libm::sin(angle),
            );
            let dist = libm::sqrt(x * x + y * y);
            let got = wall_overlap_f64(x, y, dist, radius, plate);
            // Exact numerator in integers scaled by 2^104, exact free too.
            let f = fixed52(plate) - fixed52(radius);
            let num = fixed52(x).pow(2) + fixed52(y).pow(2) - f * f;
            let want = (num as f64 / 2f64.powi(104)) / (dist + free);
            let err = (got - want).abs();
            assert!(
                err <= bound(u, want, free),
                "beyond {beyond}: error {err:e}"
            );
            naive_worst = naive_worst.max((dist - free - want).abs() / want);
        }
        // Without the compensation the relative error is ~u R / overlap.
        assert!(naive_worst > 1e-7, "naive {naive_worst:e}");
    }

    #[test]
    fn overflow_gives_non_finite_not_a_panic() {
        let big = 3e19_f32;
        let d = libm::sqrtf(big * big);
        assert!(!wall_overlap_f32(big, 0.0, d, 1.0, 23.0).is_finite());
    }
}
