//! The Jacobi integral of docs/physics.md §2e: with `eps = 1` and no friction,
//! in the frame rotating with the drive the body force is static and the
//! wall is still, so
//! `J = sum(½ m |v'|² - ½ m w² |r'|² - m A w² x') + sum(½ k xi²)`
//! is conserved up to integrator error, for any number of beads.
//!
//! `J` is computed here from the state alone, in the plate frame:
//! `v' = v - w z × r` (so `|v'|` is the rotating-frame speed), `|r'| = |r|`,
//! `x' = r . u(t)` with `u(t) = (cos w t, sin w t)` the drive direction, and
//! the contact energy `½ k xi²` summed by brute force over every overlapping
//! pair (`xi = 2 d - |r_i - r_j|`) and every wall overlap
//! (`xi = |r| - (R - d)`).
//!
//! Parameters, chosen to keep the test to a couple of seconds while staying
//! a dense N-body run with thousands of collisions: 120 beads (`d = 0.3 cm`,
//! `m = 0.39 g`) in a plate of `R = 4.5 cm` (53 % coverage), `A = 1.8 cm`,
//! `w = 7.54 1/s`, soft contacts (stiffness from a 10 % overlap at `A w`
//! instead of the default 1 %) at 200 steps per contact, which gives
//! ~34 000 steps per period. The accuracy is set mostly by the steps per contact,
//! less by the stiffness (the ignored [`jacobi_drift_table`] measures both,
//! into `docs/data/integrator-jacobi.csv`). The beads start on the
//! placement lattice with random velocities up to `A w / 2` so that contacts
//! start at once.

use core::f64::consts::PI;
use swirl_kernel::{Bead, Params, Stiffness, TimeStep, World};
use swirl_tests::{rng, uniform_in};

const BEADS: usize = 120;
const PERIODS: u64 = 10;
/// Steps between two samples of the contacts (a head-on contact lasts as
/// many steps as the steps per contact, at least 50 here) and between two
/// samples of `J`.
const PROBE: u64 = 25;
const SAMPLE: u64 = 200;

/// The terms of `J`, summed over the beads.
#[derive(Clone, Copy, Debug)]
struct Jacobi {
    kinetic: f64,
    centrifugal: f64,
    drive: f64,
    contact: f64,
}

impl Jacobi {
    fn value(&self) -> f64 {
        self.kinetic + self.centrifugal + self.drive + self.contact
    }
    fn scale(&self) -> f64 {
        self.kinetic.abs() + self.centrifugal.abs() + self.drive.abs() + self.contact.abs()
    }
}

/// `J` of the current state, from positions, velocities, time and the
/// parameters only.
fn jacobi<const N: usize>(world: &World<f64, N>, p: &Params, k: f64) -> Jacobi {
    let (w, a, d, m) = (p.omega, p.amplitude, p.bead_radius, p.bead_mass);
    let t = world.time();
    let (ux, uy) = ((w * t).cos(), (w * t).sin());
    let beads: Vec<_> = (0..world.len())
        .map(|i| world.bead(i).expect("bead"))
        .collect();
    let mut j = Jacobi {
        kinetic: 0.0,
        centrifugal: 0.0,
        drive: 0.0,
        contact: 0.0,
    };
    for b in &beads {
        let [x, y] = b.position;
        let (vx, vy) = (b.velocity[0] + w * y, b.velocity[1] - w * x);
        j.kinetic += 0.5 * m * (vx * vx + vy * vy);
        j.centrifugal -= 0.5 * m * w * w * (x * x + y * y);
        j.drive -= m * a * w * w * (x * ux + y * uy);
        let xi = (x * x + y * y).sqrt() - (p.plate_radius - d);
        if xi > 0.0 {
            j.contact += 0.5 * k * xi * xi;
        }
    }
    for (i, bi) in beads.iter().enumerate() {
        for bj in &beads[i + 1..] {
            let (dx, dy) = (
                bi.position[0] - bj.position[0],
                bi.position[1] - bj.position[1],
            );
            let xi = 2.0 * d - (dx * dx + dy * dy).sqrt();
            if xi > 0.0 {
                j.contact += 0.5 * k * xi * xi;
            }
        }
    }
    j
}

/// Pairs in contact, as a flat upper-triangle bitmap.
fn contacts<const N: usize>(world: &World<f64, N>, into: &mut [bool]) {
    let pos: Vec<_> = world.positions().collect();
    let n = pos.len();
    for i in 0..n {
        for j in i + 1..n {
            let (dx, dy) = (pos[i].x - pos[j].x, pos[i].y - pos[j].y);
            into[i * n + j] = dx * dx + dy * dy < 4.0;
        }
    }
}

/// What one run measured, relative to the sum of `|terms|` of `J(0)`.
#[derive(Clone, Copy, Debug)]
struct Drift {
    /// `J(end) - J(0)`.
    end: f64,
    /// Largest `|J(t) - J(0)|` over the samples.
    worst: f64,
    /// Bead-bead contacts begun.
    collisions: usize,
    steps_per_period: u64,
    /// The sum of `|terms|` of `J(0)` (erg).
    scale: f64,
}

/// Runs the set-up above for 10 periods with the stiffness from an overlap
/// of `overlap` `d` at `A w`, at `steps_per_contact`.
fn measure(overlap: f64, steps_per_contact: f64) -> Drift {
    measure_run(overlap, steps_per_contact, true)
}

/// [`measure`], with the drive (`A = 1.8 cm`) or without it (`A = 1e-6
/// cm`, the same stiffness, time step, lattice and start velocities as
/// with the drive).
fn measure_run(overlap: f64, steps_per_contact: f64, driven: bool) -> Drift {
    let driven_params = Params {
        plate_radius: 4.5,
        amplitude: 1.8,
        omega: 7.54,
        eps: 1.0,
        mu_k: 0.0,
        mu_c: 0.0,
        stiffness: Stiffness::MaxOverlap(overlap),
        time_step: TimeStep::PerContact(steps_per_contact),
        ..Params::default()
    };
    let params = if driven {
        driven_params
    } else {
        let w = World::<f64, 1>::new(&driven_params).expect("params");
        Params {
            amplitude: 1e-6,
            stiffness: Stiffness::Direct(w.resolved().stiffness),
            time_step: TimeStep::Direct(w.resolved().dt),
            ..driven_params
        }
    };
    let mut r = rng(0x5eed_0002);
    let lattice =
        World::<f64, BEADS>::place(&driven_params, BEADS, &[], &mut r).expect("placement");
    let mut world = World::<f64, BEADS>::new(&params).expect("params");
    let v_max = 0.5 * driven_params.amplitude * driven_params.omega;
    for i in 0..lattice.len() {
        let [x, y] = lattice.bead(i).expect("bead").position;
        let (vx, vy) = (
            uniform_in(&mut r, -v_max, v_max),
            uniform_in(&mut r, -v_max, v_max),
        );
        world
            .add_bead(Bead::background(x, y).moving(vx, vy))
            .expect("bead");
    }
    let k = world.resolved().stiffness;
    let per_period = (2.0 * PI / params.omega / world.resolved().dt).round() as u64;
    let j0 = jacobi(&world, &params, k);
    let (mut worst, mut last) = (0.0_f64, 0.0);
    let n = world.len();
    let (mut before, mut now) = (vec![false; n * n], vec![false; n * n]);
    let mut collisions = 0usize;
    let mut steps = 0;
    while steps < PERIODS * per_period {
        world.run(PROBE).expect("step");
        steps += PROBE;
        contacts(&world, &mut now);
        collisions += now.iter().zip(&before).filter(|(a, b)| **a && !**b).count();
        std::mem::swap(&mut now, &mut before);
        if steps % SAMPLE == 0 {
            last = jacobi(&world, &params, k).value() - j0.value();
            worst = worst.max(last.abs());
        }
    }
    let scale = j0.scale();
    println!(
        "overlap {overlap}, {steps_per_contact} steps per contact ({per_period} per period): \
         J(0) = {:.6e} (kinetic {:.4e}, centrifugal {:.4e}, drive {:.4e}, contact {:.4e}); \
         {collisions} bead-bead contacts; relative to the sum of |terms|: J(end) - J(0) = {:.3e}, \
         largest |J - J(0)| = {:.3e}",
        j0.value(),
        j0.kinetic,
        j0.centrifugal,
        j0.drive,
        j0.contact,
        last / scale,
        worst / scale
    );
    Drift {
        end: last / scale,
        worst: worst / scale,
        collisions,
        steps_per_period: per_period,
        scale,
    }
}

/// §2(e): `|J(t) - J(0)| <= 1e-4 * (sum of |terms of J(0)|)` at every
/// sample over 10 drive periods, 120 beads, `f64`, at 200 steps per contact.
///
/// Not at the kernel's default 50: there the largest deviation in this
/// set-up is several times 1e-4 (see `docs/integrator.md`).
#[test]
fn jacobi_integral_is_conserved() {
    let drift = measure(0.1, 200.0);
    assert!(
        drift.collisions > 10_000,
        "only {} contacts: not an N-body test",
        drift.collisions
    );
    assert!(
        drift.worst <= 1e-4,
        "J drifted by {:.3e} of its scale",
        drift.worst
    );
}

/// Writes the Jacobi rows of `docs/integrator.md` to
/// `docs/data/integrator-jacobi.csv` (and its units sidecar): the table's
/// runs at 10 % and 1 % overlap, then those the text quotes at 5 % and
/// 2.5 % and the two without the drive. Run with
/// `cargo test --release -p swirl-tests --test jacobi -- --ignored`.
#[test]
#[ignore = "writes the Jacobi table of docs/integrator.md (docs/data/integrator-jacobi.csv, about 20 s in release)"]
fn jacobi_drift_table() {
    let runs = [
        (0.1, 50.0),
        (0.1, 100.0),
        (0.1, 200.0),
        (0.1, 500.0),
        (0.01, 50.0),
        (0.05, 50.0),
        (0.05, 100.0),
        (0.05, 200.0),
        (0.025, 100.0),
    ];
    // The table's runs, then at 10 % and 1 % without the drive.
    let all = runs
        .iter()
        .map(|&(o, s)| (o, s, true))
        .chain([(0.1, 50.0, false), (0.01, 50.0, false)]);
    let rows: Vec<Vec<String>> = all
        .map(|(overlap, spc, driven)| {
            let d = measure_run(overlap, spc, driven);
            vec![
                (if driven { "1.8" } else { "1e-6" }).to_owned(),
                format!("{overlap}"),
                format!("{spc}"),
                format!("{}", d.steps_per_period),
                format!("{}", d.collisions),
                format!("{:e}", d.end),
                format!("{:e}", d.worst),
                format!("{:e}", d.scale),
            ]
        })
        .collect();
    swirl_tests::written::write_table(
        "integrator-jacobi",
        &[
            (
                "amplitude_cm",
                "cm",
                "drive amplitude A (1e-6: no drive, with the stiffness, dt and start of A = 1.8)",
            ),
            (
                "overlap",
                "1",
                "overlap at A w (A = 1.8 cm), units of d, that sets k = m (A w / (overlap d))^2",
            ),
            ("steps_per_contact", "1", "t_c / dt of a bead-bead contact"),
            ("steps_per_period", "1", "time steps per drive period"),
            (
                "contacts",
                "1",
                "bead-bead contacts begun in 10 periods (sampled every 25 steps)",
            ),
            (
                "j_end_minus_j0",
                "1",
                "J(end) - J(0) over the sum of the absolute values of J(0)'s terms",
            ),
            (
                "largest_abs_j_minus_j0",
                "1",
                "largest abs(J - J(0)) over the samples (every 200 steps), same scale",
            ),
            (
                "j0_scale_erg",
                "erg",
                "the scale: sum of the absolute values of J(0)'s terms",
            ),
        ],
        &rows,
    );
}
