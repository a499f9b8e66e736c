//! Newton's third law for the bead-bead contact of docs/physics.md §1: the force
//! on `j` from `i` is the exact negation of the force on `i` from `j`, so
//! the bead-bead forces sum to zero and, away from the wall,
//! `sum_i m_i (a_i - g) = 0` with `g = A w² u(t)` the drive's body
//! acceleration (§4's drive direction `u`), up to the rounding of the
//! per-bead sums.
//!
//! Rounding bound used: each bead's force is a sum of at most a handful of
//! pair forces (at most 6 equal disks touch one, a few more around an
//! intruder), then scaled by `1 / m_i`, shifted by `g`, converted to
//! physical units and multiplied back by `m_i` here: at most ~16 roundings
//! of relative size `eps_S` (the scalar's machine epsilon) on terms no larger
//! than `m_i (|a_i - g| + |g|)`. So the test requires
//! `|sum_i m_i (a_i - g)| <= 16 eps_S sum_i m_i (|a_i - g| + |g|)`.

use swirl_kernel::contact::{NormalLaw, bead_bead};
use swirl_kernel::{Bead, Params, Scalar, Vec2, World};
use swirl_tests::{Pcg64Mcg, rng, uniform_in};

const CAP: usize = 320;

/// A dense cluster in the middle of the default plate (`R = 23 d`), well
/// away from the wall: two intruders of different kinds, then background
/// beads on a hexagonal lattice with gaps of 0.4 % of `d` within `14 d` of
/// the centre, all with random velocities up to 15 cm/s (about the plate
/// speed `A w`) so that many pairs close their gaps and overlap within a few
/// tens of steps.
fn dense_cluster<S: Scalar>(r: &mut Pcg64Mcg) -> World<S, CAP> {
    let params = Params::default();
    let d = params.bead_radius;
    let mut world = World::<S, CAP>::new(&params).expect("params");
    let v = 15.0;
    let intruders = [(0.9, 0.4, 0.67, 10.04), (-1.2, -0.5, 0.45, 2.0)];
    for (x, y, radius, mass) in intruders {
        world
            .add_bead(
                Bead::intruder(x, y, radius, mass)
                    .moving(uniform_in(r, -v, v), uniform_in(r, -v, v)),
            )
            .expect("intruder");
    }
    let spacing = 2.0 * d * 1.002;
    let row = spacing * 3.0_f64.sqrt() / 2.0;
    for j in -17i32..=17 {
        for i in -17i32..=17 {
            let x = (f64::from(i) + if j % 2 == 0 { 0.0 } else { 0.5 }) * spacing;
            let y = f64::from(j) * row;
            if (x * x + y * y).sqrt() > 14.0 * d {
                continue;
            }
            let clear = intruders.iter().all(|&(ix, iy, radius, _)| {
                ((x - ix).powi(2) + (y - iy).powi(2)).sqrt() > radius + d + 1e-3 * d
            });
            if clear {
                let bead =
                    Bead::background(x, y).moving(uniform_in(r, -v, v), uniform_in(r, -v, v));
                world.add_bead(bead).expect("background bead");
            }
        }
    }
    world
}

/// Overlapping pairs, brute force (physical positions and radii).
fn overlapping_pairs<S: Scalar>(world: &World<S, CAP>) -> usize {
    let beads: Vec<_> = (0..world.len())
        .map(|i| world.bead(i).expect("bead"))
        .collect();
    let mut n = 0;
    for (i, a) in beads.iter().enumerate() {
        for b in &beads[i + 1..] {
            let (dx, dy) = (a.position[0] - b.position[0], a.position[1] - b.position[1]);
            if (dx * dx + dy * dy).sqrt() < a.radius + b.radius {
                n += 1;
            }
        }
    }
    n
}

/// Steps the dense cluster 200 steps and checks the momentum balance at
/// every step; returns the largest `|sum m (a - g)| / (eps_S * scale)` seen.
fn check_balance<S: Scalar>(epsilon: f64) -> f64 {
    let mut r = rng(0x3e17_0003);
    let mut world = dense_cluster::<S>(&mut r);
    let p = *world.params();
    let wall_free = p.plate_radius - 0.67;
    let accel = p.amplitude * p.omega * p.omega;
    let (mut worst, mut most_pairs) = (0.0_f64, 0);
    for step in 0..200 {
        world.step().expect("step");
        let u = world.drive_direction();
        let g = [accel * u[0], accel * u[1]];
        let (mut sum, mut scale) = ([0.0_f64; 2], 0.0);
        for i in 0..world.len() {
            let b = world.bead(i).expect("bead");
            let [x, y] = b.position;
            assert!((x * x + y * y).sqrt() < wall_free, "bead {i} near the wall");
            let a = world.acceleration(i).expect("acceleration");
            let (fx, fy) = (b.mass * (a[0] - g[0]), b.mass * (a[1] - g[1]));
            sum = [sum[0] + fx, sum[1] + fy];
            scale += fx.hypot(fy) + b.mass * accel;
        }
        let ratio = sum[0].hypot(sum[1]) / (epsilon * scale);
        worst = worst.max(ratio);
        if step % 20 == 19 {
            most_pairs = most_pairs.max(overlapping_pairs(&world));
        }
    }
    println!(
        "{}: {} beads, up to {most_pairs} overlapping pairs; largest |sum m (a - g)| = {worst:.3} eps_S * scale",
        S::NAME,
        world.len()
    );
    assert!(
        most_pairs >= 100,
        "only {most_pairs} overlapping pairs: not a dense packing"
    );
    worst
}

/// §1 with Newton's third law: total bead-bead force vanishes to rounding,
/// `f64`.
#[test]
fn total_pair_force_vanishes_f64() {
    let worst = check_balance::<f64>(f64::EPSILON);
    assert!(worst <= 16.0, "momentum balance off by {worst} eps * scale");
}

/// §1 with Newton's third law: total bead-bead force vanishes to rounding,
/// `f32`.
#[test]
fn total_pair_force_vanishes_f32() {
    let worst = check_balance::<f32>(f64::from(f32::EPSILON));
    assert!(worst <= 16.0, "momentum balance off by {worst} eps * scale");
}

/// `bead_bead(i, j) == -bead_bead(j, i)` bit for bit, on `count` random
/// overlapping and non-overlapping configurations.
fn pair_force_is_antisymmetric<S: Scalar>(count: usize) {
    let mut r = rng(0xb17e_0005);
    let s = |r: &mut Pcg64Mcg, lo, hi| S::from_f64(uniform_in(r, lo, hi));
    let (mut touching, mut apart) = (0, 0);
    for _ in 0..count {
        let reach = s(&mut r, 1.5, 4.0);
        let p_i = Vec2::new(s(&mut r, -20.0, 20.0), s(&mut r, -20.0, 20.0));
        // Separation up to 1.2 reach: about 30 % of the pairs do not touch.
        let (dist, angle) = (
            uniform_in(&mut r, 0.0, 1.2) * reach.to_f64(),
            uniform_in(&mut r, 0.0, 6.3),
        );
        let p_j = p_i
            + Vec2::new(
                S::from_f64(dist * angle.cos()),
                S::from_f64(dist * angle.sin()),
            );
        let v_i = Vec2::new(s(&mut r, -0.05, 0.05), s(&mut r, -0.05, 0.05));
        let v_j = Vec2::new(s(&mut r, -0.05, 0.05), s(&mut r, -0.05, 0.05));
        let law = NormalLaw {
            k: s(&mut r, 1e-4, 1e-2),
            gamma: s(&mut r, 0.0, 1e-2),
        };
        let ij = bead_bead(p_i, p_j, v_i, v_j, reach, law);
        let ji = bead_bead(p_j, p_i, v_j, v_i, reach, law);
        match (ij, ji) {
            (Some(a), Some(b)) => {
                touching += 1;
                assert_eq!(a.x.to_bits_u64(), (-b.x).to_bits_u64(), "x: {a:?} vs {b:?}");
                assert_eq!(a.y.to_bits_u64(), (-b.y).to_bits_u64(), "y: {a:?} vs {b:?}");
            }
            (None, None) => apart += 1,
            other => panic!("contact seen from one side only: {other:?}"),
        }
    }
    println!(
        "{}: {touching} touching and {apart} apart pairs checked",
        S::NAME
    );
    assert!(touching > count / 2 && apart > count / 10);
}

/// §1: the pure contact law is antisymmetric bit for bit, `f64`.
#[test]
fn pair_force_is_antisymmetric_bit_for_bit_f64() {
    pair_force_is_antisymmetric::<f64>(200_000);
}

/// §1: the pure contact law is antisymmetric bit for bit, `f32`.
#[test]
fn pair_force_is_antisymmetric_bit_for_bit_f32() {
    pair_force_is_antisymmetric::<f32>(200_000);
}
