//! A completed two-body collision in the world (velocity Verlet, unclamped
//! spring-dashpot) never gains kinetic energy of relative motion.
//!
//! What is exactly true: in continuous time `dE/dt = -gamma xi_dot² <= 0`,
//! so any `eps < 1` loses energy. The discrete step is not exact: the
//! contact starts and ends between steps and the normal is sampled, which
//! moves the rebound either way; at `n = 10` steps per contact an
//! oblique `eps = 0.9889` collision gained 0.037 % (this target found it)
//! and `eps = 0.999` up to 1.9 % (docs/robustness.md,
//! `kernel/tests/properties.rs`). So this target checks `eps <= 0.95`,
//! where the worst rebound seen at `n = 10` keeps 0.9933 of the energy. Head-on and oblique, equal and unequal
//! beads, any entry phase, every scalar type (fixed-point: up to the drift
//! its rounding of each kick allows; `Q32_32` at fine time steps and slow
//! grazing contacts does gain that much, ~0.1 %).
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::{Probe, unit};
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
    let eps = 0.05 + 0.90 * unit(u32::from(inp.eps) << 16);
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
                e <= before + noise,
                "collision gained energy: {e} > {before} (ratio {}), eps {eps}, {n_c} steps per contact",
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
