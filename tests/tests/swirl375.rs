//! Sanity run of the `swirl375` set-up (`Params::default()`: the paper's
//! Fig. 1 without the intruder, 375 beads, `R = 6.9 cm`, `A = 1.8 cm`,
//! 1.2 Hz), 10 drive periods in `f32` and in `f64`. A sanity check, not a
//! validation.
//!
//! What it checks: every step succeeds, and the cluster ends pressed
//! towards the wall. A close-packed disk of `N` beads has radius
//! `rho = d sqrt(N eta)`, `eta = 2 sqrt(3) / pi` (docs/physics.md §3), here
//! `rho = 6.10 cm`; pressed against the wall, its centre of mass sits
//! `R - rho = 0.80 cm` from the plate centre (a looser round cluster less,
//! a crescent hugging the wall a little more). The beads start
//! on a random subset of a lattice centred on the plate (`r_cm` of a few
//! hundredths of a cm) and at rest; the swirling drive throws them against
//! the wall within the first period. The check requires the mean `r_cm`
//! over the last period to exceed `0.5 (R - rho)`: well beyond the start,
//! and reachable only by a cluster that is pressed against the wall, not by
//! one spread over the plate.
//!
//! About 850 000 steps of 375 beads per scalar: ~25 s each in release.

use swirl_kernel::{Params, Scalar, World};
use swirl_tests::rng;

const BEADS: usize = 375;
const PERIODS: u64 = 10;
/// Observations per period.
const SAMPLES: u64 = 50;

fn run<S: Scalar>() {
    let params = Params::default();
    let mut world =
        World::<S, BEADS>::place(&params, BEADS, &[], &mut rng(375)).expect("placement");
    let start = world.observe();
    let dt = world.resolved().dt;
    let per_period = (2.0 * core::f64::consts::PI / params.omega / dt).round() as u64;
    let eta = 2.0 * 3.0_f64.sqrt() / core::f64::consts::PI;
    let rho = params.bead_radius * (BEADS as f64 * eta).sqrt();
    let room = params.plate_radius - rho;
    let clock = std::time::Instant::now();
    world.run((PERIODS - 1) * per_period).expect("step");
    let (mut r_cm, mut c, mut s, mut e_cm, mut spin) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..SAMPLES {
        world
            .run((k + 1) * per_period / SAMPLES - k * per_period / SAMPLES)
            .expect("step");
        let o = world.observe();
        r_cm += o.r_cm;
        let theta = o.theta_deg.to_radians();
        (c, s) = (c + theta.cos(), s + theta.sin());
        e_cm += o.e_cm;
        spin += o.spin;
    }
    let n = SAMPLES as f64;
    let (r_cm, theta, e_cm, spin) = (r_cm / n, s.atan2(c).to_degrees(), e_cm / n, spin / n);
    println!(
        "swirl375 {}: {} steps in {:.1} s ({:.0} ns per bead-step); r_cm from {:.4} cm to {r_cm:.4} cm \
         (R - rho = {room:.4} cm), last-period means: theta {theta:.1} deg, E_CM {e_cm:.1}, w_s {spin:.3} 1/s",
        S::NAME,
        world.steps(),
        clock.elapsed().as_secs_f64(),
        clock.elapsed().as_secs_f64() * 1e9 / (world.steps() as f64 * BEADS as f64),
        start.r_cm,
    );
    assert!(
        start.r_cm < 0.1 * room,
        "start not centred: r_cm = {}",
        start.r_cm
    );
    assert!(
        r_cm > 0.5 * room,
        "cluster not pressed towards the wall: r_cm = {r_cm} cm, R - rho = {room} cm"
    );
}

/// `swirl375`, `f32`: 10 periods without error, cluster pressed outwards.
#[test]
fn swirl375_f32() {
    run::<f32>();
}

/// `swirl375`, `f64`: 10 periods without error, cluster pressed outwards.
#[test]
fn swirl375_f64() {
    run::<f64>();
}
