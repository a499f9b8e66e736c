//! Bead-bead contact (`contact::bead_bead`) for every scalar type.
//!
//! Invariants: the force is finite; Newton's third law holds bit for bit
//! (`f(i, j) == -f(j, i)`) whenever the centres differ; no force when the
//! beads are clearly apart and a force when they clearly overlap; with no
//! dashpot the force pushes the beads apart; `|f| <= k reach + gamma |v_ij|`
//! (while `|p_i - p_j|²` is a normal number: below, the unit normal loses
//! precision);
//! fixed-point: a finite result is accurate (an overflow never passes as a
//! finite number) and a result whose every intermediate is well inside the
//! range is finite.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::{Probe, bits, direction, f64s, norm, positive, real, s, v2};
use swirl_kernel::contact::{NormalLaw, bead_bead};
use swirl_kernel::{Q16_48, Q32_32};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    /// 0: independent positions; 1: a small offset; 2: near the contact
    /// distance.
    mode: u8,
    p_i: [u64; 2],
    p_j: [u64; 2],
    angle: u32,
    v_i: [u64; 2],
    v_j: [u64; 2],
    reach: u64,
    k: u64,
    gamma: u64,
    no_dashpot: bool,
}

fn check<S: Probe>(inp: &Input) {
    let lo = S::MIN_EXP;
    let reach = positive(inp.reach, -8, 6);
    let pi = [real(inp.p_i[0], lo, 9), real(inp.p_i[1], lo, 9)];
    let pj = match inp.mode % 3 {
        0 => [real(inp.p_j[0], lo, 9), real(inp.p_j[1], lo, 9)],
        1 => [
            pi[0] + real(inp.p_j[0], lo, 3),
            pi[1] + real(inp.p_j[1], lo, 3),
        ],
        _ => {
            let u = direction(inp.angle);
            let r = reach * (1.0 + real(inp.p_j[0], -60, -2));
            [pi[0] + r * u[0], pi[1] + r * u[1]]
        }
    };
    let (k, gamma) = (
        positive(inp.k, -20, 8),
        if inp.no_dashpot {
            0.0
        } else {
            positive(inp.gamma, -20, 8)
        },
    );
    let law = NormalLaw {
        k: s::<S>(k),
        gamma: s::<S>(gamma),
    };
    let (p_i, p_j) = (v2::<S>(pi[0], pi[1]), v2::<S>(pj[0], pj[1]));
    let v_i = v2::<S>(real(inp.v_i[0], lo, 6), real(inp.v_i[1], lo, 6));
    let v_j = v2::<S>(real(inp.v_j[0], lo, 6), real(inp.v_j[1], lo, 6));
    let reach_s = s::<S>(reach);

    let f_ij = bead_bead(p_i, p_j, v_i, v_j, reach_s, law);
    let f_ji = bead_bead(p_j, p_i, v_j, v_i, reach_s, law);
    assert_eq!(
        f_ij.is_some(),
        f_ji.is_some(),
        "contact decision not symmetric"
    );

    // The values the kernel actually saw, in f64.
    let (a, b) = (f64s(p_i), f64s(p_j));
    let (k, gamma, reach) = (law.k.to_f64(), law.gamma.to_f64(), reach_s.to_f64());
    let delta = [a[0] - b[0], a[1] - b[1]];
    let dist = norm(delta);
    let dv = [
        v_i.x.to_f64() - v_j.x.to_f64(),
        v_i.y.to_f64() - v_j.y.to_f64(),
    ];
    // Floats: relative rounding; fixed-point: absolute, and a truncated
    // squared distance `q` off moves the distance by `q / (2 dist)`.
    let tol = if S::FIXED {
        64.0 * S::ULP * (1.0 + reach + 1.0 / reach)
    } else {
        64.0 * S::ULP * reach
    };
    if S::FIXED && dist * dist >= S::RANGE / 2.0 {
        // The squared distance saturates: the kernel sees "far apart".
        assert!(
            f_ij.is_none() || dist < reach + tol,
            "saturated distance in contact"
        );
        return;
    }
    if dist > reach + tol {
        assert!(
            f_ij.is_none(),
            "force between beads {dist} apart, reach {reach}"
        );
    }
    if dist < reach - tol {
        assert!(
            f_ij.is_some(),
            "no force at distance {dist} < reach {reach}"
        );
    }
    let Some(f) = f_ij else { return };
    let f_back = f_ji.unwrap_or_default();
    let bound = k * reach + gamma * norm(dv);
    if !S::FIXED {
        assert!(f.is_finite(), "non-finite force {f:?}");
        if p_i != p_j {
            assert_eq!(bits(f), bits(-f_back), "third law: {f:?} vs {f_back:?}");
        }
        if dist > S::TINY {
            let mag = norm(f64s(f));
            assert!(
                mag <= bound * (1.0 + 1e-5),
                "|f| = {mag} above k reach + gamma |v| = {bound}"
            );
        }
        if gamma == 0.0 && p_i != p_j {
            let push = f.x.to_f64() * delta[0] + f.y.to_f64() * delta[1];
            assert!(push >= 0.0, "a pure spring pulls: {f:?}, delta {delta:?}");
        }
        return;
    }
    // Fixed-point: compare with the same law evaluated in f64.
    let n = if dist > 0.0 {
        [delta[0] / dist, delta[1] / dist]
    } else {
        [1.0, 0.0]
    };
    let rate = -(dv[0] * n[0] + dv[1] * n[1]);
    let mag = k * (reach - dist) + gamma * rate;
    let want = [n[0] * mag, n[1] * mag];
    let inside = bound
        .max(k * reach)
        .max(gamma * norm(dv))
        .max(reach * reach)
        < S::RANGE / 4.0;
    if inside && dist > 1e-3 {
        assert!(f.is_finite(), "spurious saturation: {f:?}, want {want:?}");
    }
    if f.is_finite() && dist > 1e-3 {
        let err = norm([f.x.to_f64() - want[0], f.y.to_f64() - want[1]]);
        let allowed = 1e3 * S::ULP * (1.0 + bound) * (1.0 + 1.0 / (dist * dist));
        assert!(
            err <= allowed,
            "fixed-point force {f:?} vs {want:?}: error {err} > {allowed}"
        );
    }
    if f.is_finite() && f_back.is_finite() && p_i != p_j {
        assert_eq!(
            bits(f),
            bits(-f_back),
            "third law (fixed): {f:?} vs {f_back:?}"
        );
    }
}

fuzz_target!(|inp: Input| {
    match inp.scalar % 4 {
        0 => check::<f32>(&inp),
        1 => check::<f64>(&inp),
        2 => check::<Q16_48>(&inp),
        _ => check::<Q32_32>(&inp),
    }
});
