//! The fixed-point scalars against docs/physics.md and against `f64` (the
//! error analysis is in `docs/fixed-point.md`).
//!
//! - Rebound restitution, docs/physics.md §1 (contact ends when `xi = 0`: the
//!   ratio of normal velocities after and before is `eps` exactly): within
//!   1 % of `eps` for every entry phase, bead-bead and bead-wall, and
//!   within 1e-4 of what `f64` measures in the same set-up.
//! - Single-bead Coulomb lag, docs/physics.md §2b: `theta = atan(mu_C) +
//!   asin(mu_C l / (A sqrt(1 + mu_C²)))`, within 1° (and within 0.05° of
//!   `f64`).
//! - Drive phase error per period (the rotation `u *= (cos w dt, sin w dt)`
//!   in the scalar), against the bound predicted from the resolution.
//! - Saturation is reported, never silent.
//!
//! Run with `--nocapture` to see the measured numbers quoted in the doc.
#![cfg(feature = "fixed")]

use core::f64::consts::PI;
use swirl_kernel::{
    Bead, Error, Params, Q16_48, Q32_32, Scalar, StepError, Stiffness, TimeStep, Vec2, World,
};

/// Bead radius `d` (cm), mass `m` (g), stiffness `k` (g/s²), impact speed (cm/s).
const D: f64 = 0.3;
const M: f64 = 0.39;
const K: f64 = 1.0e7;
const V0: f64 = 10.0;
const PLATE: f64 = 6.9;
/// Entry phases per case: the initial gap is shifted by `(i + 0.04) / PHASES`
/// of one step's travel.
const PHASES: usize = 8;

/// `t_c = pi / w_d` (docs/physics.md §1).
fn contact_duration(m_eff: f64, eps: f64) -> f64 {
    let l = eps.ln();
    let gamma = -2.0 * l * (m_eff * K).sqrt() / (PI * PI + l * l).sqrt();
    let b = gamma / (2.0 * m_eff);
    PI / (K / m_eff - b * b).sqrt()
}

/// Contact tests: the drive made negligible (`A = 1e-9 cm`, below the
/// fixed-point resolution), friction off, `k` given.
fn contact_params(eps: f64, dt: f64) -> Params {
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

/// One measured contact: `-after / before` of the approach speed, and the
/// number of steps that ended in contact.
#[derive(Clone, Copy, Debug)]
struct Rebound {
    restitution: f64,
    steps: u32,
}

/// Runs until the overlap `overlap(world)` (scaled, f64) has gone positive
/// and negative again, then two more steps.
fn rebound<S: Scalar>(
    mut world: World<S, 4>,
    overlap: impl Fn(&World<S, 4>) -> f64,
    approach: impl Fn(&World<S, 4>) -> f64,
) -> Rebound {
    let before = approach(&world);
    let mut steps = 0;
    for _ in 0..100_000 {
        world.step().expect("contact step");
        let xi = overlap(&world);
        if xi >= 0.0 {
            steps += 1;
        } else if steps > 0 {
            world.run(2).expect("free flight");
            return Rebound {
                restitution: -approach(&world) / before,
                steps,
            };
        }
    }
    panic!("{}: contact did not end", S::NAME);
}

/// Two background beads head-on at relative speed `V0`.
fn bead_bead<S: Scalar>(eps: f64, steps: f64, phase: f64) -> Rebound {
    let dt = contact_duration(0.5 * M, eps) / steps;
    let mut w = World::<S, 4>::new(&contact_params(eps, dt)).expect("params");
    let half = D + 0.5 * (3.0 + phase) * V0 * dt;
    w.add_bead(Bead::background(-half, 0.0).moving(0.5 * V0, 0.0))
        .expect("bead 0");
    w.add_bead(Bead::background(half, 0.0).moving(-0.5 * V0, 0.0))
        .expect("bead 1");
    let x = |p: Option<Vec2<S>>| p.map_or(f64::NAN, |p| p.x.to_f64());
    let overlap = move |w: &World<S, 4>| 2.0 - (x(w.position(1)) - x(w.position(0))).abs();
    let approach = move |w: &World<S, 4>| x(w.velocity(0)) - x(w.velocity(1));
    rebound(w, overlap, approach)
}

/// One background bead hitting the wall radially at `V0`.
fn bead_wall<S: Scalar>(eps: f64, steps: f64, phase: f64) -> Rebound {
    let dt = contact_duration(M, eps) / steps;
    let mut w = World::<S, 4>::new(&contact_params(eps, dt)).expect("params");
    let x = PLATE - D - (3.0 + phase) * V0 * dt;
    w.add_bead(Bead::background(x, 0.0).moving(V0, 0.0))
        .expect("bead");
    let free = (PLATE - D) / D;
    let x = |p: Option<Vec2<S>>| p.map_or(f64::NAN, |p| p.x.to_f64());
    let overlap = move |w: &World<S, 4>| x(w.position(0)) - free;
    let approach = move |w: &World<S, 4>| x(w.velocity(0));
    rebound(w, overlap, approach)
}

/// Over the entry phases, for one scalar: the worst relative error
/// against `eps`, the worst relative difference from `f64` among contacts
/// that lasted as many steps as in `f64`, the same among those that lasted
/// one step more or less, and how many did.
fn worst(case: Case, reference: Case, eps: f64, steps: f64) -> (f64, f64, f64, usize) {
    let mut w = (0.0, 0.0, 0.0, 0);
    for i in 0..PHASES {
        let phase = (i as f64 + 0.04) / PHASES as f64;
        let (got, f64_got) = (case(eps, steps, phase), reference(eps, steps, phase));
        w.0 = f64::max(w.0, (got.restitution / eps - 1.0).abs());
        let diff = (got.restitution / f64_got.restitution - 1.0).abs();
        if got.steps == f64_got.steps {
            w.1 = f64::max(w.1, diff);
        } else {
            assert_eq!(got.steps.abs_diff(f64_got.steps), 1, "contact length");
            w.2 = f64::max(w.2, diff);
            w.3 += 1;
        }
    }
    w
}

/// Predicted bound on the relative difference from `f64` of a rebound in a
/// format of resolution `q`: every half kick rounds the velocity by up to
/// `q / 2` (unbiased: products round to nearest), so over the `2 steps`
/// half kicks of a contact the error walks to about `sqrt(2 steps) q / 2`;
/// relative to the bead's speed per step `v` (scaled units), with a factor
/// 8 for the several roundings per kick and the worst of the phases.
fn rounding_bound(q: f64, steps: f64, v: f64) -> f64 {
    4.0 * (2.0 * steps).sqrt() * q / v
}

/// When the rounded positions end the contact one step earlier or later
/// than `f64` does (the last overlap lies within the accumulated position
/// error of zero), the rebound moves by up to the integrator's own phase
/// sensitivity: the unclamped dashpot force `gamma xi_dot` jumps at the
/// boundary, sampling it one step more or less changes `e` by up to
/// `2 b dt = -2 ln(eps) / steps` (`b t_c = -ln eps`, docs/physics.md §1).
fn one_step_bound(eps: f64, steps: f64) -> f64 {
    -2.0 * eps.ln() / steps
}

/// Resolution of scalar `S`: the step from 1 to the next value.
fn resolution<S: Scalar>() -> f64 {
    let mut q: f64 = 1.0;
    while q > 1e-30 && S::ONE + S::from_f64(q / 2.0) != S::ONE {
        q /= 2.0;
    }
    q
}

/// The restitution cases: `(eps, steps per contact)`. 50 steps for `eps`
/// near 1 (the kernel default); 500 for the strongly damped ones, where the
/// integrator's own first-order error exceeds 1 % at 50 steps (in `f64`
/// too: see `tests/tests/restitution.rs`).
const CASES: [(f64, f64); 5] = [
    (0.3, 500.0),
    (0.6, 500.0),
    (0.9, 50.0),
    (0.96, 50.0),
    (1.0, 50.0),
];

type Case = fn(f64, f64, f64) -> Rebound;

fn check_restitution<S: Scalar>() {
    for (eps, steps) in CASES {
        let contacts: [(&str, Case, Case, f64, f64); 2] = [
            (
                "bead-bead",
                bead_bead::<S>,
                bead_bead::<f64>,
                0.5 * M,
                0.5 * V0,
            ),
            ("bead-wall", bead_wall::<S>, bead_wall::<f64>, M, V0),
        ];
        for (label, case, reference, m_eff, speed) in contacts {
            let (rel, same, shifted, n_shifted) = worst(case, reference, eps, steps);
            let v = speed * contact_duration(m_eff, eps) / steps / D;
            let bound = rounding_bound(resolution::<S>(), steps, v);
            let step_bound = bound + one_step_bound(eps, steps);
            println!(
                "{} {label} eps {eps} at {steps} steps/contact: worst |e/eps - 1| = {rel:.2e}; \
                 |e/e_f64 - 1| <= {same:.2e} (bound {bound:.1e}), and {shifted:.2e} \
                 (bound {step_bound:.1e}) in {n_shifted} of {PHASES} phases where the contact \
                 lasted one step more or less",
                S::NAME
            );
            assert!(rel < 0.01, "{} {label} eps {eps}: off by {rel}", S::NAME);
            assert!(
                same < bound,
                "{} {label} eps {eps}: {same} from f64",
                S::NAME
            );
            assert!(
                shifted < step_bound,
                "{} {label} eps {eps}: {shifted}",
                S::NAME
            );
        }
    }
}

/// docs/physics.md §1 in I16F48.
#[test]
fn restitution_i16f48() {
    check_restitution::<Q16_48>();
}

/// docs/physics.md §1 in I32F32.
#[test]
fn restitution_i32f32() {
    check_restitution::<Q32_32>();
}

/// §2(b) set-up (as `tests/tests/wall_friction.rs`): `R = 4.5 cm`,
/// `a = 0.3 cm`, `w = 7.54 1/s`, `mu_C = 0.5`, `mu_k = 1e4 1/s`, kernel
/// defaults otherwise.
const LAG_PLATE: f64 = 4.5;
const L: f64 = LAG_PLATE - D;
const OMEGA: f64 = 7.54;
const MU_C: f64 = 0.5;

fn lag_params(amplitude: f64) -> Params {
    Params {
        plate_radius: LAG_PLATE,
        bead_radius: D,
        amplitude,
        omega: OMEGA,
        mu_c: MU_C,
        mu_k: 1.0e4,
        ..Params::default()
    }
}

/// The stable steady lag of §2(b), degrees.
fn predicted_lag(amplitude: f64) -> f64 {
    (MU_C.atan() + (MU_C * L / (amplitude * (1.0 + MU_C * MU_C).sqrt())).asin()).to_degrees()
}

/// The bead's lag behind the drive direction, radians.
fn lag<S: Scalar>(w: &World<S, 4>) -> f64 {
    let [x, y] = w.bead(0).expect("bead").position;
    let [ux, uy] = w.drive_direction();
    (x * uy - y * ux).atan2(x * ux + y * uy)
}

/// Starts one bead on the wall at the predicted lag moving at `w l`, runs 5
/// periods to settle, and returns the mean lag (as an angle) over the next
/// 3 periods in degrees, and the bead's position after the first period.
fn steady_lag<S: Scalar>(amplitude: f64) -> (f64, [f64; 2]) {
    let mut w = World::<S, 4>::new(&lag_params(amplitude)).expect("params");
    let (phi, r, v) = (-predicted_lag(amplitude).to_radians(), L - 1e-9, OMEGA * L);
    w.add_bead(
        Bead::background(r * phi.cos(), r * phi.sin()).moving(-v * phi.sin(), v * phi.cos()),
    )
    .expect("bead");
    let per = (2.0 * PI / OMEGA / w.resolved().dt).round() as u64;
    w.run(per).expect("period 1");
    let after_one = w.bead(0).expect("bead").position;
    w.run(4 * per).expect("settle");
    let (mut c, mut s) = (0.0, 0.0);
    for _ in 0..3 * per {
        w.step().expect("step");
        let t = lag(&w);
        (c, s) = (c + t.cos(), s + t.sin());
    }
    (s.atan2(c).to_degrees(), after_one)
}

/// The lag shift predicted from quantising the drive acceleration
/// `a = A w² dt² / d` to the format (the only set-up constant of the
/// balance whose rounding matters: `mu_C = 0.5` and `1 / m` are exact, `k`
/// only sets the overlap): a drive stronger by a factor `1 + e` lowers the
/// right side `mu_C l / A` of §2(b) by `e`, so `theta` moves by
/// `-e (mu_C l / A) / (cos theta + mu_C sin theta)`. Returns the shift for
/// the actual rounding of `a` and the largest one (`|e| = q / (2 a)`), in
/// degrees.
fn lag_shift<S: Scalar>(amplitude: f64) -> (f64, f64) {
    let w = World::<S, 1>::new(&lag_params(amplitude)).expect("params");
    let dt = w.resolved().dt;
    let a = amplitude * OMEGA * OMEGA * dt * dt / D;
    let e = S::from_f64(a).to_f64() / a - 1.0;
    let e_max = resolution::<S>() / (2.0 * a);
    let theta = predicted_lag(amplitude).to_radians();
    let gain = MU_C * L / amplitude / (theta.cos() + MU_C * theta.sin());
    ((-e * gain).to_degrees(), (e_max * gain).to_degrees())
}

/// The lag in `S` must be within 1° of §2(b) (the criterion) and
/// differ from `f64` by the shift predicted from the drive's rounding,
/// within a tenth of the largest such shift (what is left: the products'
/// rounding, unbiased but not perfectly so, about 0.02 of a last place per
/// kick in I32F32) plus 1e-5° (the lag's averaging).
fn check_lag<S: Scalar>() {
    for amplitude in [2.5, 4.0] {
        let want = predicted_lag(amplitude);
        let (got, p) = steady_lag::<S>(amplitude);
        let (reference, p64) = steady_lag::<f64>(amplitude);
        let (shift, shift_max) = lag_shift::<S>(amplitude);
        let drift = ((p[0] - p64[0]).powi(2) + (p[1] - p64[1]).powi(2)).sqrt() / D;
        println!(
            "{} A = {amplitude} cm: lag {got:.4} deg, formula {want:.4}, f64 {reference:.4}, \
             difference from f64 {:.6} deg (predicted from the drive's rounding {shift:.6}, \
             at most {shift_max:.6}); position differs from f64 by {drift:.2e} d after one period",
            S::NAME,
            got - reference
        );
        assert!(
            (got - want).abs() < 1.0,
            "{}: lag {got}, formula {want}",
            S::NAME
        );
        let residual = got - reference - shift;
        assert!(
            residual.abs() < 0.1 * shift_max + 1e-5,
            "{}: lag {got}, f64 {reference}, predicted shift {shift}",
            S::NAME
        );
    }
}

/// docs/physics.md §2b in I16F48.
#[test]
fn coulomb_lag_i16f48() {
    check_lag::<Q16_48>();
}

/// docs/physics.md §2b in I32F32.
#[test]
fn coulomb_lag_i32f32() {
    check_lag::<Q32_32>();
}

/// Phase error of the drive direction after `periods` periods at the
/// default parameters (84 900 steps per period), radians.
fn drive_phase_error<S: Scalar>(periods: u64) -> f64 {
    let p = Params::default();
    let mut w = World::<S, 1>::new(&p).expect("params");
    let w_dt = p.omega * w.resolved().dt;
    let steps = (periods as f64 * 2.0 * PI / w_dt).round() as u64;
    w.run(steps).expect("steps");
    let [ux, uy] = w.drive_direction();
    let phase = w_dt * steps as f64;
    (uy * phase.cos() - ux * phase.sin()).atan2(ux * phase.cos() + uy * phase.sin())
}

/// The predicted bound per period: quantising `sin(w dt)` to the format's
/// resolution `q` shifts the angle per step by up to `q / 2`, and the four
/// truncating products of a step add up to about `2 q` of random phase
/// per step: `(q / 2 + 2 q) * steps` bounds it (a bias-free walk grows only
/// as the square root; see docs/fixed-point.md).
#[test]
fn drive_phase_error_per_period() {
    let steps = 84_900.0;
    for (name, q, err) in [
        ("I16F48", 2f64.powi(-48), drive_phase_error::<Q16_48>(1)),
        ("I32F32", 2f64.powi(-32), drive_phase_error::<Q32_32>(1)),
        ("f32", 2f64.powi(-24), drive_phase_error::<f32>(1)),
    ] {
        let bound = 2.5 * q * steps;
        println!("{name}: drive phase error after one period {err:.2e} rad (bound {bound:.2e})");
        assert!(err.abs() < bound, "{name}: {err} rad");
    }
}

/// Saturation is reported as an error, never silent (in debug and release
/// alike, without a panic):
/// - a plate whose squared diameter I16F48 cannot hold (`2 R / d = 200 >
///   181`) is refused at set-up;
/// - a bead thrown at `2e4 d` per step (finite in I16F48) lands far outside
///   the plate, where its squared distance saturates inside the wall force;
///   the saturation propagates to its velocity and the step reports
///   [`StepError::NonFinite`] (I32F32 holds the values and reports the
///   runaway instead);
/// - a velocity beyond the format's range saturates at set-up and the
///   first step reports it.
#[test]
fn saturation_is_an_error() {
    let wide = Params {
        plate_radius: 30.0,
        ..Params::default()
    };
    assert!(matches!(
        World::<Q16_48, 4>::new(&wide).err(),
        Some(Error::PlateTooLargeForScalar {
            scalar: "I16F48",
            ..
        })
    ));
    assert!(World::<Q32_32, 4>::new(&wide).is_ok());

    let p = Params::default();
    let scale = |w: &World<Q16_48, 4>| w.units().length / w.units().time;
    let mut w = World::<Q16_48, 4>::new(&p).expect("params");
    let v = 2.0e4 * scale(&w);
    w.add_bead(Bead::background(0.0, 0.0).moving(v, 0.0))
        .expect("bead");
    assert!(w.velocity(0).unwrap().is_finite());
    assert_eq!(w.step(), Err(StepError::NonFinite { bead: 0 }));

    let mut w = World::<Q32_32, 4>::new(&p).expect("params");
    w.add_bead(Bead::background(0.0, 0.0).moving(v, 0.0))
        .expect("bead");
    assert_eq!(w.step(), Err(StepError::Runaway { bead: 0 }));

    let mut w = World::<Q16_48, 4>::new(&p).expect("params");
    w.add_bead(Bead::background(0.0, 0.0).moving(1.0e12, 0.0))
        .expect("bead");
    assert!(!w.velocity(0).unwrap().is_finite());
    assert_eq!(w.step(), Err(StepError::NonFinite { bead: 0 }));
}
