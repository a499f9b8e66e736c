//! Tests of the cell list against brute force.

extern crate std;

use super::*;

/// A small deterministic generator for test positions.
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn finds_exactly_the_brute_force_pairs() {
    const N: usize = 300;
    let half = 20.0;
    let mut s = 7u64;
    let mut pos = [Vec2::<f64>::ZERO; N];
    let mut species = [BACKGROUND; N];
    let radius = [1.0, 4.0, 2.5];
    for (i, p) in pos.iter_mut().enumerate() {
        // Some beads slightly outside the square, as at the wall.
        *p = Vec2::new(
            (lcg(&mut s) * 2.0 - 1.0) * 20.5,
            (lcg(&mut s) * 2.0 - 1.0) * 20.5,
        );
        if i % 37 == 0 {
            species[i] = 1 + (i % 2) as u8;
        }
    }
    let mut g = Grid::<f64, { N + 1 }>::new(half, 2.0);
    let rmax = 4.0;
    let reach: [u8; 3] = [
        1,
        g.cells_for_reach(radius[1] + rmax) as u8,
        g.cells_for_reach(radius[2] + rmax) as u8,
    ];
    g.rebuild(&mut pos, &mut species, |_, _| {});
    let mut found = [[false; N]; N];
    let mut visits = 0;
    g.for_each_pair(&pos, &species, &reach, |i, j, _| {
        assert!(!found[i][j] && !found[j][i], "pair ({i}, {j}) twice");
        found[i][j] = true;
        visits += 1;
    });
    let mut contacts = 0;
    for i in 0..N {
        for j in (i + 1)..N {
            let r = radius[species[i] as usize] + radius[species[j] as usize];
            if (pos[i] - pos[j]).norm2() < r * r {
                contacts += 1;
                assert!(found[i][j] || found[j][i], "missed ({i}, {j})");
            }
        }
    }
    assert!(contacts > 50 && visits < N * N / 4, "{contacts} {visits}");
}

#[test]
fn interior_cells_lie_inside_the_disc_and_rim_beads_are_the_rest() {
    const N: usize = 500;
    let mut s = 9u64;
    for (half, radius) in [
        (23.0, 21.0),
        (23.0, 5.0),
        (17.0, 16.9),
        (40.0, 39.0),
        (3.0, 2.5),
    ] {
        let mut g = Grid::<f64, N>::new(half, 2.0);
        g.set_interior(radius);
        let side = g.side();
        // Brute force over the corners of every cell.
        for cy in 0..g.dims() {
            for cx in 0..g.dims() {
                let corner = |c: usize| {
                    let (a, b) = (-half + c as f64 * side, -half + (c + 1) as f64 * side);
                    a.abs().max(b.abs())
                };
                let inside = libm::hypot(corner(cx), corner(cy)) < radius * (1.0 - 1e-9);
                let outside = libm::hypot(corner(cx), corner(cy)) > radius * (1.0 + 1e-9);
                let interior = g.interior_columns(cy).contains(&cx);
                assert!(
                    !interior || !outside,
                    "cell ({cx}, {cy}) of {half} / {radius}"
                );
                assert!(
                    !inside || interior,
                    "cell ({cx}, {cy}) of {half} / {radius} missed"
                );
            }
        }
        // Every bead is a rim bead once, or a background bead inside.
        let mut pos = [Vec2::<f64>::ZERO; N];
        let mut species = [BACKGROUND; N];
        for (i, p) in pos.iter_mut().enumerate() {
            *p = Vec2::new(
                (lcg(&mut s) * 2.0 - 1.0) * half,
                (lcg(&mut s) * 2.0 - 1.0) * half,
            );
            species[i] = u8::from(i % 50 == 0);
        }
        g.rebuild(&mut pos, &mut species, |_, _| {});
        let mut seen = [0u8; N];
        g.for_each_rim_bead(|i| seen[i] += 1);
        let mut skipped = 0;
        for i in 0..N {
            if seen[i] == 0 {
                skipped += 1;
                assert_eq!(species[i], BACKGROUND);
                assert!(pos[i].norm2().sqrt() <= radius, "bead {i} at {:?}", pos[i]);
            } else {
                assert_eq!(seen[i], 1);
            }
        }
        if radius > 20.0 {
            assert!(skipped > N / 2, "{skipped} of {N} skipped");
        }
    }
}

#[test]
fn survives_non_finite_positions() {
    let mut pos = [
        Vec2::new(f64::NAN, 0.0),
        Vec2::new(f64::INFINITY, -f64::INFINITY),
        Vec2::new(1e300, 3.0),
    ];
    let mut g = Grid::<f64, 3>::new(10.0, 2.0);
    g.rebuild(&mut pos, &mut [0; 3], |_, _| {});
    let mut n = 0;
    g.for_each_pair(&pos, &[0; 3], &[1], |_, _, _| n += 1);
    assert!(n <= 3);
}

#[test]
fn a_rebuild_stores_the_beads_in_bucket_order_whatever_order_they_were_in() {
    const N: usize = 200;
    let mut s = 3u64;
    let mut pos = [Vec2::<f64>::ZERO; N];
    let mut species = [BACKGROUND; N];
    for (i, p) in pos.iter_mut().enumerate() {
        *p = Vec2::new(
            (lcg(&mut s) * 2.0 - 1.0) * 12.0,
            (lcg(&mut s) * 2.0 - 1.0) * 12.0,
        );
        species[i] = u8::from(i % 23 == 0);
    }
    let (mut first_pos, first_species) = (pos, species);
    // `tag` is a third per-bead array of the caller: it follows the swaps.
    let mut tag: [usize; N] = core::array::from_fn(|i| i);
    let mut g = Grid::<f64, N>::new(12.0, 2.0);
    let cells = g.dims() * g.dims();
    let mut layouts = [[0u16; N]; 2];
    for layout in layouts.iter_mut() {
        g.rebuild(&mut pos, &mut species, |a, b| tag.swap(a, b));
        let mut last = 0;
        for slot in 0..N {
            let bead = g.bead(slot);
            assert_eq!(g.slot(bead), slot);
            assert_eq!(tag[slot], bead);
            assert_eq!(
                (pos[slot], species[slot]),
                (first_pos[bead], first_species[bead])
            );
            let bucket = g.bucket_of(bead) as usize;
            let want = if species[slot] == BACKGROUND {
                let (cx, cy) = g.coords(pos[slot]);
                cy * g.dims() + cx
            } else {
                cells
            };
            assert_eq!(bucket, want, "slot {slot}");
            // Buckets ascend with the slot, beads ascend within one.
            assert!(bucket >= last);
            if slot > 0 && bucket == g.bucket_of(g.bead(slot - 1)) as usize {
                assert!(g.bead(slot - 1) < bead);
            }
            last = bucket;
            layout[bead] = slot as u16;
        }
        // Move every bead a little, within its cell, for the second pass:
        // the layout must not depend on the order the beads were in.
        let side = g.side();
        for (slot, p) in pos.iter_mut().enumerate() {
            let frac = |v: f64| ((v + 12.0) / side).fract();
            if (0.1..0.9).contains(&frac(p.x)) {
                p.x += 0.01;
                first_pos[g.bead(slot)].x = p.x;
            }
        }
    }
    assert_eq!(layouts[0], layouts[1]);
    assert!(g.bucket_of(N) == 0 && g.slot(N + 5) == N + 5);
}

/// The runs of consecutive stretches of slots, one after the other, are
/// the runs of all slots in the same order, for stretches of any length
/// (cutting cells and rows anywhere, and the bucket of the other species).
#[test]
fn runs_of_stretches_of_slots_are_the_whole_sweeps() {
    const N: usize = 300;
    let mut s = 11u64;
    let mut pos = [Vec2::<f64>::ZERO; N];
    let mut species = [BACKGROUND; N];
    for (i, p) in pos.iter_mut().enumerate() {
        *p = Vec2::new(
            (lcg(&mut s) * 2.0 - 1.0) * 20.5,
            (lcg(&mut s) * 2.0 - 1.0) * 20.5,
        );
        if i % 37 == 0 {
            species[i] = 1;
        }
    }
    // 10 cells per side: both the unclamped rows and the top two.
    let mut g = Grid::<f64, { N + 1 }>::new(20.0, 4.0);
    assert_eq!(g.dims(), 10);
    g.rebuild(&mut pos, &mut species, |_, _| {});
    let reach = [1u8, 2];
    let runs = |slots: Range<usize>| {
        let mut out = std::vec::Vec::new();
        g.for_each_run_with(&pos, &species, &reach, 1, slots, |i, run, b| {
            out.push((i, run, b));
        });
        out
    };
    let whole = runs(0..usize::MAX);
    assert!(whole.iter().any(|r| !r.2) && whole.len() > 2 * N - 10);
    for stretch in [1, 7, 64, 150, 299, 300] {
        let cut: std::vec::Vec<_> = (0..N.div_ceil(stretch))
            .flat_map(|k| runs(k * stretch..(k + 1) * stretch))
            .collect();
        assert_eq!(cut, whole, "stretches of {stretch}");
    }
}
