//! A kernel world for a scenario: pick the scalar and a const capacity
//! (one dispatch, for new worlds and restored ones alike), place the beads
//! from a seeded RNG, and hide the concrete type behind [`Simulation`].

use crate::scenario::{MAX_BEADS, ScalarKind, Scenario, ScenarioError};
use rand_core::SeedableRng;
use rand_pcg::Pcg64Mcg;
use swirl_kernel::snapshot::SnapshotError;
use swirl_kernel::{BeadState, EnergyTotals, Observables, Resolved, Scalar, StepError, World};

/// The const capacities the host instantiates; a scenario gets the
/// smallest that holds its beads. The last is [`MAX_BEADS`].
pub const CAPACITIES: [usize; 6] = [256, 512, 1024, 2048, 4096, MAX_BEADS];

/// The smallest capacity in [`CAPACITIES`] that holds `beads`.
///
/// ```
/// assert_eq!(swirl_host::run::world::capacity_for(376), Some(512));
/// assert_eq!(swirl_host::run::world::capacity_for(9000), None);
/// ```
pub fn capacity_for(beads: usize) -> Option<usize> {
    CAPACITIES.into_iter().find(|&c| c >= beads)
}

/// What a run needs from a world, whatever its scalar and capacity.
/// `Send`, so that a world can be stepped on another thread (a rayon
/// pool, or Python's `swirl` stepping with the GIL released).
pub trait Simulation: Send {
    /// Steps `steps` times, stopping at the first error.
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError>;
    /// Observables of the current state.
    fn observe(&self) -> Observables;
    /// Each intruder's distance from the background CM of `obs`, in bead
    /// order.
    fn intruder_distances(&self, obs: &Observables) -> Vec<f64>;
    /// The validated parameters with `k` and `dt` resolved.
    fn resolved(&self) -> Resolved;
    /// Steps taken.
    fn steps(&self) -> u64;
    /// Simulated time.
    fn time(&self) -> f64;
    /// Beads in the world.
    fn len(&self) -> usize;
    /// `true` without beads.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The const capacity.
    fn capacity(&self) -> usize;
    /// The scalar type's name.
    fn scalar_name(&self) -> &'static str;
    /// FNV-1a digest of the state (bit-identical states, equal digests).
    fn state_digest(&self) -> u64;
    /// Bead `i` in physical units.
    fn bead(&self, i: usize) -> Option<BeadState>;
    /// The kernel state as bytes ([`World::write_state`]), for checkpoints
    /// (by default: not supported).
    fn write_state(&self) -> Result<Vec<u8>, String> {
        Err("this simulation cannot be checkpointed".into())
    }
    /// The energy ledger's totals, if the world is stepped with one
    /// (`run::ledger`).
    fn energy(&self) -> Option<EnergyTotals> {
        None
    }
}

impl<S: Scalar + Send, const N: usize> Simulation for World<S, N> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        self.run(steps)
    }
    fn observe(&self) -> Observables {
        World::observe(self)
    }
    fn intruder_distances(&self, obs: &Observables) -> Vec<f64> {
        World::intruder_distances(self, obs)
            .map(|(_, r)| r)
            .collect()
    }
    fn resolved(&self) -> Resolved {
        *World::resolved(self)
    }
    fn steps(&self) -> u64 {
        World::steps(self)
    }
    fn time(&self) -> f64 {
        World::time(self)
    }
    fn len(&self) -> usize {
        World::len(self)
    }
    fn capacity(&self) -> usize {
        N
    }
    fn scalar_name(&self) -> &'static str {
        S::NAME
    }
    fn state_digest(&self) -> u64 {
        World::state_digest(self)
    }
    fn bead(&self, i: usize) -> Option<BeadState> {
        World::bead(self, i)
    }
    fn write_state(&self) -> Result<Vec<u8>, String> {
        let mut buf = vec![0u8; self.state_len()];
        let n = World::write_state(self, &mut buf).map_err(|e| e.to_string())?;
        buf.truncate(n);
        Ok(buf)
    }
}

/// The placement RNG of a seed: `Pcg64Mcg::seed_from_u64(seed)`.
pub fn placement_rng(seed: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(seed)
}

/// The scenario's world in scalar `S` and capacity `CAP`, intruders at
/// indices `0..k`, background beads placed from `seed`.
///
/// Errors: any kernel set-up error, mapped to the scenario key (e.g. `N`
/// when the beads do not fit or exceed `CAP`).
pub fn build_world<S: Scalar, const CAP: usize>(
    scenario: &Scenario,
    seed: u64,
) -> Result<Box<World<S, CAP>>, ScenarioError> {
    let mut rng = placement_rng(seed);
    World::<S, CAP>::place(
        &scenario.params(),
        scenario.n_beads,
        &scenario.intruder_placements(),
        &mut rng,
    )
    .map(Box::new)
    .map_err(|e| scenario.kernel_error(e))
}

/// Where a new world comes from (a placement or a snapshot): it builds the
/// world once [`dispatch`] has picked its scalar and capacity.
pub(super) trait WorldSource {
    type Error;
    fn make<S: Scalar + Send + 'static, const CAP: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, Self::Error>;
}

/// The one capacity dispatch: `make` instantiated for the scalar `kind`
/// and the capacity `cap` (one of [`CAPACITIES`]).
pub(super) fn dispatch<M: WorldSource>(
    kind: ScalarKind,
    cap: usize,
    make: M,
) -> Result<Box<dyn Simulation>, M::Error> {
    fn in_capacity<S: Scalar + Send + 'static, M: WorldSource>(
        cap: usize,
        make: M,
    ) -> Result<Box<dyn Simulation>, M::Error> {
        const C: [usize; 6] = CAPACITIES;
        match cap {
            c if c == C[0] => make.make::<S, { C[0] }>(),
            c if c == C[1] => make.make::<S, { C[1] }>(),
            c if c == C[2] => make.make::<S, { C[2] }>(),
            c if c == C[3] => make.make::<S, { C[3] }>(),
            c if c == C[4] => make.make::<S, { C[4] }>(),
            _ => make.make::<S, { C[5] }>(),
        }
    }
    match kind {
        ScalarKind::F32 => in_capacity::<f32, M>(cap, make),
        ScalarKind::F64 => in_capacity::<f64, M>(cap, make),
        ScalarKind::Fixed => in_capacity::<swirl_kernel::Fixed, M>(cap, make),
    }
}

/// The capacity a scenario's world gets; an error blamed on `N` if none
/// holds its beads.
pub(super) fn capacity_of(scenario: &Scenario) -> Result<usize, ScenarioError> {
    capacity_for(scenario.total_beads()).ok_or_else(|| {
        ScenarioError::at(
            "N",
            format!(
                "{} beads exceed the largest world ({MAX_BEADS})",
                scenario.total_beads()
            ),
        )
    })
}

/// A new world: a scenario placed from a seed.
struct Place<'a> {
    scenario: &'a Scenario,
    seed: u64,
}

impl WorldSource for Place<'_> {
    type Error = ScenarioError;
    fn make<S: Scalar + Send + 'static, const CAP: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, ScenarioError> {
        Ok(build_world::<S, CAP>(self.scenario, self.seed)?)
    }
}

/// A world read back from its kernel state.
struct Read<'a>(&'a [u8]);

impl WorldSource for Read<'_> {
    type Error = SnapshotError;
    fn make<S: Scalar + Send + 'static, const CAP: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, SnapshotError> {
        Ok(Box::new(World::<S, CAP>::read_state(self.0)?))
    }
}

/// The scenario's world for `seed` in the chosen scalar, in the smallest
/// capacity of [`CAPACITIES`] that holds it.
pub fn build(
    scenario: &Scenario,
    seed: u64,
    scalar: ScalarKind,
) -> Result<Box<dyn Simulation>, ScenarioError> {
    dispatch(scalar, capacity_of(scenario)?, Place { scenario, seed })
}

/// The world of a kernel state (a checkpoint's), in the scenario's scalar
/// and the capacity its run used (the smallest that holds its beads). The
/// state must belong to the scenario: same parameters, same bead count.
pub fn restore(scenario: &Scenario, state: &[u8]) -> Result<Box<dyn Simulation>, String> {
    let cap = capacity_of(scenario).map_err(|e| e.to_string())?;
    let sim = dispatch(scenario.run.scalar, cap, Read(state))
        .map_err(|e| format!("kernel state: {e}"))?;
    if sim.resolved().params != scenario.params() || sim.len() != scenario.total_beads() {
        return Err("the kernel state does not belong to the checkpoint's scenario".into());
    }
    Ok(sim)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn small() -> Scenario {
        Scenario::from_toml_str("N = 40\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\n").unwrap()
    }

    #[test]
    fn builds_in_both_scalars_deterministically() {
        let s = small();
        for scalar in [ScalarKind::F32, ScalarKind::F64, ScalarKind::Fixed] {
            let a = build(&s, 7, scalar).unwrap();
            let b = build(&s, 7, scalar).unwrap();
            let c = build(&s, 8, scalar).unwrap();
            assert_eq!(a.len(), 40);
            assert_eq!(a.capacity(), 256);
            let kernel_name = match scalar {
                ScalarKind::Fixed => "I16F48",
                other => other.name(),
            };
            assert_eq!(a.scalar_name(), kernel_name);
            assert_eq!(a.state_digest(), b.state_digest());
            assert_ne!(a.state_digest(), c.state_digest());
        }
    }

    #[test]
    fn too_many_beads_blame_n() {
        let mut s = small();
        s.n_beads = 300;
        let e = build(&s, 1, ScalarKind::F32).err().unwrap();
        assert_eq!(e.key.as_deref(), Some("N"));
        assert!(e.message.contains("do not fit"), "{e}");
    }
}
