//! Fixed-point scalars (feature `fixed`): [`Fx`] wraps a 64-bit type of the
//! [`fixed`] crate and implements [`Scalar`](crate::Scalar) with saturating arithmetic.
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
//! - [`Scalar::is_finite`](crate::Scalar::is_finite) is `false` for both, which the step reports as
//!   [`StepError::NonFinite`](crate::StepError::NonFinite).
//!
//! Division by zero saturates (sign of the dividend; `0 / 0` gives `MAX`).
//! The square root of a negative number is `0` (the kernel never asks for
//! one: its arguments are sums of squares). the cell index of a value works on
//! the bits. Every result is a pure integer function of the operands' bits.
//! Only [`Scalar::from_f64`](crate::Scalar::from_f64) and
//! [`Scalar::to_f64`](crate::Scalar::to_f64) convert from and to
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

use fixed::types::{I16F48, I32F32};

mod exact;
mod kick;
mod ops;
mod scalar;
#[cfg(test)]
mod tests;

/// A fixed-point number with saturating, never-panicking arithmetic. `F` is
/// a 64-bit signed type of the [`fixed`] crate; [`Scalar`](crate::Scalar) is implemented
/// for [`I16F48`] ([`Fixed`], the default) and [`I32F32`].
///
/// Products round to nearest (ties to even), quotients and square roots
/// truncate. `MIN` and `MAX` stand for overflow: every result that does not
/// fit saturates, every operation on a saturated value stays saturated, and
/// [`Scalar::is_finite`](crate::Scalar::is_finite) is `false` there, so the step reports it as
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
