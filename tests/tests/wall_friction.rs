//! A single bead sliding on the wall with Coulomb friction, docs/physics.md §2b:
//! the steady lag behind the drive direction solves
//! `sin(theta) - mu_C cos(theta) = mu_C l / A`, stable root
//! `theta = atan(mu_C) + asin(mu_C l / (A sqrt(1 + mu_C²)))`, `l = R - a`,
//! and exists only for `A >= mu_C l / sqrt(1 + mu_C²)`.
//!
//! Set-up: `R = 4.5 cm`, `a = 0.3 cm`, `m = 0.39 g`, `w = 7.54 1/s`,
//! `mu_C = 0.5`, `mu_k = 1e4 1/s`, kernel defaults otherwise (`eps = 0.96`,
//! stiffness from 1 % overlap at `A w`, 50 steps per bead-bead contact).
//! The wall overlap under the steady normal force `m w² (A cos(theta) + l)`
//! is `7e-6 cm` at `A = 2.5 cm` and `4e-6 cm` at `A = 4 cm`: it lengthens
//! `l` by under 2e-6 of itself and moves `theta` by
//! `mu_C dl / (A (cos theta + mu_C sin theta))`: 1.1e-4° and 2.7e-5°,
//! which is what the lag measured against `l = R - a` shows. The check
//! therefore uses the formula at the bead's measured mean distance `l`
//! from the plate centre, where the remaining difference is the
//! integrator's (see `check_steady_lag` for its size and tolerance).

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, World};

const PLATE: f64 = 4.5;
const RADIUS: f64 = 0.3;
const L: f64 = PLATE - RADIUS;
const OMEGA: f64 = 7.54;
const MU_C: f64 = 0.5;

fn params(amplitude: f64) -> Params {
    Params {
        plate_radius: PLATE,
        bead_radius: RADIUS,
        amplitude,
        omega: OMEGA,
        mu_c: MU_C,
        mu_k: 1.0e4,
        ..Params::default()
    }
}

/// The stable steady lag of §2(b) at arm `l`, radians.
fn lag_at(amplitude: f64, l: f64) -> f64 {
    MU_C.atan() + (MU_C * l / (amplitude * (1.0 + MU_C * MU_C).sqrt())).asin()
}

/// The stable steady lag of §2(b) at `l = R - a`, radians.
fn predicted_lag(amplitude: f64) -> f64 {
    lag_at(amplitude, L)
}

/// One bead on the wall at lag `lag` (radians) behind the drive direction
/// (which points along `+x` at `t = 0`), moving counter-clockwise along the
/// wall at the drive's angular speed: speed `w l`.
fn bead_on_wall(amplitude: f64, lag: f64) -> World<f64, 4> {
    let mut world = World::<f64, 4>::new(&params(amplitude)).expect("params");
    let (phi, r, v) = (-lag, L - 1e-9, OMEGA * L);
    world
        .add_bead(
            Bead::background(r * phi.cos(), r * phi.sin()).moving(-v * phi.sin(), v * phi.cos()),
        )
        .expect("bead");
    world
}

/// One drive period, sampled every step.
#[derive(Clone, Copy, Debug)]
struct Period {
    /// Mean lag as an angle (argument of the mean of `e^{i lag}`), radians.
    mean_lag: f64,
    /// Smallest and largest lag seen, radians (meaningful when the lag does
    /// not wrap around ±pi).
    lag_range: (f64, f64),
    /// Smallest distance of the bead centre from the plate centre.
    r_min: f64,
    /// Mean distance of the bead centre from the plate centre.
    r_mean: f64,
}

/// Lag of bead 0 behind the drive direction, in (-pi, pi].
fn lag(world: &World<f64, 4>) -> f64 {
    let [x, y] = world.bead(0).expect("bead").position;
    let [ux, uy] = world.drive_direction();
    (x * uy - y * ux).atan2(x * ux + y * uy)
}

fn run_periods(world: &mut World<f64, 4>, periods: usize) -> Vec<Period> {
    let per = (2.0 * PI / OMEGA / world.resolved().dt).round() as u64;
    (0..periods)
        .map(|_| {
            let (mut c, mut s) = (0.0, 0.0);
            let (mut lo, mut hi, mut r_min, mut r_sum) = (f64::MAX, f64::MIN, f64::MAX, 0.0);
            for _ in 0..per {
                world.step().expect("step");
                let t = lag(world);
                (c, s) = (c + t.cos(), s + t.sin());
                (lo, hi) = (lo.min(t), hi.max(t));
                let [x, y] = world.bead(0).expect("bead").position;
                r_min = r_min.min((x * x + y * y).sqrt());
                r_sum += (x * x + y * y).sqrt();
            }
            Period {
                mean_lag: s.atan2(c),
                lag_range: (lo, hi),
                r_min,
                r_mean: r_sum / per as f64,
            }
        })
        .collect()
}

/// Settles for 5 periods from lag `start`, then checks the mean lag over 3
/// periods against §2(b) at the measured arm `l` (within 1e-6°), and that
/// the bead stayed on the wall at a steady lag.
fn check_steady_lag(amplitude: f64, start: f64) {
    let mut world = bead_on_wall(amplitude, start);
    let periods = run_periods(&mut world, 8);
    let measured = &periods[5..];
    let (c, s) = measured.iter().fold((0.0, 0.0), |(c, s), p| {
        (c + p.mean_lag.cos(), s + p.mean_lag.sin())
    });
    let got = s.atan2(c).to_degrees();
    let l = measured.iter().map(|p| p.r_mean).sum::<f64>() / measured.len() as f64;
    let want = lag_at(amplitude, l).to_degrees();
    let spread = measured
        .iter()
        .map(|p| (p.lag_range.1 - p.lag_range.0).to_degrees())
        .fold(0.0, f64::max);
    let r_min = measured.iter().map(|p| p.r_min).fold(f64::MAX, f64::min);
    println!(
        "A = {amplitude} cm, start lag {:.2} deg: lag {got:.7} deg, formula at measured l {want:.7} deg \
         (at R - a {:.7} deg), difference {:.2e} deg, lag spread {spread:.2e} deg, l - (R - a) = {:.2e} cm, \
         r_min - (R - a) = {:.2e} cm",
        start.to_degrees(),
        predicted_lag(amplitude).to_degrees(),
        got - want,
        l - L,
        r_min - L
    );
    // Measured differences at the measured arm: 1.6e-8° and 2.8e-9° when
    // started at the predicted lag, 1.8e-7° and 3.1e-8° from lag 0 (the
    // last of the transient): 1e-6° is about 5 times the worst. Against
    // `l = R - a` the lag sits 1.1e-4° off: this check resolves the wall
    // compliance.
    assert!(
        (got - want).abs() < 1e-6,
        "lag {got} deg, formula at the measured l {want} deg"
    );
    // Lag swing within a period: 4e-11° from the predicted lag, 2.3e-5°
    // and 1.5e-5° from lag 0 (still settling); 1e-4° is 4 times the worst.
    assert!(spread < 1e-4, "lag not steady: spread {spread} deg");
    // On the wall means pressed into it at every step: r > R - a.
    assert!(
        r_min > L,
        "bead left the wall: r_min - (R - a) = {} cm",
        r_min - L
    );
}

/// §2(b) at `A = 2.5 cm` (formula 75.270°), starting at the predicted lag.
#[test]
fn steady_lag_at_2_5_cm_from_predicted_lag() {
    check_steady_lag(2.5, predicted_lag(2.5));
}

/// §2(b) at `A = 2.5 cm`, starting in phase with the drive (lag 0): the
/// bead must find the stable root by itself.
#[test]
fn steady_lag_at_2_5_cm_from_zero_lag() {
    check_steady_lag(2.5, 0.0);
}

/// §2(b) at `A = 4.0 cm` (formula 54.572°), starting at the predicted lag.
#[test]
fn steady_lag_at_4_cm_from_predicted_lag() {
    check_steady_lag(4.0, predicted_lag(4.0));
}

/// §2(b) at `A = 4.0 cm`, starting in phase with the drive.
#[test]
fn steady_lag_at_4_cm_from_zero_lag() {
    check_steady_lag(4.0, 0.0);
}

/// §2(b) existence limit: at `A = 1.5 cm < mu_C l / sqrt(1 + mu_C²) =
/// 1.878 cm` there is no synchronous sliding state. Started on the wall at
/// speed `w l` and lag 90° (where the drive pushes it hardest along the
/// wall), the bead falls behind, leaves the wall and never settles at a
/// constant lag: in every one of periods 2 to 12 its lag sweeps more than
/// 30° (a locked bead sweeps under 0.05°, see the tests above).
#[test]
fn no_synchronous_state_below_existence_limit() {
    let amplitude = 1.5;
    let limit = MU_C * L / (1.0 + MU_C * MU_C).sqrt();
    assert!(amplitude < limit);
    let mut world = bead_on_wall(amplitude, PI / 2.0);
    let periods = run_periods(&mut world, 12);
    let r_min = periods.iter().map(|p| p.r_min).fold(f64::MAX, f64::min);
    let sweeps: Vec<f64> = periods[1..]
        .iter()
        .map(|p| (p.lag_range.1 - p.lag_range.0).to_degrees())
        .collect();
    let means: Vec<f64> = periods.iter().map(|p| p.mean_lag.to_degrees()).collect();
    println!(
        "A = {amplitude} cm (limit {limit:.4} cm): smallest r {r_min:.3} cm (l = {L} cm), \
         lag sweep per period {sweeps:.1?} deg, mean lag per period {means:.1?} deg"
    );
    assert!(
        r_min < L - RADIUS,
        "bead never left the wall: r_min = {r_min} cm"
    );
    let least = sweeps.iter().copied().fold(f64::MAX, f64::min);
    assert!(
        least > 30.0,
        "a period with a lag sweep of only {least} deg"
    );
}
