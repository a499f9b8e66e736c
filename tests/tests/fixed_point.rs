//! The fixed-point scalars against docs/physics.md and against `f64` (the
//! error analysis is in `docs/fixed-point.md`).
//!
//! - Single-bead Coulomb lag, docs/physics.md §2b: `theta = atan(mu_C) +
//!   asin(mu_C l / (A sqrt(1 + mu_C²)))`, within 1° (and within 0.05° of
//!   `f64`).
//! - Drive phase error per period (the rotation `u *= (cos w dt, sin w dt)`
//!   in the scalar), against the bound predicted from the resolution.
//! - Saturation is reported, never silent.
//!
//! The rebound restitution in fixed point is checked with the other
//! contacts in `restitution.rs`. Run with `--nocapture` to see the measured
//! numbers; the ignored [`fixed_point_tables`] writes those the doc quotes.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Error, Params, Q16_48, Q32_32, Scalar, StepError, World};

/// Bead radius `d` (cm).
const D: f64 = 0.3;

/// Resolution of scalar `S`: the step from 1 to the next value.
fn resolution<S: Scalar>() -> f64 {
    let mut q: f64 = 1.0;
    while q > 1e-30 && S::ONE + S::from_f64(q / 2.0) != S::ONE {
        q /= 2.0;
    }
    q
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

/// One lag measurement of scalar `S` at `amplitude` (cm), degrees.
struct LagCase {
    amplitude: f64,
    /// §2(b)'s formula.
    want: f64,
    got: f64,
    /// The same run in `f64`.
    reference: f64,
    /// The shift predicted from the drive's rounding, and the largest one.
    shift: f64,
    shift_max: f64,
    /// Distance from `f64`'s position after one period, in `d`.
    drift: f64,
}

/// The lag of §2(b) in `S` at the amplitudes 2.5 and 4 cm.
fn measure_lag<S: Scalar>() -> Vec<LagCase> {
    let mut out = Vec::new();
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
        out.push(LagCase {
            amplitude,
            want,
            got,
            reference,
            shift,
            shift_max,
            drift,
        });
    }
    out
}

/// The lag in `S` must be within 1° of §2(b) (the criterion) and
/// differ from `f64` by the shift predicted from the drive's rounding,
/// within a tenth of the largest such shift (what is left: the products'
/// rounding, unbiased but not perfectly so, about 0.02 of a last place per
/// kick in I32F32) plus 1e-5° (the lag's averaging).
fn check_lag<S: Scalar>() {
    for c in measure_lag::<S>() {
        let (got, want, reference, shift) = (c.got, c.want, c.reference, c.shift);
        assert!(
            (got - want).abs() < 1.0,
            "{}: lag {got}, formula {want}",
            S::NAME
        );
        let residual = got - reference - shift;
        assert!(
            residual.abs() < 0.1 * c.shift_max + 1e-5,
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
/// default parameters (84 900 steps per period), radians, and the steps
/// run.
fn drive_phase_error<S: Scalar>(periods: u64) -> (f64, u64) {
    let p = Params::default();
    let mut w = World::<S, 1>::new(&p).expect("params");
    let w_dt = p.omega * w.resolved().dt;
    let steps = (periods as f64 * 2.0 * PI / w_dt).round() as u64;
    w.run(steps).expect("steps");
    let [ux, uy] = w.drive_direction();
    let phase = w_dt * steps as f64;
    let err = (uy * phase.cos() - ux * phase.sin()).atan2(ux * phase.cos() + uy * phase.sin());
    (err, steps)
}

/// Steps per period the drive phase bound is computed for.
const BOUND_STEPS: f64 = 84_900.0;

/// The drive phase error after one period of I16F48, I32F32 and f32:
/// `(name, error, bound, steps)`.
fn drive_phases() -> [(&'static str, f64, f64, u64); 3] {
    let one = |name, q: f64, (err, steps): (f64, u64)| {
        let bound = 2.5 * q * BOUND_STEPS;
        println!("{name}: drive phase error after one period {err:.2e} rad (bound {bound:.2e})");
        (name, err, bound, steps)
    };
    [
        one("I16F48", 2f64.powi(-48), drive_phase_error::<Q16_48>(1)),
        one("I32F32", 2f64.powi(-32), drive_phase_error::<Q32_32>(1)),
        one("f32", 2f64.powi(-24), drive_phase_error::<f32>(1)),
    ]
}

/// The predicted bound per period: quantising `sin(w dt)` to the format's
/// resolution `q` shifts the angle per step by up to `q / 2`, and the four
/// truncating products of a step add up to about `2 q` of random phase
/// per step: `(q / 2 + 2 q) * steps` bounds it (a bias-free walk grows only
/// as the square root; see docs/fixed-point.md).
#[test]
fn drive_phase_error_per_period() {
    for (name, err, bound, _) in drive_phases() {
        assert!(err.abs() < bound, "{name}: {err} rad");
    }
}

/// Writes the drive phase and Coulomb lag tables of `docs/fixed-point.md`
/// to `docs/data/fixed-point-drive.csv` and `docs/data/fixed-point-lag.csv`
/// (and their units sidecars): what [`drive_phase_error_per_period`],
/// [`coulomb_lag_i16f48`] and [`coulomb_lag_i32f32`] measure and check.
/// Run with `cargo test --release -p swirl-tests --test fixed_point -- --ignored`.
#[test]
#[ignore = "writes the drive phase and lag tables of docs/fixed-point.md (docs/data/fixed-point-drive.csv, fixed-point-lag.csv)"]
fn fixed_point_tables() {
    let rows: Vec<Vec<String>> = drive_phases()
        .iter()
        .map(|(name, err, bound, steps)| {
            vec![
                (*name).to_owned(),
                format!("{steps}"),
                format!("{bound:e}"),
                format!("{err:e}"),
            ]
        })
        .collect();
    swirl_tests::written::write_table(
        "fixed-point-drive",
        &[
            ("scalar", "1", "the format the drive direction is turned in"),
            (
                "steps",
                "1",
                "steps of one drive period at the default parameters",
            ),
            (
                "bound_rad",
                "rad",
                "predicted bound 2.5 q per step, times 84 900 steps",
            ),
            (
                "phase_error_rad",
                "rad",
                "phase of the drive direction after one period minus the exact phase",
            ),
        ],
        &rows,
    );
    let mut rows = Vec::new();
    for (scalar, cases) in [
        (Q16_48::NAME, measure_lag::<Q16_48>()),
        (Q32_32::NAME, measure_lag::<Q32_32>()),
    ] {
        for c in cases {
            rows.push(vec![
                scalar.to_owned(),
                format!("{}", c.amplitude),
                format!("{:e}", c.want),
                format!("{:e}", c.reference),
                format!("{:e}", c.got),
                format!("{:e}", c.got - c.reference),
                format!("{:e}", c.shift),
                format!("{:e}", c.shift_max),
                format!("{:e}", c.drift),
            ]);
        }
    }
    swirl_tests::written::write_table(
        "fixed-point-lag",
        &[
            (
                "scalar",
                "1",
                "the fixed-point format (the reference is f64)",
            ),
            ("amplitude_cm", "cm", "drive amplitude A"),
            (
                "formula_deg",
                "deg",
                "the stable steady lag of physics.md 2(b)",
            ),
            (
                "f64_deg",
                "deg",
                "mean lag over 3 periods after 5 of settling, in f64",
            ),
            ("lag_deg", "deg", "the same in this format"),
            ("diff_deg", "deg", "lag_deg - f64_deg"),
            (
                "predicted_deg",
                "deg",
                "the shift predicted from the rounding of the drive acceleration",
            ),
            (
                "largest_deg",
                "deg",
                "the largest such shift, |e| = q / (2 a)",
            ),
            (
                "drift_d",
                "1",
                "distance from f64's position after one period, in bead radii d",
            ),
        ],
        &rows,
    );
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
