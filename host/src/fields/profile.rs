//! Radial profiles from a grid's time sums: each cell goes to the ring
//! `k = floor(|x| / dr)` of its centre's distance from the grid's centre.
//! Per ring, `phi` and `n` are the means over its cells and samples (an
//! area average: `sum_k n_k A_k` is the grid's integral of `n`), the
//! velocity's polar components and `T` are mass-weighted over its cells
//! and samples (Favre averages): `v_r = sum rho V.e_r / sum rho`,
//! `v_theta = sum rho V.e_theta / sum rho`, `T = sum e / (2 sum rho)`.

use super::grid::Grid;

/// One ring of a radial profile.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ring {
    /// Centre of the ring `(k + 1/2) dr` (length).
    pub r: f64,
    /// Area of its cells (length²).
    pub area: f64,
    /// Packing fraction (1).
    pub phi: f64,
    /// Number density (1/length²).
    pub n: f64,
    /// Radial velocity, outward positive (length/time); NaN without mass.
    pub v_r: f64,
    /// Azimuthal velocity, counter-clockwise positive (length/time).
    pub v_theta: f64,
    /// Granular temperature per degree of freedom (length²/time²).
    pub temperature: f64,
}

/// The profile of `grid` over `samples` samples in rings of width `dr`
/// out to `r_max`.
pub(crate) fn radial(grid: &Grid, samples: u64, dr: f64, r_max: f64) -> Vec<Ring> {
    let rings = (r_max / dr).ceil() as usize;
    // Per ring: cells, sum phi, sum n, sum rho, sum p_r, sum p_theta, sum e.
    let mut acc = vec![[0.0f64; 7]; rings];
    let sums = grid.sums();
    for j in 0..grid.cells {
        for i in 0..grid.cells {
            let [x, y] = grid.offset(i, j);
            let r = x.hypot(y);
            let k = (r / dr).floor() as usize;
            let Some(a) = acc.get_mut(k) else { continue };
            let s = &sums[j * grid.cells + i];
            let (er, et) = if r > 0.0 {
                ([x / r, y / r], [-y / r, x / r])
            } else {
                ([0.0; 2], [0.0; 2])
            };
            a[0] += 1.0;
            a[1] += s.phi;
            a[2] += s.n;
            a[3] += s.rho;
            a[4] += s.momentum[0] * er[0] + s.momentum[1] * er[1];
            a[5] += s.momentum[0] * et[0] + s.momentum[1] * et[1];
            a[6] += s.fluctuation;
        }
    }
    let cell = grid.spacing * grid.spacing;
    acc.iter()
        .enumerate()
        .map(|(k, a)| {
            let per_cell = a[0] * samples as f64;
            let mass = |x: f64| if a[3] > 0.0 { x / a[3] } else { f64::NAN };
            Ring {
                r: (k as f64 + 0.5) * dr,
                area: a[0] * cell,
                phi: a[1] / per_cell,
                n: a[2] / per_cell,
                v_r: mass(a[4]),
                v_theta: mass(a[5]),
                temperature: mass(0.5 * a[6]),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fields::lucy::Lucy;
    use swirl_kernel::BeadState;

    /// One bead moving outward along x at 2 length/time: rings within the
    /// kernel's reach see v_r > 0 where the bead sits radially outward
    /// (cells near it), the integral of n over all rings is 1 per sample.
    #[test]
    fn one_beads_number_integrates_to_one() {
        let b = BeadState {
            position: [0.7, 0.0],
            velocity: [2.0, 0.0],
            radius: 0.3,
            mass: 1.0,
            intruder: false,
        };
        let mut g = Grid::new(64, 0.05);
        let k = Lucy::new(0.5);
        g.add(&[b], [0.0, 0.0], &k);
        g.add(&[b], [0.0, 0.0], &k);
        let rings = radial(&g, 2, 0.1, 1.6);
        let total: f64 = rings.iter().map(|r| r.n * r.area).sum();
        // Midpoint rule of a C^2 kernel on 20 cells per cutoff: measured
        // 1e-5; bounded at 1e-3.
        assert!((total - 1.0).abs() < 1e-3, "{total}");
        assert!(rings[0].v_r.is_nan() || rings[0].n == 0.0);
        let at = &rings[7];
        assert!(at.v_r > 0.0 && at.temperature >= 0.0, "{at:?}");
    }
}
