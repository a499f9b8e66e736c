//! The candidate pairs of one state: a half-shell sweep over the background
//! cells, and every larger bead's search of the cells within its reach.

use super::Grid;
use crate::{Scalar, Vec2};
use core::ops::Range;

impl<S: Scalar, const N: usize> Grid<S, N> {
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
        visit: impl FnMut(usize, Range<usize>, bool),
    ) {
        self.for_each_run_with(pos, species, reach_cells, 0, 0..usize::MAX, visit);
    }

    /// [`for_each_run`](Self::for_each_run) with every bead of another
    /// species than the background searching `extra_cells` more cells on
    /// each side (for a pair list with a skin), and only the runs of the
    /// slots `i` in `slots`. The slots come in ascending order (the cells
    /// row by row, then the bucket of the other species), so the runs of
    /// consecutive stretches of slots, one after the other, are those of
    /// all slots; the runs of each bead come in ascending slot order.
    #[inline]
    pub(crate) fn for_each_run_with(
        &self,
        pos: &[Vec2<S>],
        species: &[u8],
        reach_cells: &[u8],
        extra_cells: usize,
        slots: Range<usize>,
        mut visit: impl FnMut(usize, Range<usize>, bool),
    ) {
        let dims = self.dims;
        let cells = dims * dims;
        let Some(starts) = self.start.get(..=cells) else {
            return;
        };
        // The rows whose cells may hold a slot of `slots`: from the row of
        // the last cell starting at or before `slots.start` to that of the
        // last cell starting before `slots.end`.
        let (a, b) = (slots.start, slots.end);
        let row_of = |c: usize| c.saturating_sub(1) / dims.max(1);
        let rows = row_of(starts.partition_point(|&s| (s as usize) <= a))
            ..row_of(starts.partition_point(|&s| (s as usize) < b)) + 1;
        // A cell's slots within `slots`.
        let clip = |first: u16, last: u16| (first as usize).max(a)..(last as usize).min(b);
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
        for cy in rows.start..wrapped.min(rows.end) {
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
                let mine = clip(first, last);
                if mine.is_empty() {
                    continue;
                }
                for i in mine {
                    visit(i, i + 1..right_end as usize, true);
                    visit(i, lo as usize..hi as usize, true);
                }
            }
        }
        for cy in wrapped.max(rows.start)..dims.min(rows.end) {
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
                let mine = clip(first, last);
                if mine.is_empty() {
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
                for i in mine {
                    visit(i, i + 1..right_end, true);
                    visit(i, above.clone(), true);
                }
            }
        }
        let large = self.bucket_slots(cells);
        for i in large.start.max(a)..large.end.min(b) {
            let (Some(&p), Some(&s)) = (pos.get(i), species.get(i)) else {
                continue;
            };
            let (cx, cy) = self.coords(p);
            let reach = reach_cells.get(s as usize).copied().unwrap_or(1) as usize + extra_cells;
            for ny in cy.saturating_sub(reach)..=(cy + reach).min(dims - 1) {
                for nx in cx.saturating_sub(reach)..=(cx + reach).min(dims - 1) {
                    visit(i, self.cell(nx, ny), false);
                }
            }
            visit(i, i + 1..large.end, false);
        }
    }
}
