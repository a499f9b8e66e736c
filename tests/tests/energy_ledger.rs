//! The energy ledger against exact statements: it leaves the step's bits
//! alone (the golden digests), its works add up to the change of kinetic
//! energy within the rounding bound it derives (for every scalar, with
//! every channel on), and the spring work plus the change of elastic energy
//! (the integrator's energy error) shrinks as `dt²`.

use swirl_kernel::golden::{self, CAPACITY, STEPS};
use swirl_kernel::{
    Bead, Channel, EnergyLedger, EnergyTotals, Params, Q16_48, Q32_32, Scalar, TimeStep, World,
};

/// Runs the golden scene `steps` steps with the ledger and returns the
/// digest and the totals; `mu_b` turns the bottom friction on.
fn golden_with_ledger<S: Scalar>(steps: u64, mu_b: f64) -> (u64, EnergyTotals) {
    let mut world = golden::scene::<S>().unwrap();
    if mu_b > 0.0 {
        let params = Params {
            mu_b,
            ..*world.params()
        };
        let beads: Vec<_> = (0..world.len()).filter_map(|i| world.bead(i)).collect();
        world.init(&params).unwrap();
        for b in beads {
            let [x, y] = b.position;
            let bead = if b.intruder {
                Bead::intruder(x, y, b.radius, b.mass)
            } else {
                Bead::background(x, y)
            };
            world
                .add_bead(bead.moving(b.velocity[0], b.velocity[1]))
                .unwrap();
        }
    }
    let mut ledger = Box::new(EnergyLedger::<CAPACITY>::new());
    for _ in 0..steps {
        world.step_with_ledger(&mut ledger).unwrap();
    }
    (world.state_digest(), ledger.totals())
}

fn report(name: &str, t: &EnergyTotals) {
    let drive = t.work[Channel::Drive as usize];
    eprintln!(
        "{name}: steps {}, drive work {drive:.6e}, closing error {:.3e} ({:.3e} of the drive's work), bound {:.3e}, integrator error {:.3e}, works {:?}",
        t.steps,
        t.closing_error,
        t.closing_error / drive.abs(),
        t.closing_bound,
        t.integrator_error,
        t.work
    );
}

#[test]
fn the_ledger_leaves_every_golden_digest_unchanged() {
    fn check<S: Scalar>() {
        let (digest, t) = golden_with_ledger::<S>(STEPS, 0.0);
        assert_eq!(Some(digest), golden::expected(S::NAME), "{}", S::NAME);
        assert_eq!(t.steps, STEPS);
    }
    check::<f64>();
    check::<f32>();
    check::<Q16_48>();
    check::<Q32_32>();
}

#[test]
fn the_ledger_closes_within_its_bound_for_every_scalar() {
    fn check<S: Scalar>(mu_b: f64) -> EnergyTotals {
        let (_, t) = golden_with_ledger::<S>(STEPS, mu_b);
        report(S::NAME, &t);
        let drive = t.work[Channel::Drive as usize];
        assert!(drive.abs() > 0.0);
        assert!(
            t.closing_error.abs() <= t.closing_bound,
            "{}: {t:?}",
            S::NAME
        );
        t
    }
    for mu_b in [0.0, 5.0] {
        let t = check::<f64>(mu_b);
        // f64: rounding only, far below a part in 1e9 of the injected work.
        let drive = t.work[Channel::Drive as usize];
        assert!(t.closing_error.abs() <= 1e-9 * drive.abs(), "{t:?}");
        // Every dissipative channel takes energy out; the bottom friction only when on.
        for c in [
            Channel::BeadDashpot,
            Channel::WallDashpot,
            Channel::WallFriction,
        ] {
            assert!(t.work[c as usize] < 0.0, "{c:?}: {t:?}");
        }
        assert_eq!(t.work[Channel::BottomFriction as usize] < 0.0, mu_b > 0.0);
        check::<f32>(mu_b);
        check::<Q16_48>(mu_b);
        check::<Q32_32>(mu_b);
    }
}

/// The largest `|integrator error|` over one head-on elastic collision of
/// two beads at `steps_per_contact`.
fn collision_error(steps_per_contact: f64) -> f64 {
    let params = Params {
        eps: 1.0,
        time_step: TimeStep::PerContact(steps_per_contact),
        ..Params::default()
    };
    let mut w = World::<f64, 4>::new(&params).unwrap();
    // Touching at t = 0, so that the contact begins on a step at every dt.
    w.add_bead(Bead::background(-0.3, 0.0).moving(20.0, 0.0))
        .unwrap();
    w.add_bead(Bead::background(0.3, 0.0).moving(-20.0, 0.0))
        .unwrap();
    let mut ledger = EnergyLedger::<4>::new();
    let dt = w.resolved().dt;
    let steps = (3.0 * w.resolved().contact_time / dt) as u64;
    let mut worst = 0.0f64;
    for _ in 0..steps {
        w.step_with_ledger(&mut ledger).unwrap();
        worst = worst.max(ledger.totals().integrator_error.abs());
    }
    let t = ledger.totals();
    assert!(
        t.elastic == 0.0 && t.kinetic > 0.0,
        "the collision is over: {t:?}"
    );
    worst
}

#[test]
fn the_integrator_energy_error_shrinks_as_dt_squared() {
    let errors: Vec<f64> = [25.0, 50.0, 100.0, 200.0]
        .iter()
        .map(|&s| collision_error(s))
        .collect();
    eprintln!("largest |integrator error| at 25, 50, 100, 200 steps per contact: {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        eprintln!("ratio {ratio:.3}");
        // Halving dt divides an O(dt²) error by 4; the next order,
        // relative (pi / 25)² = 1.6 % at the coarsest dt, moves the ratio
        // by at most about 0.06 (measured: 3.997, 4.003, 4.001).
        assert!((3.9..4.1).contains(&ratio), "{errors:?}");
    }
}
