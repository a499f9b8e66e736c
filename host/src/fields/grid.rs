//! A square grid of field points about a centre, and the time sums of the
//! coarse-grained fields at each (docs/fields.md). One sample puts every
//! bead's kernel-weighted moments on the cells within the cutoff, then
//! reduces each cell to its densities, its local-linear velocity and its
//! fluctuation energy, which are summed over samples.
//!
//! At a cell `x`, with `w_i = m_i W(x_i - x)`: the packing fraction
//! `phi = sum pi a_i^2 W`, the number density `n = sum W`, the mass density
//! `rho = sum w_i`; the velocity `V(x)` is the intercept of the
//! `w`-weighted least-squares fit `v_i ~ V + B (x_i - x)` (local-linear
//! kernel regression: a uniform or linear flow, such as a solid-body
//! rotation, is reproduced exactly), and the fluctuation energy density
//! `e = sum w_i |v_i - V - B (x_i - x)|^2` is that fit's residual.

use super::lucy::Lucy;
use std::f64::consts::PI;
use swirl_kernel::BeadState;

/// Relative size below which a direction of the beads' spread about a cell
/// carries no gradient (fewer than 2 distinct positions along it).
const FLAT: f64 = 1e-9;

/// One sample's kernel-weighted moments at a cell (`dx = x_i - x`).
#[derive(Clone, Copy, Debug, Default)]
struct Moments {
    phi: f64,
    n: f64,
    /// `sum w`, `sum w dx`, `sum w dx dx^T` (xx, xy, yy).
    m: f64,
    mx: [f64; 2],
    mxx: [f64; 3],
    /// Per velocity component: `sum w v`, `sum w v dx`.
    v: [f64; 2],
    vx: [[f64; 2]; 2],
    /// `sum w |v|^2`.
    vv: f64,
}

/// Time sums at a cell: `sum phi`, `sum n`, `sum rho`, `sum rho V`,
/// `sum e` over the samples.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct CellSums {
    /// Packing fraction (1).
    pub(crate) phi: f64,
    /// Number density (1/length²).
    pub(crate) n: f64,
    /// Mass density (mass/length²).
    pub(crate) rho: f64,
    /// Momentum density of the local-linear velocity, `rho V`.
    pub(crate) momentum: [f64; 2],
    /// Fluctuation energy density `e` (twice the kinetic energy density of
    /// the fluctuations, mass/time²).
    pub(crate) fluctuation: f64,
}

/// A square grid of `cells`² field points, spacing `spacing`, centred on
/// the sample's centre, with its time sums.
#[derive(Clone, Debug)]
pub struct Grid {
    /// Cells per side.
    pub(crate) cells: usize,
    /// Cell side (length).
    pub spacing: f64,
    scratch: Vec<Moments>,
    sums: Vec<CellSums>,
}

impl Grid {
    /// A grid of `cells`² cells of side `spacing` (covering a square of
    /// half-side `cells spacing / 2`).
    pub(crate) fn new(cells: usize, spacing: f64) -> Self {
        Self {
            cells,
            spacing,
            scratch: vec![Moments::default(); cells * cells],
            sums: vec![CellSums::default(); cells * cells],
        }
    }

    /// Cell `(i, j)`'s centre relative to the grid's centre.
    pub(crate) fn offset(&self, i: usize, j: usize) -> [f64; 2] {
        let half = 0.5 * self.cells as f64 * self.spacing;
        let at = |k: usize| (k as f64 + 0.5) * self.spacing - half;
        [at(i), at(j)]
    }

    /// The time sums, row by row (`j` slowest), as [`Grid::offset`] orders.
    pub(crate) fn sums(&self) -> &[CellSums] {
        &self.sums
    }

    /// The cells within `c` of `x` (relative to the centre) along one axis.
    fn span(&self, x: f64, c: f64) -> std::ops::Range<usize> {
        let half = 0.5 * self.cells as f64 * self.spacing;
        let lo = ((x - c + half) / self.spacing - 0.5).ceil().max(0.0);
        let hi = ((x + c + half) / self.spacing - 0.5)
            .floor()
            .min(self.cells as f64 - 1.0);
        if hi < lo {
            0..0
        } else {
            lo as usize..hi as usize + 1
        }
    }

    /// Adds one sample: `beads` (plate frame) about `centre`.
    pub(crate) fn add(&mut self, beads: &[BeadState], centre: [f64; 2], kernel: &Lucy) {
        self.scratch.fill(Moments::default());
        let c = kernel.cutoff;
        for b in beads {
            let x = [b.position[0] - centre[0], b.position[1] - centre[1]];
            let v = b.velocity;
            for j in self.span(x[1], c) {
                for i in self.span(x[0], c) {
                    let o = self.offset(i, j);
                    let d = [x[0] - o[0], x[1] - o[1]];
                    let k = kernel.at_squared(d[0] * d[0] + d[1] * d[1]);
                    if k == 0.0 {
                        continue;
                    }
                    let w = b.mass * k;
                    let m = &mut self.scratch[j * self.cells + i];
                    m.phi += PI * b.radius * b.radius * k;
                    m.n += k;
                    m.m += w;
                    for a in 0..2 {
                        m.mx[a] += w * d[a];
                        m.v[a] += w * v[a];
                        m.vx[a][0] += w * v[a] * d[0];
                        m.vx[a][1] += w * v[a] * d[1];
                    }
                    m.mxx[0] += w * d[0] * d[0];
                    m.mxx[1] += w * d[0] * d[1];
                    m.mxx[2] += w * d[1] * d[1];
                    m.vv += w * (v[0] * v[0] + v[1] * v[1]);
                }
            }
        }
        for (s, m) in self.sums.iter_mut().zip(&self.scratch) {
            s.phi += m.phi;
            s.n += m.n;
            if m.m > 0.0 {
                let (velocity, residual) = local_linear(m);
                s.rho += m.m;
                s.momentum[0] += m.m * velocity[0];
                s.momentum[1] += m.m * velocity[1];
                s.fluctuation += residual;
            }
        }
    }
}

/// The local-linear fit of a cell's moments (`m.m > 0`): the velocity at
/// the cell and the fit's weighted residual `sum w |v - fit|^2` (clamped
/// at 0 against rounding). The spread's pseudo-inverse drops directions
/// without spread, so one bead, or beads on a line, still give a fit.
fn local_linear(m: &Moments) -> ([f64; 2], f64) {
    let mean = [m.mx[0] / m.m, m.mx[1] / m.m];
    // Weighted covariance of the positions, and of each velocity component
    // with them, about their weighted means.
    let cxx = m.mxx[0] / m.m - mean[0] * mean[0];
    let cxy = m.mxx[1] / m.m - mean[0] * mean[1];
    let cyy = m.mxx[2] / m.m - mean[1] * mean[1];
    let inverse = pseudo_inverse([cxx, cxy, cyy]);
    let mut velocity = [0.0; 2];
    let mut residual = m.vv;
    for (a, va) in velocity.iter_mut().enumerate() {
        let vbar = m.v[a] / m.m;
        let cov = [
            m.vx[a][0] / m.m - vbar * mean[0],
            m.vx[a][1] / m.m - vbar * mean[1],
        ];
        let g = [
            inverse[0] * cov[0] + inverse[1] * cov[1],
            inverse[1] * cov[0] + inverse[2] * cov[1],
        ];
        *va = vbar - g[0] * mean[0] - g[1] * mean[1];
        // sum w (v - vbar)^2 minus what the gradient explains.
        residual -= m.m * (vbar * vbar + g[0] * cov[0] + g[1] * cov[1]);
    }
    (velocity, residual.max(0.0))
}

/// The pseudo-inverse of the symmetric 2×2 matrix `(xx, xy, yy)`,
/// eigenvalues below `FLAT` times the largest taken as 0.
fn pseudo_inverse([a, b, d]: [f64; 3]) -> [f64; 3] {
    let mid = 0.5 * (a + d);
    let rad = (0.25 * (a - d) * (a - d) + b * b).sqrt();
    let (l1, l2) = (mid + rad, mid - rad);
    if l1 <= 0.0 {
        return [0.0; 3];
    }
    // Unit eigenvector of l1.
    let (ex, ey) = if b.abs() > 0.0 {
        let (x, y) = (b, l1 - a);
        let n = (x * x + y * y).sqrt();
        (x / n, y / n)
    } else if a >= d {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let i1 = 1.0 / l1;
    let i2 = if l2 > FLAT * l1 { 1.0 / l2 } else { 0.0 };
    // i1 e e^T + i2 f f^T with f = (-ey, ex).
    [
        i1 * ex * ex + i2 * ey * ey,
        (i1 - i2) * ex * ey,
        i1 * ey * ey + i2 * ex * ex,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bead(x: f64, y: f64, vx: f64, vy: f64) -> BeadState {
        BeadState {
            position: [x, y],
            velocity: [vx, vy],
            radius: 0.1,
            mass: 2.0,
            intruder: false,
        }
    }

    #[test]
    fn the_pseudo_inverse_inverts_and_drops_flat_directions() {
        let p = pseudo_inverse([2.0, 0.5, 1.0]);
        let det = 2.0 - 0.25;
        for (got, want) in p.iter().zip([1.0 / det, -0.5 / det, 2.0 / det]) {
            assert!((got - want).abs() < 1e-12, "{p:?}");
        }
        // Beads on the x axis: no y gradient.
        assert_eq!(pseudo_inverse([4.0, 0.0, 0.0]), [0.25, 0.0, 0.0]);
        assert_eq!(pseudo_inverse([0.0, 0.0, 0.0]), [0.0; 3]);
    }

    /// Three beads of a linear flow `v = (1 + 2 y, 3 - x)`: every cell
    /// all three reach gets that flow exactly and no fluctuation; one bead
    /// alone gives its own velocity.
    #[test]
    fn a_linear_flow_is_fitted_exactly() {
        let flow = |x: f64, y: f64| bead(x, y, 1.0 + 2.0 * y, 3.0 - x);
        let beads = [flow(0.1, 0.0), flow(-0.2, 0.3), flow(0.2, 0.25)];
        let mut g = Grid::new(8, 0.125);
        g.add(&beads, [0.0, 0.0], &Lucy::new(0.6));
        let mut reached = 0;
        for j in 0..8 {
            for i in 0..8 {
                let s = g.sums()[j * 8 + i];
                let [x, y] = g.offset(i, j);
                let near = |b: &BeadState| (b.position[0] - x).hypot(b.position[1] - y) < 0.6;
                if !beads.iter().all(near) {
                    continue;
                }
                reached += 1;
                let v = [s.momentum[0] / s.rho, s.momentum[1] / s.rho];
                assert!((v[0] - (1.0 + 2.0 * y)).abs() < 1e-9, "{v:?} at {x} {y}");
                assert!((v[1] - (3.0 - x)).abs() < 1e-9, "{v:?} at {x} {y}");
                assert!(s.fluctuation <= 1e-12 * s.rho, "{s:?}");
            }
        }
        assert!(reached > 20, "{reached}");
        let mut one = Grid::new(4, 0.25);
        one.add(&[bead(0.0, 0.0, 5.0, -1.0)], [0.0, 0.0], &Lucy::new(0.5));
        let s = one.sums()[5];
        assert!((s.momentum[0] / s.rho - 5.0).abs() < 1e-12);
        assert_eq!(s.fluctuation, 0.0);
    }

    /// Two beads at one point moving apart: their mean is 0, the
    /// fluctuation `sum w |v|^2`.
    #[test]
    fn opposite_velocities_at_one_point_are_fluctuation() {
        let beads = [bead(0.0, 0.0, 1.0, 0.0), bead(0.0, 0.0, -1.0, 0.0)];
        let mut g = Grid::new(2, 0.2);
        let k = Lucy::new(0.5);
        g.add(&beads, [0.0, 0.0], &k);
        let s = g.sums()[0];
        let w = 2.0 * k.at_squared(0.02);
        assert!(s.momentum[0].abs() < 1e-12);
        assert!((s.fluctuation - 2.0 * w).abs() < 1e-9 * w, "{s:?}");
    }
}
