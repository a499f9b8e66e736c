//! A completed two-body collision in the world (velocity Verlet, unclamped
//! spring-dashpot) with `eps < 1` never gains kinetic energy of relative
//! motion when the step resolves it; and never gains more than the
//! discretisation's bound when it does not.
//!
//! What is exactly true: in continuous time `dE/dt = -gamma xi_dot² <= 0`,
//! so any `eps < 1` loses energy. The discrete step starts and ends the
//! contact between steps, which moves the rebound either way by up to
//! `DISCRETE_COLLISION_GAIN / n²` of the normal energy (`n` the pair's
//! steps per contact; measured 3.71 / n², bound 6 / n²). So: when
//! `collisions_dissipate(eps, n)` (the dashpot's loss `1 - eps²` exceeds
//! that), the energy after is at most the energy before; otherwise (`eps`
//! up to 1, coarse steps) at most `1 + 6 / n²` times it. Head-on and
//! oblique, equal and unequal beads, any entry phase, 10..200 steps per
//! contact, every scalar type (fixed-point: plus the drift its rounding of
//! each kick allows; `Q32_32` at fine time steps and slow grazing contacts
//! does gain that much, ~0.1 %). The first version of this target, with a
//! bare `eps <= 0.99`, found the gain (docs/robustness.md).
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::{Probe, unit};
use swirl_kernel::params::{
    DISCRETE_COLLISION_GAIN, collision_rounding_gain, collisions_dissipate, contact_time,
};
use swirl_kernel::{Bead, Params, Q16_48, Q32_32, Stiffness, TimeStep, World};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    eps: u16,
    steps_per_contact: u16,
    radius: u16,
    mass: u16,
    impact: u16,
    speed: u16,
    phase: u16,
    spin: u32,
}

fn check<S: Probe>(inp: &Input) {
    let base = Params::default();
    let Ok(resolved) = base.validate() else {
        return;
    };
    let eps = (0.05 + 0.95 * unit(u32::from(inp.eps) << 16) * 1.000_1).min(1.0);
    let n_c = 10.0 + 190.0 * unit(u32::from(inp.steps_per_contact) << 16);
    let params = Params {
        plate_radius: 100.0 * base.bead_radius,
        amplitude: 1e-6 * base.bead_radius,
        eps,
        stiffness: Stiffness::Direct(resolved.stiffness),
        time_step: TimeStep::PerContact(n_c),
        ..base
    };
    let Ok(mut world) = World::<S, 2>::new(&params) else {
        return;
    };
    let (d, m) = (params.bead_radius, params.bead_mass);
    let radius = d * 2f64.powf(-1.0 + 3.0 * unit(u32::from(inp.radius) << 16));
    let mass = m * 2f64.powf(-1.0 + 5.0 * unit(u32::from(inp.mass) << 16));
    let reach = d + radius;
    let b = 0.95 * reach * unit(u32::from(inp.impact) << 16);
    let speed =
        base.amplitude * base.omega * 2f64.powf(-3.0 + 4.0 * unit(u32::from(inp.speed) << 16));
    let dt = world.resolved().dt;
    // Start apart along x by the distance covered in `phase` steps.
    let gap = speed * dt * 3.0 * unit(u32::from(inp.phase) << 16);
    let x = (reach * reach - b * b).sqrt() + gap + 1e-9 * d;
    let a = unit(inp.spin) * core::f64::consts::TAU;
    let (c, s) = (a.cos(), a.sin());
    let rot = |x: f64, y: f64| (c * x - s * y, s * x + c * y);
    let (x1, y1) = rot(x, b);
    let (vx, vy) = rot(-speed, 0.0);
    if world.add_bead(Bead::background(0.0, 0.0)).is_err()
        || world
            .add_bead(Bead::intruder(x1, y1, radius, mass).moving(vx, vy))
            .is_err()
    {
        return;
    }
    let m_eff = m * mass / (m + mass);
    let ke = |w: &World<S, 2>| {
        let (Some(p), Some(q)) = (w.bead(0), w.bead(1)) else {
            return (0.0, 0.0, 0.0);
        };
        let dv = [q.velocity[0] - p.velocity[0], q.velocity[1] - p.velocity[1]];
        let dp = [q.position[0] - p.position[0], q.position[1] - p.position[1]];
        let dist = dp[0].hypot(dp[1]);
        (
            0.5 * m_eff * (dv[0] * dv[0] + dv[1] * dv[1]),
            dist,
            dp[0] * dv[0] + dp[1] * dv[1],
        )
    };
    // The pair's own steps per contact (a lighter pair's contact is shorter).
    let n_pair = contact_time(m_eff, resolved.stiffness, eps) / dt;
    // Floats round every position each step: allow the drift that can
    // cause (`f32`: up to ~1e-3 at fine steps and slow impacts).
    let rounding = if S::FIXED {
        0.0
    } else {
        let w = (resolved.stiffness / m_eff).sqrt();
        collision_rounding_gain(S::ULP / 2.0, w, x1.hypot(y1) + reach, speed)
    };
    let allowed = rounding
        + if collisions_dissipate(eps, n_pair) {
            1.0
        } else {
            1.0 + DISCRETE_COLLISION_GAIN / (n_pair * n_pair)
        };
    let (before, _, _) = ke(&world);
    // Fixed-point rounds every half kick to its quantum `q` (a velocity of
    // `q d / dt`): over `k` steps the relative velocity may drift by up to
    // `2 sqrt(2) k q d / dt`, an energy of `m_eff |v| that`. Floats: none.
    let quantum = if S::FIXED {
        2.0 * 2f64.sqrt() * S::ULP * d / dt
    } else {
        0.0
    };
    let mut touched = false;
    for k in 1..(4.0 * n_c) as usize + 40 {
        if world.step().is_err() {
            return;
        }
        let (e, dist, closing) = ke(&world);
        if dist < reach {
            touched = true;
        } else if touched && closing > 0.0 {
            let noise = m_eff * (2.0 * before / m_eff).sqrt() * quantum * k as f64;
            assert!(
                e <= before * allowed + noise,
                "collision gained energy: {e} > {before} (ratio {}, allowed {allowed}), eps {eps}, {n_pair} steps per contact",
                e / before
            );
            return;
        }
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
