//! The memory of a [`SpreadWorld`](super::SpreadWorld)'s full pair list:
//! the caller's (the kernel allocates nothing), as arrays
//! ([`ArrayMemory`]) or a host's vectors.

use crate::grid::Grid;
use crate::{Scalar, Vec2};

/// The parts of a full pair list, for `P` pairs and `N` beads.
pub struct ListParts<'a, S> {
    /// The listed pairs of slots (room `P`).
    pub pairs: &'a mut [[u16; 2]],
    /// The force of each listed pair on its first bead, zero where it does
    /// not touch (room `P`).
    pub forces: &'a mut [Vec2<S>],
    /// Each slot's pairs in list order: `2 k` as the first bead of pair
    /// `k`, `2 k + 1` as its second (room `2 P`).
    pub entries: &'a mut [u32],
    /// Where each slot's pairs end in `entries` (room `N`).
    pub entries_end: &'a mut [u32],
    /// Whether each slot is listed at the rim (room `N`).
    pub rim: &'a mut [bool],
}

/// Memory for a full pair list; the same memory at every step.
pub trait ListMemory<S> {
    /// The parts, each with its room.
    fn parts(&mut self) -> ListParts<'_, S>;
}

impl<S: Scalar> ListParts<'_, S> {
    /// `true` if the index has room for `n` beads and two entries for each
    /// pair (the list's room, `pairs`, is checked as it is built).
    pub(super) fn holds(&self, n: usize) -> bool {
        let pairs = self.pairs.len();
        self.entries_end.len() >= n
            && self.rim.len() >= n
            && self.forces.len() >= pairs
            && self.entries.len() >= 2 * pairs
            && u32::try_from(2 * pairs).is_ok()
    }

    /// Indexes the first `listed` pairs by bead, for `n` beads (each
    /// slot's entries in list order). Call only when
    /// [`holds`](Self::holds).
    pub(super) fn index(&mut self, listed: usize, n: usize) {
        let ends = self.entries_end.get_mut(..n).unwrap_or(&mut []);
        let pairs = self.pairs.get(..listed).unwrap_or(&[]);
        ends.fill(0);
        for &[i, j] in pairs {
            for b in [i, j] {
                if let Some(e) = ends.get_mut(b as usize) {
                    *e += 1;
                }
            }
        }
        // Counts into starts, then each entry advances its slot's start to
        // the slot's end.
        let mut total = 0;
        for e in ends.iter_mut() {
            (*e, total) = (total, total + *e);
        }
        for (k, &[i, j]) in pairs.iter().enumerate() {
            let k = k as u32;
            for (b, entry) in [(i, 2 * k), (j, 2 * k + 1)] {
                if let Some(e) = ends.get_mut(b as usize) {
                    if let Some(slot) = self.entries.get_mut(*e as usize) {
                        *slot = entry;
                    }
                    *e += 1;
                }
            }
        }
    }

    /// Marks the first `n` slots that `grid` lists at the rim.
    pub(super) fn mark_rim<const N: usize>(&mut self, n: usize, grid: &Grid<S, N>) {
        let rim = self.rim.get_mut(..n).unwrap_or(&mut []);
        rim.fill(false);
        grid.for_each_rim_bead(|i| {
            if let Some(r) = rim.get_mut(i) {
                *r = true;
            }
        });
    }
}

/// A full pair list in arrays: room for `P` pairs of `N` beads, `4 + 8 +
/// size_of::<Vec2<S>>()` bytes per pair and 5 per bead.
#[derive(Clone, Debug)]
pub struct ArrayMemory<S, const N: usize, const P: usize> {
    pairs: [[u16; 2]; P],
    forces: [Vec2<S>; P],
    entries: [[u32; 2]; P],
    entries_end: [u32; N],
    rim: [bool; N],
}

impl<S: Scalar, const N: usize, const P: usize> ArrayMemory<S, N, P> {
    /// Empty memory, every entry zero.
    pub const fn new() -> Self {
        Self {
            pairs: [[0; 2]; P],
            forces: [Vec2::ZERO; P],
            entries: [[0; 2]; P],
            entries_end: [0; N],
            rim: [false; N],
        }
    }
}

impl<S: Scalar, const N: usize, const P: usize> Default for ArrayMemory<S, N, P> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: Scalar, const N: usize, const P: usize> ListMemory<S> for ArrayMemory<S, N, P> {
    fn parts(&mut self) -> ListParts<'_, S> {
        ListParts {
            pairs: &mut self.pairs,
            forces: &mut self.forces,
            entries: self.entries.as_flattened_mut(),
            entries_end: &mut self.entries_end,
            rim: &mut self.rim,
        }
    }
}
