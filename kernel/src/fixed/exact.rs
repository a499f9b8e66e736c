//! Exact integer square roots and quotients for the fixed-point scalars.
//!
//! Both are pure integer results, `floor(sqrt(n))` and `floor(n / d)` of
//! 128-bit values. Where the target has `f64` in hardware (x86 with SSE2,
//! AArch64 with NEON) they start from an `f64` estimate and correct it with
//! exact 128-bit products. Every other target runs integer routines built
//! for 32-bit cores ([`div_wide`], [`isqrt_wide`]): schoolbook division in
//! base `2^16`, whose digit estimates are 32-by-32-bit divisions (one
//! instruction from the Cortex-M3 up), and Newton's iteration on that
//! division for the root. Both paths end at the same integer: the tests
//! below check each against `core`'s `isqrt` and 128-bit division on the
//! host, and the golden digests compare x86_64 (estimates) with the
//! Cortex-M and wasm32 (integer routines). The estimate is compiled out
//! where `f64` is in software (`ports/check-no-float.py`).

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
        return u128::from(isqrt_wide(n));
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

/// `floor(a 2^frac / b)` for `a < 2^63`, `frac <= 48`, if it is below
/// `2^63`; `None` for larger quotients and for `b = 0`. Exact for every
/// input, on every target: the quotient of the `fixed` crate's
/// `checked_div` on the magnitudes, without its 128-bit division
/// (thousands of instructions on a 32-bit core).
#[inline]
pub(super) fn quotient(a: u64, b: u64, frac: u32) -> Option<u64> {
    let n = u128::from(a) << frac;
    // q < 2^63 exactly when n < b 2^63 (< 2^126, no wrap).
    if b == 0 || n >= u128::from(b) << 63 {
        return None;
    }
    Some(div_wide(n, b))
}

/// `a b` exactly, from four 32-by-32-bit products (`UMULL` on a Cortex-M;
/// LLVM lowers a plain `u128` product there to a 128-bit multiplication).
#[inline]
fn wide_mul(a: u64, b: u64) -> u128 {
    let (a1, a0) = (a >> 32, a & 0xffff_ffff);
    let (b1, b0) = (b >> 32, b & 0xffff_ffff);
    let mid = u128::from(a0 * b1) + u128::from(a1 * b0);
    (u128::from(a1 * b1) << 64) + (mid << 32) + u128::from(a0 * b0)
}

/// `floor(n / d)` for `d >= 1` and `n < d 2^64` (the quotient fits `u64`;
/// `0` otherwise, which no caller asks for).
///
/// Knuth's algorithm D (TAOCP vol. 2, 4.3.1) in base `2^16`: `d` shifted
/// to its top bit, then four quotient digits ([`Divisor::digit`]). The
/// shifts and remainders stay in 64-bit halves (a variable `u128` shift
/// goes through memory on a 32-bit core).
#[inline(never)]
fn div_wide(n: u128, d: u64) -> u64 {
    let (hi, lo) = ((n >> 64) as u64, n as u64);
    if d == 0 || hi >= d {
        return 0;
    }
    let shift = d.leading_zeros();
    let d = Divisor::new(d << shift);
    // n < d 2^64 before the shift, so no bit is lost; `(lo >> 1) >> (63 -
    // shift)` is `lo >> (64 - shift)` without a shift by 64.
    let r = (hi << shift) | ((lo >> 1) >> (63 - shift));
    let lo = lo << shift;
    let (r, q3) = d.digit(r, lo >> 48);
    let (r, q2) = d.digit(r, (lo >> 32) & 0xffff);
    let (r, q1) = d.digit(r, (lo >> 16) & 0xffff);
    let (_, q0) = d.digit(r, lo & 0xffff);
    (q3 << 48) | (q2 << 32) | (q1 << 16) | q0
}

/// A divisor with its top bit set, in the pieces [`div_wide`] uses.
#[derive(Clone, Copy)]
struct Divisor {
    d: u64,
    /// The top 16-bit digit, `>= 2^15`.
    top: u32,
}

impl Divisor {
    #[inline(always)]
    fn new(d: u64) -> Self {
        Self {
            d,
            top: (d >> 48) as u32,
        }
    }

    /// One quotient digit of `(r 2^16 + next) / d` for `r < d`, `next <
    /// 2^16`, and the remainder (`< d`). The estimate from the top two
    /// digits of the dividend (the top 32 bits of `r`) and the top digit
    /// of `d` (a 32-by-32-bit division) is at most 2 above the digit
    /// (Knuth's theorem B); the exact product corrects it.
    #[inline(always)]
    fn digit(self, r: u64, next: u64) -> (u64, u64) {
        let dividend = (u128::from(r) << 16) | u128::from(next);
        let estimate = ((r >> 32) as u32).checked_div(self.top).unwrap_or(0);
        let mut digit = u64::from(estimate.min(0xffff));
        let (d1, d0) = (self.d >> 32, self.d & 0xffff_ffff);
        let mut product = (u128::from(digit * d1) << 32) + u128::from(digit * d0);
        // digit >= 1 whenever product > dividend >= 0, so product >= d.
        if product > dividend {
            digit = digit.wrapping_sub(1);
            product = product.wrapping_sub(u128::from(self.d));
            if product > dividend {
                digit = digit.wrapping_sub(1);
                product = product.wrapping_sub(u128::from(self.d));
            }
        }
        // The remainder is below d < 2^64.
        (dividend.wrapping_sub(product) as u64, digit)
    }
}

/// `floor(sqrt(t))` of a 32-bit value: Newton's iteration from above on
/// 32-bit divisions.
#[inline]
fn isqrt_u32(t: u32) -> u32 {
    if t == 0 {
        return 0;
    }
    // 2^ceil(bits / 2) > sqrt(t): the iteration falls monotonically from
    // there to the floor of the root and stops when it would rise.
    let mut x = 1u32 << (32 - t.leading_zeros()).div_ceil(2);
    loop {
        let next = (x + t.checked_div(x).unwrap_or(0)) / 2;
        if next >= x {
            return x;
        }
        x = next;
    }
}

/// `floor(sqrt(n))` for `n < 2^112` (the root is below `2^56`).
///
/// From the root of the top 32 bits (`s`, so `(s + 1) 2^(e/2)` is above
/// the root within a relative `2^-15`), two steps of Newton's iteration
/// `x <- floor((x + floor(n / x)) / 2)` on [`div_wide`], which never go
/// below the root's floor and leave `x` within one of it, then a test of
/// `x²`.
#[inline(never)]
fn isqrt_wide(n: u128) -> u64 {
    if n == 0 {
        return 0;
    }
    let bits = 128 - n.leading_zeros();
    let e = bits.saturating_sub(32).next_multiple_of(2);
    let s = isqrt_u32((n >> e) as u32);
    let mut x = u64::from(s + 1) << (e / 2);
    for _ in 0..2 {
        // x >= floor(sqrt(n)) >= 1, so n / x <= x < 2^57: div_wide's bound.
        x = (x + div_wide(n, x)) / 2;
    }
    while wide_mul(x, x) > n {
        x -= 1;
    }
    x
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
    fn the_integer_root_equals_core_isqrt() {
        let mut state = 7;
        let random = (0..200_000).map(|_| {
            let (hi, lo) = (lcg(&mut state), lcg(&mut state));
            ((u128::from(hi) << 64) | u128::from(lo)) >> (16 + lcg(&mut state) % 112)
        });
        let squares = (1..3000u128).flat_map(|k| {
            let r = k * 0x1_0000_7fff_ffff_u128 % (1 << 56);
            [r * r - 1, r * r, r * r + 1]
        });
        let shifted = edges().flat_map(|x| [u128::from(x) << 48, u128::from(x) << 32]);
        let top = [(1u128 << 112) - 1, 1 << 111, (1 << 111) - 1, 0, 1, 2, 3, 4];
        for n in random.chain(squares).chain(shifted).chain(top) {
            assert_eq!(u128::from(isqrt_wide(n)), n.isqrt(), "isqrt {n}");
        }
        for t in edges()
            .map(|x| x as u32)
            .chain([u32::MAX, u32::MAX - 1, 1 << 30])
        {
            assert_eq!(isqrt_u32(t), t.isqrt(), "isqrt {t}");
        }
    }

    #[test]
    fn the_integer_quotient_equals_128_bit_division() {
        let mut state = 9;
        let mut value = || lcg(&mut state) >> (1 + lcg(&mut state) % 63);
        let mut saturated = 0;
        for k in 0..300_000u32 {
            let a = value();
            // Divisors of every length, powers of two and their neighbours
            // too (the estimate's worst cases sit at a divisor's top digit).
            let b = match k % 4 {
                0 => (1u64 << (k % 63)).wrapping_sub(u64::from(k % 3)),
                _ => value(),
            };
            for frac in [48, 32] {
                let n = u128::from(a) << frac;
                let want = n.checked_div(u128::from(b)).filter(|&q| q < 1 << 63);
                assert_eq!(
                    quotient(a, b, frac).map(u128::from),
                    want,
                    "{a} << {frac} / {b}"
                );
                saturated += usize::from(want.is_none());
            }
            let (hi, lo) = (value() % b.max(1), value() ^ (value() << 1));
            let n = (u128::from(hi) << 64) | u128::from(lo);
            if b > 0 {
                assert_eq!(u128::from(div_wide(n, b)), n / u128::from(b), "{n} / {b}");
            }
        }
        assert!(saturated > 10_000, "{saturated}");
        assert_eq!(quotient(1, 0, 48), None);
        assert_eq!(quotient((1 << 63) - 1, 1, 0), Some((1 << 63) - 1));
        assert_eq!(quotient(1 << 15, 1, 48), None); // 2^63: too large
        assert_eq!(quotient((1 << 15) - 1, 1, 48), Some(((1 << 15) - 1) << 48));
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
