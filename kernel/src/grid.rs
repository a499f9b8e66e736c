//! Fixed-capacity cell list for the neighbour search.
//!
//! The square `[-R, R]²` around the plate is cut into `dims × dims` cells of
//! side at least one background contact distance (`2 d`), with at most `N`
//! cells. Beads are counting-sorted into cells every step (O(N), no
//! allocation, no per-cell capacity that could overflow). Beads that stray
//! outside the square (overlapping the wall) are clamped into the edge
//! cells, which keeps every contact within the searched neighbourhood.
//!
//! Pairs are visited once each: a background bead looks at the 3 × 3 block
//! around its cell for background partners with a higher index; a larger
//! bead (any other species) looks as far as its own reach for background
//! partners and for other large beads with a higher index. This stays
//! correct for intruders of any size.

use crate::{Scalar, Vec2};

/// Species index of the background beads.
pub const BACKGROUND: u8 = 0;

/// Cell list over at most `N` beads and at most `N` cells.
#[derive(Clone, Debug)]
pub struct Grid<S, const N: usize> {
    /// Cells per side.
    dims: usize,
    /// `1 / side`, scaled units.
    inv_side: S,
    /// Half width of the covered square (the plate radius).
    half_width: S,
    /// After a rebuild: `end[c]` is one past the last slot of cell `c` in
    /// `sorted`; cell `c` starts at `end[c - 1]` (0 for `c = 0`).
    end: [u16; N],
    /// Cell of each bead.
    cell_of: [u16; N],
    /// Bead indices ordered by cell.
    sorted: [u16; N],
    /// Beads sorted at the last rebuild.
    len: usize,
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

impl<S: Scalar, const N: usize> Grid<S, N> {
    /// Bead indices are stored as `u16`: a larger capacity fails to compile.
    const INDEX_FITS: () = assert!(N <= u16::MAX as usize, "bead capacity above 65535");

    /// A grid over `[-half_width, half_width]²` with cells no smaller than
    /// `min_side` (both in scaled units; set-up only).
    ///
    /// ```
    /// use swirl_kernel::grid::Grid;
    /// let g = Grid::<f64, 400>::new(23.0, 2.0);
    /// assert_eq!(g.dims(), 20); // 46 / 2 = 23 per side, capped at sqrt(400)
    /// assert!(g.side() >= 2.0);
    /// ```
    pub fn new(half_width: f64, min_side: f64) -> Self {
        let () = Self::INDEX_FITS;
        let by_size = libm::floor(2.0 * half_width / min_side);
        let by_size = if by_size >= 1.0 { by_size as usize } else { 1 };
        let dims = by_size.min(isqrt(N)).max(1);
        Self {
            dims,
            inv_side: S::from_f64(dims as f64 / (2.0 * half_width)),
            half_width: S::from_f64(half_width),
            end: [0; N],
            cell_of: [0; N],
            sorted: [0; N],
            len: 0,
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

    /// Flat cell index of a position (clamped into the grid).
    #[inline]
    fn cell_index(&self, p: Vec2<S>) -> usize {
        let cx = ((p.x + self.half_width) * self.inv_side).floor_index(self.dims);
        let cy = ((p.y + self.half_width) * self.inv_side).floor_index(self.dims);
        cy * self.dims + cx
    }

    /// Sorts the first `min(pos.len(), N)` beads into cells.
    pub fn rebuild(&mut self, pos: &[Vec2<S>]) {
        let n = pos.len().min(N);
        let cells = self.dims * self.dims;
        for e in self.end.iter_mut().take(cells) {
            *e = 0;
        }
        for (i, p) in pos.iter().enumerate().take(n) {
            let c = self.cell_index(*p);
            if let Some(cell) = self.cell_of.get_mut(i) {
                *cell = c as u16;
            }
            if let Some(e) = self.end.get_mut(c) {
                *e = e.wrapping_add(1);
            }
        }
        // Inclusive prefix sum: end[c] = beads in cells 0..=c.
        let mut acc = 0u16;
        for e in self.end.iter_mut().take(cells) {
            acc = acc.wrapping_add(*e);
            *e = acc;
        }
        // Scatter back to front so each cell keeps ascending bead order and
        // `end[c]` ends as the start of cell c; then shift to ends.
        for i in (0..n).rev() {
            let c = self.cell_of.get(i).copied().unwrap_or(0) as usize;
            if let Some(e) = self.end.get_mut(c) {
                *e = e.wrapping_sub(1);
                if let Some(s) = self.sorted.get_mut(*e as usize) {
                    *s = i as u16;
                }
            }
        }
        // Now end[c] is the start of cell c: the end of cell c is the start
        // of cell c + 1 (n for the last).
        for c in 0..cells {
            let next = if c + 1 < cells {
                self.end.get(c + 1).copied().unwrap_or(n as u16)
            } else {
                n as u16
            };
            if let Some(e) = self.end.get_mut(c) {
                *e = next;
            }
        }
        self.len = n;
    }

    /// The beads in cell `(cx, cy)` (empty if out of range).
    #[inline]
    fn cell(&self, cx: usize, cy: usize) -> &[u16] {
        let c = cy * self.dims + cx;
        let end = self.end.get(c).copied().unwrap_or(0) as usize;
        let start = if c == 0 {
            0
        } else {
            self.end.get(c - 1).copied().unwrap_or(0) as usize
        };
        self.sorted.get(start..end).unwrap_or(&[])
    }

    /// Calls `visit(i, j)` once for every candidate pair, following the
    /// rules in the module docs. `species[i]` is bead `i`'s species and
    /// `reach_cells[s]` the search radius in cells of species `s` (ignored
    /// for [`BACKGROUND`], which searches one cell).
    #[inline]
    pub fn for_each_pair(
        &self,
        species: &[u8],
        reach_cells: &[u8],
        mut visit: impl FnMut(usize, usize),
    ) {
        let dims = self.dims;
        for cy in 0..dims {
            for cx in 0..dims {
                for &i in self.cell(cx, cy) {
                    let i = i as usize;
                    let si = species.get(i).copied().unwrap_or(BACKGROUND);
                    let reach = if si == BACKGROUND {
                        1
                    } else {
                        reach_cells.get(si as usize).copied().unwrap_or(1) as usize
                    };
                    let (x0, x1) = (cx.saturating_sub(reach), (cx + reach).min(dims - 1));
                    let (y0, y1) = (cy.saturating_sub(reach), (cy + reach).min(dims - 1));
                    for ny in y0..=y1 {
                        for nx in x0..=x1 {
                            #[cfg(feature = "fault-injection")]
                            if self.drop_neighbour_cell && (nx, ny) == (cx + 1, cy + 1) {
                                continue;
                            }
                            for &j in self.cell(nx, ny) {
                                let j = j as usize;
                                let sj = species.get(j).copied().unwrap_or(BACKGROUND);
                                let wanted = match (si == BACKGROUND, sj == BACKGROUND) {
                                    (true, true) | (false, false) => j > i,
                                    (true, false) => false,
                                    (false, true) => true,
                                };
                                if wanted {
                                    visit(i, j);
                                }
                            }
                        }
                    }
                }
            }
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
            *p = Vec2::new((lcg(&mut s) * 2.0 - 1.0) * 20.5, (lcg(&mut s) * 2.0 - 1.0) * 20.5);
            if i % 37 == 0 {
                species[i] = 1 + (i % 2) as u8;
            }
        }
        let mut g = Grid::<f64, N>::new(half, 2.0);
        let rmax = 4.0;
        let reach: [u8; 3] = [
            1,
            g.cells_for_reach(radius[1] + rmax) as u8,
            g.cells_for_reach(radius[2] + rmax) as u8,
        ];
        g.rebuild(&pos);
        let mut found = [[false; N]; N];
        let mut visits = 0;
        g.for_each_pair(&species, &reach, |i, j| {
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
    fn survives_non_finite_positions() {
        let pos = [
            Vec2::new(f64::NAN, 0.0),
            Vec2::new(f64::INFINITY, -f64::INFINITY),
            Vec2::new(1e300, 3.0),
        ];
        let mut g = Grid::<f64, 3>::new(10.0, 2.0);
        g.rebuild(&pos);
        let mut n = 0;
        g.for_each_pair(&[0; 3], &[1], |_, _| n += 1);
        assert!(n <= 3);
    }
}
