//! Every variant of the kernel's set-up [`Error`] (and of [`StepError`])
//! reached from a bad input through the public API, with its `Display`
//! message. (Input validation: no formula of `docs/physics.md` is tested
//! here, except in the `t_c / 10` limit, which uses §1's
//! `t_c = pi / w_d` with `m_eff` of the lightest pair.)

use core::f64::consts::PI;
use swirl_kernel::{Bead, Error, IntruderAt, Params, StepError, TimeStep, World};
use swirl_tests::rng;

fn base() -> Params {
    Params::default()
}

/// §1: `t_c = sqrt(m_eff / k) sqrt(pi² + ln² eps)`, computed here.
fn contact_time(m_eff: f64, k: f64, eps: f64) -> f64 {
    let l = eps.ln();
    (m_eff / k).sqrt() * (PI * PI + l * l).sqrt()
}

#[test]
fn non_finite_parameter_and_bead_coordinate() {
    let mut p = base();
    p.amplitude = f64::NAN;
    let e = p.validate().unwrap_err();
    assert!(
        matches!(e, Error::NonFinite { name: "A", value } if value.is_nan()),
        "{e:?}"
    );
    assert_eq!(e.to_string(), "A = NaN is not finite");

    let mut w = World::<f64, 4>::new(&base()).expect("params");
    let e = w
        .add_bead(Bead::background(f64::INFINITY, 0.0))
        .unwrap_err();
    assert_eq!(
        e,
        Error::NonFinite {
            name: "x",
            value: f64::INFINITY
        }
    );
    assert_eq!(e.to_string(), "x = inf is not finite");
    let e = w
        .add_bead(Bead::background(0.0, 0.0).moving(0.0, f64::NEG_INFINITY))
        .unwrap_err();
    assert_eq!(e.to_string(), "vy = -inf is not finite");
    assert!(w.is_empty());
}

#[test]
fn non_positive_parameter_and_intruder() {
    let mut p = base();
    p.bead_mass = 0.0;
    let e = p.validate().unwrap_err();
    assert_eq!(
        e,
        Error::NonPositive {
            name: "m",
            value: 0.0
        }
    );
    assert_eq!(e.to_string(), "m = 0 must be positive");

    let mut w = World::<f64, 4>::new(&base()).expect("params");
    let e = w
        .add_bead(Bead::intruder(0.0, 0.0, -0.5, 10.0))
        .unwrap_err();
    assert_eq!(
        e,
        Error::NonPositive {
            name: "intruder_radius",
            value: -0.5
        }
    );
    assert_eq!(e.to_string(), "intruder_radius = -0.5 must be positive");
}

#[test]
fn negative_friction() {
    let mut p = base();
    p.mu_c = -0.1;
    let e = p.validate().unwrap_err();
    assert_eq!(
        e,
        Error::Negative {
            name: "mu_c",
            value: -0.1
        }
    );
    assert_eq!(e.to_string(), "mu_c = -0.1 must not be negative");
}

#[test]
fn restitution_out_of_range() {
    for (eps, msg) in [
        (0.0, "eps = 0 is outside (0, 1]"),
        (1.5, "eps = 1.5 is outside (0, 1]"),
    ] {
        let mut p = base();
        p.eps = eps;
        let e = p.validate().unwrap_err();
        assert_eq!(e, Error::RestitutionOutOfRange { eps });
        assert_eq!(e.to_string(), msg);
    }
}

#[test]
fn time_step_too_large_for_contact() {
    let mut p = base();
    p.time_step = TimeStep::PerContact(5.0);
    let e = p.validate().unwrap_err();
    let Error::TimeStepTooLargeForContact { dt, limit } = e else {
        panic!("{e:?}");
    };
    // The default stiffness: 1 % overlap at A w, k = m (A w / (0.01 d))².
    let v = p.amplitude * p.omega / (0.01 * p.bead_radius);
    let k = p.bead_mass * v * v;
    let t_c = contact_time(0.5 * p.bead_mass, k, p.eps);
    assert!((dt / (t_c / 5.0) - 1.0).abs() < 1e-12, "dt {dt}");
    assert!((limit / (t_c / 10.0) - 1.0).abs() < 1e-12, "limit {limit}");
    assert_eq!(
        e.to_string(),
        format!("dt = {dt:e} exceeds t_c/10 = {limit:e}: the contact would be under-resolved")
    );
    assert!(e.to_string().starts_with("dt = 9.8"), "{e}");
}

/// A light intruder added later shortens the lightest pair's contact below
/// `10 dt`: `m_eff` of two intruders of mass `m / 2` is `m / 4`, so the
/// limit drops by `sqrt(2)` below a `dt` that sat exactly at `t_c / 10`.
#[test]
fn time_step_too_large_for_contact_via_light_intruder() {
    let mut p = base();
    p.time_step = TimeStep::PerContact(10.0);
    let mut w = World::<f64, 4>::new(&p).expect("dt = t_c / 10 is allowed");
    w.add_bead(Bead::background(0.0, 0.0))
        .expect("background bead");
    let e = w
        .add_bead(Bead::intruder(2.0, 0.0, 0.3, 0.5 * p.bead_mass))
        .unwrap_err();
    let Error::TimeStepTooLargeForContact { dt, limit } = e else {
        panic!("{e:?}");
    };
    let k = w.resolved().stiffness;
    let t_c = contact_time(0.5 * p.bead_mass, k, p.eps);
    assert!((dt / (t_c / 10.0) - 1.0).abs() < 1e-12);
    assert!(
        (limit / (t_c / 10.0 / 2.0_f64.sqrt()) - 1.0).abs() < 1e-12,
        "limit {limit}"
    );
    assert!(e.to_string().contains("exceeds t_c/10"), "{e}");
    assert_eq!(w.len(), 1, "the world is unchanged");
}

#[test]
fn time_step_too_large_for_friction() {
    let mut p = base();
    p.time_step = TimeStep::Direct(1.0e-5);
    p.mu_k = 2.0e5;
    let e = p.validate().unwrap_err();
    let Error::TimeStepTooLargeForFriction { mu_k_dt } = e else {
        panic!("{e:?}");
    };
    assert!((mu_k_dt - 2.0).abs() < 1e-12);
    assert_eq!(
        e.to_string(),
        format!("mu_k * dt = {mu_k_dt} must be below 1 (the friction step would reverse v_t)")
    );
    assert!(e.to_string().starts_with("mu_k * dt = 2"));
}

#[test]
fn capacity_exceeded_by_add_bead() {
    let mut w = World::<f64, 2>::new(&base()).expect("params");
    w.add_bead(Bead::background(-1.0, 0.0)).expect("first");
    w.add_bead(Bead::background(1.0, 0.0)).expect("second");
    let e = w.add_bead(Bead::background(0.0, 2.0)).unwrap_err();
    assert_eq!(
        e,
        Error::CapacityExceeded {
            requested: 3,
            capacity: 2
        }
    );
    assert_eq!(e.to_string(), "3 beads exceed the world's capacity of 2");
}

#[test]
fn capacity_exceeded_by_place() {
    let steel = IntruderAt {
        radius: 0.67,
        mass: 10.04,
        distance: 5.9,
        angle: 0.0,
    };
    let e = World::<f32, 10>::place(&base(), 10, &[steel], &mut rng(1)).unwrap_err();
    assert_eq!(
        e,
        Error::CapacityExceeded {
            requested: 11,
            capacity: 10
        }
    );
    assert_eq!(e.to_string(), "11 beads exceed the world's capacity of 10");
}

#[test]
fn too_many_species() {
    let mut w = World::<f64, 16>::new(&base()).expect("params");
    // The background is kind 1 of 8; seven heavier intruder kinds fit.
    for s in 0..7 {
        let x = -5.0 + 1.5 * f64::from(s);
        w.add_bead(Bead::intruder(x, 0.0, 0.5, 1.0 + f64::from(s)))
            .expect("kind within the limit");
    }
    let e = w.add_bead(Bead::intruder(0.0, 3.0, 0.5, 20.0)).unwrap_err();
    assert_eq!(e, Error::TooManySpecies { limit: 8 });
    assert_eq!(
        e.to_string(),
        "more than 8 distinct (radius, mass) kinds of bead"
    );
    // A ninth bead of a kind already present is fine.
    w.add_bead(Bead::intruder(0.0, 3.0, 0.5, 1.0))
        .expect("known kind");
}

#[test]
fn beads_do_not_fit() {
    let e = World::<f32, 800>::place(&base(), 700, &[], &mut rng(2)).unwrap_err();
    let Error::BeadsDoNotFit { requested, fit } = e else {
        panic!("{e:?}");
    };
    assert_eq!(requested, 700);
    // Hexagonal close packing of disks of radius d in a disk of radius
    // R - d holds at most ~0.9069 (R/d - 1)² = 439 of them.
    assert!(fit > 375 && fit < 450, "fit {fit}");
    assert_eq!(
        e.to_string(),
        format!("700 beads do not fit in the plate (at most {fit} lattice sites)")
    );

    let mut p = base();
    p.plate_radius = 0.2;
    let e = p.validate().unwrap_err();
    assert_eq!(
        e,
        Error::BeadsDoNotFit {
            requested: 1,
            fit: 0
        }
    );
    assert_eq!(
        e.to_string(),
        "1 bead does not fit in the plate (at most 0 lattice sites)"
    );
}

#[test]
fn outside_plate() {
    let mut w = World::<f64, 4>::new(&base()).expect("params");
    let e = w.add_bead(Bead::background(6.7, 0.0)).unwrap_err();
    assert_eq!(e, Error::OutsidePlate { bead: 0 });
    assert_eq!(e.to_string(), "bead 0 lies outside the plate");

    let steel = IntruderAt {
        radius: 0.67,
        mass: 10.04,
        distance: 6.5,
        angle: 1.0,
    };
    let e = World::<f32, 400>::place(&base(), 100, &[steel], &mut rng(3)).unwrap_err();
    assert_eq!(e, Error::OutsidePlate { bead: 0 });
}

#[test]
fn overlap() {
    let mut w = World::<f64, 4>::new(&base()).expect("params");
    w.add_bead(Bead::background(0.0, 0.0)).expect("first");
    let e = w.add_bead(Bead::background(0.5, 0.0)).unwrap_err();
    assert_eq!(e, Error::Overlap { i: 0, j: 1 });
    assert_eq!(e.to_string(), "beads 0 and 1 overlap in the initial state");
    // Touching exactly is not an overlap.
    w.add_bead(Bead::background(0.0, 0.6)).expect("touching");
}

/// A bead that moves more than `0.1 d` in a step: `StepError::Runaway`.
#[test]
fn step_error_runaway() {
    let mut w = World::<f64, 4>::new(&base()).expect("params");
    w.add_bead(Bead::background(0.0, 0.0).moving(1.0e4, 0.0))
        .expect("bead");
    let e = w.step().unwrap_err();
    assert_eq!(e, StepError::Runaway { bead: 0 });
    assert_eq!(
        e.to_string(),
        "bead 0 moved more than a tenth of its radius in one step; try a smaller time step"
    );
}

/// A bead thrown so fast that its distance from the centre overflows:
/// the wall force is `0 * inf`, `StepError::NonFinite`.
#[test]
fn step_error_non_finite() {
    let mut w = World::<f64, 4>::new(&base()).expect("params");
    w.add_bead(Bead::background(0.0, 0.0).moving(1.0e300, 0.0))
        .expect("finite input");
    let e = w.step().unwrap_err();
    assert_eq!(e, StepError::NonFinite { bead: 0 });
    assert_eq!(
        e.to_string(),
        "bead 0 has a non-finite position or velocity; try a smaller time step"
    );
}

/// Two beads driven into each other on a spring 1e5 times too soft sink
/// past a bead radius (a centre reaches the other's surface) long before
/// either moves 0.1 d in a step: `StepError::Overlap`.
#[test]
fn step_error_overlap() {
    let p = base();
    let k = p.validate().expect("params").stiffness * 1e-5;
    let soft = Params {
        stiffness: swirl_kernel::Stiffness::Direct(k),
        time_step: TimeStep::Direct(1e-5),
        ..p
    };
    let mut w = World::<f64, 4>::new(&soft).expect("params");
    let (d, v) = (p.bead_radius, p.amplitude * p.omega);
    w.add_bead(Bead::background(-1.01 * d, 0.0).moving(v, 0.0))
        .expect("bead");
    w.add_bead(Bead::background(1.01 * d, 0.0).moving(-v, 0.0))
        .expect("bead");
    let e = w.run(20_000).unwrap_err();
    let StepError::Overlap { bead } = e else {
        panic!("{e:?}")
    };
    assert!(bead < 2);
    let gap = w.bead(1).unwrap().position[0] - w.bead(0).unwrap().position[0];
    let overlap = (2.0 * d - gap) / d;
    assert!(overlap > 1.0 && overlap < 1.01, "overlap {overlap} d");
    assert_eq!(
        e.to_string(),
        format!(
            "bead {bead} overlaps a neighbour or the wall by more than a radius; \
             try a stiffer spring or a smaller time step"
        )
    );
}
