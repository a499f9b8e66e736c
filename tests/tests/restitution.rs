//! Rebound restitution and contact duration of the linear spring-dashpot,
//! docs/physics.md §1, in the kernel's convention "contact ends when `xi = 0`"
//! (force not clamped at zero):
//!
//! - the ratio of the normal velocities after and before a contact is
//!   `eps` exactly;
//! - the contact lasts `t_c = pi / w_d`, `w_d = sqrt(w0² - b²)`,
//!   `w0² = k / m_eff`, `b = gamma / (2 m_eff)`,
//!   `gamma = -2 ln(eps) sqrt(m_eff k) / sqrt(pi² + ln² eps)`, with
//!   `m_eff = m / 2` for two background beads and `m_eff = m` at the wall.
//!
//! The velocity Verlet integrator's error is first order in `dt` and depends
//! on the phase at which the contact begins, so every case is run at 40
//! entry phases (the initial gap shifted by `(i + 0.04) / 40` of one step's
//! travel, `i = 0..40`: the offset keeps clear of the phase-0 case where
//! rounding decides whether a zero overlap counts as contact) and the worst
//! case is checked. The worst case is near phase 0 for `eps` close to 1: the
//! unclamped dashpot force jumps to `gamma v0` at contact, and sampling it one
//! step late or early costs up to `2 b dt` in restitution. The drive is made negligible: `A = 1e-9 cm`
//! with the stiffness given directly, so the body force `A w²` changes the
//! velocity by ~1e-10 of the impact speed during a contact; wall friction is
//! off (`mu_k = mu_C = 0`) and the wall impact is radial anyway.
//!
//! `steps` counts time steps per contact duration *of the contact under
//! test*: for the wall that is `t_c(m_eff = m) / dt`, √2 times the kernel's
//! `steps_per_contact` (which refers to two background beads), a stricter
//! resolution than the kernel's default gives the wall.
//!
//! The fixed-point scalars (`I16F48`, `I32F32`) run the same contacts: their
//! rebound within 1 % of `eps`, and within the bound predicted from their
//! resolution of what `f64` measures in the same set-up (the error
//! analysis is in `docs/fixed-point.md`). Run with `--nocapture` to see the
//! measured numbers; the ignored [`integrator_accuracy_table`] and
//! [`fixed_point_rebound_table`] write the tables `docs/integrator.md` and
//! `docs/fixed-point.md` quote.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, Q16_48, Q32_32, Scalar, Stiffness, TimeStep, Vec2, World};
use swirl_tests::zero_crossing;

/// Bead radius `d` (cm), mass `m` (g), stiffness `k` (g/s²), impact speed (cm/s).
const D: f64 = 0.3;
const M: f64 = 0.39;
const K: f64 = 1.0e7;
const V0: f64 = 10.0;
const PLATE: f64 = 6.9;
const EPS_ALL: [f64; 5] = [0.3, 0.6, 0.9, 0.96, 1.0];
const PHASES: usize = 40;

/// `t_c = pi / w_d` of docs/physics.md §1, computed here from the formulas.
fn contact_duration(m_eff: f64, k: f64, eps: f64) -> f64 {
    let l = eps.ln();
    let gamma = -2.0 * l * (m_eff * k).sqrt() / (PI * PI + l * l).sqrt();
    let b = gamma / (2.0 * m_eff);
    PI / (k / m_eff - b * b).sqrt()
}

fn params(eps: f64, dt: f64) -> Params {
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

/// One measured contact.
#[derive(Clone, Copy, Debug)]
struct Rebound {
    /// `-v_n(after) / v_n(before)`.
    restitution: f64,
    /// Time between the interpolated zero crossings of the overlap.
    duration: f64,
    /// Steps that ended in contact (overlap `>= 0`).
    steps: u32,
}

/// A contact of scalar `S`: the setting-up function's signature, `(eps,
/// steps per contact, entry phase)` to the rebound and the formula's `t_c`.
type Contact = fn(f64, f64, f64) -> (Rebound, f64);

/// `v`'s components in `f64`.
fn xy<S: Scalar>(v: Option<Vec2<S>>) -> [f64; 2] {
    let v = v.expect("bead");
    [v.x.to_f64(), v.y.to_f64()]
}

/// Runs one contact. `overlap(world)` is the overlap (units of `d`) and
/// `normal_speed(world)` the approach speed along the normal (any unit,
/// positive when approaching).
fn run_contact<S: Scalar>(
    mut world: World<S, 4>,
    overlap: impl Fn(&World<S, 4>) -> f64,
    normal_speed: impl Fn(&World<S, 4>) -> f64,
    max_steps: usize,
) -> Rebound {
    let dt = world.resolved().dt;
    let before = normal_speed(&world);
    let (mut entry, mut exit) = (None, None);
    let mut steps = 0;
    let mut prev = overlap(&world);
    assert!(prev < 0.0, "the bodies must start apart");
    for n in 1..=max_steps {
        world.step().expect("contact step");
        let xi = overlap(&world);
        if xi >= 0.0 {
            steps += 1;
        }
        if entry.is_none() && prev < 0.0 && xi >= 0.0 {
            entry = Some(zero_crossing((n - 1) as f64, prev, n as f64, xi));
        } else if entry.is_some() && prev >= 0.0 && xi < 0.0 {
            exit = Some(zero_crossing((n - 1) as f64, prev, n as f64, xi));
            // Apart: the velocities are final after this step's second kick.
            world.run(2).expect("free flight");
            break;
        }
        prev = xi;
    }
    let (Some(entry), Some(exit)) = (entry, exit) else {
        panic!(
            "{}: contact did not complete within {max_steps} steps",
            S::NAME
        );
    };
    assert!(overlap(&world) < 0.0);
    Rebound {
        restitution: -normal_speed(&world) / before,
        duration: (exit - entry) * dt,
        steps,
    }
}

/// Two background beads meeting head-on at relative speed `V0`, with
/// `steps` steps per contact and the entry phase `phase` in `[0, 1)` of a
/// step. Returns the rebound and the formula's `t_c`.
fn bead_bead<S: Scalar>(eps: f64, steps: f64, phase: f64) -> (Rebound, f64) {
    let t_c = contact_duration(0.5 * M, K, eps);
    let dt = t_c / steps;
    let mut world = World::<S, 4>::new(&params(eps, dt)).expect("params");
    let gap = (3.0 + phase) * V0 * dt;
    let half = D + 0.5 * gap;
    world
        .add_bead(Bead::background(-half, 0.0).moving(0.5 * V0, 0.0))
        .expect("bead 0");
    world
        .add_bead(Bead::background(half, 0.0).moving(-0.5 * V0, 0.0))
        .expect("bead 1");
    let overlap = |w: &World<S, 4>| {
        let (a, b) = (xy(w.position(0)), xy(w.position(1)));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        2.0 - (dx * dx + dy * dy).sqrt()
    };
    let approach = |w: &World<S, 4>| {
        let (a, b) = (xy(w.position(0)), xy(w.position(1)));
        let (va, vb) = (xy(w.velocity(0)), xy(w.velocity(1)));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let r = (dx * dx + dy * dy).sqrt();
        let (dvx, dvy) = (vb[0] - va[0], vb[1] - va[1]);
        -(dvx * dx + dvy * dy) / r
    };
    let max = (10.0 * steps) as usize + 100;
    (run_contact(world, overlap, approach, max), t_c)
}

/// A background bead hitting the wall radially at speed `V0`.
fn bead_wall<S: Scalar>(eps: f64, steps: f64, phase: f64) -> (Rebound, f64) {
    let t_c = contact_duration(M, K, eps);
    let dt = t_c / steps;
    let mut world = World::<S, 4>::new(&params(eps, dt)).expect("params");
    let free = PLATE - D;
    let gap = (3.0 + phase) * V0 * dt;
    world
        .add_bead(Bead::background(free - gap, 0.0).moving(V0, 0.0))
        .expect("bead");
    let overlap = |w: &World<S, 4>| {
        let [x, y] = xy(w.position(0));
        (x * x + y * y).sqrt() - free / D
    };
    let approach = |w: &World<S, 4>| {
        let ([x, y], [vx, vy]) = (xy(w.position(0)), xy(w.velocity(0)));
        (vx * x + vy * y) / (x * x + y * y).sqrt()
    };
    let max = (10.0 * steps) as usize + 100;
    (run_contact(world, overlap, approach, max), t_c)
}

/// Worst relative errors over the entry phases: `(restitution, duration)`.
fn worst(case: Contact, eps: f64, steps: f64) -> (f64, f64) {
    (0..PHASES)
        .map(|i| {
            let (r, t_c) = case(eps, steps, (i as f64 + 0.04) / PHASES as f64);
            (
                (r.restitution / eps - 1.0).abs(),
                (r.duration / t_c - 1.0).abs(),
            )
        })
        .fold((0.0, 0.0), |(a, b), (x, y)| (a.max(x), b.max(y)))
}

/// Checks every `eps` at `steps` per contact: restitution within 0.5 % of
/// `eps`, duration within 2 % of `t_c`.
fn check(name: &str, case: Contact, eps_set: &[f64], steps: f64) {
    let mut failures = Vec::new();
    for &eps in eps_set {
        let (e_err, t_err) = worst(case, eps, steps);
        println!(
            "{name} eps={eps} steps={steps}: worst restitution error {:.3e}, duration error {:.3e}",
            e_err, t_err
        );
        if e_err > 0.005 || t_err > 0.02 {
            failures.push((eps, e_err, t_err));
        }
    }
    assert!(
        failures.is_empty(),
        "{name} at {steps} steps per contact: (eps, restitution error, duration error) {failures:?}"
    );
}

/// docs/physics.md §1 (unclamped): bead-bead rebound `eps`, duration `pi / w_d`
/// with `m_eff = m / 2`, at 500 steps per contact.
#[test]
fn bead_bead_rebound_at_500_steps_per_contact() {
    check("bead-bead", bead_bead::<f64>, &EPS_ALL, 500.0);
}

/// docs/physics.md §1 (unclamped): bead-wall rebound `eps`, duration `pi / w_d`
/// with `m_eff = m`, at 500 steps per wall contact.
#[test]
fn bead_wall_rebound_at_500_steps_per_contact() {
    check("bead-wall", bead_wall::<f64>, &EPS_ALL, 500.0);
}

/// docs/physics.md §1 (unclamped), the paper's regime `eps` in {0.96, 1}, at the
/// kernel's default 50 steps per bead-bead contact.
#[test]
fn bead_bead_rebound_at_default_resolution() {
    check("bead-bead", bead_bead::<f64>, &[0.96, 1.0], 50.0);
}

/// docs/physics.md §1 (unclamped), `eps` in {0.96, 1}, at 50 steps per *wall*
/// contact (the kernel's default gives the wall 50 √2 ≈ 71).
#[test]
fn bead_wall_rebound_at_default_resolution() {
    check("bead-wall", bead_wall::<f64>, &[0.96, 1.0], 50.0);
}

/// Entry phases of the mean error at `eps = 1` in the accuracy table's
/// generator.
const MEAN_PHASES: usize = 1000;

/// Steps per contact of the accuracy table.
const TABLE_STEPS: [f64; 4] = [50.0, 100.0, 200.0, 500.0];

/// Writes the accuracy table of `docs/integrator.md` to
/// `docs/data/integrator-restitution.csv` (and its units sidecar): the
/// worst-case relative errors of restitution and contact duration over the
/// entry phases, per contact, `eps` and steps per contact; and the mean
/// signed error at `eps = 1` over 1000 phases to
/// `docs/data/integrator-restitution-mean.csv`. Run with
/// `cargo test --release -p swirl-tests --test restitution -- --ignored`.
#[test]
#[ignore = "writes the accuracy table of docs/integrator.md (docs/data/integrator-restitution.csv)"]
fn integrator_accuracy_table() {
    let mut rows = Vec::new();
    for (name, case) in [
        ("bead-bead", bead_bead::<f64> as Contact),
        ("bead-wall", bead_wall::<f64>),
    ] {
        for eps in EPS_ALL {
            for steps in TABLE_STEPS {
                let (e, t) = worst(case, eps, steps);
                println!("{name} eps={eps} steps={steps}: {e:.3e} / {t:.3e}");
                rows.push(vec![
                    name.to_owned(),
                    format!("{eps}"),
                    format!("{steps}"),
                    format!("{PHASES}"),
                    format!("{e:e}"),
                    format!("{t:e}"),
                ]);
            }
        }
    }
    // The mean signed error over many phases at eps = 1 (no dashpot):
    // the error has either sign, with mean zero.
    let mut means = Vec::new();
    for (name, case) in [
        ("bead-bead", bead_bead::<f64> as Contact),
        ("bead-wall", bead_wall::<f64>),
    ] {
        let n = MEAN_PHASES;
        let mean = (0..n)
            .map(|i| {
                let (r, _) = case(1.0, 50.0, (i as f64 + 0.04) / n as f64);
                r.restitution - 1.0
            })
            .sum::<f64>()
            / n as f64;
        println!("{name} eps=1 steps=50: mean restitution error over {n} phases {mean:.2e}");
        means.push(vec![
            name.to_owned(),
            "1".to_owned(),
            "50".to_owned(),
            format!("{n}"),
            format!("{mean:e}"),
        ]);
    }
    swirl_tests::written::write_table(
        "integrator-restitution-mean",
        &[
            (
                "contact",
                "1",
                "bead-bead (m_eff = m / 2) or bead-wall (m_eff = m), head-on at 10 cm/s",
            ),
            ("eps", "1", "coefficient of restitution set"),
            (
                "steps_per_contact",
                "1",
                "t_c / dt of the contact under test",
            ),
            (
                "phases",
                "1",
                "entry phases (i + 0.04) / phases of a step, i = 0..phases",
            ),
            (
                "mean_restitution_error",
                "1",
                "mean of e / eps - 1 over the phases (signed)",
            ),
        ],
        &means,
    );
    let phases = format!("entry phases (i + 0.04) / {PHASES} of a step, the worst taken");
    swirl_tests::written::write_table(
        "integrator-restitution",
        &[
            (
                "contact",
                "1",
                "bead-bead (m_eff = m / 2) or bead-wall (m_eff = m), head-on at 10 cm/s",
            ),
            ("eps", "1", "coefficient of restitution set"),
            (
                "steps_per_contact",
                "1",
                "t_c / dt of the contact under test (t_c = pi / w_d)",
            ),
            ("phases", "1", &phases),
            (
                "restitution_error",
                "1",
                "worst |e / eps - 1| over the phases, e = -v_n(after) / v_n(before)",
            ),
            (
                "duration_error",
                "1",
                "worst |duration / t_c - 1| over the phases (zero crossings of the overlap)",
            ),
        ],
        &rows,
    );
}

/// Over the entry phases, for one scalar: the worst relative error
/// against `eps`, the worst relative difference from `f64` among contacts
/// that lasted as many steps as in `f64`, the same among those that lasted
/// one step more or less, and how many did.
fn worst_against_f64(
    case: Contact,
    reference: Contact,
    eps: f64,
    steps: f64,
) -> (f64, f64, f64, usize) {
    let mut w = (0.0, 0.0, 0.0, 0);
    for i in 0..PHASES {
        let phase = (i as f64 + 0.04) / PHASES as f64;
        let ((got, _), (f64_got, _)) = (case(eps, steps, phase), reference(eps, steps, phase));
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

/// The fixed-point cases: `(eps, steps per contact)`. 50 steps for `eps`
/// near 1 (the kernel default); 500 for the strongly damped ones, where the
/// integrator's own first-order error exceeds 1 % at 50 steps (in `f64`
/// too, see [`integrator_accuracy_table`]).
const FIXED_CASES: [(f64, f64); 5] = [
    (0.3, 500.0),
    (0.6, 500.0),
    (0.9, 50.0),
    (0.96, 50.0),
    (1.0, 50.0),
];

/// One fixed-point case against `f64`, over the entry phases.
struct AgainstF64 {
    contact: &'static str,
    eps: f64,
    steps: f64,
    /// Worst `|e / eps - 1|`.
    rel: f64,
    /// Worst `|e / e_f64 - 1|` where the contact lasted as many steps as in
    /// `f64`, and its bound.
    same: f64,
    bound: f64,
    /// The same where it lasted one step more or less, its bound, and in
    /// how many phases.
    shifted: f64,
    step_bound: f64,
    n_shifted: usize,
}

/// docs/physics.md §1 in scalar `S`, every case of [`FIXED_CASES`] at
/// both contacts, measured against `eps` and against `f64`.
fn against_f64<S: Scalar>() -> Vec<AgainstF64> {
    let mut out = Vec::new();
    for (eps, steps) in FIXED_CASES {
        let contacts: [(&str, Contact, Contact, f64, f64); 2] = [
            (
                "bead-bead",
                bead_bead::<S>,
                bead_bead::<f64>,
                0.5 * M,
                0.5 * V0,
            ),
            ("bead-wall", bead_wall::<S>, bead_wall::<f64>, M, V0),
        ];
        for (contact, case, reference, m_eff, speed) in contacts {
            let (rel, same, shifted, n_shifted) = worst_against_f64(case, reference, eps, steps);
            let v = speed * contact_duration(m_eff, K, eps) / steps / D;
            let bound = rounding_bound(resolution::<S>(), steps, v);
            let step_bound = bound + one_step_bound(eps, steps);
            println!(
                "{} {contact} eps {eps} at {steps} steps/contact: worst |e/eps - 1| = {rel:.2e}; \
                 |e/e_f64 - 1| <= {same:.2e} (bound {bound:.1e}), and {shifted:.2e} \
                 (bound {step_bound:.1e}) in {n_shifted} of {PHASES} phases where the contact \
                 lasted one step more or less",
                S::NAME
            );
            out.push(AgainstF64 {
                contact,
                eps,
                steps,
                rel,
                same,
                bound,
                shifted,
                step_bound,
                n_shifted,
            });
        }
    }
    out
}

/// docs/physics.md §1 in scalar `S`: within 1 % of `eps`, and within the
/// rounding bounds of `f64`'s rebound in the same set-up.
fn check_against_f64<S: Scalar>() {
    for c in against_f64::<S>() {
        let (label, eps) = (c.contact, c.eps);
        assert!(
            c.rel < 0.01,
            "{} {label} eps {eps}: off by {}",
            S::NAME,
            c.rel
        );
        assert!(
            c.same < c.bound,
            "{} {label} eps {eps}: {} from f64",
            S::NAME,
            c.same
        );
        assert!(
            c.shifted < c.step_bound,
            "{} {label} eps {eps}: {}",
            S::NAME,
            c.shifted
        );
    }
}

/// Writes the rebound table of `docs/fixed-point.md` to
/// `docs/data/fixed-point-restitution.csv` (and its units sidecar): what
/// [`rebound_in_i16f48`] and [`rebound_in_i32f32`] measure and check. Run
/// with `cargo test --release -p swirl-tests --test restitution -- --ignored`.
#[test]
#[ignore = "writes the rebound table of docs/fixed-point.md (docs/data/fixed-point-restitution.csv)"]
fn fixed_point_rebound_table() {
    let mut rows = Vec::new();
    for (scalar, cases) in [
        (Q16_48::NAME, against_f64::<Q16_48>()),
        (Q32_32::NAME, against_f64::<Q32_32>()),
    ] {
        for c in cases {
            rows.push(vec![
                scalar.to_owned(),
                c.contact.to_owned(),
                format!("{}", c.eps),
                format!("{}", c.steps),
                format!("{PHASES}"),
                format!("{:e}", c.rel),
                format!("{:e}", c.same),
                format!("{:e}", c.bound),
                format!("{:e}", c.shifted),
                format!("{:e}", c.step_bound),
                format!("{}", c.n_shifted),
            ]);
        }
    }
    swirl_tests::written::write_table(
        "fixed-point-restitution",
        &[
            (
                "scalar",
                "1",
                "the fixed-point format (the reference is f64)",
            ),
            (
                "contact",
                "1",
                "bead-bead (m_eff = m / 2) or bead-wall (m_eff = m), head-on at 10 cm/s",
            ),
            ("eps", "1", "coefficient of restitution set"),
            (
                "steps_per_contact",
                "1",
                "t_c / dt of the contact under test (t_c = pi / w_d)",
            ),
            ("phases", "1", "entry phases (i + 0.04) / phases of a step"),
            (
                "restitution_error",
                "1",
                "worst |e / eps - 1| over the phases in this format",
            ),
            (
                "diff_same_steps",
                "1",
                "worst |e / e_f64 - 1| over the phases whose contact lasted as many steps as in f64",
            ),
            (
                "bound_same_steps",
                "1",
                "predicted bound on it, 4 sqrt(2 steps) q / v",
            ),
            (
                "diff_shifted",
                "1",
                "worst |e / e_f64 - 1| over the phases whose contact lasted one step more or less (0 if none)",
            ),
            (
                "bound_shifted",
                "1",
                "predicted bound on it, the one above plus -2 ln(eps) / steps",
            ),
            (
                "shifted_phases",
                "1",
                "phases whose contact lasted one step more or less than in f64",
            ),
        ],
        &rows,
    );
}

/// docs/physics.md §1 in I16F48, against `eps` and `f64`.
#[test]
fn rebound_in_i16f48() {
    check_against_f64::<Q16_48>();
}

/// docs/physics.md §1 in I32F32, against `eps` and `f64`.
#[test]
fn rebound_in_i32f32() {
    check_against_f64::<Q32_32>();
}
