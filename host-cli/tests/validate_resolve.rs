//! `swirl validate --resolve REL`: from a pilot ensemble it sizes the
//! ensembles so that the statistics check detects a relative difference
//! `REL` in `w_s`, `theta` and `E_CM` (99 %, 80 % power), reruns them, and
//! adds a `resolution` check per observable. Shown on a plate small enough
//! for seconds (the fig45 plate with 60 beads, a soft spring and a coarse
//! step: `max_overlap = 0.05`, 10 steps per contact, `mu_k = 2000 1/s`;
//! ensembles of 2 periods): a reachable `REL` grows the ensembles
//! and passes, an unreachable one fails at the cap.

use swirl_host::scenario::Scenario;
use swirl_host::validate::ensemble::Window;
use swirl_host::validate::power::detectable;
use swirl_host::validate::verdicts::RESOLVED;
use swirl_host::validate::{Options, Report, run};
use swirl_kernel::fault::Fault;
use swirl_kernel::{Stiffness, TimeStep, World};

fn small() -> Scenario {
    let mut s = Scenario::preset("fig45").expect("preset fig45");
    s.n_beads = 60;
    s.intruders.clear();
    s.stiffness = Stiffness::MaxOverlap(0.05);
    s.time_step = TimeStep::PerContact(10.0);
    // mu_k dt below 1 at this step (the friction stays Coulomb almost
    // everywhere, docs/physics.md §1).
    s.mu_k = 2000.0;
    s.name = Some("fig45 with N = 60, soft and coarse".into());
    s
}

/// A pilot of 2 + 2 seeds of 2 periods (means over the second), the force
/// check and horizon of the fault tests.
fn options(rel: f64, max_seeds: usize) -> Options {
    Options {
        seeds: 2,
        configurations: 200,
        window: Window {
            periods: 2.0,
            from: 1.0,
        },
        horizon: (0.5, 0.5),
        progress: false,
        resolve: Some(rel),
        max_seeds,
        ..Options::quick()
    }
}

fn validate(rel: f64, max_seeds: usize, fault: Option<Fault>) -> Report {
    let tamper = move |w: &mut World<f64, 256>| {
        if let Some(f) = fault {
            w.inject_fault(f);
        }
    };
    let r = run::<f64, 256>(&small(), &options(rel, max_seeds), &tamper).expect("valid");
    eprintln!(
        "REL {rel}, at most {max_seeds} seeds, fault {fault:?}:\n{}",
        r.text()
    );
    r
}

/// Every check but the horizon passed. The horizon's 1000 steps are 0.3
/// periods at this coarse step, longer than f64's chaotic horizon here
/// (the RMS difference grows by `e^53` per period and passes 1e-9 d near
/// step 750 on a clean kernel): the check is made for the default
/// resolution, and this test is about the statistics.
fn passed_but_horizon(r: &Report, skip: &str) -> bool {
    r.checks
        .iter()
        .filter(|c| !c.name.starts_with("horizon") && !c.name.starts_with(skip))
        .all(|c| c.pass)
}

/// The `resolution` checks, one per resolved observable.
fn resolution(r: &Report) -> Vec<&swirl_host::validate::Check> {
    let checks: Vec<_> = r
        .checks
        .iter()
        .filter(|c| c.name.starts_with("resolution"))
        .collect();
    assert_eq!(checks.len(), RESOLVED.len(), "{}", r.text());
    checks
}

#[test]
fn a_reachable_resolution_grows_the_ensembles_and_passes() {
    let rel = REACHABLE;
    let r = validate(rel, 32, None);
    assert!(r.ensembles.seeds > 2, "no growth: {}", r.text());
    assert!(passed_but_horizon(&r, ""), "{}", r.text());
    assert!(resolution(&r).iter().all(|c| c.pass), "{}", r.text());
    for c in r
        .ensembles
        .compared
        .iter()
        .filter(|c| RESOLVED.contains(&c.name))
    {
        assert!(
            detectable(&c.difference) <= rel * c.reference.mean.abs(),
            "{}: {}",
            c.name,
            r.text()
        );
    }
}

#[test]
fn an_unreachable_resolution_fails_at_the_cap() {
    let r = validate(1e-3, 4, None);
    assert_eq!(r.ensembles.seeds, 4, "{}", r.text());
    assert!(resolution(&r).iter().all(|c| !c.pass), "{}", r.text());
    // Nothing else is wrong: the force checks (exact, seed-independent)
    // pass. The statistics checks are left out here: four 99 % Welch
    // intervals over 4 seeds each miss zero by chance for about 4 % of
    // seed sets (the cell side 2.4 gave this one such a set: r_cm
    // -0.045 +- 0.038); their agreement is what the reachable test above
    // holds, at up to 32 seeds.
    let forces: Vec<_> = r
        .checks
        .iter()
        .filter(|c| c.name.starts_with("forces"))
        .collect();
    assert!(
        !forces.is_empty() && forces.iter().all(|c| c.pass),
        "{}",
        r.text()
    );
}

/// A resolution these ensembles reach within 32 seeds: at 32 seeds the
/// detectable differences are about 3 % of `theta`, 7 % of `E_CM` and
/// 36 % of `w_s`, whose mean is small this early.
const REACHABLE: f64 = 0.5;
