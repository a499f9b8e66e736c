//! [`Scalar`] and the step's fast paths for [`Fx`], one macro for both
//! formats.

use super::{Fx, exact, kick};
use crate::scalar::Hooks;
use crate::{MAX_SPECIES, Scalar, Vec2};
use fixed::types::{I16F48, I32F32};

/// `|d| < r` for `1 <= r <= 2^63`, as one unsigned comparison: `d + r - 1`
/// (wrapping) lies in `[0, 2r - 2]` exactly then, since it moves by less
/// than `2^64` as `d` runs over `i64`.
#[inline(always)]
pub(super) fn abs_below(d: i64, r: u64) -> bool {
    (d as u64).wrapping_add(r).wrapping_sub(1) < (r << 1).wrapping_sub(1)
}

macro_rules! fixed_scalar {
    ($F:ty, $name:literal) => {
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
            /// `|self|` on the bits, branch-free: `saturating_abs` maps
            /// `MIN` to `MAX` and keeps `MAX`, as the sticky negation does.
            #[inline]
            fn abs(self) -> Self {
                Fx(self.0.saturating_abs())
            }
        }

        impl Hooks for Fx<$F> {
            /// `dist - (plate - radius)`: exact up to `dist`'s own
            /// truncation, no compensation needed.
            #[inline]
            fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self {
                let _ = (x, y);
                dist - (plate - radius)
            }
            /// `reach - dist`.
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
                inv_mass: &[Self; MAX_SPECIES],
                g: Vec2<Self>,
                unit: bool,
            ) -> Option<Self> {
                kick::and_drift(pos, vel, force, species, inv_mass, g, unit)
            }
            /// As [`kick_and_drift_all`](Hooks::kick_and_drift_all).
            #[inline]
            fn kick_all_within(
                vel: &mut [Vec2<Self>],
                force: &[Vec2<Self>],
                species: &[u8],
                inv_mass: &[Self; MAX_SPECIES],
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
            /// [`may_touch`](Hooks::may_touch): rejects when `plate <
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
