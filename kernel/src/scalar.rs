//! The number type the step runs in.
//!
//! The step only ever uses the operations of [`Scalar`]: the four arithmetic
//! operators, comparison, [`Scalar::sqrt`] and [`Scalar::floor_index`]. No
//! trigonometry, no exponentials: those are evaluated once in `f64` at
//! set-up and converted with [`Scalar::from_f64`]. A fixed-point type can
//! therefore implement the trait without any floating-point code reaching
//! the step.
//!
//! The float implementations call [`libm`] rather than the standard library:
//! `libm` gives the same bits on every target (x86, Cortex-M, WASM), which is
//! what the kernel's determinism promise rests on.

use crate::Vec2;
use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A real number type the kernel can step in.
///
/// Implementations promise:
/// - the arithmetic operators are deterministic (same bits on every target);
/// - [`sqrt`](Scalar::sqrt) of a non-negative argument is the correctly
///   rounded (floats) or truncated (fixed-point) square root, and never
///   panics; the kernel never passes a negative argument;
/// - [`floor_index`](Scalar::floor_index) never panics, whatever the value.
///
/// ```
/// use swirl_kernel::Scalar;
/// fn hypot<S: Scalar>(x: S, y: S) -> S { (x * x + y * y).sqrt() }
/// assert_eq!(hypot(3.0_f32, 4.0), 5.0);
/// assert_eq!(hypot(3.0_f64, 4.0), 5.0);
/// ```
pub trait Scalar:
    Copy
    + Debug
    + Default
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
{
    /// Additive identity.
    const ZERO: Self;
    /// Multiplicative identity.
    const ONE: Self;
    /// Short name used in reports (`"f32"`, `"f64"`, ...).
    const NAME: &'static str;

    /// Converts a set-up constant. Floats round to nearest; out-of-range
    /// values become infinities (floats) or saturate (fixed-point).
    fn from_f64(x: f64) -> Self;
    /// Converts to `f64` for observables and output (exact for `f32`/`f64`).
    fn to_f64(self) -> f64;
    /// Square root of a non-negative value.
    fn sqrt(self) -> Self;
    /// The value's bit pattern, zero-extended, for state digests.
    fn to_bits_u64(self) -> u64;
    /// The value with the bit pattern `bits`, the inverse of
    /// [`to_bits_u64`](Scalar::to_bits_u64) (extra high bits are dropped),
    /// for restoring snapshots.
    fn from_bits_u64(bits: u64) -> Self;
    /// `false` for NaN and infinities; for fixed-point, `false` at the
    /// saturated extremes (`MIN`, `MAX`), which stand for overflow.
    fn is_finite(self) -> bool;
    /// `floor(self)` as a cell index clamped into `0..len` (`len >= 1`);
    /// NaN maps to `0`. Never panics.
    fn floor_index(self, len: usize) -> usize;

    /// The smaller of two values (the first if they compare equal or
    /// unordered).
    #[inline]
    fn min(self, other: Self) -> Self {
        if other < self { other } else { self }
    }
    /// The larger of two values (the first if they compare equal or
    /// unordered).
    #[inline]
    fn max(self, other: Self) -> Self {
        if other > self { other } else { self }
    }
    /// Absolute value.
    #[inline]
    fn abs(self) -> Self {
        if self < Self::ZERO { -self } else { self }
    }
    /// `|self| <= bound` for `bound >= 0`; `false` for NaN. Fixed point
    /// overrides it with two comparisons against `±bound` (no absolute
    /// value).
    #[inline]
    fn within(self, bound: Self) -> bool {
        self.abs() <= bound
    }
    /// Length `sqrt(x² + y²)` of the vector `(x, y)`. The default squares
    /// directly (what floats want: no extra rounding); fixed point
    /// overrides it to scale by the larger component first, because the
    /// square of a small fixed-point number keeps few significant bits.
    #[inline]
    fn hypot(x: Self, y: Self) -> Self {
        (x * x + y * y).sqrt()
    }
    /// Overlap `sqrt(x² + y²) - (plate - radius)` of a bead of `radius` at
    /// `(x, y)` with the wall of radius `plate`, given `dist`, the rounded
    /// `sqrt(x² + y²)`. The default subtracts, `dist - (plate - radius)`
    /// (exact in fixed point up to `dist`'s own truncation); the floats
    /// override it with a compensated form whose error is a few units of
    /// roundoff of the overlap itself rather than of `plate` (see
    /// `overlap.rs`).
    #[inline]
    fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self {
        let _ = (x, y);
        dist - (plate - radius)
    }
    /// Overlap `(reach + reach_err) - |p_i - p_j|` of two beads, given the
    /// rounded `delta = p_i - p_j` and `dist = |delta|`; `reach_err` is the
    /// rounding error of the contact distance `reach = r_i + r_j` (see
    /// [`Reach`](crate::contact::Reach)). Must give the same bits with the
    /// beads swapped. The default is `reach - dist`; `f32` overrides it
    /// with a compensated form (see `overlap.rs`).
    #[inline]
    fn pair_overlap(
        p_i: Vec2<Self>,
        p_j: Vec2<Self>,
        delta: Vec2<Self>,
        dist: Self,
        reach: Self,
        reach_err: Self,
    ) -> Self {
        let _ = (p_i, p_j, delta, reach_err);
        reach - dist
    }
    /// `self / 2`, rounded as `self * 0.5` rounds (exact in floats; ties to
    /// even in fixed point, which overrides it to shift the bits instead of
    /// multiplying). Used by the half kicks.
    fn half(self) -> Self;
    /// A velocity after a half kick, `v + (f inv_mass + g) / 2` per
    /// component (scaled units: `f` the contact force, `inv_mass` the
    /// bead's inverse mass, `g` the drive's acceleration). The default
    /// rounds every operation as the operators do; fixed point overrides it
    /// with a path of the same bits that skips the saturation tests when
    /// every input is small, and the product for the unit mass (`x * 1 =
    /// x` in floats too, so they just multiply).
    #[inline(always)]
    fn kicked(v: Vec2<Self>, f: Vec2<Self>, inv_mass: Self, g: Vec2<Self>) -> Vec2<Self> {
        let a = f.scale(inv_mass) + g;
        v + Vec2::new(a.x.half(), a.y.half())
    }
    /// The first half kick and drift of every bead `k` at once, where the
    /// type has a faster way than bead by bead: `vel[k] = kicked(vel[k],
    /// force[k], inv_mass[species[k] % MAX_SPECIES], g)`, then `pos[k] +=
    /// vel[k]`, returning the largest `|v_x|` or `|v_y|` after the kicks
    /// (zero for no beads), the same bits as that loop; `None` (the
    /// default) when it has none, with nothing changed. `unit` tells that
    /// every bead is of species 0 with inverse mass one. Fixed point checks
    /// first that every input is small enough that no operation can
    /// saturate, then kicks in plain integer arithmetic.
    #[inline]
    fn kick_and_drift_all(
        pos: &mut [Vec2<Self>],
        vel: &mut [Vec2<Self>],
        force: &[Vec2<Self>],
        species: &[u8],
        inv_mass: &[Self; crate::MAX_SPECIES],
        g: Vec2<Self>,
        unit: bool,
    ) -> Option<Self> {
        let _ = (pos, vel, force, species, inv_mass, g, unit);
        None
    }
    /// The second half kick of every bead at once, as
    /// [`kick_and_drift_all`](Scalar::kick_and_drift_all) without the
    /// drift: `Some(true)` if every velocity component ends within `limit`
    /// in magnitude; `None` (the default) with nothing changed.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn kick_all_within(
        vel: &mut [Vec2<Self>],
        force: &[Vec2<Self>],
        species: &[u8],
        inv_mass: &[Self; crate::MAX_SPECIES],
        g: Vec2<Self>,
        limit: Self,
        unit: bool,
    ) -> Option<bool> {
        let _ = (vel, force, species, inv_mass, g, limit, unit);
        None
    }
    /// Preselection of a pair for [`bead_bead`](crate::contact::bead_bead):
    /// `false` only where its own test `(p_i - p_j).norm2() < reach * reach`
    /// (rounded as this type rounds) is false too, so a rejected pair never
    /// touches. The default is that very test; fixed point overrides it with
    /// exact integer arithmetic, which skips the saturation checks of every
    /// operation.
    #[inline]
    fn may_touch(p_i: Vec2<Self>, p_j: Vec2<Self>, reach: Self) -> bool {
        (p_i - p_j).norm2() < reach * reach
    }
    /// Preselection of a bead of `radius` at `p` for
    /// [`bead_wall`](crate::contact::bead_wall) with a plate of radius
    /// `plate`: `false` only where its own test (`|p|² > (plate - radius)²`
    /// and `plate >= radius`, rounded as this type rounds) is false too. The
    /// default is that very test; fixed point overrides it as
    /// [`may_touch`](Scalar::may_touch).
    #[inline]
    fn may_touch_wall(p: Vec2<Self>, radius: Self, plate: Self) -> bool {
        let free = plate - radius;
        p.norm2() > free * free && free >= Self::ZERO
    }
}

/// `floor(x)` clamped into `0..len`: below 1 (negatives and NaN too) maps to
/// 0; above, the truncating `as i32` cast equals `floor` for positive values
/// and saturates for huge ones, and `min` keeps the result in range. (No
/// `libm::floor`: its software rounding cost 10 % of the step.)
macro_rules! clamp_index {
    ($x:expr, $len:expr) => {{
        let x = $x;
        if x >= 1.0 {
            (x as i32 as usize).min($len.saturating_sub(1))
        } else {
            0
        }
    }};
}

impl Scalar for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const NAME: &'static str = "f64";

    #[inline]
    fn half(self) -> Self {
        self * 0.5
    }
    /// Clears the sign bit (one instruction, no branch): the same value as
    /// the default for every number; `-0.0` and NaN come out positive.
    #[inline]
    fn abs(self) -> Self {
        libm::fabs(self)
    }

    #[inline]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrt(self)
    }
    #[inline]
    fn to_bits_u64(self) -> u64 {
        self.to_bits()
    }
    #[inline]
    fn from_bits_u64(bits: u64) -> Self {
        f64::from_bits(bits)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline]
    fn floor_index(self, len: usize) -> usize {
        clamp_index!(self, len)
    }
    #[inline]
    fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self {
        crate::overlap::wall_overlap_f64(x, y, dist, radius, plate)
    }
}

impl Scalar for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const NAME: &'static str = "f32";

    #[inline]
    fn half(self) -> Self {
        self * 0.5
    }
    /// Clears the sign bit, as for `f64`.
    #[inline]
    fn abs(self) -> Self {
        libm::fabsf(self)
    }

    #[inline]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn sqrt(self) -> Self {
        libm::sqrtf(self)
    }
    #[inline]
    fn to_bits_u64(self) -> u64 {
        u64::from(self.to_bits())
    }
    #[inline]
    fn from_bits_u64(bits: u64) -> Self {
        f32::from_bits(bits as u32)
    }
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline]
    fn floor_index(self, len: usize) -> usize {
        clamp_index!(self, len)
    }
    #[inline]
    fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self {
        crate::overlap::wall_overlap_f32(x, y, dist, radius, plate)
    }
    #[inline]
    fn pair_overlap(
        p_i: Vec2<Self>,
        p_j: Vec2<Self>,
        delta: Vec2<Self>,
        dist: Self,
        reach: Self,
        reach_err: Self,
    ) -> Self {
        crate::overlap::pair_overlap_f32(p_i, p_j, delta, dist, reach, reach_err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_index_clamps_and_never_panics() {
        let cases: [(f64, usize, usize); 9] = [
            (-3.5, 4, 0),
            (0.0, 4, 0),
            (0.999, 4, 0),
            (1.0, 4, 1),
            (3.999, 4, 3),
            (4.0, 4, 3),
            (1e300, 4, 3),
            (f64::NAN, 4, 0),
            (f64::INFINITY, 1, 0),
        ];
        for (x, len, want) in cases {
            assert_eq!(x.floor_index(len), want, "f64 {x}");
            assert_eq!((x as f32).floor_index(len), want, "f32 {x}");
        }
        assert_eq!(2.0_f64.floor_index(0), 0);
    }

    #[test]
    fn sqrt_is_correctly_rounded() {
        assert_eq!(Scalar::sqrt(2.0_f64), core::f64::consts::SQRT_2);
        assert_eq!(Scalar::sqrt(2.0_f32), core::f32::consts::SQRT_2);
        assert_eq!(Scalar::sqrt(0.0_f64), 0.0);
    }

    #[test]
    fn min_max_abs() {
        assert_eq!(Scalar::min(1.0_f32, 2.0), 1.0);
        assert_eq!(Scalar::max(1.0_f64, 2.0), 2.0);
        assert_eq!(Scalar::abs(-1.5_f64), 1.5);
    }
}
