//! `World::inject_fault` (feature `fault-injection`): see [`crate::fault`].

use super::World;
use crate::Scalar;
use crate::fault::Fault;
use crate::grid::BACKGROUND;

impl<S: Scalar, const N: usize> World<S, N> {
    /// Applies a deliberate defect from now on (test-only). Faults add up:
    /// two `DampingScale` faults multiply.
    pub fn inject_fault(&mut self, fault: Fault) {
        match fault {
            Fault::DampingScale(factor) => {
                let f = S::from_f64(factor);
                self.damping *= factor;
                for law in self.pair.iter_mut().flat_map(|row| row.iter_mut()) {
                    law.gamma = law.gamma * f;
                }
                for kind in self.kinds.iter_mut() {
                    kind.wall.normal.gamma = kind.wall.normal.gamma * f;
                }
            }
            Fault::StiffnessScale(factor) => {
                let f = S::from_f64(factor);
                for law in self.pair.iter_mut().flat_map(|row| row.iter_mut()) {
                    law.k = law.k * f;
                }
                for kind in self.kinds.iter_mut() {
                    kind.wall.normal.k = kind.wall.normal.k * f;
                }
            }
            Fault::DropNeighbourCell => self.grid.drop_neighbour_cell = true,
            Fault::NoWallFriction => {
                for kind in self.kinds.iter_mut() {
                    kind.wall.viscous = S::ZERO;
                    kind.wall.coulomb = S::ZERO;
                }
            }
            Fault::NoBottomFriction => self.bottom.on = false,
            Fault::IntruderExtraDrift => self.extra_drift = true,
        }
        self.forces_current = false;
    }

    /// The drift of fault `IntruderExtraDrift`: every intruder drifts a
    /// second time, `p += v`, and the cell list is rebuilt.
    pub(crate) fn fault_drift(&mut self) {
        if !self.extra_drift {
            return;
        }
        let beads = self.pos.iter_mut().zip(&self.vel).zip(&self.species);
        for ((p, &v), &s) in beads.take(self.len) {
            if s != BACKGROUND {
                *p += v;
            }
        }
        self.grid_valid = false;
    }
}
