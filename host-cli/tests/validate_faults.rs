//! `swirl validate` must go red when the kernel is wrong: each check is
//! shown to fail under a deliberate fault (kernel feature
//! `fault-injection`, enabled for this crate's tests only), and to pass
//! without one, for the f64, f32 and fixed-point kernels: a 2 % stiffness
//! error, a missed neighbour cell, wall friction off and a wrong damping
//! each fail the contact-force or contact-set check, an intruder drifting
//! twice per step fails the horizon, and on a plate with bottom friction
//! (`mu_b > 0`) the drag left out fails the bottom-friction check.

use swirl_host::scenario::{Intruder, Scenario};
use swirl_host::validate::ensemble::Window;
use swirl_host::validate::{Options, Report, forces, run};
use swirl_kernel::fault::Fault;
use swirl_kernel::{Fixed, Scalar, World};

/// A small, fast scenario: the Fig. 4/5 plate (R = 4.5 cm, w = 7.54 1/s,
/// A = 1.5 cm) with 60 beads.
fn small() -> Scenario {
    let mut s = Scenario::preset("fig45").expect("preset fig45");
    s.n_beads = 60;
    s.intruders.clear();
    s.name = Some("fig45 with N = 60".into());
    s
}

fn options() -> Options {
    Options {
        seeds: 8,
        configurations: 200,
        window: Window {
            periods: 2.0,
            from: 1.0,
        },
        horizon: (0.5, 0.5),
        progress: false,
        ..Options::quick()
    }
}

fn validate(fault: Option<Fault>) -> Report {
    let tamper = move |w: &mut World<f64, 256>| {
        if let Some(f) = fault {
            w.inject_fault(f);
        }
    };
    let r = run::<f64, 256>(&small(), &options(), &tamper).expect("valid scenario");
    eprintln!("fault {fault:?}:\n{}", r.text());
    r
}

/// `true` when every check whose name starts with `prefix` passed.
fn passed(r: &Report, prefix: &str) -> bool {
    let mut checks = r
        .checks
        .iter()
        .filter(|c| c.name.starts_with(prefix))
        .peekable();
    assert!(checks.peek().is_some(), "no check named {prefix}*");
    checks.all(|c| c.pass)
}

#[test]
fn clean_kernel_passes_every_check() {
    let r = validate(None);
    assert!(r.passed(), "{}", r.text());
}

#[test]
fn mis_scaled_damping_fails_forces_horizon_and_statistics() {
    let r = validate(Some(Fault::DampingScale(20.0)));
    assert!(!passed(&r, "forces: contact force"));
    assert!(!passed(&r, "horizon"));
    assert!(!passed(&r, "statistics"));
}

#[test]
fn a_tiny_damping_error_is_seen_by_the_force_check() {
    let tamper = |w: &mut World<f64, 256>| w.inject_fault(Fault::DampingScale(1.0 + 1e-6));
    let f = forces::check::<f64, 256>(&small().params(), 200, &tamper);
    assert!(f.max_force_error > 1e-9, "{f:?}");
    let clean = forces::check::<f64, 256>(&small().params(), 200, &|_: &mut World<f64, 256>| {});
    assert!(clean.max_force_error <= 1e-12, "{clean:?}");
}

#[test]
fn dropped_neighbour_cell_fails_the_contact_set() {
    let r = validate(Some(Fault::DropNeighbourCell));
    assert!(!passed(&r, "forces: contact set"));
    assert!(r.forces.missed > 0);
    assert!(!passed(&r, "horizon"));
}

/// The small plate with one intruder (D = 2 d, M = 4 m) at half the
/// radius, so that the intruder's dynamics is part of every check.
fn with_intruder() -> Scenario {
    let mut s = small();
    s.intruders.push(Intruder {
        radius: 2.0 * s.bead_radius,
        mass: 4.0 * s.bead_mass,
        r0: 0.5 * s.plate_radius,
        angle_deg: 180.0,
    });
    s.name = Some("fig45 with N = 60 and an intruder".into());
    s
}

/// Short ensembles and horizon: enough for the force checks and the
/// horizon, which see every fault below at once; the statistics of two
/// short ensembles only need to pass on a clean kernel.
fn fast() -> Options {
    Options {
        seeds: 2,
        configurations: 200,
        window: Window {
            periods: 0.3,
            from: 0.1,
        },
        horizon: (0.1, 0.2),
        progress: false,
        ..Options::quick()
    }
}

fn fast_validate<S: Scalar + Send + Sync>(fault: Option<Fault>) -> Report {
    let tamper = move |w: &mut World<S, 256>| {
        if let Some(f) = fault {
            w.inject_fault(f);
        }
    };
    let r = run::<S, 256>(&with_intruder(), &fast(), &tamper).expect("valid scenario");
    eprintln!("{} fault {fault:?}:\n{}", S::NAME, r.text());
    r
}

/// Each fault and the one check that alone must catch it; every other
/// check's verdict is printed, not asserted (several see more than one
/// fault).
const MUST_CATCH: [(Fault, &str); 5] = [
    (Fault::StiffnessScale(1.02), "forces: contact force"),
    (Fault::DropNeighbourCell, "forces: contact set"),
    (Fault::NoWallFriction, "forces: contact force"),
    (Fault::DampingScale(1.1), "forces: contact force"),
    (Fault::IntruderExtraDrift, "horizon"),
];

fn every_fault_is_caught<S: Scalar + Send + Sync>() {
    let clean = fast_validate::<S>(None);
    assert!(clean.passed(), "{}", clean.text());
    for (fault, check) in MUST_CATCH {
        let r = fast_validate::<S>(Some(fault));
        assert!(
            !passed(&r, check),
            "{} {fault:?}: `{check}` passed\n{}",
            S::NAME,
            r.text()
        );
    }
}

#[test]
fn f64_kernel_every_fault_caught_by_its_check() {
    every_fault_is_caught::<f64>();
}

#[test]
fn f32_kernel_every_fault_caught_by_its_check() {
    every_fault_is_caught::<f32>();
}

#[test]
fn fixed_point_kernel_every_fault_caught_by_its_check() {
    every_fault_is_caught::<Fixed>();
}

/// The small plate with its intruder and bottom friction `mu_b = 10 1/s`
/// (`mu_b dt = 1e-4`).
fn with_bottom_friction() -> Scenario {
    let mut s = with_intruder();
    s.mu_b = 10.0;
    s.name = Some("fig45 with N = 60, an intruder and mu_b = 10 1/s".into());
    s
}

/// With `mu_b > 0` every check passes on a clean kernel, the force check
/// compares the drag on beads without a contact, and the fault that drops
/// the drag fails that check (and the acceleration check, which sees it
/// as well).
fn bottom_friction_is_checked<S: Scalar + Send + Sync>() {
    let run_with = |fault: Option<Fault>| {
        let tamper = move |w: &mut World<S, 256>| {
            if let Some(f) = fault {
                w.inject_fault(f);
            }
        };
        let r = run::<S, 256>(&with_bottom_friction(), &fast(), &tamper).expect("valid scenario");
        eprintln!("{} mu_b = 10, fault {fault:?}:\n{}", S::NAME, r.text());
        r
    };
    let clean = run_with(None);
    assert!(clean.passed(), "{}", clean.text());
    assert!(clean.forces.bottom_beads > 100, "{:?}", clean.forces);
    let r = run_with(Some(Fault::NoBottomFriction));
    assert!(!passed(&r, "forces: bottom friction"), "{}", r.text());
    assert!(!passed(&r, "forces: acceleration"), "{}", r.text());
}

#[test]
fn f64_kernel_without_bottom_friction_is_caught() {
    bottom_friction_is_checked::<f64>();
}

#[test]
fn f32_kernel_without_bottom_friction_is_caught() {
    bottom_friction_is_checked::<f32>();
}

/// The energy ledgers (check `ledger`) agree on a clean kernel with every
/// channel on, for every scalar (the clean runs above), and part when the
/// kernel loses its wall friction or mis-scales its dashpots: the
/// kernel's channel then does other work than the reference's.
#[test]
fn a_wrong_channel_fails_the_ledger_check() {
    for fault in [Fault::NoWallFriction, Fault::DampingScale(1.1)] {
        let r = fast_validate::<f64>(Some(fault));
        assert!(!passed(&r, "ledger"), "{fault:?}\n{}", r.text());
    }
    let clean = fast_validate::<f64>(None);
    assert!(passed(&clean, "ledger"), "{}", clean.text());
    assert!(clean.ledger.steps == swirl_host::validate::ledger::WINDOW);
}
