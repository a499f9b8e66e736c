//! Sanity run of the `swirl375` set-up (`Params::default()`: the paper's
//! Fig. 1 without the intruder, 375 beads, `R = 6.9 cm`, `A = 1.8 cm`,
//! 1.2 Hz), 10 drive periods in `f32` and in `f64`. A sanity check, not a
//! validation.
//!
//! What it checks: every step succeeds, the cluster ends pressed towards
//! the wall, phase-locked to the drive with its CM circling at the drive's
//! speed, lagging by a steady theta and counter-rotating (w_s < 0); the
//! bounds on theta and w_s come from the two scalars' runs (see the
//! comments at the assertions). A close-packed disk of `N` beads has radius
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
//! Measured over the last period (seed 375): f32 theta 78.29° (resultant
//! 0.9968), E_CM 0.9939 of ½ N m r_cm² w², w_s -0.1886 1/s, r_cm 0.603 cm;
//! f64 80.21° (0.9983), 0.9847, -0.1411 1/s, 0.587 cm.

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
    let (mut r_cm, mut c, mut s, mut e_cm, mut spin, mut ring) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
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
        ring += 0.5 * BEADS as f64 * params.bead_mass * (o.r_cm * params.omega).powi(2);
    }
    let n = SAMPLES as f64;
    let resultant = c.hypot(s) / n;
    let (r_cm, theta, e_cm, spin, ring) = (
        r_cm / n,
        s.atan2(c).to_degrees(),
        e_cm / n,
        spin / n,
        ring / n,
    );
    println!(
        "swirl375 {}: {} steps in {:.1} s ({:.0} ns per bead-step); r_cm from {:.4} cm to {r_cm:.4} cm \
         (R - rho = {room:.4} cm), last-period means: theta {theta:.2} deg (resultant {resultant:.4}), E_CM {e_cm:.1} \
         = {:.4} of ½ N m r_cm² w², w_s {spin:.4} 1/s",
        S::NAME,
        world.steps(),
        clock.elapsed().as_secs_f64(),
        clock.elapsed().as_secs_f64() * 1e9 / (world.steps() as f64 * BEADS as f64),
        start.r_cm,
        e_cm / ring,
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
    // Phase lock: the lag's resultant length over the period is 1 - 3e-3
    // (f32) and 1 - 2e-3 (f64); a cluster that slips against the drive
    // drops far below. 0.99 allows about 3 times the measured deficit.
    assert!(resultant > 0.99, "theta not steady: resultant {resultant}");
    // The CM circles at the drive's w: E_CM = ½ N m r_cm² w² (measured
    // 0.994 and 0.985 of it); 0.05 is about 3 times the larger deviation.
    assert!(
        (e_cm / ring - 1.0).abs() < 0.05,
        "E_CM = {e_cm}, ½ N m r_cm² w² = {ring}"
    );
    // theta and w_s are one chaotic trajectory's period means: the two
    // scalars (different trajectories of the same physics) differ by 1.9°
    // and 0.048 1/s, and an 8-period mean in f64 (periods 4-12, the Fig. 2
    // reproduction) gives w_s = -0.180 1/s. Bounds around the runs' means:
    // 5 times the theta difference, 2.5 times the w_s one (which keeps
    // w_s < 0, the counter-rotation): a change of the physics by more than
    // that fails, a different realisation of the same physics does not.
    assert!(
        (theta - 79.2).abs() < 10.0,
        "theta = {theta} deg, measured 78.3 (f32) and 80.2 (f64)"
    );
    assert!(
        (spin + 0.165).abs() < 0.12,
        "w_s = {spin} 1/s, measured -0.189 (f32) and -0.141 (f64)"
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
