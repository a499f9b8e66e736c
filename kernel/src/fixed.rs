//! Fixed-point scalars (feature `fixed`): [`Fx`] wraps a 64-bit type of the
//! [`fixed`] crate and implements [`Scalar`] with saturating arithmetic.
//!
//! The `fixed` operators panic on overflow when debug assertions are on and
//! wrap silently when they are off; [`Fx`] calls only their explicit
//! `saturating_*`/`checked_*` methods and computes products itself on
//! `i128`, rounded to nearest (ties to even) and saturated, so no operation
//! can panic or wrap.
//! The two extreme bit patterns `MIN` and `MAX` play the part of the float
//! infinities:
//! - an operation whose exact result does not fit returns `MIN` or `MAX`;
//! - an operation with a saturated operand returns a saturated result
//!   (sticky, like infinity and NaN; even `MAX * 0` stays `MAX`), so a
//!   saturation anywhere in a force reaches the positions and velocities;
//! - [`Scalar::is_finite`] is `false` for both, which the step reports as
//!   [`StepError::NonFinite`](crate::StepError::NonFinite).
//!
//! Division by zero saturates (sign of the dividend; `0 / 0` gives `MAX`).
//! The square root of a negative number is `0` (the kernel never asks for
//! one: its arguments are sums of squares). [`Scalar::floor_index`] works on
//! the bits. Every result is a pure integer function of the operands' bits.
//! Only [`Scalar::from_f64`] and [`Scalar::to_f64`] convert from and to
//! floating point, and the step calls neither. Where `f64` is in hardware
//! (x86 with SSE2, AArch64), square roots and quotients start from an `f64`
//! estimate that exact integer steps correct to the same integer
//! (`exact`); elsewhere that code is compiled out, so on a target without
//! an FPU the step pulls in no soft-float routine
//! (`ports/check-no-float.py`).
//!
//! Formats (see `docs/fixed-point.md` for the error analysis):
//! - [`Fixed`] = [`Q16_48`] = `Fx<I16F48>`: 15 integer bits and 48 fraction
//!   bits; the default. Squared distances must stay below `2^15`:
//!   `World::new` refuses a plate with `(2 R / d)² >= 2^15` (`R > 90 d`).
//! - [`Q32_32`] = `Fx<I32F32>`: 31 integer bits and 32 fraction bits.

use crate::{Scalar, Vec2};
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};
use fixed::types::{I16F48, I32F32};

mod exact;
mod kick;

/// A fixed-point number with saturating, never-panicking arithmetic. `F` is
/// a 64-bit signed type of the [`fixed`] crate; [`Scalar`] is implemented
/// for [`I16F48`] ([`Fixed`], the default) and [`I32F32`].
///
/// Products round to nearest (ties to even), quotients and square roots
/// truncate. `MIN` and `MAX` stand for overflow: every result that does not
/// fit saturates, every operation on a saturated value stays saturated, and
/// [`Scalar::is_finite`] is `false` there, so the step reports it as
/// [`StepError::NonFinite`](crate::StepError::NonFinite). Division by zero
/// saturates; the square root of a negative value is 0. The error analysis
/// behind the formats is in `docs/fixed-point.md`.
///
/// ```
/// use swirl_kernel::{Fixed, Scalar};
/// let x = Fixed::from_f64(2.25);
/// assert_eq!(x.sqrt().to_f64(), 1.5);
/// let big = Fixed::from_f64(1e9); // beyond I16F48's range: saturates
/// assert!(!big.is_finite());
/// assert!(!(big - big).is_finite()); // saturation is sticky
/// assert!(!(Fixed::ONE / Fixed::ZERO).is_finite()); // no panic
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Fx<F>(pub F);

/// The default fixed-point scalar: [`Q16_48`].
pub type Fixed = Q16_48;
/// `Fx<I16F48>`: range `±2^15`, resolution `2^-48`.
pub type Q16_48 = Fx<I16F48>;
/// `Fx<I32F32>`: range `±2^31`, resolution `2^-32`.
pub type Q32_32 = Fx<I32F32>;

/// `|d| < r` for `1 <= r <= 2^63`, as one unsigned comparison: `d + r - 1`
/// (wrapping) lies in `[0, 2r - 2]` exactly then, since it moves by less
/// than `2^64` as `d` runs over `i64`.
#[inline(always)]
fn abs_below(d: i64, r: u64) -> bool {
    (d as u64).wrapping_add(r).wrapping_sub(1) < (r << 1).wrapping_sub(1)
}

macro_rules! fixed_scalar {
    ($F:ty, $name:literal) => {
        impl Fx<$F> {
            /// `true` at the saturated extremes `MIN` and `MAX`: exactly
            /// the two bit patterns whose successor (wrapping) is `MIN` or
            /// `MIN + 1`, one test instead of two.
            #[inline]
            fn is_saturated(self) -> bool {
                (self.0.to_bits() as u64).wrapping_add(1) & !1 == 1 << 63
            }

            /// `true` when either operand is saturated.
            #[inline]
            fn either_saturated(self, o: Self) -> bool {
                self.is_saturated() | o.is_saturated()
            }

            /// `true` when both bit patterns lie in `[-2^62, 2^62)` (the two
            /// top bits of each are equal): neither is saturated, and their
            /// sum or difference fits `i64` exactly.
            #[inline]
            fn both_quarter_range(a: Self, b: Self) -> bool {
                let spread = |x: Self| {
                    let bits = x.0.to_bits();
                    bits ^ (bits << 1)
                };
                (spread(a) | spread(b)) >= 0
            }

            /// [`Add`] where an operand is saturated or the sum overflows
            /// (out of line: the step never gets here).
            #[cold]
            #[inline(never)]
            fn add_saturated(self, o: Self) -> Self {
                if self.is_saturated() {
                    self
                } else if o.is_saturated() {
                    o
                } else {
                    Fx(self.0.saturating_add(o.0))
                }
            }

            /// [`Sub`] where an operand is saturated or the difference
            /// overflows.
            #[cold]
            #[inline(never)]
            fn sub_saturated(self, o: Self) -> Self {
                if self.is_saturated() {
                    self
                } else if o.is_saturated() {
                    -o
                } else {
                    Fx(self.0.saturating_sub(o.0))
                }
            }

            /// The saturated value of the given sign.
            #[inline]
            fn saturated(negative: bool) -> Self {
                Fx(if negative { <$F>::MIN } else { <$F>::MAX })
            }

            /// The saturated value with the sign of the product or quotient
            /// of `self` and `o` (zero counts as positive).
            #[inline]
            fn saturated_like(self, o: Self) -> Self {
                Self::saturated(self.0.is_negative() != o.0.is_negative())
            }
        }

        impl Add for Fx<$F> {
            type Output = Self;
            /// Exact when it fits and neither operand is saturated; else
            /// saturated (sticky). The common case costs one test: both
            /// operands in `[-2^62, 2^62)` bits, so neither is `MIN`/`MAX`
            /// and the sum cannot overflow.
            #[inline]
            fn add(self, o: Self) -> Self {
                if Self::both_quarter_range(self, o) {
                    return Fx(<$F>::from_bits(
                        self.0.to_bits().wrapping_add(o.0.to_bits()),
                    ));
                }
                match self.0.checked_add(o.0) {
                    Some(sum) if !self.either_saturated(o) => Fx(sum),
                    _ => self.add_saturated(o),
                }
            }
        }

        impl Sub for Fx<$F> {
            type Output = Self;
            /// As [`Add`]: exact, or saturated, one test in the common case.
            #[inline]
            fn sub(self, o: Self) -> Self {
                if Self::both_quarter_range(self, o) {
                    return Fx(<$F>::from_bits(
                        self.0.to_bits().wrapping_sub(o.0.to_bits()),
                    ));
                }
                match self.0.checked_sub(o.0) {
                    Some(diff) if !self.either_saturated(o) => Fx(diff),
                    _ => self.sub_saturated(o),
                }
            }
        }

        impl Neg for Fx<$F> {
            type Output = Self;
            #[inline]
            fn neg(self) -> Self {
                if self.is_saturated() {
                    Self::saturated(!self.0.is_negative())
                } else {
                    Fx(self.0.saturating_neg())
                }
            }
        }

        impl Mul for Fx<$F> {
            type Output = Self;
            /// Rounds to nearest, ties to even, saturating. `fixed`'s own
            /// product truncates towards `-inf`, and rounding ties up would
            /// bias every `x * 0.5` with an odd last bit: both shift each
            /// kick the same way, which acts on the beads like a tilt of
            /// the plate (docs/fixed-point.md).
            #[inline]
            fn mul(self, o: Self) -> Self {
                if self.either_saturated(o) {
                    return self.saturated_like(o);
                }
                const FRAC: u32 = <$F>::FRAC_NBITS;
                const HALF: i128 = 1 << (FRAC - 1);
                let exact = i128::from(self.0.to_bits()) * i128::from(o.0.to_bits());
                // Floor of (exact + HALF - 1 + odd) / 2^FRAC, `odd` the last
                // bit of the truncated quotient: a tie rounds to even.
                let odd = (exact >> FRAC) & 1;
                let rounded = (exact + HALF - 1 + odd) >> FRAC;
                match i64::try_from(rounded) {
                    Ok(bits) => Fx(<$F>::from_bits(bits)),
                    Err(_) => self.saturated_like(o),
                }
            }
        }

        impl Div for Fx<$F> {
            type Output = Self;
            /// Rounds towards zero; division by zero saturates.
            #[inline]
            fn div(self, o: Self) -> Self {
                if self.either_saturated(o) {
                    return self.saturated_like(o);
                }
                // Neither is MIN, so both magnitudes are below 2^63.
                let (a, b) = (self.0.to_bits(), o.0.to_bits());
                let small =
                    exact::small_quotient(a.unsigned_abs(), b.unsigned_abs(), <$F>::FRAC_NBITS);
                if let Some(q) = small {
                    // q < 2^53: the truncated quotient fits the type.
                    let q = q as i64;
                    return Fx(<$F>::from_bits(if (a < 0) != (b < 0) { -q } else { q }));
                }
                match self.0.checked_div(o.0) {
                    Some(q) => Fx(q),
                    None => self.saturated_like(o),
                }
            }
        }

        impl AddAssign for Fx<$F> {
            #[inline]
            fn add_assign(&mut self, o: Self) {
                *self = *self + o;
            }
        }

        impl SubAssign for Fx<$F> {
            #[inline]
            fn sub_assign(&mut self, o: Self) {
                *self = *self - o;
            }
        }

        impl Scalar for Fx<$F> {
            const ZERO: Self = Fx(<$F>::ZERO);
            const ONE: Self = Fx(<$F>::ONE);
            const NAME: &'static str = $name;

            /// Rounds to nearest; NaN and out-of-range values saturate.
            #[inline]
            fn from_f64(x: f64) -> Self {
                // `checked_from_num` has no panic path (`saturating_from_num`
                // keeps one for NaN): `ports/panic-check`.
                match <$F>::checked_from_num(x) {
                    Some(v) => Fx(v),
                    None => Self::saturated(x < 0.0),
                }
            }
            #[inline]
            fn to_f64(self) -> f64 {
                self.0.to_num::<f64>()
            }
            /// Truncated square root; `0` for negative arguments, `MAX` for
            /// a saturated one.
            #[inline]
            fn sqrt(self) -> Self {
                if self.is_saturated() {
                    Self::saturated(false)
                } else if self.0 <= <$F>::ZERO {
                    Self::ZERO
                } else {
                    // The root of `bits / 2^F` is `isqrt(bits 2^F) / 2^F`,
                    // truncated: `core`'s exact integer root, branch-light
                    // (the `fixed` crate's own root runs a digit loop, the
                    // step's most expensive operation). `bits 2^F < 2^(63+F)`
                    // fits `u128`, and its root `< 2^((63+F)/2)` fits `i64`.
                    let bits = self.0.to_bits().unsigned_abs();
                    let root = exact::scaled_root(bits, <$F>::FRAC_NBITS);
                    match i64::try_from(root) {
                        Ok(r) => Fx(<$F>::from_bits(r)),
                        Err(_) => Self::saturated(false),
                    }
                }
            }
            #[inline]
            fn to_bits_u64(self) -> u64 {
                self.0.to_bits() as u64
            }
            #[inline]
            fn from_bits_u64(bits: u64) -> Self {
                Fx(<$F>::from_bits(bits as i64))
            }
            #[inline]
            fn is_finite(self) -> bool {
                !self.is_saturated()
            }
            /// Scales by the larger component `m` first: `m sqrt(u² + v²)`
            /// with `u, v <= 1`, so a slow tangential speed keeps its
            /// significant bits (squaring 1e-6 d per step directly would
            /// leave I16F48 about 3e-3 relative precision).
            #[inline]
            fn hypot(x: Self, y: Self) -> Self {
                let (ax, ay) = (Scalar::abs(x), Scalar::abs(y));
                let m = Scalar::max(ax, ay);
                if m <= Self::ZERO {
                    return Self::ZERO;
                }
                let (u, v) = (ax / m, ay / m);
                m * (u * u + v * v).sqrt()
            }
            /// `|self|` on the bits, branch-free: `saturating_abs` maps
            /// `MIN` to `MAX` and keeps `MAX`, as the sticky negation does.
            #[inline]
            fn abs(self) -> Self {
                Fx(self.0.saturating_abs())
            }
            /// `-bound <= self <= bound`: the same answer as the default for
            /// a non-saturated `bound >= 0` (`|MIN| = MAX` fails both).
            #[inline]
            fn within(self, bound: Self) -> bool {
                (-bound <= self) & (self <= bound)
            }
            /// Shifts the bits, rounding ties to even: the same bits as
            /// `self * 0.5` (a saturated value stays saturated).
            #[inline]
            fn half(self) -> Self {
                if self.is_saturated() {
                    return self;
                }
                let b = self.0.to_bits();
                // b < MAX here, so b + 1 cannot overflow.
                Fx(<$F>::from_bits((b + ((b >> 1) & 1)) >> 1))
            }
            /// The default's bits without its tests when the unit mass
            /// (`f * 1 = f`) meets inputs in `[-2^61, 2^61)` bits: then no
            /// input is saturated, `f + g` fits `[-2^62, 2^62)`, its half
            /// `[-2^61, 2^61)` and `v` plus that half fits `i64`.
            #[inline(always)]
            fn kicked(v: Vec2<Self>, f: Vec2<Self>, inv_mass: Self, g: Vec2<Self>) -> Vec2<Self> {
                const OFFSET: u64 = 1 << 61;
                let lifted = |x: Self| (x.0.to_bits() as u64).wrapping_add(OFFSET);
                let small = lifted(v.x)
                    | lifted(v.y)
                    | lifted(f.x)
                    | lifted(f.y)
                    | lifted(g.x)
                    | lifted(g.y);
                if inv_mass != Self::ONE || small >= 2 * OFFSET {
                    let a = f.scale(inv_mass) + g;
                    return v + Vec2::new(a.x.half(), a.y.half());
                }
                let component = |v: Self, f: Self, g: Self| {
                    // No sum here can wrap (the ranges above).
                    let a = f.0.to_bits().wrapping_add(g.0.to_bits());
                    // Halved with ties to even, as `half`.
                    let half = a.wrapping_add((a >> 1) & 1) >> 1;
                    Fx(<$F>::from_bits(v.0.to_bits().wrapping_add(half)))
                };
                Vec2::new(component(v.x, f.x, g.x), component(v.y, f.y, g.y))
            }
            /// Plain integer kicks where no operation can saturate (see
            /// `fixed/kick.rs`).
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
                kick::and_drift(pos, vel, force, species, inv_mass, g, unit)
            }
            /// As [`kick_and_drift_all`](Scalar::kick_and_drift_all).
            #[inline]
            fn kick_all_within(
                vel: &mut [Vec2<Self>],
                force: &[Vec2<Self>],
                species: &[u8],
                inv_mass: &[Self; crate::MAX_SPECIES],
                g: Vec2<Self>,
                limit: Self,
                unit: bool,
            ) -> Option<bool> {
                kick::within(vel, force, species, inv_mass, g, limit, unit)
            }
            /// Exact integer arithmetic on the bits, no saturation checks:
            /// rejects when `|dx| >= |reach|` or `|dy| >= |reach|` (then the
            /// rounded `dx²` alone is at least the rounded `reach²`), else
            /// when `dx² + dy² >= reach² + 2 ulp` exactly: the rounded test
            /// adds two products each rounded by at most half an ulp and
            /// compares with a third, so it cannot pass there either.
            #[inline]
            fn may_touch(p_i: Vec2<Self>, p_j: Vec2<Self>, reach: Self) -> bool {
                // Wrapping: a difference that overflows wraps to some value;
                // if that one passes, the rounded test (where the difference
                // saturates) rejects the pair, so only rejections need to be
                // exact, and a difference that fits is exact.
                let diff = |a: Self, b: Self| a.0.to_bits().wrapping_sub(b.0.to_bits());
                let (dx, dy) = (diff(p_i.x, p_j.x), diff(p_i.y, p_j.y));
                let r = reach.0.to_bits().unsigned_abs();
                if !(abs_below(dx, r) && abs_below(dy, r)) {
                    return false;
                }
                let (ax, ay) = (dx.unsigned_abs(), dy.unsigned_abs());
                // ax, ay < r <= 2^63: each square < 2^126, no overflow.
                let sq = |a: u64| u128::from(a) * u128::from(a);
                sq(ax) + sq(ay) < sq(r) + (1u128 << (<$F>::FRAC_NBITS + 1))
            }
            /// Exact integer arithmetic on the bits, as
            /// [`may_touch`](Scalar::may_touch): rejects when `plate <
            /// radius` or `x² + y² <= (plate - radius)² - 2 ulp` exactly
            /// (the rounded `|p|²` is then at least one ulp below the rounded
            /// square of the free radius).
            #[inline]
            fn may_touch_wall(p: Vec2<Self>, radius: Self, plate: Self) -> bool {
                let free = i128::from(plate.0.to_bits()) - i128::from(radius.0.to_bits());
                let Ok(free) = u64::try_from(free) else {
                    return false;
                };
                let sq = |a: u64| u128::from(a) * u128::from(a);
                // Each square < 2^128; the two position squares <= 2^126 each.
                let d2 = sq(p.x.0.to_bits().unsigned_abs()) + sq(p.y.0.to_bits().unsigned_abs());
                d2 > sq(free).saturating_sub(1u128 << (<$F>::FRAC_NBITS + 1))
            }
            #[inline]
            fn floor_index(self, len: usize) -> usize {
                // Arithmetic shift: the integer part, rounded towards -inf.
                let floor = self.0.to_bits() >> <$F>::FRAC_NBITS;
                if floor <= 0 {
                    0
                } else {
                    usize::try_from(floor)
                        .unwrap_or(usize::MAX)
                        .min(len.saturating_sub(1))
                }
            }
        }
    };
}

fixed_scalar!(I16F48, "I16F48");
fixed_scalar!(I32F32, "I32F32");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_is_sticky_and_detected() {
        let max = Q16_48::from_f64(1e300);
        let min = Q16_48::from_f64(-1e300);
        let one = Q16_48::ONE;
        assert!(!max.is_finite() && !min.is_finite());
        assert!(Q16_48::from_f64(32767.0).is_finite());
        assert!(!Q16_48::from_f64(f64::NAN).is_finite());
        // Overflow of a finite operation saturates.
        let big = Q16_48::from_f64(30000.0);
        assert_eq!(big + big, max);
        assert_eq!(-big - big, min);
        assert_eq!(big * big, max);
        assert_eq!(big * -big, min);
        // Sticky: no operation brings a saturated value back.
        assert_eq!(max - one, max);
        assert_eq!(one - max, min);
        assert_eq!(min + max, min);
        assert_eq!(max * Q16_48::ZERO, max);
        assert_eq!(-max, min);
        assert_eq!(-min, max);
        assert_eq!(Scalar::abs(min), max);
        assert_eq!(Scalar::abs(max), max);
        assert_eq!(one / max, max);
        assert_eq!(max.sqrt(), max);
    }

    #[test]
    fn products_round_to_nearest_ties_to_even() {
        let q = |bits: i64| Fx(I32F32::from_bits(bits));
        let half = Q32_32::from_f64(0.5);
        // x * 0.5 with an odd last bit is a tie: to even, both signs.
        assert_eq!(q(3) * half, q(2));
        assert_eq!(q(5) * half, q(2));
        assert_eq!(q(7) * half, q(4));
        assert_eq!(q(-3) * half, q(-2));
        assert_eq!(q(-5) * half, q(-2));
        // Not a tie: nearest. 3 * 0.75 = 2.25 ulp -> 2; 3 * 0.875 = 2.625 -> 3.
        assert_eq!(q(3) * Q32_32::from_f64(0.75), q(2));
        assert_eq!(q(3) * Q32_32::from_f64(0.875), q(3));
        assert_eq!(q(-3) * Q32_32::from_f64(0.875), q(-3));
        // Unbiased over all last bits: the sum of x * 0.5 for x = -8..8 is exact.
        let sum: i64 = (-8..8).map(|b| (q(b) * half).0.to_bits()).sum();
        assert_eq!(sum, -4);
    }

    #[test]
    fn division_by_zero_saturates() {
        let z = Q32_32::ZERO;
        assert_eq!(Q32_32::ONE / z, Fx(I32F32::MAX));
        assert_eq!(-Q32_32::ONE / z, Fx(I32F32::MIN));
        assert_eq!(z / z, Fx(I32F32::MAX));
        assert!(!(Q16_48::ONE / Q16_48::ZERO).is_finite());
        let tiny = Fx(I16F48::from_bits(1));
        assert_eq!(Q16_48::from_f64(1000.0) / tiny, Fx(I16F48::MAX));
    }

    #[test]
    fn sqrt_never_panics() {
        assert_eq!(Q16_48::from_f64(-4.0).sqrt(), Q16_48::ZERO);
        assert_eq!(Q16_48::from_f64(6.25).sqrt().to_f64(), 2.5);
        // Truncated: with raw bits b, b^2 <= 2 * 2^64 < (b + 1)^2.
        let b = u128::from(Q32_32::from_f64(2.0).sqrt().to_bits_u64());
        assert!(b * b <= 2 << 64 && (b + 1) * (b + 1) > 2 << 64, "{b}");
        // The smallest positive value has a positive root (no 0 / 0 later).
        assert!(Fx(I16F48::from_bits(1)).sqrt() > Q16_48::ZERO);
        let top = Fx(I16F48::from_bits(i64::MAX - 1));
        assert!(top.sqrt().is_finite());
    }

    #[test]
    fn floor_index_clamps() {
        let cases: [(f64, usize, usize); 8] = [
            (-3.5, 4, 0),
            (-0.25, 4, 0),
            (0.999, 4, 0),
            (1.0, 4, 1),
            (3.999, 4, 3),
            (4.0, 4, 3),
            (1e300, 4, 3),
            (2.0, 0, 0),
        ];
        for (x, len, want) in cases {
            assert_eq!(Q16_48::from_f64(x).floor_index(len), want, "I16F48 {x}");
            assert_eq!(Q32_32::from_f64(x).floor_index(len), want, "I32F32 {x}");
        }
    }

    #[test]
    fn conversions_round_trip_and_bits_are_raw() {
        assert_eq!(Q16_48::from_f64(0.5).to_bits_u64(), 1 << 47);
        assert_eq!(Q32_32::from_f64(-1.0).to_bits_u64(), (-(1i64 << 32)) as u64);
        assert_eq!(Q32_32::from_f64(1.25).to_f64(), 1.25);
        assert_eq!(Q16_48::NAME, "I16F48");
        assert_eq!(Scalar::abs(Q16_48::from_f64(-2.0)).to_f64(), 2.0);
    }

    /// A small deterministic generator of raw bits.
    fn lcg(state: &mut u64) -> u64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *state
    }

    #[test]
    fn sums_take_the_fast_path_only_where_it_is_exact() {
        // The fast path must give the bits of the checked formulation for
        // every pair: straddle its range limit, the saturated patterns and
        // overflow, and add random pairs.
        let edges: [i64; 16] = [
            0,
            1,
            -1,
            (1 << 61) + 7,
            (1 << 62) - 1,
            1 << 62,
            (1 << 62) + 1,
            -(1 << 62),
            -(1 << 62) - 1,
            -(1 << 62) + 1,
            i64::MAX,
            i64::MAX - 1,
            i64::MIN,
            i64::MIN + 1,
            i64::MAX / 3,
            i64::MIN / 3,
        ];
        let mut state = 7;
        let values: [i64; 2000] = core::array::from_fn(|k| match edges.get(k) {
            Some(&e) => e,
            None => lcg(&mut state) as i64 >> (lcg(&mut state) % 64),
        });
        let mut fast = 0;
        for &a in &values {
            for &b in values.iter().step_by(37).chain(&edges) {
                let (x, y) = (Fx(I16F48::from_bits(a)), Fx(I16F48::from_bits(b)));
                let sum = match x.0.checked_add(y.0) {
                    Some(s) if !x.either_saturated(y) => Fx(s),
                    _ => x.add_saturated(y),
                };
                let diff = match x.0.checked_sub(y.0) {
                    Some(d) if !x.either_saturated(y) => Fx(d),
                    _ => x.sub_saturated(y),
                };
                assert_eq!(x + y, sum, "{a} + {b}");
                assert_eq!(x - y, diff, "{a} - {b}");
                fast += usize::from(Q16_48::both_quarter_range(x, y));
                let (x, y) = (Fx(I32F32::from_bits(a)), Fx(I32F32::from_bits(b)));
                assert_eq!(
                    (x + y).0.to_bits(),
                    (Fx(I16F48::from_bits(a)) + Fx(I16F48::from_bits(b)))
                        .0
                        .to_bits()
                );
                assert_eq!(
                    (x - y).0.to_bits(),
                    (Fx(I16F48::from_bits(a)) - Fx(I16F48::from_bits(b)))
                        .0
                        .to_bits()
                );
            }
        }
        // Both paths were taken.
        assert!(fast > 1000 && fast < values.len() * (values.len() / 37 + 17));
    }

    #[test]
    fn kicks_take_the_fast_path_only_where_it_is_exact() {
        // The operators' formulation, which the fast path must reproduce.
        fn reference<F>(v: Vec2<Fx<F>>, f: Vec2<Fx<F>>, inv: Fx<F>, g: Vec2<Fx<F>>) -> Vec2<Fx<F>>
        where
            Fx<F>: Scalar,
        {
            let a = f.scale(inv) + g;
            v + Vec2::new(a.x.half(), a.y.half())
        }
        let edges: [i64; 14] = [
            0,
            1,
            -1,
            3,
            (1 << 61) - 1,
            1 << 61,
            -(1 << 61),
            -(1 << 61) - 1,
            i64::MAX,
            i64::MIN,
            i64::MAX - 1,
            (1 << 62) + 5,
            (1 << 62) - (1 << 59),
            -(1 << 62) + (1 << 59),
        ];
        // Every combination of the edges in one component.
        for &a in &edges {
            for &b in &edges {
                for &c in &edges {
                    let q = |x: i64| Fx(I16F48::from_bits(x));
                    let (v, f, g) = (
                        Vec2::new(q(a), q(0)),
                        Vec2::new(q(b), q(1)),
                        Vec2::new(q(c), q(-1)),
                    );
                    let one = Q16_48::ONE;
                    assert_eq!(
                        Q16_48::kicked(v, f, one, g),
                        reference(v, f, one, g),
                        "{a} {b} {c}"
                    );
                }
            }
        }
        let mut state = 11;
        let mut pick = |k: u64| match edges.get((k % 24) as usize) {
            Some(&e) => e,
            None => lcg(&mut state) as i64 >> (lcg(&mut state) % 64),
        };
        let mut fast = 0;
        for k in 0..200_000u64 {
            let b: [i64; 6] = core::array::from_fn(|c| {
                pick(k.wrapping_mul(7).wrapping_add(c as u64 * 13) ^ k >> 3)
            });
            let q = |x: i64| Fx(I16F48::from_bits(x));
            let (v, f, g) = (
                Vec2::new(q(b[0]), q(b[1])),
                Vec2::new(q(b[2]), q(b[3])),
                Vec2::new(q(b[4]), q(b[5])),
            );
            for inv in [Q16_48::ONE, Q16_48::from_f64(0.1)] {
                assert_eq!(
                    Q16_48::kicked(v, f, inv, g),
                    reference(v, f, inv, g),
                    "{b:?}"
                );
            }
            fast += usize::from(b.iter().all(|x| x.unsigned_abs() < 1 << 60));
            let q = |x: i64| Fx(I32F32::from_bits(x));
            let (v, f, g) = (
                Vec2::new(q(b[0]), q(b[1])),
                Vec2::new(q(b[2]), q(b[3])),
                Vec2::new(q(b[4]), q(b[5])),
            );
            assert_eq!(
                Q32_32::kicked(v, f, Q32_32::ONE, g),
                reference(v, f, Q32_32::ONE, g),
                "{b:?}"
            );
        }
        // Both paths were taken often.
        assert!(fast > 2_000 && fast < 190_000, "{fast}");
    }

    #[test]
    fn abs_below_is_the_absolute_value_test() {
        let edges = [
            0,
            1,
            -1,
            2,
            -2,
            i64::MAX,
            i64::MIN,
            i64::MIN + 1,
            1 << 62,
            -(1 << 62),
        ];
        let mut state = 17;
        for k in 0..100_000u64 {
            let d = edges
                .get(k as usize % 20)
                .copied()
                .unwrap_or_else(|| lcg(&mut state) as i64 >> (k % 64));
            let r = match k % 5 {
                0 => 1 << 63,
                1 => 1,
                2 => d.unsigned_abs().max(1),
                3 => d.unsigned_abs().saturating_add(1).min(1 << 63),
                _ => (lcg(&mut state) >> (k % 64)).clamp(1, 1 << 63),
            };
            assert_eq!(abs_below(d, r), d.unsigned_abs() < r, "{d} {r}");
        }
    }

    #[test]
    fn within_is_the_absolute_value_bound() {
        let edges = [
            0,
            1,
            -1,
            i64::MAX,
            i64::MIN,
            i64::MIN + 1,
            i64::MAX - 1,
            1 << 40,
            -(1 << 40),
        ];
        let mut state = 19;
        for k in 0..20_000usize {
            let x = edges
                .get(k % 18)
                .copied()
                .unwrap_or_else(|| lcg(&mut state) as i64 >> (k % 64));
            let b = match k % 3 {
                0 => x.unsigned_abs().min(i64::MAX as u64 - 1) as i64,
                1 => 1 << 40,
                _ => (lcg(&mut state) >> (1 + k % 63)).min(i64::MAX as u64 - 1) as i64,
            };
            let (x, b) = (Fx(I16F48::from_bits(x)), Fx(I16F48::from_bits(b)));
            assert_eq!(x.within(b), Scalar::abs(x) <= b, "{x:?} {b:?}");
        }
    }

    #[test]
    fn half_is_the_product_with_one_half() {
        fn check<F: Copy>(q: impl Fn(i64) -> Fx<F>, half: Fx<F>)
        where
            Fx<F>: Scalar + PartialEq,
        {
            let mut s = 3;
            let edges = [i64::MIN, i64::MIN + 1, -3, -2, -1, 0, 1, 2, 3, i64::MAX - 1];
            let random = (0..2000).map(|_| lcg(&mut s) as i64 >> (lcg(&mut s) % 60));
            for b in edges.into_iter().chain([i64::MAX]).chain(random) {
                assert_eq!(q(b).half(), q(b) * half, "bits {b}");
            }
        }
        check(|b| Fx(I16F48::from_bits(b)), Q16_48::from_f64(0.5));
        check(|b| Fx(I32F32::from_bits(b)), Q32_32::from_f64(0.5));
    }

    #[test]
    fn sqrt_truncates_like_the_fixed_crate() {
        let mut s = 11;
        for _ in 0..5000 {
            let b = (lcg(&mut s) >> 1 >> (lcg(&mut s) % 62)) as i64;
            let (x, y) = (I16F48::from_bits(b), I32F32::from_bits(b));
            if Fx(x).is_finite() {
                assert_eq!(Some(Fx(x).sqrt().0), x.checked_sqrt(), "I16F48 {b}");
            }
            if Fx(y).is_finite() {
                assert_eq!(Some(Fx(y).sqrt().0), y.checked_sqrt(), "I32F32 {b}");
            }
        }
    }

    #[test]
    fn quotients_truncate_like_the_fixed_crate() {
        let mut s = 13;
        let mut value = || (lcg(&mut s) as i64) >> (lcg(&mut s) % 64);
        for k in 0..100_000 {
            let (a, b) = (value(), if k % 7 == 0 { 1 << (k % 60) } else { value() });
            let (x, y) = (Fx(I16F48::from_bits(a)), Fx(I16F48::from_bits(b)));
            if x.is_finite() && y.is_finite() {
                let want = x.0.checked_div(y.0).map_or_else(|| x.saturated_like(y), Fx);
                assert_eq!(x / y, want, "I16F48 {a} / {b}");
            }
            let (x, y) = (Fx(I32F32::from_bits(a)), Fx(I32F32::from_bits(b)));
            if x.is_finite() && y.is_finite() {
                let want = x.0.checked_div(y.0).map_or_else(|| x.saturated_like(y), Fx);
                assert_eq!(x / y, want, "I32F32 {a} / {b}");
            }
        }
    }

    /// Pairs straddling the rounded contact test by a few ulps, and pairs
    /// far from it: the exact preselection never rejects a pair the rounded
    /// test accepts, and does reject the far ones.
    #[test]
    fn preselections_keep_every_pair_the_rounded_tests_keep() {
        let q = |b: i64| Fx(I16F48::from_bits(b));
        let v = |x: i64, y: i64| Vec2::new(q(x), q(y));
        let mut s = 5;
        let (mut kept, mut rejected) = (0, 0);
        for _ in 0..20000 {
            // A reach of 0.5..4 and a direction; a distance within +-8 ulp
            // (of the squared distance) of it, or well off.
            let reach = q((1 << 47) + (lcg(&mut s) >> 14) as i64);
            let r = reach.to_f64();
            let angle = (lcg(&mut s) >> 11) as f64 / (1u64 << 53) as f64 * core::f64::consts::TAU;
            let off = if lcg(&mut s).is_multiple_of(4) {
                1e-3
            } else {
                1e-14
            };
            let dist = r + off * (((lcg(&mut s) % 17) as f64) - 8.0);
            let at = |c: f64| (c * (1u64 << 48) as f64) as i64;
            let base = v(at(1.5), at(-2.25));
            let other = v(
                base.x.0.to_bits() + at(dist * libm::cos(angle)),
                base.y.0.to_bits() + at(dist * libm::sin(angle)),
            );
            let rounded = (base - other).norm2() < reach * reach;
            let exact = Q16_48::may_touch(base, other, reach);
            assert!(
                exact || !rounded,
                "rejected a touching pair at {dist} for {r}"
            );
            if exact {
                kept += 1
            } else {
                rejected += 1
            }
            // The wall: a bead of radius 1 on a plate whose free radius is `dist` off.
            let plate = q(reach.0.to_bits() + (1 << 48) + at(dist - r));
            let (p, one) = (other - base, Q16_48::ONE);
            let free = plate - one;
            let rounded = p.norm2() > free * free && free >= Q16_48::ZERO;
            assert!(
                Q16_48::may_touch_wall(p, one, plate) || !rounded,
                "wall at {dist}"
            );
        }
        assert!(
            kept > 1000 && rejected > 1000,
            "{kept} kept, {rejected} rejected"
        );
    }
}
