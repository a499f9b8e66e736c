//! A kernel world for a scenario: pick the scalar and a const capacity
//! (one dispatch, for new worlds and restored ones alike), place the beads
//! from a seeded RNG, and hide the concrete type behind [`Simulation`].

use super::error::StateError;
use crate::scenario::{MAX_BEADS, ScalarKind, Scenario, ScenarioError, WorldKind};
use rand_core::SeedableRng;
use rand_pcg::Pcg64Mcg;
use swirl_kernel::snapshot::SnapshotError;
use swirl_kernel::{
    BeadState, EnergyTotals, Observables, PairListWorld, Resolved, Scalar, StepError, World,
};

/// The const capacities the host instantiates; a scenario gets the
/// smallest that holds its beads. The last is [`MAX_BEADS`].
pub(crate) const CAPACITIES: [usize; 9] =
    [256, 512, 1024, 2048, 4096, 8192, 16_384, 32_768, MAX_BEADS];

/// The smallest capacity in [`CAPACITIES`] that holds `beads` (376 beads:
/// 512; more than [`MAX_BEADS`]: `None`).
pub(crate) fn capacity_for(beads: usize) -> Option<usize> {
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
    fn write_state(&self) -> Result<Vec<u8>, StateError> {
        Err(StateError::Unsupported)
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
    fn write_state(&self) -> Result<Vec<u8>, StateError> {
        let mut buf = vec![0u8; self.state_len()];
        let n = World::write_state(self, &mut buf).map_err(StateError::Encode)?;
        buf.truncate(n);
        Ok(buf)
    }
}

/// The reads of [`Simulation`] for a world that wraps a kernel [`World`]:
/// each goes to `$world` (an expression of `$self` that derefs to the
/// world), the capacity is the impl's `N`, the scalar its `S`.
macro_rules! reads_through {
    ($self:ident => $world:expr) => {
        fn observe(&$self) -> swirl_kernel::Observables {
            $world.observe()
        }
        fn intruder_distances(&$self, obs: &swirl_kernel::Observables) -> Vec<f64> {
            $crate::run::world::Simulation::intruder_distances(&*$world, obs)
        }
        fn resolved(&$self) -> swirl_kernel::Resolved {
            *$world.resolved()
        }
        fn steps(&$self) -> u64 {
            $world.steps()
        }
        fn time(&$self) -> f64 {
            $world.time()
        }
        fn len(&$self) -> usize {
            $world.len()
        }
        fn capacity(&$self) -> usize {
            N
        }
        fn scalar_name(&$self) -> &'static str {
            S::NAME
        }
        fn state_digest(&$self) -> u64 {
            $world.state_digest()
        }
        fn bead(&$self, i: usize) -> Option<swirl_kernel::BeadState> {
            $world.bead(i)
        }
        fn write_state(&$self) -> Result<Vec<u8>, $crate::run::error::StateError> {
            $crate::run::world::Simulation::write_state(&*$world)
        }
    };
}
pub(super) use reads_through;

/// Reads go to the world inside; a full pair list is no failure: that step
/// is complete and exact (its forces from the cell list alone).
impl<S: Scalar + Send, const N: usize, const P: usize> Simulation for PairListWorld<S, N, P> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            match self.step() {
                Ok(()) | Err(StepError::PairListFull { .. }) => {}
                Err(e) => return Err(e),
            }
        }
        Ok(())
    }
    reads_through!(self => self.world());
}

/// The placement RNG of a seed: `Pcg64Mcg::seed_from_u64(seed)`.
pub(crate) fn placement_rng(seed: u64) -> Pcg64Mcg {
    Pcg64Mcg::seed_from_u64(seed)
}

/// The scenario's world in scalar `S` and capacity `CAP`, intruders at
/// indices `0..k`, background beads placed from `seed`.
///
/// Errors: any kernel set-up error, mapped to the scenario key (e.g. `N`
/// when the beads do not fit or exceed `CAP`).
pub(crate) fn build_world<S: Scalar, const CAP: usize>(
    scenario: &Scenario,
    seed: u64,
) -> Result<Box<World<S, CAP>>, ScenarioError> {
    // Set up in place: nothing the size of the world on the stack.
    let mut world = Box::new(World::<S, CAP>::empty());
    let rng = &mut placement_rng(seed);
    world
        .place_into(
            &scenario.params(),
            scenario.n_beads,
            &scenario.intruder_placements(),
            rng,
        )
        .map_err(|e| scenario.kernel_error(e))?;
    Ok(world)
}

/// Where a new world comes from (a placement or a snapshot): it builds the
/// world once [`dispatch`] has picked its scalar and capacity (and `P`, a
/// pair list's room: 4 pairs per bead).
pub(super) trait WorldSource {
    type Error;
    fn make<S: Scalar + Send + Sync + 'static, const CAP: usize, const P: usize>(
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
    fn in_capacity<S: Scalar + Send + Sync + 'static, M: WorldSource>(
        cap: usize,
        make: M,
    ) -> Result<Box<dyn Simulation>, M::Error> {
        const C: [usize; 9] = CAPACITIES;
        match cap {
            c if c == C[0] => make.make::<S, { C[0] }, { 4 * C[0] }>(),
            c if c == C[1] => make.make::<S, { C[1] }, { 4 * C[1] }>(),
            c if c == C[2] => make.make::<S, { C[2] }, { 4 * C[2] }>(),
            c if c == C[3] => make.make::<S, { C[3] }, { 4 * C[3] }>(),
            c if c == C[4] => make.make::<S, { C[4] }, { 4 * C[4] }>(),
            c if c == C[5] => make.make::<S, { C[5] }, { 4 * C[5] }>(),
            c if c == C[6] => make.make::<S, { C[6] }, { 4 * C[6] }>(),
            c if c == C[7] => make.make::<S, { C[7] }, { 4 * C[7] }>(),
            _ => make.make::<S, { C[8] }, { 4 * C[8] }>(),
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
    // Out of line: inlined into `dispatch`, every capacity's world would
    // take its room in one stack frame.
    #[inline(never)]
    fn make<S: Scalar + Send + Sync + 'static, const CAP: usize, const P: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, ScenarioError> {
        let s = self.scenario;
        match s.run.world {
            WorldKind::Plain => Ok(build_world::<S, CAP>(s, self.seed)?),
            WorldKind::Threads => {
                let mut w = super::threads::empty::<S, CAP>();
                let rng = &mut placement_rng(self.seed);
                w.world_mut()
                    .place_into(&s.params(), s.n_beads, &s.intruder_placements(), rng)
                    .map_err(|e| s.kernel_error(e))?;
                Ok(w)
            }
            WorldKind::Pairs => {
                // Set up in place: nothing the size of the world on the stack.
                let mut w = Box::new(PairListWorld::<S, CAP, P>::empty());
                let rng = &mut placement_rng(self.seed);
                w.world_mut()
                    .place_into(&s.params(), s.n_beads, &s.intruder_placements(), rng)
                    .map_err(|e| s.kernel_error(e))?;
                Ok(w)
            }
        }
    }
}

/// A world read back from its kernel state, stepped by the world `kind`
/// (whichever wrote it: all write the same bytes).
struct Read<'a>(&'a [u8], WorldKind);

impl WorldSource for Read<'_> {
    type Error = SnapshotError;
    #[inline(never)]
    fn make<S: Scalar + Send + Sync + 'static, const CAP: usize, const P: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, SnapshotError> {
        Ok(match self.1 {
            WorldKind::Plain => {
                let mut w = Box::new(World::<S, CAP>::empty());
                w.read_state_into(self.0)?;
                w
            }
            WorldKind::Threads => super::threads::read::<S, CAP>(self.0)?,
            WorldKind::Pairs => {
                let mut w = Box::new(PairListWorld::<S, CAP, P>::empty());
                w.world_mut().read_state_into(self.0)?;
                w
            }
        })
    }
}

/// The scenario's world for `seed` in the chosen scalar, in the smallest
/// capacity of `CAPACITIES` that holds it, stepped by the scenario's
/// `world`.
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
pub fn restore(scenario: &Scenario, state: &[u8]) -> Result<Box<dyn Simulation>, StateError> {
    let cap = capacity_of(scenario)?;
    let sim = dispatch(scenario.run.scalar, cap, Read(state, scenario.run.world))
        .map_err(StateError::Decode)?;
    if sim.resolved().params != scenario.params() || sim.len() != scenario.total_beads() {
        return Err(StateError::Foreign);
    }
    Ok(sim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_smallest_capacity_that_holds_the_beads() {
        assert_eq!(capacity_for(376), Some(512));
        assert_eq!(capacity_for(9000), Some(16_384));
        assert_eq!(capacity_for(65_536), None);
    }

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

    /// `small()` with 150 beads (many contacts), in `scalar` and the world
    /// `kind`.
    fn busy(scalar: ScalarKind, kind: WorldKind) -> Scenario {
        let mut s = small();
        s.n_beads = 150;
        (s.run.scalar, s.run.world) = (scalar, kind);
        s
    }

    #[test]
    fn pairs_and_plain_step_and_checkpoint_to_the_same_bits() {
        for scalar in [ScalarKind::F32, ScalarKind::F64, ScalarKind::Fixed] {
            let pairs = busy(scalar, WorldKind::Pairs);
            let plain = busy(scalar, WorldKind::Plain);
            let mut a = build(&pairs, 3, scalar).unwrap();
            let mut b = build(&plain, 3, scalar).unwrap();
            assert_eq!(a.state_digest(), b.state_digest());
            a.run_steps(700).unwrap();
            b.run_steps(700).unwrap();
            assert_eq!(a.state_digest(), b.state_digest(), "{scalar:?}");
            assert!(a.observe().kinetic_energy > 0.0);
            let state = a.write_state().unwrap();
            assert_eq!(state, b.write_state().unwrap(), "{scalar:?}");
            // Each resumes with the other world, bit for bit.
            let mut a2 = restore(&plain, &state).unwrap();
            let mut b2 = restore(&pairs, &b.write_state().unwrap()).unwrap();
            for sim in [&mut a, &mut b, &mut a2, &mut b2] {
                sim.run_steps(300).unwrap();
            }
            let d = a.state_digest();
            assert!(
                [&b, &a2, &b2].iter().all(|s| s.state_digest() == d),
                "{scalar:?}"
            );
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
