//! Frictionless libration of a single bead on the wall, docs/physics.md §2a:
//! the angle `phi` to the drive direction obeys `l phi'' = -A w² sin(phi)`,
//! so small librations have angular frequency `w sqrt(A / l)`, `l = R - a`.
//!
//! Set-up: `R = 4.5 cm`, `a = 0.3 cm`, `w = 7.54 1/s`, `mu_k = mu_C = 0`,
//! kernel defaults otherwise (`eps = 0.96`: the dashpot damps only the
//! radial bounce on the wall, not the tangential libration). The bead
//! starts on the wall co-moving with the drive (speed `w l`), `3°` ahead of
//! the drive direction. At that amplitude the pendulum's exact frequency is
//! `w sqrt(A / l) AGM(1, cos(phi0 / 2))` (complete elliptic integral by the
//! arithmetic-geometric mean), 1.713e-4 below the small-angle value; the
//! test compares with the exact one, so what remains is the integrator's
//! error. The period is timed between the first and the last of the
//! interpolated zero crossings of `phi` over about six librations.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, World};
use swirl_tests::zero_crossing;

const PLATE: f64 = 4.5;
const RADIUS: f64 = 0.3;
const L: f64 = PLATE - RADIUS;
const OMEGA: f64 = 7.54;
/// Starting angle ahead of the drive direction (rad): the amplitude.
const PHI0: f64 = 3.0 * PI / 180.0;

/// Arithmetic-geometric mean.
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..32 {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    a
}

/// Exact libration angular frequency at amplitude `PHI0` (pendulum with
/// `g / l = A w² / l`): `w0 AGM(1, cos(PHI0 / 2))`.
fn pendulum_frequency(amplitude: f64) -> f64 {
    OMEGA * (amplitude / L).sqrt() * agm(1.0, (0.5 * PHI0).cos())
}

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
    let (phi, r, v) = (PHI0, L - 1e-9, OMEGA * L);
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
    let want = pendulum_frequency(amplitude);
    let got = libration_frequency(amplitude);
    println!(
        "A = {amplitude} cm: libration {got:.7} rad/s, pendulum at 3° {want:.7} rad/s \
         (small-angle {:.7}), relative error {:.2e}",
        OMEGA * (amplitude / L).sqrt(),
        got / want - 1.0
    );
    // Measured: -2.4e-5 at A = 1 cm, -4.0e-6 at A = 2.5 cm; 1e-4 is 4 times
    // the worst and 1.7 times smaller than the amplitude correction, so
    // the small-angle formula would fail it.
    assert!((got / want - 1.0).abs() < 1e-4);
}

/// §2(a): the pendulum frequency within 1e-4 at `A = 2.5 cm`.
#[test]
fn libration_frequency_at_2_5_cm() {
    check(2.5);
}

/// §2(a): the pendulum frequency within 1e-4 at `A = 1 cm`.
#[test]
fn libration_frequency_at_1_cm() {
    check(1.0);
}
