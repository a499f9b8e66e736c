//! The kernel world `validate` steps: the scenario's `world` (the pair
//! list by default, as `swirl run` steps it), read and changed through the
//! [`World`] inside, which the comparisons with the reference read.

use super::MAX_VALIDATE_BEADS;
use crate::run::threads::{Pool, Threaded, VecMemory};
use crate::scenario::WorldKind;
use swirl_kernel::{EnergyLedger, PairListWorld, Scalar, SpreadWorld, StepError, World};

/// Room of the pair list: 4 pairs per bead of the largest world validate
/// takes (16 KB; the dense scenes list about 1.65 pairs per bead).
const PAIRS: usize = 4 * MAX_VALIDATE_BEADS;

/// A kernel world stepped as the scenario's `world` key says.
pub(crate) enum Stepped<S, const N: usize> {
    /// `world = "plain"`: the cell list alone.
    Plain(Box<World<S, N>>),
    /// `world = "pairs"`: the pair list (the default).
    Pairs(Box<PairListWorld<S, N, PAIRS>>),
    /// `world = "threads"`: the threaded world, its jobs on the current
    /// rayon pool.
    Threads(Box<Threaded<S, N>>),
}

impl<S: Scalar + Send + Sync, const N: usize> Stepped<S, N> {
    /// `world`, to be stepped by the world `kind`.
    pub(crate) fn new(kind: WorldKind, world: World<S, N>) -> Self {
        match kind {
            WorldKind::Plain => Self::Plain(Box::new(world)),
            WorldKind::Pairs => Self::Pairs(Box::new(PairListWorld::new(world))),
            WorldKind::Threads => {
                Self::Threads(Box::new(SpreadWorld::new(world, VecMemory::new(N))))
            }
        }
    }

    /// The world inside.
    pub(crate) fn world(&self) -> &World<S, N> {
        match self {
            Self::Plain(w) => w,
            Self::Pairs(w) => w.world(),
            Self::Threads(w) => w.world(),
        }
    }

    /// The world inside, to change (drops a pair list: the next step
    /// rebuilds it).
    pub(crate) fn world_mut(&mut self) -> &mut World<S, N> {
        match self {
            Self::Plain(w) => w,
            Self::Pairs(w) => w.world_mut(),
            Self::Threads(w) => w.world_mut(),
        }
    }

    /// One step. A full pair list is no failure: that step is complete and
    /// exact (its forces from the cell list alone).
    pub(crate) fn step(&mut self) -> Result<(), StepError> {
        let stepped = match self {
            Self::Plain(w) => w.step(),
            Self::Pairs(w) => w.step(),
            Self::Threads(w) => w.step(&Pool),
        };
        match stepped {
            Err(StepError::PairListFull { .. }) => Ok(()),
            other => other,
        }
    }

    /// `steps` steps, stopping at the first error.
    pub(crate) fn run(&mut self, steps: u64) -> Result<(), StepError> {
        (0..steps).try_for_each(|_| self.step())
    }

    /// One step with `ledger` kept (the same step). The threaded world has
    /// no ledger step: its world steps alone, with the same bits (as
    /// `swirl run --ledger` steps it as the pair list).
    pub(crate) fn step_with_ledger(
        &mut self,
        ledger: &mut EnergyLedger<N>,
    ) -> Result<(), StepError> {
        let stepped = match self {
            Self::Plain(w) => w.step_with_ledger(ledger),
            Self::Pairs(w) => w.step_with_ledger(ledger),
            Self::Threads(w) => w.world_mut().step_with_ledger(ledger),
        };
        match stepped {
            Err(StepError::PairListFull { .. }) => Ok(()),
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::validate::bridge::placed;
    use swirl_kernel::Fixed;

    /// Every `world` key steps validate's world to the plain world's bits,
    /// with and without the ledger, and keeps the plain world's ledger to
    /// the bit; a world changed through `world_mut` mid-run steps on alike.
    fn same_bits<S: Scalar + Send + Sync>() {
        let s = Scenario::from_toml_str(
            "N = 150\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\nmu_b = 2\n",
        )
        .unwrap();
        let mut plain = placed::<S, 160>(&s, 3).unwrap();
        let mut plain_ledger = EnergyLedger::new();
        plain.run(400).unwrap();
        plain.reevaluate_forces();
        for _ in 0..300 {
            plain.step_with_ledger(&mut plain_ledger).unwrap();
        }
        for kind in [WorldKind::Plain, WorldKind::Pairs, WorldKind::Threads] {
            let mut w = Stepped::new(kind, placed::<S, 160>(&s, 3).unwrap());
            let mut ledger = EnergyLedger::new();
            w.run(400).unwrap();
            w.world_mut().reevaluate_forces();
            for _ in 0..300 {
                w.step_with_ledger(&mut ledger).unwrap();
            }
            assert_eq!(w.world().steps(), 700, "{kind:?}");
            assert_eq!(w.world().state_digest(), plain.state_digest(), "{kind:?}");
            assert_eq!(ledger.totals(), plain_ledger.totals(), "{kind:?}");
        }
    }

    #[test]
    fn every_world_steps_to_the_plain_worlds_bits() {
        same_bits::<f32>();
        same_bits::<f64>();
        same_bits::<Fixed>();
    }
}
