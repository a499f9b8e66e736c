//! Rebound restitution and contact duration of the linear spring-dashpot,
//! docs/physics.md §1, in the kernel's convention "contact ends when `xi = 0`"
//! (force not clamped at zero):
//!
//! - the ratio of the normal velocities after and before a contact is
//!   `eps` exactly;
//! - the contact lasts `t_c = pi / w_d`, `w_d = sqrt(w0² - b²)`,
//!   `w0² = k / m_eff`, `b = gamma / (2 m_eff)`,
//!   `gamma = -2 ln(eps) sqrt(m_eff k) / sqrt(pi² + ln² eps)`, with
//!   `m_eff = m / 2` for two background beads and `m_eff = m` at the wall.
//!
//! The velocity Verlet integrator's error is first order in `dt` and depends
//! on the phase at which the contact begins, so every case is run at 40
//! entry phases (the initial gap shifted by `(i + 0.04) / 40` of one step's
//! travel, `i = 0..40`: the offset keeps clear of the phase-0 case where
//! rounding decides whether a zero overlap counts as contact) and the worst
//! case is checked. The worst case is near phase 0 for `eps` close to 1: the
//! unclamped dashpot force jumps to `gamma v0` at contact, and sampling it one
//! step late or early costs up to `2 b dt` in restitution. The drive is made negligible: `A = 1e-9 cm`
//! with the stiffness given directly, so the body force `A w²` changes the
//! velocity by ~1e-10 of the impact speed during a contact; wall friction is
//! off (`mu_k = mu_C = 0`) and the wall impact is radial anyway.
//!
//! `steps` counts time steps per contact duration *of the contact under
//! test*: for the wall that is `t_c(m_eff = m) / dt`, √2 times the kernel's
//! `steps_per_contact` (which refers to two background beads), a stricter
//! resolution than the kernel's default gives the wall.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, Stiffness, TimeStep, World};
use swirl_tests::zero_crossing;

/// Bead radius `d` (cm), mass `m` (g), stiffness `k` (g/s²), impact speed (cm/s).
const D: f64 = 0.3;
const M: f64 = 0.39;
const K: f64 = 1.0e7;
const V0: f64 = 10.0;
const PLATE: f64 = 6.9;
const EPS_ALL: [f64; 5] = [0.3, 0.6, 0.9, 0.96, 1.0];
const PHASES: usize = 40;

/// `t_c = pi / w_d` of docs/physics.md §1, computed here from the formulas.
fn contact_duration(m_eff: f64, k: f64, eps: f64) -> f64 {
    let l = eps.ln();
    let gamma = -2.0 * l * (m_eff * k).sqrt() / (PI * PI + l * l).sqrt();
    let b = gamma / (2.0 * m_eff);
    PI / (k / m_eff - b * b).sqrt()
}

fn params(eps: f64, dt: f64) -> Params {
    Params {
        bead_radius: D,
        bead_mass: M,
        plate_radius: PLATE,
        amplitude: 1.0e-9,
        omega: 7.54,
        eps,
        mu_k: 0.0,
        mu_c: 0.0,
        mu_b: 0.0,
        stiffness: Stiffness::Direct(K),
        time_step: TimeStep::Direct(dt),
    }
}

/// One measured contact.
#[derive(Clone, Copy, Debug)]
struct Rebound {
    /// `-v_n(after) / v_n(before)`.
    restitution: f64,
    /// Time between the interpolated zero crossings of the overlap.
    duration: f64,
}

/// Runs one contact. `overlap(world)` is the overlap (units of `d`) and
/// `normal_speed(world)` the approach speed along the normal (cm/s,
/// positive when approaching).
fn run_contact(
    mut world: World<f64, 4>,
    overlap: impl Fn(&World<f64, 4>) -> f64,
    normal_speed: impl Fn(&World<f64, 4>) -> f64,
    max_steps: usize,
) -> Rebound {
    let dt = world.resolved().dt;
    let before = normal_speed(&world);
    let (mut entry, mut exit) = (None, None);
    let mut prev = overlap(&world);
    assert!(prev < 0.0, "the bodies must start apart");
    for n in 1..=max_steps {
        world.step().expect("contact step");
        let xi = overlap(&world);
        if entry.is_none() && prev < 0.0 && xi >= 0.0 {
            entry = Some(zero_crossing((n - 1) as f64, prev, n as f64, xi));
        } else if entry.is_some() && prev >= 0.0 && xi < 0.0 {
            exit = Some(zero_crossing((n - 1) as f64, prev, n as f64, xi));
            // Apart: the velocities are final after this step's second kick.
            world.run(2).expect("free flight");
            break;
        }
        prev = xi;
    }
    let (Some(entry), Some(exit)) = (entry, exit) else {
        panic!("contact did not complete within {max_steps} steps");
    };
    assert!(overlap(&world) < 0.0);
    Rebound {
        restitution: -normal_speed(&world) / before,
        duration: (exit - entry) * dt,
    }
}

/// Two background beads meeting head-on at relative speed `V0`, with
/// `steps` steps per contact and the entry phase `phase` in `[0, 1)` of a
/// step. Returns the rebound and the formula's `t_c`.
fn bead_bead(eps: f64, steps: f64, phase: f64) -> (Rebound, f64) {
    let t_c = contact_duration(0.5 * M, K, eps);
    let dt = t_c / steps;
    let mut world = World::<f64, 4>::new(&params(eps, dt)).expect("params");
    let gap = (3.0 + phase) * V0 * dt;
    let half = D + 0.5 * gap;
    world
        .add_bead(Bead::background(-half, 0.0).moving(0.5 * V0, 0.0))
        .expect("bead 0");
    world
        .add_bead(Bead::background(half, 0.0).moving(-0.5 * V0, 0.0))
        .expect("bead 1");
    let overlap = |w: &World<f64, 4>| {
        let (a, b) = (w.position(0).expect("0"), w.position(1).expect("1"));
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        2.0 - (dx * dx + dy * dy).sqrt()
    };
    let approach = |w: &World<f64, 4>| {
        let (a, b) = (w.bead(0).expect("0"), w.bead(1).expect("1"));
        let (dx, dy) = (b.position[0] - a.position[0], b.position[1] - a.position[1]);
        let r = (dx * dx + dy * dy).sqrt();
        let (dvx, dvy) = (b.velocity[0] - a.velocity[0], b.velocity[1] - a.velocity[1]);
        -(dvx * dx + dvy * dy) / r
    };
    let max = (10.0 * steps) as usize + 100;
    (run_contact(world, overlap, approach, max), t_c)
}

/// A background bead hitting the wall radially at speed `V0`.
fn bead_wall(eps: f64, steps: f64, phase: f64) -> (Rebound, f64) {
    let t_c = contact_duration(M, K, eps);
    let dt = t_c / steps;
    let mut world = World::<f64, 4>::new(&params(eps, dt)).expect("params");
    let free = PLATE - D;
    let gap = (3.0 + phase) * V0 * dt;
    world
        .add_bead(Bead::background(free - gap, 0.0).moving(V0, 0.0))
        .expect("bead");
    let overlap = |w: &World<f64, 4>| {
        let p = w.position(0).expect("bead");
        (p.x * p.x + p.y * p.y).sqrt() - free / D
    };
    let approach = |w: &World<f64, 4>| {
        let b = w.bead(0).expect("0");
        let [x, y] = b.position;
        (b.velocity[0] * x + b.velocity[1] * y) / (x * x + y * y).sqrt()
    };
    let max = (10.0 * steps) as usize + 100;
    (run_contact(world, overlap, approach, max), t_c)
}

/// Worst relative errors over the entry phases: `(restitution, duration)`.
fn worst(case: fn(f64, f64, f64) -> (Rebound, f64), eps: f64, steps: f64) -> (f64, f64) {
    (0..PHASES)
        .map(|i| {
            let (r, t_c) = case(eps, steps, (i as f64 + 0.04) / PHASES as f64);
            (
                (r.restitution / eps - 1.0).abs(),
                (r.duration / t_c - 1.0).abs(),
            )
        })
        .fold((0.0, 0.0), |(a, b), (x, y)| (a.max(x), b.max(y)))
}

/// Checks every `eps` at `steps` per contact: restitution within 0.5 % of
/// `eps`, duration within 2 % of `t_c`.
fn check(name: &str, case: fn(f64, f64, f64) -> (Rebound, f64), eps_set: &[f64], steps: f64) {
    let mut failures = Vec::new();
    for &eps in eps_set {
        let (e_err, t_err) = worst(case, eps, steps);
        println!(
            "{name} eps={eps} steps={steps}: worst restitution error {:.3e}, duration error {:.3e}",
            e_err, t_err
        );
        if e_err > 0.005 || t_err > 0.02 {
            failures.push((eps, e_err, t_err));
        }
    }
    assert!(
        failures.is_empty(),
        "{name} at {steps} steps per contact: (eps, restitution error, duration error) {failures:?}"
    );
}

/// docs/physics.md §1 (unclamped): bead-bead rebound `eps`, duration `pi / w_d`
/// with `m_eff = m / 2`, at 500 steps per contact.
#[test]
fn bead_bead_rebound_at_500_steps_per_contact() {
    check("bead-bead", bead_bead, &EPS_ALL, 500.0);
}

/// docs/physics.md §1 (unclamped): bead-wall rebound `eps`, duration `pi / w_d`
/// with `m_eff = m`, at 500 steps per wall contact.
#[test]
fn bead_wall_rebound_at_500_steps_per_contact() {
    check("bead-wall", bead_wall, &EPS_ALL, 500.0);
}

/// docs/physics.md §1 (unclamped), the paper's regime `eps` in {0.96, 1}, at the
/// kernel's default 50 steps per bead-bead contact.
#[test]
fn bead_bead_rebound_at_default_resolution() {
    check("bead-bead", bead_bead, &[0.96, 1.0], 50.0);
}

/// docs/physics.md §1 (unclamped), `eps` in {0.96, 1}, at 50 steps per *wall*
/// contact (the kernel's default gives the wall 50 √2 ≈ 71).
#[test]
fn bead_wall_rebound_at_default_resolution() {
    check("bead-wall", bead_wall, &[0.96, 1.0], 50.0);
}

/// Prints the table of `docs/integrator.md`: worst-case relative errors of
/// restitution and contact duration against steps per contact. Run with
/// `cargo test -p swirl-tests --test restitution -- --ignored --nocapture`.
#[test]
#[ignore = "prints the accuracy table of docs/integrator.md"]
fn integrator_accuracy_table() {
    for (name, case) in [
        (
            "bead-bead",
            bead_bead as fn(f64, f64, f64) -> (Rebound, f64),
        ),
        ("bead-wall", bead_wall),
    ] {
        println!(
            "\n{name}: worst restitution error / worst duration error over {PHASES} entry phases\n"
        );
        println!("| eps | 50 | 100 | 200 | 500 |");
        println!("| --- | --- | --- | --- | --- |");
        for eps in EPS_ALL {
            let cells: Vec<String> = [50.0, 100.0, 200.0, 500.0]
                .iter()
                .map(|&s| {
                    let (e, t) = worst(case, eps, s);
                    format!("{:.2e} / {:.2e}", e, t)
                })
                .collect();
            println!("| {eps} | {} |", cells.join(" | "));
        }
    }
}
