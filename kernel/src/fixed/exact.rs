//! Exact integer square roots and quotients for the fixed-point scalars.
//!
//! Both are pure integer results, `floor(sqrt(n))` and `floor(n / d)` of
//! 128-bit values. Where the target has `f64` in hardware (x86 with SSE2,
//! AArch64 with NEON) they start from an `f64` estimate and correct it with
//! exact 128-bit products, which ends at the same integer as the plain
//! integer routines (`core`'s `isqrt`, 128-bit division) that every other
//! target runs: same bits everywhere, which the tests below check on the
//! host against the integer routines, and the golden digests across x86_64,
//! Cortex-M and wasm32. The estimate spares the software 128-bit division
//! (`__divti3`) and most of the integer root's work; on a target without
//! an FPU the estimate is compiled out (`ports/check-no-float.py`).

/// `true` where `f64` arithmetic is in hardware and the estimates are used.
pub(super) const FLOAT_ESTIMATES: bool = cfg!(any(
    target_feature = "sse2",
    all(target_arch = "aarch64", target_feature = "neon")
));

/// `2^k` for `k <= 1023`, exact.
#[inline]
const fn pow2(k: u32) -> f64 {
    f64::from_bits(((1023 + k as u64) & 0x7ff) << 52)
}

/// `floor(sqrt(bits 2^frac))` for `bits < 2^63`, `frac <= 48` (so the
/// argument is below `2^111` and the root below `2^56`).
#[inline]
pub(super) fn scaled_root(bits: u64, frac: u32) -> u128 {
    let n = u128::from(bits) << frac;
    if !FLOAT_ESTIMATES {
        return n.isqrt();
    }
    // Within a few units of the root (relative error about 2^-52), clamped
    // to the root's range so that the squares below cannot wrap.
    let estimate = libm::sqrt(bits as i64 as f64 * pow2(frac)) as u64;
    let mut r = u128::from(estimate.min(1 << 56));
    // r <= 2^56: r² <= 2^112 fits; r² > n >= 0 implies r >= 1.
    while r.wrapping_mul(r) > n {
        r = r.wrapping_sub(1);
    }
    // Now r² <= n < 2^111, so r + 1 < 2^56 and its square fits.
    while (r + 1).wrapping_mul(r + 1) <= n {
        r = r.wrapping_add(1);
    }
    r
}

/// `floor(a 2^frac / b)` for `a < 2^63`, `0 < b < 2^63`, `frac <= 48`, if
/// the estimate finds it below `2^52` (the quotients of the step: unit
/// vectors and ratios at most a few); `None` otherwise, and always `None`
/// without hardware `f64`, for the caller's integer division.
#[inline]
pub(super) fn small_quotient(a: u64, b: u64, frac: u32) -> Option<u64> {
    if !FLOAT_ESTIMATES || b == 0 {
        return None;
    }
    let estimate = a as i64 as f64 / b as i64 as f64 * pow2(frac);
    // NaN never arises (b > 0).
    if estimate >= pow2(52) {
        return None;
    }
    let (n, d) = (u128::from(a) << frac, u128::from(b));
    // The estimate is within 2 of the quotient (relative error below
    // 2^-51 on a value below 2^52): q <= 2^52 + 2, q d < 2^116 fits.
    let mut q = estimate as u64;
    while u128::from(q) * d > n {
        q = q.wrapping_sub(1);
    }
    while u128::from(q + 1) * d <= n {
        q = q.wrapping_add(1);
    }
    Some(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(state: &mut u64) -> u64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *state
    }

    /// Edge cases: small values, powers of two and their neighbours,
    /// squares and their neighbours, the top of the range.
    fn edges() -> impl Iterator<Item = u64> {
        let around = |x: u64| [x.saturating_sub(1), x, x.saturating_add(1)];
        (0..63)
            .flat_map(move |k| around(1 << k))
            .chain((1..40u64).flat_map(move |k| around((k << 20) * (k << 20))))
            .chain([0, 2, 3, 5, (1 << 63) - 1, (1 << 63) - 2])
            .filter(|&x| x < 1 << 63)
    }

    #[test]
    fn the_host_takes_the_estimate() {
        // The tests below compare the estimate with the integer routines:
        // blind if the host skipped it.
        #[cfg(target_arch = "x86_64")]
        const {
            assert!(FLOAT_ESTIMATES)
        };
        assert_eq!(pow2(0), 1.0);
        assert_eq!(pow2(48), 281_474_976_710_656.0);
    }

    #[test]
    fn roots_equal_the_integer_root() {
        let mut state = 3;
        let random = (0..200_000).map(|_| lcg(&mut state) >> (1 + lcg(&mut state) % 63));
        for bits in edges().chain(random) {
            for frac in [48, 32] {
                let want = (u128::from(bits) << frac).isqrt();
                assert_eq!(scaled_root(bits, frac), want, "{bits} << {frac}");
            }
        }
    }

    #[test]
    fn quotients_equal_the_integer_quotient() {
        let mut state = 5;
        let mut taken = 0;
        let random: [u64; 600] =
            core::array::from_fn(|_| lcg(&mut state) >> (1 + lcg(&mut state) % 63));
        for &a in random
            .iter()
            .chain(&[0, 1, 2, 3, (1 << 63) - 1, 1 << 52, (1 << 52) - 1])
        {
            for &b in random
                .iter()
                .step_by(3)
                .chain(&[1, 2, 3, 7, (1 << 63) - 1, 1 << 48])
            {
                for frac in [48, 32] {
                    let Some(q) = small_quotient(a, b, frac) else {
                        continue;
                    };
                    taken += 1;
                    let want = (u128::from(a) << frac) / u128::from(b);
                    assert_eq!(u128::from(q), want, "{a} << {frac} / {b}");
                }
            }
        }
        assert!(taken > 50_000, "{taken}");
        // Division by zero and quotients of 2^52 or more are left to the
        // caller.
        assert_eq!(small_quotient(1, 0, 48), None);
        assert_eq!(small_quotient(1 << 20, 1, 32), None);
        assert!(small_quotient((1 << 20) - 1, 1, 32).is_some());
    }
}
