//! Interior cells: those entirely inside a disc around the centre, whose
//! background beads cannot touch the wall, so the wall search skips them.

use super::Grid;
use crate::Scalar;
use core::ops::Range;

impl<S: Scalar, const N: usize> Grid<S, N> {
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
    pub(super) fn interior_columns(&self, cy: usize) -> Range<usize> {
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
}
