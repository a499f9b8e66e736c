//! The number type the step runs in.
//!
//! The step only ever uses the operations of [`Scalar`]: the four arithmetic
//! operators, comparison, the square root and a cell index from a value. No
//! trigonometry, no exponentials: those are evaluated once in `f64` at
//! set-up and converted with [`Scalar::from_f64`]. A fixed-point type can
//! therefore implement the trait without any floating-point code reaching
//! the step.
//!
//! The trait is sealed: it is implemented for `f32`, `f64` and, with feature
//! `fixed`, [`Fx`](crate::Fx) over `I16F48` and `I32F32`, and nowhere else.
//! The step's fast paths (the kicks of all beads at once, the pair
//! preselection, the compensated overlaps) are a crate-private supertrait,
//! so they are not part of the API.
//!
//! The float implementations call [`libm`] rather than the standard library:
//! `libm` gives the same bits on every target (x86, Cortex-M, WASM), which is
//! what the kernel's determinism promise rests on.

mod float;
mod hooks;

pub(crate) use hooks::Hooks;

use crate::Vec2;
use core::fmt::Debug;
use core::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A real number type the kernel can step in: `f32`, `f64`, and with feature
/// `fixed` [`Fixed`](crate::Fixed) and [`Q32_32`](crate::Q32_32). Sealed:
/// no other type can implement it.
///
/// Every implementation is deterministic (the same bits on every target);
/// [`sqrt`](Scalar::sqrt) of a non-negative argument is the correctly
/// rounded (floats) or truncated (fixed-point) square root, and no method
/// panics.
///
/// ```
/// use swirl_kernel::Scalar;
/// fn hypot<S: Scalar>(x: S, y: S) -> S { (x * x + y * y).sqrt() }
/// assert_eq!(hypot(3.0_f32, 4.0), 5.0);
/// assert_eq!(hypot(3.0_f64, 4.0), 5.0);
/// assert_eq!(<f32 as Scalar>::NAME, "f32");
/// ```
pub trait Scalar:
    Hooks
    + Copy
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
    /// Short name used in reports and snapshots (`"f32"`, `"f64"`,
    /// `"I16F48"`, `"I32F32"`).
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
}

impl<S: Scalar> Vec2<S> {
    /// The zero vector.
    pub const ZERO: Self = Self {
        x: S::ZERO,
        y: S::ZERO,
    };

    /// `true` if both components are finite.
    ///
    /// ```
    /// use swirl_kernel::Vec2;
    /// assert!(Vec2::new(1.0_f32, 2.0).is_finite());
    /// assert!(!Vec2::new(f64::NAN, 0.0).is_finite());
    /// ```
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }
}
