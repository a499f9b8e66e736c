//! The rebuild: a counting sort of the beads into buckets and the move of
//! the caller's per-bead arrays into that order, in place; and the same
//! from the buckets a snapshot stored.

use super::{BACKGROUND, Grid, cell_coords, fill_identity, swap_in};
use crate::{Scalar, Vec2};

/// Bucket of a bead at `p` of species `species` in such a grid: its cell
/// for the background, the extra bucket `dims²` for any other species.
#[inline]
fn bucket_at<S: Scalar>(dims: usize, inv_side: S, half_width: S, p: Vec2<S>, species: u8) -> usize {
    if species == BACKGROUND {
        let (cx, cy) = cell_coords(dims, inv_side, half_width, p);
        cy * dims + cx
    } else {
        dims * dims
    }
}

/// Counting sort of the first `n` beads by `bucket(bead, slot)` (`slot`:
/// the bead's slot before the sort) into `0..buckets`: writes each bead's
/// new slot into `slot_of`, ascending bead order within a bucket, and
/// leaves `start[c]` as the first slot of bucket `c`.
fn assign_slots(
    start: &mut [u16],
    slot_of: &mut [u16],
    n: usize,
    buckets: usize,
    bucket: impl Fn(usize, usize) -> usize,
) {
    for s in start.iter_mut().take(buckets) {
        *s = 0;
    }
    for (bead, &slot) in slot_of.iter().enumerate().take(n) {
        if let Some(count) = start.get_mut(bucket(bead, slot as usize)) {
            *count = count.wrapping_add(1);
        }
    }
    // Inclusive prefix sum: start[c] = beads in buckets 0..=c.
    let mut acc = 0u16;
    for s in start.iter_mut().take(buckets) {
        acc = acc.wrapping_add(*s);
        *s = acc;
    }
    // Back to front: each bucket keeps ascending bead order and `start[c]`
    // ends as the first slot of bucket `c`.
    for (bead, slot) in slot_of.iter_mut().enumerate().take(n).rev() {
        if let Some(first) = start.get_mut(bucket(bead, *slot as usize)) {
            *first = first.wrapping_sub(1);
            *slot = *first;
        }
    }
}

impl<S: Scalar, const N: usize> Grid<S, N> {
    /// Counting-sorts the first `n = min(pos.len(), species.len(), N)`
    /// beads into buckets from their positions and moves them into bucket
    /// order: `pos` and `species` (indexed by slot, as every per-bead array
    /// of the caller) are permuted in place, and `carry(a, b)` is called for
    /// every swap of slots `a` and `b` so that the caller's other arrays
    /// follow (at most `n - 1` swaps). O(n) time, no extra memory.
    ///
    /// ```
    /// use swirl_kernel::{Vec2, grid::Grid};
    /// let mut pos = [Vec2::new(9.0, 9.0), Vec2::new(0.0, 0.0), Vec2::new(0.5, 0.0)];
    /// let mut tag = ['a', 'b', 'c'];
    /// let mut g = Grid::<f64, 101>::new(10.0, 2.0);
    /// g.rebuild(&mut pos, &mut [0; 3], |a, b| tag.swap(a, b));
    /// // Beads 1 and 2 share the central cell, bead 0 is in the last one.
    /// assert_eq!(tag, ['b', 'c', 'a']);
    /// assert_eq!(pos[0], Vec2::new(0.0, 0.0));
    /// ```
    pub fn rebuild(
        &mut self,
        pos: &mut [Vec2<S>],
        species: &mut [u8],
        carry: impl FnMut(usize, usize),
    ) {
        let n = pos.len().min(species.len()).min(N);
        let (dims, inv_side, half_width) = (self.dims, self.inv_side, self.half_width);
        let (now_pos, now_species) = (&*pos, &*species);
        assign_slots(
            &mut self.start,
            &mut self.slot_of,
            n,
            dims * dims + 1,
            |_, slot| match (now_pos.get(slot), now_species.get(slot)) {
                (Some(&p), Some(&s)) => bucket_at(dims, inv_side, half_width, p, s),
                _ => 0,
            },
        );
        self.move_into_slots(n, pos, species, carry);
    }

    /// The bucket bead `bead` was sorted into at the last rebuild (for
    /// snapshots; 0 beyond the sorted beads).
    pub(crate) fn bucket_of(&self, bead: usize) -> u16 {
        if bead >= self.len {
            return 0;
        }
        let slot = self.slot(bead);
        let starts = self.start.get(..=self.dims * self.dims).unwrap_or(&[]);
        // The last bucket starting at or before the slot holds it.
        let after = starts.partition_point(|&s| s as usize <= slot);
        after.saturating_sub(1) as u16
    }

    /// Scratch for the bucket of every bead, to be filled from a snapshot
    /// and then checked and sorted by [`resort`](Self::resort).
    pub(crate) fn buckets_mut(&mut self) -> &mut [u16] {
        &mut self.bead_at
    }

    /// For a list read as unbuilt: `true` if the first `n` buckets written
    /// through [`buckets_mut`](Self::buckets_mut) are all zero. The scratch
    /// is cleared either way.
    pub(crate) fn unbuilt(&mut self, n: usize) -> bool {
        let zero = self.bead_at.iter().take(n).all(|&b| b == 0);
        fill_identity(&mut self.bead_at);
        zero
    }

    /// Sorts the beads, stored in index order (a new world's), by the
    /// buckets written through [`buckets_mut`](Self::buckets_mut) and moves
    /// them into that order as [`rebuild`](Self::rebuild) does: `false` (the
    /// list left unusable until the next rebuild, the beads in index order)
    /// unless every background bead of `species` is in a cell and every
    /// other bead in the extra bucket.
    pub(crate) fn resort(
        &mut self,
        pos: &mut [Vec2<S>],
        species: &mut [u8],
        carry: impl FnMut(usize, usize),
    ) -> bool {
        let cells = self.dims * self.dims;
        let n = pos.len().min(species.len()).min(N);
        let valid = self.bead_at.iter().zip(species.iter()).all(|(&b, &s)| {
            let b = b as usize;
            if s == BACKGROUND {
                b < cells
            } else {
                b == cells
            }
        });
        fill_identity(&mut self.slot_of);
        if valid {
            let buckets = &self.bead_at;
            assign_slots(
                &mut self.start,
                &mut self.slot_of,
                n,
                cells + 1,
                |bead, _| buckets.get(bead).copied().unwrap_or(0) as usize,
            );
        }
        fill_identity(&mut self.bead_at);
        self.len = 0;
        if valid {
            self.move_into_slots(n, pos, species, carry);
        }
        valid
    }

    /// Moves every bead `b < n` from the slot `bead_at` says it is in to
    /// `slot_of[b]`, by cycles of swaps, each of which puts one bead in
    /// place; then `n` beads are sorted.
    fn move_into_slots(
        &mut self,
        n: usize,
        pos: &mut [Vec2<S>],
        species: &mut [u8],
        mut carry: impl FnMut(usize, usize),
    ) {
        for k in 0..n {
            // At most `n` swaps in all; the bound only guards the loop.
            for _ in 0..n {
                let bead = self.bead(k);
                let target = self.slot(bead);
                if target == k || target >= n {
                    break;
                }
                swap_in(pos, k, target);
                swap_in(species, k, target);
                swap_in(&mut self.bead_at, k, target);
                carry(k, target);
            }
        }
        self.len = n;
    }
}
