//! Test-only faults (feature `fault-injection`, off by default).
//!
//! A fault perturbs the physics on purpose, so that a validation suite can
//! prove that its checks fail when the kernel is wrong. Never enable this
//! feature for real runs.

/// A deliberate defect, applied with `World::inject_fault`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fault {
    /// Multiply every dashpot coefficient `gamma` (bead-bead and bead-wall)
    /// by this factor, as if the damping were derived wrongly from `eps`.
    DampingScale(f64),
    /// Multiply every spring constant `k` (bead-bead and bead-wall) by this
    /// factor, as if the stiffness were derived wrongly.
    StiffnessScale(f64),
    /// The cell search skips the upper-right diagonal neighbour cell, so
    /// some contacts are never seen.
    DropNeighbourCell,
    /// No wall friction: `mu_k = mu_C = 0` for every bead kind.
    NoWallFriction,
    /// No bottom friction: the step leaves out the drag of `mu_b`, as if
    /// the term were never added to the forces.
    NoBottomFriction,
    /// Every intruder drifts twice per step (`p += v dt` once more), as if
    /// a loop visited it twice.
    IntruderExtraDrift,
}
