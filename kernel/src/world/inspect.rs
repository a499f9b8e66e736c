//! Read-only inspection of the contact set, for validation.

use super::World;
use crate::contact::{bead_bead, bead_wall};
use crate::{Scalar, Vec2};

impl<S: Scalar, const N: usize> World<S, N> {
    /// Re-evaluates the stored contact forces at the current state
    /// (positions and full-step velocities). After [`World::step`] the
    /// stored forces are those the step used, evaluated with the half-step
    /// velocities; call this before [`World::acceleration`] to compare
    /// against forces computed from the state as read back.
    pub fn reevaluate_forces(&mut self) {
        self.compute_forces();
    }

    /// Calls `visit(i, partner, force)` once for every contact at the
    /// current state, found exactly as the step finds it (same cell search,
    /// same laws): `partner` is `Some(j)` for bead `j` (each pair once, in
    /// either order) and `None` for the wall; `force` is the force on `i` in physical units (the force on
    /// `j` is its negation). Rebuilds the cell list; the state is unchanged.
    pub fn for_each_contact(&mut self, mut visit: impl FnMut(usize, Option<usize>, [f64; 2])) {
        let n = self.len;
        let u = self.units();
        let to_phys = u.mass * u.length / (u.time * u.time);
        let phys = |f: Vec2<S>| [f.x.to_f64() * to_phys, f.y.to_f64() * to_phys];
        let Self {
            pos,
            vel,
            species,
            kinds,
            pair,
            reach_cells,
            grid,
            plate_radius,
            ..
        } = self;
        let pos = pos.get(..n).unwrap_or(&[]);
        let vel = vel.get(..n).unwrap_or(&[]);
        let species = species.get(..n).unwrap_or(&[]);
        grid.rebuild(pos);
        let radius = |s: u8| kinds.get(s as usize).map_or(S::ONE, |k| k.radius);
        grid.for_each_pair(species, reach_cells, |i, j| {
            let (Some(&pi), Some(&pj), Some(&vi), Some(&vj), Some(&si), Some(&sj)) = (
                pos.get(i),
                pos.get(j),
                vel.get(i),
                vel.get(j),
                species.get(i),
                species.get(j),
            ) else {
                return;
            };
            let law = pair
                .get(si as usize)
                .and_then(|row| row.get(sj as usize))
                .copied()
                .unwrap_or_default();
            if let Some(f) = bead_bead(pi, pj, vi, vj, radius(si) + radius(sj), law) {
                visit(i, Some(j), phys(f));
            }
        });
        for (i, ((p, v), s)) in pos.iter().zip(vel).zip(species).enumerate() {
            if let Some(k) = kinds.get(*s as usize)
                && let Some(w) = bead_wall(*p, *v, k.radius, *plate_radius, k.wall)
            {
                visit(i, None, phys(w.total()));
            }
        }
    }
}
