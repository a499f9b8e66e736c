//! Tests of the cell list rebuilt only when a bead may have left the reach
//! of its listed cell: no contact is missed, the list is reused, and a
//! snapshot carries it (the order in which forces add up follows it).

use crate::World;
use crate::contact::bead_wall;
use crate::golden::SplitMix64;
use crate::{Bead, IntruderAt, Params, Scalar, Vec2};
use rand_core::Rng;

const N: usize = 400;

/// The paper's beads and drive in a plate of `radius` cm (375 beads and a
/// steel intruder: 71 % covered at 6.9 cm), every bead given a random
/// velocity of up to `speed` cm/s per component, so that contacts start at
/// once.
fn dense(radius: f64, speed: f64) -> World<f64, N> {
    let p = Params {
        plate_radius: radius,
        ..Params::default()
    };
    let mut rng = SplitMix64::new(42);
    let steel = IntruderAt {
        radius: 0.67,
        mass: 10.04,
        distance: 1.5,
        angle: 0.3,
    };
    let placed = World::<f64, N>::place(&p, 375, &[steel], &mut rng).unwrap();
    let mut symmetric = || ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
    placed
        .launched(|| [symmetric() * speed, symmetric() * speed])
        .unwrap()
}

/// Contacts found by the search, and the force on every bead.
fn contacts(w: &mut World<f64, N>) -> (usize, [Vec2<f64>; N]) {
    let (view, _) = w.contacts();
    let mut found = 0;
    let mut force = [Vec2::ZERO; N];
    // By bead index: the two lists store the beads in different slots.
    view.for_each(|i, j, f| {
        found += 1;
        force[view.bead(i)] += f;
        if let Some(j) = j {
            force[view.bead(j)] -= f;
        }
    });
    (found, force)
}

#[test]
fn a_reused_cell_list_finds_every_contact() {
    // A fast gas (9 % covered, up to 60 cm/s): beads pass each other and
    // leave their listed cells' neighbourhoods within a few hundred steps.
    let mut w = dense(10.0, 60.0);
    let (mut reused, mut total) = (0, 0);
    for _ in 0..3000 {
        w.step().unwrap();
        let mut fresh = w.clone();
        fresh.grid_valid = false;
        let (n_fresh, f_fresh) = contacts(&mut fresh);
        let drift = w.drift;
        let (n, f) = contacts(&mut w);
        if w.drift == drift && drift > 0.0 {
            reused += 1;
        }
        assert_eq!(n, n_fresh, "step {}", w.steps());
        for (a, b) in f.iter().zip(&f_fresh) {
            // The same contacts, summed in another order at most.
            assert!(
                (*a - *b).norm2() <= 1e-24 * (1.0 + b.norm2()),
                "{a:?} {b:?}"
            );
        }
        total += n;
    }
    assert!(total > 3000 * 10, "too few contacts to test: {total}");
    assert!(
        reused > 2500,
        "the list was reused on {reused} of 3000 steps"
    );
}

/// The bucket of every bead at the last rebuild, in index order.
fn buckets<S: Scalar, const M: usize>(w: &World<S, M>) -> [u16; M] {
    core::array::from_fn(|i| w.grid.bucket_of(i))
}

#[test]
fn a_snapshot_carries_the_cell_list() {
    let mut w = dense(6.9, 15.0);
    w.run(1000).unwrap();
    assert!(
        w.grid_valid && w.drift > 0.0,
        "the list should be stale here"
    );
    let mut buf = [0u8; World::<f64, N>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    let mut back = World::<f64, N>::read_state(&buf[..n]).unwrap();
    // The list as built 0..k steps ago, not one rebuilt from the positions.
    let mut fresh = back.clone();
    let len = fresh.len;
    let World {
        grid, pos, species, ..
    } = &mut fresh;
    grid.rebuild(&mut pos[..len], &mut species[..len], |_, _| {});
    assert_ne!(buckets(&fresh), buckets(&w), "no bead changed cells");
    assert_eq!(buckets(&back), buckets(&w));
    assert_eq!((back.grid_valid, back.drift), (w.grid_valid, w.drift));
    for _ in 0..3000 {
        w.step().unwrap();
        back.step().unwrap();
    }
    assert_eq!(back.state_digest(), w.state_digest());
    // A bead added since the last build: written and read as unbuilt.
    let mut w = World::<f64, N>::new(&Params::default()).unwrap();
    w.add_bead(Bead::background(1.0, 0.0)).unwrap();
    w.run(10).unwrap();
    assert!(w.grid_valid);
    w.add_bead(Bead::background(-1.0, 0.0)).unwrap();
    let n = w.write_state(&mut buf).unwrap();
    let back = World::<f64, N>::read_state(&buf[..n]).unwrap();
    assert!(!back.grid_valid);
    let mut again = [0u8; World::<f64, N>::MAX_STATE_LEN];
    let m = back.write_state(&mut again).unwrap();
    assert_eq!(buf[..n], again[..m], "equal states, equal bytes");
}

#[test]
fn a_snapshot_with_a_bead_in_the_wrong_bucket_is_rejected() {
    let mut w = dense(6.9, 15.0);
    w.run(10).unwrap();
    let mut buf = [0u8; World::<f64, N>::MAX_STATE_LEN];
    let n = w.write_state(&mut buf).unwrap();
    // Bead 0 is the intruder: its bucket (the last two bytes of its record)
    // must be the extra one; move it into cell 0 and fix the checksum.
    let bead0 = n - 8 - 51 * w.len() + 49;
    buf[bead0..bead0 + 2].copy_from_slice(&0u16.to_le_bytes());
    let sum = crate::snapshot::fnv1a(&buf[..n - 8]);
    buf[n - 8..n].copy_from_slice(&sum.to_le_bytes());
    assert_eq!(
        World::<f64, N>::read_state(&buf[..n]).err(),
        Some(crate::snapshot::SnapshotError::Invalid { field: "cell list" })
    );
}

/// Steps `w` and checks after every step that the search finds exactly the
/// wall contacts of a test of every bead: the beads skipped as interior
/// (listed in cells well inside the plate, possibly since many steps) never
/// touch the wall. Returns the wall contacts seen.
fn wall_contacts_match<S: Scalar, const M: usize>(w: &mut World<S, M>, steps: usize) -> usize {
    let mut seen = 0;
    for _ in 0..steps {
        w.step().unwrap();
        let mut want = [false; M];
        for (i, flag) in want.iter_mut().enumerate().take(w.len) {
            let kind = w.kinds[w.species[i] as usize];
            *flag = bead_wall(w.pos[i], w.vel[i], kind.radius, w.plate_radius, kind.wall).is_some();
        }
        let mut got = [false; M];
        let (view, _) = w.contacts();
        view.for_each(|i, j, _| {
            if j.is_none() {
                assert!(!got[i], "bead {i} at the wall twice");
                got[i] = true;
            }
        });
        assert_eq!(got, want, "step {}", w.steps());
        seen += want.iter().filter(|&&b| b).count();
    }
    seen
}

#[test]
fn the_wall_search_skips_only_beads_that_cannot_touch_it() {
    // The fast gas (stale lists, beads crossing the plate) and the swirling
    // monolayer, in f64 and in f32 (whose cell coordinates round most).
    let mut gas = dense(10.0, 60.0);
    let n = wall_contacts_match(&mut gas, 3000);
    let mut dense64 = dense(6.9, 15.0);
    let m = wall_contacts_match(&mut dense64, 3000);
    let p = Params {
        plate_radius: 10.0,
        ..Params::default()
    };
    let mut rng = SplitMix64::new(7);
    let placed = World::<f32, N>::place(&p, 375, &[], &mut rng).unwrap();
    let mut symmetric = || ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
    let mut gas32 = placed
        .launched(|| [symmetric() * 60.0, symmetric() * 60.0])
        .unwrap();
    let k = wall_contacts_match(&mut gas32, 3000);
    assert!(gas32.grid.interior_cells() > 100);
    assert!(n > 3000 && m > 3000 && k > 3000, "{n} {m} {k}");
}
