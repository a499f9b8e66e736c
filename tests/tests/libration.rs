//! Frictionless libration of a single bead on the wall, docs/physics.md §2a:
//! the angle `phi` to the drive direction obeys `l phi'' = -A w² sin(phi)`,
//! so small librations have angular frequency `w sqrt(A / l)`, `l = R - a`.
//!
//! Set-up: `R = 4.5 cm`, `a = 0.3 cm`, `w = 7.54 1/s`, `mu_k = mu_C = 0`,
//! kernel defaults otherwise (`eps = 0.96`: the dashpot damps only the
//! radial bounce on the wall, not the tangential libration). The bead
//! starts on the wall co-moving with the drive (speed `w l`), `3°` ahead of
//! the drive direction; the finite amplitude lengthens the period by
//! `phi0² / 16 ≈ 2e-4`, well inside the 1 % tolerance. The period is timed
//! between the first and the last of the interpolated zero crossings of
//! `phi` over about six librations.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, World};
use swirl_tests::zero_crossing;

const PLATE: f64 = 4.5;
const RADIUS: f64 = 0.3;
const L: f64 = PLATE - RADIUS;
const OMEGA: f64 = 7.54;

/// Measured libration angular frequency (rad/s) at amplitude `a` (cm).
fn libration_frequency(amplitude: f64) -> f64 {
    let params = Params {
        plate_radius: PLATE,
        bead_radius: RADIUS,
        amplitude,
        omega: OMEGA,
        mu_k: 0.0,
        mu_c: 0.0,
        ..Params::default()
    };
    let mut world = World::<f64, 4>::new(&params).expect("params");
    let (phi, r, v) = (3.0_f64.to_radians(), L - 1e-9, OMEGA * L);
    world
        .add_bead(
            Bead::background(r * phi.cos(), r * phi.sin()).moving(-v * phi.sin(), v * phi.cos()),
        )
        .expect("bead");
    let expected_period = 2.0 * PI / (OMEGA * (amplitude / L).sqrt());
    let steps = (6.3 * expected_period / world.resolved().dt) as u64;
    let angle = |w: &World<f64, 4>| {
        let [x, y] = w.bead(0).expect("bead").position;
        let [ux, uy] = w.drive_direction();
        // Angle of the bead ahead of the drive direction.
        (ux * y - uy * x).atan2(ux * x + uy * y)
    };
    let mut crossings = Vec::new();
    let (mut prev, mut t_prev) = (angle(&world), world.time());
    for _ in 0..steps {
        world.step().expect("step");
        let (now, t) = (angle(&world), world.time());
        if (prev < 0.0) != (now < 0.0) {
            crossings.push(zero_crossing(t_prev, prev, t, now));
        }
        (prev, t_prev) = (now, t);
    }
    assert!(
        crossings.len() >= 11,
        "only {} zero crossings",
        crossings.len()
    );
    let half_periods = (crossings.len() - 1) as f64;
    let period = 2.0 * (crossings[crossings.len() - 1] - crossings[0]) / half_periods;
    2.0 * PI / period
}

fn check(amplitude: f64) {
    let want = OMEGA * (amplitude / L).sqrt();
    let got = libration_frequency(amplitude);
    println!(
        "A = {amplitude} cm: libration {got:.6} rad/s, formula {want:.6} rad/s, relative error {:.2e}",
        got / want - 1.0
    );
    assert!((got / want - 1.0).abs() < 0.01);
}

/// §2(a): `w sqrt(A / l)` within 1 % at `A = 2.5 cm`.
#[test]
fn libration_frequency_at_2_5_cm() {
    check(2.5);
}

/// §2(a): `w sqrt(A / l)` within 1 % at `A = 1 cm`.
#[test]
fn libration_frequency_at_1_cm() {
    check(1.0);
}
