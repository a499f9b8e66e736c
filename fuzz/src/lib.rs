//! Shared pieces of the fuzz targets: turning raw fuzzer words into numbers
//! that cover every magnitude, and per-scalar tolerances.
//!
//! Targets run each check for `f32`, `f64` and both fixed-point formats; a
//! check that is exact for floats but not for fixed-point says so where it
//! is made.

pub mod setup;

use swirl_kernel::{Q16_48, Q32_32, Scalar, Vec2, World};

/// A number of either sign (or zero) whose magnitude is log-uniform in
/// `[2^min_exp, 2^max_exp)`, from 64 raw bits: every scale gets the same
/// share of inputs, so underflow, cancellation and the ordinary range are
/// all reached.
pub fn real(raw: u64, min_exp: i32, max_exp: i32) -> f64 {
    if raw & 0xff == 0 {
        return 0.0;
    }
    let span = (max_exp - min_exp).max(1) as u64;
    let exp = min_exp + ((raw >> 8) % span) as i32;
    let mantissa = 1.0 + (raw >> 12 & ((1 << 40) - 1)) as f64 / (1u64 << 40) as f64;
    let sign = if raw >> 63 == 1 { -1.0 } else { 1.0 };
    sign * mantissa * pow2(exp)
}

/// `real` without the sign.
pub fn positive(raw: u64, min_exp: i32, max_exp: i32) -> f64 {
    real(raw | 1, min_exp, max_exp).abs()
}

/// `2^e` for any `e` an `f64` can hold (0 below, infinity above).
pub fn pow2(e: i32) -> f64 {
    if e > 1023 {
        f64::INFINITY
    } else if e >= -1022 {
        f64::from_bits(((e + 1023) as u64) << 52)
    } else if e >= -1074 {
        f64::from_bits(1 << (e + 1074))
    } else {
        0.0
    }
}

/// Uniform in `[0, 1)` from 32 raw bits.
pub fn unit(raw: u32) -> f64 {
    f64::from(raw) / 4_294_967_296.0
}

/// A unit vector at angle `2 pi unit(raw)`.
pub fn direction(raw: u32) -> [f64; 2] {
    let a = unit(raw) * core::f64::consts::TAU;
    [a.cos(), a.sin()]
}

/// What a target needs to know about a scalar type.
pub trait Probe: Scalar {
    /// Relative precision (floats) or resolution (fixed-point).
    const ULP: f64;
    /// `true` for fixed-point.
    const FIXED: bool;
    /// Smallest binary exponent worth generating (floats reach their
    /// subnormals, fixed-point its resolution).
    const MIN_EXP: i32;
    /// Largest magnitude representable (fixed-point) or a bound no input
    /// gets near (floats).
    const RANGE: f64;
    /// Below this length a squared length is no longer a normal number (or
    /// loses most of its bits, fixed-point): a unit vector computed from it
    /// may be off by up to ~22 %.
    const TINY: f64;
}

impl Probe for f32 {
    const ULP: f64 = f32::EPSILON as f64;
    const FIXED: bool = false;
    const MIN_EXP: i32 = -150;
    const RANGE: f64 = 1e30;
    const TINY: f64 = 2.2e-19;
}

impl Probe for f64 {
    const ULP: f64 = f64::EPSILON;
    const FIXED: bool = false;
    const MIN_EXP: i32 = -1075;
    const RANGE: f64 = 1e300;
    const TINY: f64 = 3.0e-154;
}

impl Probe for Q16_48 {
    const ULP: f64 = 3.552713678800501e-15; // 2^-48
    const FIXED: bool = true;
    const MIN_EXP: i32 = -50;
    const RANGE: f64 = 32768.0;
    const TINY: f64 = 1.0e-6;
}

impl Probe for Q32_32 {
    const ULP: f64 = 2.3283064365386963e-10; // 2^-32
    const FIXED: bool = true;
    const MIN_EXP: i32 = -34;
    const RANGE: f64 = 2147483648.0;
    const TINY: f64 = 1.0e-3;
}

/// A scalar from an `f64`.
pub fn s<S: Scalar>(x: f64) -> S {
    S::from_f64(x)
}

/// A vector from two `f64`.
pub fn v2<S: Scalar>(x: f64, y: f64) -> Vec2<S> {
    Vec2::new(S::from_f64(x), S::from_f64(y))
}

/// A vector's components as `f64`.
pub fn f64s<S: Scalar>(v: Vec2<S>) -> [f64; 2] {
    [v.x.to_f64(), v.y.to_f64()]
}

/// Bit patterns of a vector's components, with `-0` read as `+0` (the
/// sign of a zero force component is not physics: `x - x` is `+0` both
/// ways round, so `f(i, j)` and `f(j, i)` may both carry `+0` there).
pub fn bits<S: Scalar>(v: Vec2<S>) -> [u64; 2] {
    let b = |c: S| if c == S::ZERO { 0 } else { c.to_bits_u64() };
    [b(v.x), b(v.y)]
}

/// Euclidean norm of an `f64` pair.
pub fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

/// `true` if every bead's position and velocity is finite. A finite
/// physical velocity can still overflow the scalar once scaled by `dt / d`
/// (`add_bead` accepts it; the first step reports it as non-finite).
pub fn finite<S: Scalar, const N: usize>(w: &World<S, N>) -> bool {
    w.positions().chain(w.velocities()).all(|v| v.is_finite())
}
