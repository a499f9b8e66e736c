//! Read-only inspection of the contact set, for validation.

use super::World;
use crate::Scalar;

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
        let u = self.units();
        let to_phys = u.mass * u.length / (u.time * u.time);
        let (contacts, _) = self.contacts();
        contacts.for_each(|i, partner, f| {
            let force = [f.x.to_f64() * to_phys, f.y.to_f64() * to_phys];
            visit(contacts.bead(i), partner.map(|j| contacts.bead(j)), force);
        });
    }
}
