//! Cell list (`grid::Grid`): build and neighbour query against brute force,
//! for every scalar type and three capacities, with beads of up to four
//! sizes anywhere in and around the plate (also far outside, and NaN or
//! infinite).
//!
//! Invariants: the rebuild moves the beads into slots by a permutation
//! that the grid's slot and bead maps describe and that the caller's other
//! arrays follow exactly; every visited pair is two distinct beads in range, visited
//! once (in either order), labelled background-background exactly when it
//! is; the visited pairs that touch are exactly the
//! pairs that touch by brute force (same contact test, same arithmetic as
//! the step: `|p_i - p_j|² < (r_i + r_j)²` in `S`).
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use swirl_fuzz::{Probe, positive, real, unit, v2};
use swirl_kernel::grid::{BACKGROUND, Grid};
use swirl_kernel::{Q16_48, Q32_32, Vec2};

#[derive(Arbitrary, Debug)]
struct Input {
    scalar: u8,
    capacity: u8,
    half_width: u64,
    /// Radii of up to three intruder kinds (the background radius is 1).
    radii: [u64; 3],
    kinds: u8,
    beads: Vec<RawBead>,
}

#[derive(Arbitrary, Debug)]
struct RawBead {
    /// 0..: uniform over 1.3 x the square; 1: next to the previous bead;
    /// 2: far outside or non-finite.
    mode: u8,
    a: u32,
    b: u32,
    offset: [u64; 2],
    species: u8,
}

fn check<S: Probe, const N: usize>(inp: &Input) {
    let half = positive(inp.half_width, -1, 9).max(0.5);
    let kinds = 1 + (inp.kinds % 4) as usize;
    let mut radius = [1.0f64; 4];
    for (r, raw) in radius.iter_mut().skip(1).zip(inp.radii) {
        *r = positive(raw, -4, 4);
    }
    let radius_s: [S; 4] = radius.map(S::from_f64);
    let mut grid = Grid::<S, N>::new(half, 2.0);
    let r_max = radius.iter().take(kinds).fold(1.0f64, |a, &b| a.max(b));
    let mut reach = [1u8; 4];
    for (c, r) in reach.iter_mut().zip(radius) {
        *c = grid.cells_for_reach(r + r_max).min(u8::MAX as usize) as u8;
    }
    let mut pos = [Vec2::<S>::ZERO; N];
    let mut species = [BACKGROUND; N];
    let n = inp.beads.len().min(N);
    for (i, b) in inp.beads.iter().take(n).enumerate() {
        let span = 1.3 * half;
        pos[i] = match b.mode % 4 {
            0 | 3 => v2(
                (2.0 * unit(b.a) - 1.0) * span,
                (2.0 * unit(b.b) - 1.0) * span,
            ),
            1 => {
                let prev = if i > 0 { pos[i - 1] } else { Vec2::ZERO };
                prev + v2(real(b.offset[0], -30, 3), real(b.offset[1], -30, 3))
            }
            _ => match b.a % 4 {
                0 => v2(f64::NAN, real(b.offset[1], -30, 9)),
                1 => v2(f64::INFINITY, -f64::INFINITY),
                _ => v2(real(b.offset[0], -30, 40), real(b.offset[1], -30, 40)),
            },
        };
        species[i] = b.species % kinds as u8;
    }
    let (pos, species) = (&mut pos[..n], &mut species[..n]);
    let before: Vec<_> = pos.iter().zip(species.iter()).map(|(p, s)| (*p, *s)).collect();
    let mut tag: Vec<usize> = (0..n).collect();
    grid.rebuild(pos, species, |a, b| tag.swap(a, b));
    // The beads moved into slots: a permutation, carried along exactly.
    for (slot, &bead) in tag.iter().enumerate() {
        assert_eq!(grid.bead(slot), bead, "slot {slot}");
        assert_eq!(grid.slot(bead), slot, "bead {bead}");
        let (p, s) = before[bead];
        assert!(
            s == species[slot]
                && p.x.to_bits_u64() == pos[slot].x.to_bits_u64()
                && p.y.to_bits_u64() == pos[slot].y.to_bits_u64(),
            "bead {bead} stored wrongly"
        );
    }
    // Pairs and the brute force below are over the slots.
    let (pos, species) = (&*pos, &*species);
    let mut seen = vec![false; n * n];
    grid.for_each_pair(pos, species, &reach, |i, j, both_background| {
        assert!(i < n && j < n && i != j, "bad pair ({i}, {j}) of {n}");
        assert_eq!(
            both_background,
            species[i] == BACKGROUND && species[j] == BACKGROUND,
            "pair ({i}, {j}) mislabelled"
        );
        let (a, b) = (i.min(j), i.max(j));
        assert!(!seen[a * n + b], "pair ({i}, {j}) visited twice");
        seen[a * n + b] = true;
    });
    for i in 0..n {
        for j in (i + 1)..n {
            let r = radius_s[species[i] as usize] + radius_s[species[j] as usize];
            let touching = (pos[i] - pos[j]).norm2() < r * r;
            if touching {
                assert!(
                    seen[i * n + j],
                    "missed contact ({i}, {j}): {:?} {:?}, radii {r:?}, half width {half}, dims {}",
                    pos[i],
                    pos[j],
                    grid.dims()
                );
            }
        }
    }
}

fn by_capacity<S: Probe>(inp: &Input) {
    match inp.capacity % 3 {
        0 => check::<S, 16>(inp),
        1 => check::<S, 64>(inp),
        _ => check::<S, 400>(inp),
    }
}

fuzz_target!(|inp: Input| {
    match inp.scalar % 4 {
        0 => by_capacity::<f32>(&inp),
        1 => by_capacity::<f64>(&inp),
        2 => by_capacity::<Q16_48>(&inp),
        _ => by_capacity::<Q32_32>(&inp),
    }
});
