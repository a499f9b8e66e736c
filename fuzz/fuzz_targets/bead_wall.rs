//! Bead-wall contact with friction (`contact::bead_wall`) for every scalar
//! type, with the law built as the world builds it (`viscous = mu_k dt m`,
//! `mu_k dt` below `MU_K_DT_LIMIT` as validated).
//!
//! Invariants: the force is finite; no force when the bead clearly clears
//! the wall and a force when it clearly overlaps it; the friction opposes
//! the tangential velocity and is at most `min(mu_k m |v_t|, mu_C |F_n|)`;
//! one step's friction impulse never reverses `v_t`:
//! `|f_t| / m <= |v_t|` (scaled units, `dt = 1`); fixed-point: a finite
//! result is accurate.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::{Probe, direction, f64s, norm, positive, real, s, unit, v2};
use swirl_kernel::contact::{NormalLaw, WallLaw, bead_wall};
use swirl_kernel::params::MU_K_DT_LIMIT;
use swirl_kernel::{Q16_48, Q32_32, Vec2};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    /// 0: anywhere; otherwise near the wall.
    mode: u8,
    angle: u32,
    p: [u64; 2],
    v: [u64; 2],
    radius: u64,
    plate: u64,
    k: u64,
    gamma: u64,
    /// `mu_k dt` below the validated limit: uniform, or within a few units
    /// of the last place of it.
    mu_k_dt: u32,
    near_one: u8,
    mass: u64,
    coulomb: u64,
}

fn check<S: Probe>(inp: &Input) {
    let lo = S::MIN_EXP;
    let radius = positive(inp.radius, -6, 5);
    let plate = radius + positive(inp.plate, -6, 8);
    let p = if inp.mode.is_multiple_of(2) {
        [real(inp.p[0], lo, 9), real(inp.p[1], lo, 9)]
    } else {
        let u = direction(inp.angle);
        let r = (plate - radius) * (1.0 + real(inp.p[0], -60, -2));
        [r * u[0], r * u[1]]
    };
    let mu_k_dt = if inp.near_one > 0 {
        MU_K_DT_LIMIT - f64::from(inp.near_one) * f64::EPSILON
    } else {
        unit(inp.mu_k_dt) * MU_K_DT_LIMIT
    };
    let m = positive(inp.mass, -6, 6);
    let law = WallLaw {
        normal: NormalLaw {
            k: s::<S>(positive(inp.k, -20, 8)),
            gamma: s::<S>(positive(inp.gamma, -20, 8)),
        },
        viscous: s::<S>(mu_k_dt * m),
        coulomb: s::<S>(positive(inp.coulomb, -10, 2)),
    };
    let inv_m = s::<S>(1.0 / m);
    let (ps, vs) = (
        v2::<S>(p[0], p[1]),
        v2::<S>(real(inp.v[0], lo, 6), real(inp.v[1], lo, 6)),
    );
    let (radius_s, plate_s) = (s::<S>(radius), s::<S>(plate));
    let got = bead_wall(ps, vs, radius_s, plate_s, law);

    let (p, v) = (f64s(ps), f64s(vs));
    let (radius, plate) = (radius_s.to_f64(), plate_s.to_f64());
    let free = plate - radius;
    let dist = norm(p);
    if S::FIXED && dist * dist >= S::RANGE / 2.0 {
        return; // |p|² saturates: the bead is reported as non-finite.
    }
    let tol = if S::FIXED {
        64.0 * S::ULP * (1.0 + plate + 1.0 / free.max(S::ULP))
    } else {
        64.0 * S::ULP * plate
    };
    if free >= 0.0 && dist < free - tol {
        assert!(
            got.is_none(),
            "wall force on a bead {dist} from the centre, free {free}"
        );
    }
    if free >= 0.0 && dist > free + tol {
        assert!(got.is_some(), "no wall force at {dist} > free {free}");
    }
    let Some(w) = got else { return };
    let (k, gamma) = (law.normal.k.to_f64(), law.normal.gamma.to_f64());
    let (viscous, coulomb) = (law.viscous.to_f64(), law.coulomb.to_f64());
    let n = if dist > 0.0 {
        [p[0] / dist, p[1] / dist]
    } else {
        [1.0, 0.0]
    };
    let v_n = v[0] * n[0] + v[1] * n[1];
    let fric = f64s(w.friction);
    let f_n = k * (dist - free) + gamma * v_n;
    if S::FIXED {
        let inside = (k * (dist + plate) + gamma * norm(v)).max(dist * dist) < S::RANGE / 4.0;
        if inside && dist > 1e-3 {
            assert!(
                w.normal.is_finite() && w.friction.is_finite(),
                "spurious saturation: {w:?}, p {p:?}, v {v:?}, k {k}, gamma {gamma}, viscous {viscous}, mu_C {coulomb}, R {plate}, r {radius}"
            );
        }
        if !(w.normal.is_finite() && w.friction.is_finite()) || dist <= 1e-3 {
            return;
        }
        let err = norm([
            w.normal.x.to_f64() + n[0] * f_n,
            w.normal.y.to_f64() + n[1] * f_n,
        ]);
        let allowed = 1e3
            * S::ULP
            * (1.0 + k * (dist + plate) + gamma * norm(v))
            * (1.0 + 1.0 / (dist * dist));
        assert!(
            err <= allowed,
            "fixed-point normal force off by {err} > {allowed}"
        );
    }
    assert!(
        w.normal.is_finite() && w.friction.is_finite(),
        "non-finite {w:?}"
    );
    let f_t = norm(fric);
    // The tangential velocity exactly as the kernel computes it (same
    // operations in `S`): when `v` is nearly normal, `v_t` is mostly
    // rounding, and the friction follows the kernel's `v_t`, not the exact
    // one.
    let dist_s = ps.norm2().sqrt();
    let n_s = if dist_s > S::ZERO {
        Vec2::new(ps.x / dist_s, ps.y / dist_s)
    } else {
        v2::<S>(1.0, 0.0)
    };
    let vt_s = f64s(vs - n_s.scale(vs.dot(n_s)));
    let speed_s = norm(vt_s);
    // Opposes v_t, at most the smaller branch.
    let along = fric[0] * vt_s[0] + fric[1] * vt_s[1];
    let slack = 64.0 * S::ULP;
    assert!(
        along <= slack * f_t * speed_s,
        "friction {fric:?} along v_t {vt_s:?}"
    );
    let branch = (viscous * speed_s).min(coulomb * f_n.abs());
    // Fixed-point: absolute truncation errors, those of F_n magnified by
    // k, gamma and 1 / |p|. `v_n` carries an absolute error of about one
    // quantum whatever |v| (its two products round), so gamma multiplies
    // `1 + |v|`, not `|v|` alone (seed-regress-coulomb-fn-cancellation: a
    // tiny F_n, gamma 256, off by 0.4 gamma quanta).
    let abs = if S::FIXED {
        let scale = 1.0
            + speed_s
            + f_n.abs()
            + (viscous + coulomb) * (k * (1.0 + dist + plate) + gamma * (1.0 + norm(v)));
        // |v_t|² truncated: |v_t| and so f / |v_t| off by ULP / |v_t|².
        64.0 * S::ULP * scale * (1.0 + 1.0 / dist)
            + 4.0 * S::ULP * branch / (speed_s * speed_s).max(S::ULP)
    } else {
        0.0
    };
    assert!(
        f_t <= branch * (1.0 + slack) + abs + slack * coulomb * (k * plate + gamma * norm(v)),
        "friction {f_t} above min(viscous |v_t|, mu_C |F_n|) = {branch}: viscous {viscous}, |v_t| {speed_s}, mu_C {coulomb}, F_n {f_n}, dist {dist}, free {free}, k {k}, gamma {gamma}, v {v:?}"
    );
    // Never reverses v_t within one step: |f_t| / m <= |v_t| (exactly for
    // floats; fixed-point to its quantum, magnified by 1 / m).
    let impulse = f_t * inv_m.to_f64();
    let quantum = if S::FIXED {
        8.0 * S::ULP * inv_m.to_f64() * (1.0 + speed_s)
    } else {
        0.0
    };
    assert!(
        impulse <= speed_s + quantum,
        "friction impulse {impulse} reverses v_t ({speed_s}); mu_k dt = {mu_k_dt}, m = {m}"
    );
}

fuzz_target!(|inp: Input| {
    match inp.scalar % 4 {
        0 => check::<f32>(&inp),
        1 => check::<f64>(&inp),
        2 => check::<Q16_48>(&inp),
        _ => check::<Q32_32>(&inp),
    }
});
