//! [`Scalar`] for `f32` and `f64`, from one macro: the same code for both,
//! with `libm`'s functions of each width and the pair overlap of each
//! (compensated in `f32`, plain `reach - dist` in `f64`: `overlap.rs`).

use super::{Hooks, Scalar};
use crate::{MAX_SPECIES, Vec2, overlap};

/// Correctly rounded square roots: `libm`'s software routines, except on
/// wasm32 with `simd128`, where the vector instruction's lane 0 is the
/// same IEEE 754 root in one instruction (stable Rust has no scalar
/// `f32.sqrt` in `no_std`; `libm` reaches it only on nightly).
mod root {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    use core::arch::wasm32::{
        f32x4_extract_lane, f32x4_splat, f32x4_sqrt, f64x2_extract_lane, f64x2_splat, f64x2_sqrt,
    };

    /// `sqrt(x)` in `f32`, correctly rounded.
    #[inline]
    pub fn sqrtf(x: f32) -> f32 {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            f32x4_extract_lane::<0>(f32x4_sqrt(f32x4_splat(x)))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            libm::sqrtf(x)
        }
    }

    /// `sqrt(x)` in `f64`, correctly rounded.
    #[inline]
    pub fn sqrt(x: f64) -> f64 {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            f64x2_extract_lane::<0>(f64x2_sqrt(f64x2_splat(x)))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            libm::sqrt(x)
        }
    }
}

macro_rules! float_scalar {
    (
        $T:ty,
        name: $name:literal,
        abs: $abs:path,
        sqrt: $sqrt:path,
        bits: $bits:ty,
        wall_overlap: $wall:path,
        pair_overlap: |$p_i:ident, $p_j:ident, $delta:ident, $dist:ident, $reach:ident, $err:ident| $pair:expr
    ) => {
        impl Scalar for $T {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const NAME: &'static str = $name;

            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $T
            }
            #[inline]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline]
            fn sqrt(self) -> Self {
                $sqrt(self)
            }
            #[inline]
            fn to_bits_u64(self) -> u64 {
                u64::from(self.to_bits())
            }
            #[inline]
            fn from_bits_u64(bits: u64) -> Self {
                <$T>::from_bits(bits as $bits)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$T>::is_finite(self)
            }
            /// Clears the sign bit (one instruction, no branch): the same
            /// value as the comparison for every number; `-0.0` and NaN
            /// come out positive.
            #[inline]
            fn abs(self) -> Self {
                $abs(self)
            }
        }

        impl Hooks for $T {
            /// `floor(x)` clamped into `0..len`: below 1 (negatives and NaN
            /// too) maps to 0; above, the truncating `as i32` cast equals
            /// `floor` for positive values and saturates for huge ones, and
            /// `min` keeps the result in range. (No `libm::floor`: its
            /// software rounding cost 10 % of the step.)
            #[inline]
            fn floor_index(self, len: usize) -> usize {
                if self >= 1.0 {
                    (self as i32 as usize).min(len.saturating_sub(1))
                } else {
                    0
                }
            }
            #[inline]
            fn half(self) -> Self {
                self * 0.5
            }
            #[inline]
            fn within(self, bound: Self) -> bool {
                Scalar::abs(self) <= bound
            }
            #[inline]
            fn hypot(x: Self, y: Self) -> Self {
                Scalar::sqrt(x * x + y * y)
            }
            #[inline]
            fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self {
                $wall(x, y, dist, radius, plate)
            }
            #[inline]
            fn pair_overlap(
                $p_i: Vec2<Self>,
                $p_j: Vec2<Self>,
                $delta: Vec2<Self>,
                $dist: Self,
                $reach: Self,
                $err: Self,
            ) -> Self {
                $pair
            }
            #[inline(always)]
            fn kicked(v: Vec2<Self>, f: Vec2<Self>, inv_mass: Self, g: Vec2<Self>) -> Vec2<Self> {
                let a = f.scale(inv_mass) + g;
                v + Vec2::new(a.x.half(), a.y.half())
            }
            /// None: the generic loops of `world/kick.rs` are the fast path.
            #[inline]
            fn kick_and_drift_all(
                _: &mut [Vec2<Self>],
                _: &mut [Vec2<Self>],
                _: &[Vec2<Self>],
                _: &[u8],
                _: &[Self; MAX_SPECIES],
                _: Vec2<Self>,
                _: bool,
            ) -> Option<Self> {
                None
            }
            /// None, as [`kick_and_drift_all`](Hooks::kick_and_drift_all).
            #[inline]
            fn kick_all_within(
                _: &mut [Vec2<Self>],
                _: &[Vec2<Self>],
                _: &[u8],
                _: &[Self; MAX_SPECIES],
                _: Vec2<Self>,
                _: Self,
                _: bool,
            ) -> Option<bool> {
                None
            }
            #[inline]
            fn may_touch(p_i: Vec2<Self>, p_j: Vec2<Self>, reach: Self) -> bool {
                (p_i - p_j).norm2() < reach * reach
            }
            #[inline]
            fn may_touch_wall(p: Vec2<Self>, radius: Self, plate: Self) -> bool {
                let free = plate - radius;
                p.norm2() > free * free && free >= 0.0
            }
        }
    };
}

float_scalar!(
    f64,
    name: "f64",
    abs: libm::fabs,
    sqrt: root::sqrt,
    bits: u64,
    wall_overlap: overlap::wall_overlap_f64,
    pair_overlap: |_p_i, _p_j, _delta, dist, reach, _err| reach - dist
);

float_scalar!(
    f32,
    name: "f32",
    abs: libm::fabsf,
    sqrt: root::sqrtf,
    bits: u32,
    wall_overlap: overlap::wall_overlap_f32,
    pair_overlap: |p_i, p_j, delta, dist, reach, err| {
        overlap::pair_overlap_f32(p_i, p_j, delta, dist, reach, err)
    }
);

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

    #[test]
    fn bits_round_trip() {
        assert_eq!(f32::from_bits_u64((-2.5_f32).to_bits_u64()), -2.5);
        assert_eq!(f64::from_bits_u64((-2.5_f64).to_bits_u64()), -2.5);
        assert_eq!(1.0_f32.to_bits_u64(), 0x3f80_0000);
    }
}
