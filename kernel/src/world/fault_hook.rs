//! `World::inject_fault` (feature `fault-injection`): see [`crate::fault`].

use super::World;
use crate::Scalar;
use crate::fault::Fault;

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
            Fault::DropNeighbourCell => self.grid.drop_neighbour_cell = true,
        }
        self.forces_current = false;
    }
}
