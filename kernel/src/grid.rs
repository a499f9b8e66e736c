//! Fixed-capacity cell list for the neighbour search, which also keeps the
//! beads' storage in cell order.
//!
//! The square `[-R, R]²` around the plate is cut into `dims × dims` cells of
//! side at least one background contact distance (`2 d`), with at most
//! `N - 1` cells. The background beads are counting-sorted into cells, row
//! by row (O(N), no allocation, no per-cell capacity that could overflow);
//! beads of every other species go into one extra bucket at the end. A
//! rebuild then moves the beads themselves into that order: the caller's
//! per-bead arrays are permuted in place so that every cell is one
//! contiguous run of *slots*, and the grid keeps the map between a bead's
//! index (the order beads were added in, which never changes) and its slot.
//! Within a bucket beads keep ascending index order, so the layout depends
//! only on which bucket each bead is in.
//!
//! The world re-sorts only when a bead may have moved more than the
//! [`slack`](Grid::slack) (half the margin of the cell side over the
//! contact reach) since the last sort: until then every pair within reach
//! is still in neighbouring listed cells (a Verlet skin without a pair
//! list, so no memory per bead). Beads that stray outside the square
//! (overlapping the wall) are clamped into the edge cells, which keeps
//! every contact within the searched neighbourhood.
//!
//! Pairs are visited once each: background pairs by a half-shell sweep
//! (a cell with its right neighbour, and the three cells above — each a
//! single contiguous range of slots); every larger bead (any other
//! species) searches the background cells within its own reach and pairs
//! with the large beads after it. This stays correct for intruders of any
//! size.

use core::ops::Range;

use crate::{Scalar, Vec2};

/// Species index of the background beads.
pub const BACKGROUND: u8 = 0;

/// Cell list over at most `N` beads and at most `N - 1` cells.
#[derive(Clone, Debug)]
pub struct Grid<S, const N: usize> {
    /// Cells per side.
    dims: usize,
    /// `1 / side`, scaled units.
    inv_side: S,
    /// Half width of the covered square (the plate radius).
    half_width: S,
    /// After a rebuild: `start[c]` is the first slot of cell `c`, for `c` in
    /// `0..=cells`; bucket `cells` holds every bead of another species than
    /// the background and ends at `len`.
    start: [u16; N],
    /// Slot of each bead. Invariant: `slot_of` and `bead_at` are inverse
    /// permutations of `0..N`, the identity from `len` on.
    slot_of: [u16; N],
    /// Bead in each slot.
    bead_at: [u16; N],
    /// Beads sorted at the last rebuild.
    len: usize,
    /// Cells whose farthest corner lies within `sqrt(interior) / 2` cell
    /// sides of the centre are interior (see
    /// [`set_interior`](Self::set_interior)): their beads are far from the
    /// wall. Zero: none.
    interior: u64,
    /// Test-only fault: skip the upper-right neighbour cell of each search.
    #[cfg(feature = "fault-injection")]
    pub(crate) drop_neighbour_cell: bool,
}

/// Integer square root (floor), for set-up.
fn isqrt(n: usize) -> usize {
    let mut r = 0usize;
    while (r + 1).saturating_mul(r + 1) <= n {
        r += 1;
    }
    r
}

/// Swaps `a[i]` and `a[j]`; nothing if either is out of range (no panic
/// path, unlike `slice::swap`).
pub(crate) fn swap_in<T>(a: &mut [T], i: usize, j: usize) {
    let (lo, hi) = (i.min(j), i.max(j));
    if let Some((first, rest)) = a.get_mut(lo..=hi).and_then(|w| w.split_first_mut())
        && let Some(last) = rest.last_mut()
    {
        core::mem::swap(first, last);
    }
}

/// Writes the identity permutation into `a` (`a.len() <= 65536`).
fn fill_identity(a: &mut [u16]) {
    for (k, slot) in a.iter_mut().enumerate() {
        *slot = k as u16;
    }
}

/// The identity permutation of `0..N` (`N <= 65536`).
fn identity<const N: usize>() -> [u16; N] {
    let mut a = [0u16; N];
    fill_identity(&mut a);
    a
}

/// Cell coordinates of `p` in a grid of `dims × dims` cells of side
/// `1 / inv_side` over `[-half_width, half_width]²` (clamped into it).
#[inline(always)]
fn cell_coords<S: Scalar>(dims: usize, inv_side: S, half_width: S, p: Vec2<S>) -> (usize, usize) {
    (
        ((p.x + half_width) * inv_side).floor_index(dims),
        ((p.y + half_width) * inv_side).floor_index(dims),
    )
}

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
    /// Bead indices are stored as `u16`: a larger capacity fails to compile.
    const INDEX_FITS: () = assert!(N <= u16::MAX as usize, "bead capacity above 65535");

    /// A grid over `[-half_width, half_width]²` with cells no smaller than
    /// `min_side` (both in scaled units; set-up only).
    ///
    /// ```
    /// use swirl_kernel::grid::Grid;
    /// let g = Grid::<f64, 401>::new(23.0, 2.0);
    /// assert_eq!(g.dims(), 20); // 46 / 2 = 23 per side, capped at sqrt(400)
    /// assert!(g.side() >= 2.0);
    /// ```
    pub fn new(half_width: f64, min_side: f64) -> Self {
        let () = Self::INDEX_FITS;
        let by_size = libm::floor(2.0 * half_width / min_side);
        let by_size = if by_size >= 1.0 { by_size as usize } else { 1 };
        let dims = by_size.min(isqrt(N.saturating_sub(1))).max(1);
        Self {
            dims,
            inv_side: S::from_f64(dims as f64 / (2.0 * half_width)),
            half_width: S::from_f64(half_width),
            start: [0; N],
            slot_of: identity(),
            bead_at: identity(),
            len: 0,
            interior: 0,
            #[cfg(feature = "fault-injection")]
            drop_neighbour_cell: false,
        }
    }

    /// Cells per side.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// Cell side (scaled units).
    pub fn side(&self) -> f64 {
        1.0 / self.inv_side.to_f64()
    }

    /// How many cells around its own a bead with contact reach `reach`
    /// (scaled units) must search on each side.
    pub fn cells_for_reach(&self, reach: f64) -> usize {
        let c = libm::ceil(reach * self.inv_side.to_f64());
        if c >= 1.0 { c as usize } else { 1 }
    }

    /// The slot bead `bead` is stored in (`bead` itself beyond the capacity).
    ///
    /// ```
    /// use swirl_kernel::{Vec2, grid::Grid};
    /// let mut pos = [Vec2::new(5.0, 5.0), Vec2::new(-5.0, -5.0)];
    /// let mut g = Grid::<f64, 101>::new(10.0, 2.0);
    /// g.rebuild(&mut pos, &mut [0; 2], |_, _| {});
    /// // Bead 1 is in the lower cell, which comes first.
    /// assert_eq!((g.slot(0), g.slot(1)), (1, 0));
    /// assert_eq!(pos[g.slot(1)], Vec2::new(-5.0, -5.0));
    /// assert_eq!(g.bead(0), 1);
    /// ```
    #[inline]
    pub fn slot(&self, bead: usize) -> usize {
        self.slot_of.get(bead).map_or(bead, |&k| k as usize)
    }

    /// The bead stored in slot `slot` (`slot` itself beyond the capacity).
    #[inline]
    pub fn bead(&self, slot: usize) -> usize {
        self.bead_at.get(slot).map_or(slot, |&b| b as usize)
    }

    /// Cell coordinates of a position (clamped into the grid).
    #[inline(always)]
    fn coords(&self, p: Vec2<S>) -> (usize, usize) {
        cell_coords(self.dims, self.inv_side, self.half_width, p)
    }

    /// Marks as interior the cells that lie entirely inside the centred
    /// disc of radius `radius` (scaled units, set-up only; none for
    /// `radius <= 0`). [`for_each_rim_bead`](Self::for_each_rim_bead) skips
    /// the background beads listed in them.
    ///
    /// ```
    /// use swirl_kernel::grid::Grid;
    /// let mut g = Grid::<f64, 101>::new(23.0, 2.0); // 10 × 10 cells of 4.6
    /// g.set_interior(9.3 * 2f64.sqrt()); // the 4 × 4 cells around the centre
    /// assert_eq!(g.interior_cells(), 16);
    /// g.set_interior(6.4); // no whole cell (the central four reach 6.51)
    /// assert_eq!(g.interior_cells(), 0);
    /// ```
    pub fn set_interior(&mut self, radius: f64) {
        // In half cell sides, rounded down: a corner at (u, v) half sides
        // from the centre is inside when u² + v² <= interior.
        let half_sides = 2.0 * radius / self.side();
        let q = libm::floor(half_sides * half_sides * (1.0 - 1e-12));
        self.interior = if radius > 0.0 && q >= 1.0 {
            q as u64
        } else {
            0
        };
    }

    /// The interior cells of row `cy`, as a range of columns (empty if
    /// none): the cells `cx` whose farthest corner `(|2 cx + 1 - dims| + 1,
    /// |2 cy + 1 - dims| + 1)` half sides from the centre lies within the
    /// interior disc.
    #[inline]
    fn interior_columns(&self, cy: usize) -> Range<usize> {
        let dims = self.dims;
        let far2 = |c: usize| {
            let far = (2 * c + 1).abs_diff(dims) as u64 + 1;
            far * far
        };
        let Some(room) = self.interior.checked_sub(far2(cy)) else {
            return 0..0;
        };
        // The row is symmetric about the centre, where `far` is smallest:
        // the first column from the left that fits sets both ends.
        let lo = (0..dims.div_ceil(2))
            .find(|&cx| far2(cx) <= room)
            .unwrap_or(dims);
        lo..dims.saturating_sub(lo).max(lo)
    }

    /// Number of interior cells (set-up and tests).
    pub fn interior_cells(&self) -> usize {
        (0..self.dims)
            .map(|cy| self.interior_columns(cy).len())
            .sum()
    }

    /// Calls `visit(slot)` for every bead of the last rebuild except the
    /// background beads listed in interior cells: the beads that may touch
    /// the wall, in slot order.
    pub fn for_each_rim_bead(&self, mut visit: impl FnMut(usize)) {
        let dims = self.dims;
        let slot = |c: usize| self.start.get(c).copied().unwrap_or(0) as usize;
        for cy in 0..dims {
            let row = cy * dims;
            let inner = self.interior_columns(cy);
            let (left, right) = if inner.is_empty() {
                (slot(row)..slot(row + dims), 0..0)
            } else {
                (
                    slot(row)..slot(row + inner.start),
                    slot(row + inner.end)..slot(row + dims),
                )
            };
            left.chain(right).for_each(&mut visit);
        }
        self.bucket_slots(dims * dims).for_each(visit);
    }

    /// Half the margin between the cell side and a contact reach `reach`
    /// (scaled units, set-up only): how far every bead may move after a
    /// rebuild before a pair within `reach` could lie outside the cells the
    /// sweep pairs up. Zero when the cells are no wider than `reach`.
    ///
    /// ```
    /// use swirl_kernel::grid::Grid;
    /// let g = Grid::<f64, 101>::new(23.0, 2.0); // 10 cells of 4.6 per side
    /// assert!((g.slack(2.0) - 1.3).abs() < 1e-12);
    /// ```
    pub fn slack(&self, reach: f64) -> f64 {
        ((self.side() - reach) / 2.0).max(0.0)
    }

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

    /// The slots of bucket `c` (empty if out of range).
    #[inline]
    fn bucket_slots(&self, c: usize) -> Range<usize> {
        let start = self.start.get(c).copied().unwrap_or(0) as usize;
        let end = if c < self.dims * self.dims {
            self.start.get(c + 1).copied().unwrap_or(0) as usize
        } else {
            self.len
        };
        start..end.max(start)
    }

    /// The slots of the background beads in cell `(cx, cy)`.
    #[inline]
    fn cell(&self, cx: usize, cy: usize) -> Range<usize> {
        self.bucket_slots(cy * self.dims + cx)
    }

    /// Calls `visit(i, j, both_background)` once for every candidate pair
    /// of slots: every pair of [`for_each_run`](Self::for_each_run), one at
    /// a time.
    #[inline]
    pub fn for_each_pair(
        &self,
        pos: &[Vec2<S>],
        species: &[u8],
        reach_cells: &[u8],
        mut visit: impl FnMut(usize, usize, bool),
    ) {
        self.for_each_run(pos, species, reach_cells, |i, run, both_background| {
            for j in run {
                visit(i, j, both_background);
            }
        });
    }

    /// Calls `visit(i, run, both_background)` with slot `i` and a range of
    /// slots `run` such that every candidate pair `(i, j)`, `j` in `run`,
    /// comes once (`pos` and `species` as [`rebuild`](Self::rebuild) left
    /// them).
    ///
    /// Background pairs come from the cell list with a half-shell sweep
    /// (own cell, higher slot, together with the right cell; then the
    /// upper-left, upper and upper-right cells). Every bead of another
    /// species then searches the background cells within
    /// `reach_cells[species]` of its own, and is paired with every other
    /// non-background bead after it.
    ///
    /// ```
    /// use swirl_kernel::{Vec2, grid::Grid};
    /// let mut pos = [Vec2::new(9.0, 9.0), Vec2::new(0.0, 0.0), Vec2::new(1.5, 0.0)];
    /// let mut g = Grid::<f64, 101>::new(10.0, 2.0);
    /// g.rebuild(&mut pos, &mut [0; 3], |_, _| {});
    /// let mut pairs = 0;
    /// g.for_each_run(&pos, &[0; 3], &[1], |i, run, _| {
    ///     for j in run {
    ///         // The far bead is in no nearby cell.
    ///         assert_eq!((g.bead(i), g.bead(j)), (1, 2));
    ///         pairs += 1;
    ///     }
    /// });
    /// assert_eq!(pairs, 1);
    /// ```
    #[inline]
    pub fn for_each_run(
        &self,
        pos: &[Vec2<S>],
        species: &[u8],
        reach_cells: &[u8],
        mut visit: impl FnMut(usize, Range<usize>, bool),
    ) {
        let dims = self.dims;
        let cells = dims * dims;
        let Some(starts) = self.start.get(..=cells) else {
            return;
        };
        // Cells are stored row by row, so a cell and its right neighbour,
        // and the three cells above, are each one contiguous range of slots.
        //
        // Below the top two rows of a grid at least four cells wide, the
        // ranges are read without clamping at the ends of the rows: for the
        // first column the upper-left range starts at the last cell of its
        // own row, for the last column the right range runs on into the
        // first cell of the next row and the upper-right one into the first
        // cell of the row after. Those extra cells are at least `dims - 2 >=
        // 2` columns, so two cell sides and more than any background reach,
        // from the bead: they add candidates that the contact test rejects,
        // never a pair, and come before or after the true neighbours of each
        // range, so the contacts are found in the same order.
        let wrapped = if dims >= 4 { dims - 2 } else { 0 };
        #[cfg(not(feature = "fault-injection"))]
        let upper_right = dims + 2;
        #[cfg(feature = "fault-injection")]
        let upper_right = if self.drop_neighbour_cell {
            dims + 1
        } else {
            dims + 2
        };
        for cy in 0..wrapped {
            let base = cy * dims;
            // Cell `cx` of the row: its first slot `here[cx]`, its end
            // `next[cx]`, the end of its right neighbour `right[cx]`; the
            // range above from `lo[cx]` to `hi[cx]`.
            let w = starts.get(base..base + 2 * dims + 3).unwrap_or(&[]);
            let (Some(here), Some(next), Some(right), Some(lo), Some(hi)) = (
                w.get(..dims),
                w.get(1..dims + 1),
                w.get(2..dims + 2),
                w.get(dims - 1..2 * dims - 1),
                w.get(upper_right..upper_right + dims),
            ) else {
                break;
            };
            let row = here.iter().zip(next).zip(right).zip(lo).zip(hi);
            for ((((&first, &last), &right_end), &lo), &hi) in row {
                // About a third of the cells lie outside the plate or are
                // empty: skip their neighbour runs.
                if first == last {
                    continue;
                }
                for i in first as usize..last as usize {
                    visit(i, i + 1..right_end as usize, true);
                    visit(i, lo as usize..hi as usize, true);
                }
            }
        }
        for cy in wrapped..dims {
            // The first slots of this row's cells and of the next row's
            // (none above the top row), each closed by the next row's first.
            let Some(row) = starts.get(cy * dims..=cy * dims + dims) else {
                break;
            };
            let up = starts.get((cy + 1) * dims..=(cy + 1) * dims + dims);
            for cx in 0..dims {
                let (Some(&first), Some(&last)) = (row.get(cx), row.get(cx + 1)) else {
                    break;
                };
                if first == last {
                    continue;
                }
                let right_end = row.get(cx + 2).copied().unwrap_or(last) as usize;
                let above = up.map_or(0..0, |up| {
                    let lo = up.get(cx.saturating_sub(1)).copied().unwrap_or(0);
                    let hi = up.get(cx + 2).or(up.last()).copied().unwrap_or(0);
                    #[cfg(feature = "fault-injection")]
                    let hi = if self.drop_neighbour_cell {
                        up.get(cx + 1).copied().unwrap_or(0)
                    } else {
                        hi
                    };
                    lo as usize..hi as usize
                });
                for i in first as usize..last as usize {
                    visit(i, i + 1..right_end, true);
                    visit(i, above.clone(), true);
                }
            }
        }
        let large = self.bucket_slots(cells);
        for i in large.clone() {
            let (Some(&p), Some(&s)) = (pos.get(i), species.get(i)) else {
                continue;
            };
            let (cx, cy) = self.coords(p);
            let reach = reach_cells.get(s as usize).copied().unwrap_or(1) as usize;
            for ny in cy.saturating_sub(reach)..=(cy + reach).min(dims - 1) {
                for nx in cx.saturating_sub(reach)..=(cx + reach).min(dims - 1) {
                    visit(i, self.cell(nx, ny), false);
                }
            }
            visit(i, i + 1..large.end, false);
        }
    }
}

#[cfg(test)]
mod tests {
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
}
