//! Unit tests of the fixed-point scalars.

use super::scalar::abs_below;
use super::*;
use crate::scalar::Hooks;
use crate::{Scalar, Vec2};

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
        let b: [i64; 6] =
            core::array::from_fn(|c| pick(k.wrapping_mul(7).wrapping_add(c as u64 * 13) ^ k >> 3));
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
