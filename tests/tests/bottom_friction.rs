//! A lone bead with bottom friction only, docs/physics.md §2f: in the plate
//! frame `z'' = A w² e^{iwt} - mu_b z'` (`z = x + iy`), solved exactly by
//!
//! ```text
//! z(t) = z0 + C (e^{iwt} - 1) + (v0 - iwC) (1 - e^{-mu_b t}) / mu_b,
//! C = -A w / (w - i mu_b),
//! ```
//!
//! a circular orbit of radius `|C| = A w / sqrt(w² + mu_b²)` in the plate
//! frame (in the lab: radius `A mu_b / sqrt(w² + mu_b²)`, lagging the plate
//! by `atan(w / mu_b)`) about a centre that the transient
//! `(v0 - iwC) e^{-mu_b t}` moves to `z0 - C + (v0 - iwC) / mu_b`.
//!
//! Set-up: the Fig. 1 plate (`R = 6.9 cm`, `d = 0.3 cm`, `A = 1.8 cm`,
//! `w = 7.54 1/s`, kernel defaults: 84 846 steps per period), the bead at
//! rest at `z0 = C (1 + i w / mu_b)`, so that the orbit's final centre is
//! the plate centre and the bead never comes near the wall (it stays within
//! `|C| (1 + w / mu_b)` of the centre: 4.8 cm at the smallest `mu_b` below,
//! the wall contact begins at 6.6 cm). Three drags, `mu_b = w / 2, w, 3 w`
//! (lab lags 63.4°, 45°, 18.4°), three drive periods each (the transient
//! decays by `e^{-3 pi}` at the smallest), in every scalar. Measured: the
//! largest distance between the bead and the exact `z(t)` over every step,
//! relative to `A`, and the steady lab-frame radius and lag from the last
//! period.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Fixed, Params, Q32_32, Scalar, World};

const PLATE: f64 = 6.9;
const AMPLITUDE: f64 = 1.8;
const OMEGA: f64 = 7.54;
const PERIODS: u64 = 3;

/// Complex numbers as `(re, im)`: just what the closed form needs.
type C64 = (f64, f64);

fn mul(a: C64, b: C64) -> C64 {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn div(a: C64, b: C64) -> C64 {
    let n = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / n, (a.1 * b.0 - a.0 * b.1) / n)
}

fn expi(phase: f64) -> C64 {
    (phase.cos(), phase.sin())
}

/// The exact solution of §2f for drag `mu` and drive acceleration
/// `gain A w²`, from rest at `z0`.
struct Exact {
    mu: f64,
    c: C64,
    z0: C64,
}

/// `C = -A w / (w - i mu)`, times `gain`.
fn orbit(mu: f64, gain: f64) -> C64 {
    div((-gain * AMPLITUDE * OMEGA, 0.0), (OMEGA, -mu))
}

/// The start at rest from which the final orbit of drag `mu` (unit gain)
/// is centred on the plate: `z0 = C (1 + i w / mu)`.
fn centred_start(mu: f64) -> C64 {
    mul(orbit(mu, 1.0), (1.0, OMEGA / mu))
}

impl Exact {
    /// Position at time `t`.
    fn at(&self, t: f64) -> C64 {
        let (w, mu) = (OMEGA, self.mu);
        let orbit = mul(self.c, (expi(w * t).0 - 1.0, expi(w * t).1));
        let kick = mul((0.0, -w), self.c); // v0 - i w C with v0 = 0
        let decay = (1.0 - (-mu * t).exp()) / mu;
        (
            self.z0.0 + orbit.0 + kick.0 * decay,
            self.z0.1 + orbit.1 + kick.1 * decay,
        )
    }
}

/// What one run measured.
struct Run {
    /// Largest `|z - z_exact| / A` over every step.
    max_error: f64,
    /// Mean lab-frame radius over the last period, of the bead and of the
    /// closed form (the transient's remains included).
    lab_radius: (f64, f64),
    /// Mean lab-frame lag behind the plate over the last period, degrees,
    /// of the bead and of the closed form.
    lab_lag_deg: (f64, f64),
}

/// The closed form for the constants as `S` holds them: the drive's
/// acceleration `A w² dt² / d` and the drag per step `mu_b dt`, each
/// rounded into `S` (relative changes of 1e-16 in f64, 3e-8 in f32, but up
/// to 3.5e-3 for the drive in I32F32, whose `2^-32` is 0.7 % of it; the
/// orbit scales with the drive, so that rounding alone would move the bead
/// by up to `3.5e-3 |C|`).
fn exact_in<S: Scalar>(mu: f64, dt: f64, z0: C64) -> Exact {
    let d = Params::default().bead_radius;
    let drive = AMPLITUDE * OMEGA * OMEGA * dt * dt / d;
    let gain = S::from_f64(drive).to_f64() / drive;
    let mu = S::from_f64(mu * dt).to_f64() / dt;
    Exact {
        mu,
        c: orbit(mu, gain),
        z0,
    }
}

fn run<S: Scalar>(mu: f64) -> Run {
    let params = Params {
        plate_radius: PLATE,
        amplitude: AMPLITUDE,
        omega: OMEGA,
        mu_b: mu,
        ..Params::default()
    };
    let mut world = World::<S, 4>::new(&params).expect("params");
    let z0 = centred_start(mu);
    world.add_bead(Bead::background(z0.0, z0.1)).expect("bead");
    let dt = world.resolved().dt;
    let start = world.bead(0).expect("bead").position;
    let exact = exact_in::<S>(mu, dt, (start[0], start[1]));
    let per = (2.0 * PI / OMEGA / dt).round() as u64;
    let mut max_error = 0.0f64;
    let (mut radius, mut lag) = ([0.0; 2], [(0.0, 0.0); 2]);
    for step in 1..=PERIODS * per {
        world.step().expect("no wall contact, no runaway");
        let t = world.time();
        let [x, y] = world.bead(0).expect("bead").position;
        let (ex, ey) = exact.at(t);
        max_error = max_error.max((x - ex).hypot(y - ey) / AMPLITUDE);
        if step > (PERIODS - 1) * per {
            // Lab frame: plate frame plus the plate's offset A e^{iwt}.
            let [lx, ly] = world.lab_position(0).expect("bead");
            let (ux, uy) = expi(OMEGA * t);
            let exact_lab = (ex + AMPLITUDE * ux, ey + AMPLITUDE * uy);
            for (k, (px, py)) in [(lx, ly), exact_lab].into_iter().enumerate() {
                radius[k] += px.hypot(py) / per as f64;
                let behind = OMEGA * t - py.atan2(px);
                lag[k] = (lag[k].0 + behind.cos(), lag[k].1 + behind.sin());
            }
        }
    }
    let deg = |(c, s): (f64, f64)| s.atan2(c).to_degrees();
    Run {
        max_error,
        lab_radius: (radius[0], radius[1]),
        lab_lag_deg: (deg(lag[0]), deg(lag[1])),
    }
}

/// Runs the three drags in `S` and checks the trajectory within `tolerance`
/// of `A` at every step.
fn check<S: Scalar>(tolerance: f64) {
    for mu in [0.5 * OMEGA, OMEGA, 3.0 * OMEGA] {
        let r = run::<S>(mu);
        let hyp = OMEGA.hypot(mu);
        println!(
            "{} mu_b = {mu:.2} 1/s: max |z - z_exact| / A = {:.2e}; last period: lab radius {:.6} cm \
             (closed form {:.6}, steady {:.6}), lab lag {:.4} deg (closed form {:.4}, steady {:.4})",
            S::NAME,
            r.max_error,
            r.lab_radius.0,
            r.lab_radius.1,
            AMPLITUDE * mu / hyp,
            r.lab_lag_deg.0,
            r.lab_lag_deg.1,
            (OMEGA / mu).atan().to_degrees()
        );
        assert!(
            r.max_error < tolerance,
            "{} mu_b = {mu}: max error {:.3e} of A, tolerance {tolerance:.1e}",
            S::NAME,
            r.max_error
        );
    }
}

#[test]
fn lone_bead_with_bottom_friction_follows_the_exact_orbit_f64() {
    check::<f64>(TOLERANCE_F64);
}

#[test]
fn lone_bead_with_bottom_friction_follows_the_exact_orbit_f32() {
    check::<f32>(TOLERANCE_F32);
}

#[test]
fn lone_bead_with_bottom_friction_follows_the_exact_orbit_i16f48() {
    check::<Fixed>(TOLERANCE_F64);
}

#[test]
fn lone_bead_with_bottom_friction_follows_the_exact_orbit_i32f32() {
    check::<Q32_32>(TOLERANCE_I32F32);
}

/// f64 and I16F48: the integrator's own error, first order in `dt`. The
/// drag sees the half-step velocity, half a step late, which changes the
/// orbit by `w mu dt / (2 sqrt(w² + mu²))` of `|C|`, and its explicit-Euler
/// decay `1 - mu dt` per step is faster than `e^{-mu dt}` by `mu dt / 2` of
/// the rate, which moves the transient by up to `e^{-1} mu dt / 2` of its
/// size `w |C| / mu`: at `mu = w / 2` (`w dt = 7.4e-5`) 1.5e-5 and 1.2e-5
/// of `A`. Measured 2.53e-5, 2.20e-5 and 1.11e-5 of `A` (both types, the
/// same digits): 1e-4 is 4 times the worst.
const TOLERANCE_F64: f64 = 1e-4;

/// f32: the same plus rounding. The half kicks add `~1e-8 d` to velocities
/// of `~5e-4 d` per step, rounding each by up to `2^-24` of it, and the
/// drift rounds positions of `~5 d`: measured 4.52e-5, 2.62e-5 and 1.18e-5
/// of `A`; 2e-4 is 4 times the worst.
const TOLERANCE_F32: f64 = 2e-4;

/// I32F32: its `2^-32` is 0.7 % of the drive's acceleration per step
/// (3.3e-8 `d`), a rounding the closed form takes in (`exact_in`). What is
/// left is the rounding of the products, biased by about 0.02 of a last
/// place per kick (`tests/tests/fixed_point.rs`, the Coulomb lag): under the drag a bias `b` per
/// step becomes a drift of the orbit at `b / (mu dt)`, `0.04 q n / (mu dt)`
/// over `n` steps, 1.1e-2, 5.3e-3 and 1.8e-3 of `A` at the three drags.
/// Measured 4.55e-3, 3.32e-3 and 5.28e-4 of `A`: 2e-2 is 4 times the worst.
const TOLERANCE_I32F32: f64 = 2e-2;
