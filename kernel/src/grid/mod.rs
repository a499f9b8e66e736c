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

mod interior;
mod sort;
mod sweep;
#[cfg(test)]
mod tests;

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

/// Cell coordinates of `p` in a grid of `dims × dims` cells of side
/// `1 / inv_side` over `[-half_width, half_width]²` (clamped into it).
#[inline(always)]
fn cell_coords<S: Scalar>(dims: usize, inv_side: S, half_width: S, p: Vec2<S>) -> (usize, usize) {
    (
        ((p.x + half_width) * inv_side).floor_index(dims),
        ((p.y + half_width) * inv_side).floor_index(dims),
    )
}

impl<S: Scalar, const N: usize> Grid<S, N> {
    /// Bead indices are stored as `u16`: a larger capacity fails to compile.
    const INDEX_FITS: () = assert!(N <= u16::MAX as usize, "bead capacity above 65535");

    /// A grid with no cells and no bead sorted, every bit zero (so that a
    /// `static` world lands in `.bss`): what an unconfigured world holds
    /// until [`init`](Self::init).
    pub(crate) const fn empty() -> Self {
        let () = Self::INDEX_FITS;
        Self {
            dims: 0,
            inv_side: S::ZERO,
            half_width: S::ZERO,
            start: [0; N],
            slot_of: [0; N],
            bead_at: [0; N],
            len: 0,
            interior: 0,
            #[cfg(feature = "fault-injection")]
            drop_neighbour_cell: false,
        }
    }

    /// Sets the grid up in place over `[-half_width, half_width]²` with
    /// cells no smaller than `min_side` (both in scaled units; set-up
    /// only), no bead sorted, no interior cell.
    pub(crate) fn init(&mut self, half_width: f64, min_side: f64) {
        let by_size = libm::floor(2.0 * half_width / min_side);
        let by_size = if by_size >= 1.0 { by_size as usize } else { 1 };
        self.dims = by_size.min(isqrt(N.saturating_sub(1))).max(1);
        self.inv_side = S::from_f64(self.dims as f64 / (2.0 * half_width));
        self.half_width = S::from_f64(half_width);
        self.start.fill(0);
        fill_identity(&mut self.slot_of);
        fill_identity(&mut self.bead_at);
        self.len = 0;
        self.interior = 0;
        #[cfg(feature = "fault-injection")]
        {
            self.drop_neighbour_cell = false;
        }
    }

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
        let mut grid = Self::empty();
        grid.init(half_width, min_side);
        grid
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
}
