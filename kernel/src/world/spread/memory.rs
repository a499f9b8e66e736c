//! The memory of a [`SpreadWorld`](super::SpreadWorld)'s pair list and its
//! index: the caller's (the kernel allocates nothing), as arrays
//! ([`ArrayMemory`]) or a host's vectors.

use crate::grid::Grid;
use crate::{Scalar, Vec2};
use core::ops::Range;

/// The parts of a pair list cut into jobs, for `P` pairs and `N` beads.
///
/// Each pair job takes the listed background pairs of one stretch of slots
/// (its own beads) and adds their forces straight into the beads of that
/// stretch whose pairs all lie in it. A bead with pairs in another job's
/// stretch (or in the list of pairs with another species) is *shared*:
/// its pairs' forces go into `forces`, and it sums them from `entries`
/// after the pair jobs.
pub struct ListParts<'a, S> {
    /// The listed pairs of slots (room `P`).
    pub pairs: &'a mut [[u16; 2]],
    /// The force of each listed pair with a shared bead on its first bead,
    /// zero where it does not touch (room `P`).
    pub forces: &'a mut [Vec2<S>],
    /// The pairs of each shared bead in list order: `2 k` as the first bead
    /// of pair `k`, `2 k + 1` as its second (room `2 P`).
    pub entries: &'a mut [u32],
    /// Whether each slot is shared (room `N`).
    pub shared: &'a mut [bool],
    /// The shared slots of each pair job's stretch in ascending order,
    /// from the stretch's first slot on (room `N`).
    pub shared_slots: &'a mut [u16],
    /// Where each of those shared slots' pairs end in `entries`, at the
    /// same place (room `N`).
    pub entries_end: &'a mut [u32],
    /// The slots the cell list has at the rim, ascending (room `N`).
    pub rim: &'a mut [u16],
}

/// Memory for a pair list and its index; the same memory at every step.
pub trait ListMemory<S> {
    /// The parts, each with its room.
    fn parts(&mut self) -> ListParts<'_, S>;
}

/// How the listed pairs of `n` slots are cut into `cuts` pair jobs: job
/// `k` owns slots `slots(k)` and takes the background pairs `pairs(k)`
/// (those whose first slot it owns; the sweep lists them by first slot).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Cut {
    pub(super) cuts: usize,
    pub(super) n: usize,
}

impl Cut {
    /// The slots job `k` owns.
    pub(super) fn slots(self, k: usize) -> Range<usize> {
        let at = |k: usize| k * self.n / self.cuts.max(1);
        at(k)..at(k + 1)
    }

    /// The background pairs (of `pairs`) job `k` takes.
    pub(super) fn pairs(self, k: usize, pairs: &[[u16; 2]]) -> Range<usize> {
        let first = |k: usize| {
            let start = self.slots(k).start;
            pairs.partition_point(|&[i, _]| (i as usize) < start)
        };
        let end = if k + 1 < self.cuts {
            first(k + 1)
        } else {
            pairs.len()
        };
        first(k)..end.max(first(k))
    }
}

impl<S: Scalar> ListParts<'_, S> {
    /// `true` if the index has room for `n` beads and two entries for each
    /// pair (the list's room, `pairs`, is checked as it is built).
    pub(super) fn holds(&self, n: usize) -> bool {
        let pairs = self.pairs.len();
        self.shared.len() >= n
            && self.shared_slots.len() >= n
            && self.entries_end.len() >= n
            && self.rim.len() >= n
            && self.forces.len() >= pairs
            && self.entries.len() >= 2 * pairs
            && u32::try_from(2 * pairs).is_ok()
    }

    /// Lists the first `n` slots that `grid` has at the rim, ascending;
    /// returns how many.
    pub(super) fn mark_rim<const N: usize>(&mut self, n: usize, grid: &Grid<S, N>) -> usize {
        let rim = self.rim.get_mut(..n).unwrap_or(&mut []);
        let mut count = 0;
        grid.for_each_rim_bead(|i| {
            if let Some(r) = rim.get_mut(count) {
                *r = i as u16;
                count += 1;
            }
        });
        count
    }
}

/// A pair list and its index in arrays: room for `P` pairs of `N` beads,
/// `4 + 8 + size_of::<Vec2<S>>()` bytes per pair and 9 per bead.
#[derive(Clone, Debug)]
pub struct ArrayMemory<S, const N: usize, const P: usize> {
    pairs: [[u16; 2]; P],
    forces: [Vec2<S>; P],
    entries: [[u32; 2]; P],
    shared: [bool; N],
    shared_slots: [u16; N],
    entries_end: [u32; N],
    rim: [u16; N],
}

impl<S: Scalar, const N: usize, const P: usize> ArrayMemory<S, N, P> {
    /// Empty memory, every entry zero.
    pub const fn new() -> Self {
        Self {
            pairs: [[0; 2]; P],
            forces: [Vec2::ZERO; P],
            entries: [[0; 2]; P],
            shared: [false; N],
            shared_slots: [0; N],
            entries_end: [0; N],
            rim: [0; N],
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
            shared: &mut self.shared,
            shared_slots: &mut self.shared_slots,
            entries_end: &mut self.entries_end,
            rim: &mut self.rim,
        }
    }
}
