//! The arithmetic operators of [`Fx`]: exact where the result fits,
//! saturated (and sticky) where it does not, never a panic or a wrap. One
//! macro for both formats.

use super::{Fx, exact};
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};
use fixed::types::{I16F48, I32F32};

macro_rules! fixed_ops {
    ($F:ty) => {
        impl Fx<$F> {
            /// `true` at the saturated extremes `MIN` and `MAX`: exactly
            /// the two bit patterns whose successor (wrapping) is `MIN` or
            /// `MIN + 1`, one test instead of two.
            #[inline]
            pub(super) fn is_saturated(self) -> bool {
                (self.0.to_bits() as u64).wrapping_add(1) & !1 == 1 << 63
            }

            /// `true` when either operand is saturated.
            #[inline]
            pub(super) fn either_saturated(self, o: Self) -> bool {
                self.is_saturated() | o.is_saturated()
            }

            /// `true` when both bit patterns lie in `[-2^62, 2^62)` (the two
            /// top bits of each are equal): neither is saturated, and their
            /// sum or difference fits `i64` exactly.
            #[inline]
            pub(super) fn both_quarter_range(a: Self, b: Self) -> bool {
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
            pub(super) fn add_saturated(self, o: Self) -> Self {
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
            pub(super) fn sub_saturated(self, o: Self) -> Self {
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
            pub(super) fn saturated(negative: bool) -> Self {
                Fx(if negative { <$F>::MIN } else { <$F>::MAX })
            }

            /// The saturated value with the sign of the product or quotient
            /// of `self` and `o` (zero counts as positive).
            #[inline]
            pub(super) fn saturated_like(self, o: Self) -> Self {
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
                let (a_abs, b_abs) = (a.unsigned_abs(), b.unsigned_abs());
                const FRAC: u32 = <$F>::FRAC_NBITS;
                let q = exact::small_quotient(a_abs, b_abs, FRAC)
                    .or_else(|| exact::quotient(a_abs, b_abs, FRAC));
                match q {
                    // q < 2^63: the truncated quotient fits the type.
                    Some(q) => {
                        let q = q as i64;
                        Fx(<$F>::from_bits(if (a < 0) != (b < 0) { -q } else { q }))
                    }
                    // Too large, or b = 0: saturated (a negative quotient
                    // of exactly 2^63 would be MIN, the saturated value too).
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
    };
}

fixed_ops!(I16F48);
fixed_ops!(I32F32);
