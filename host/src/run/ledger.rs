//! `swirl run --ledger`: the scenario's world stepped with the kernel's
//! energy ledger ([`swirl_kernel::EnergyLedger`], `docs/physics.md` §4b),
//! the same steps to the bit, and `ledger.csv` beside `timeseries.csv`: a
//! row per sample with the ledger's totals since the start.
//!
//! A resumed run continues without its ledger (the ledger is not part of
//! the checkpoint): `--ledger` is for fresh runs.

use super::driver::{Hooks, Sample};
use super::output::{csv_table, number};
use super::world::{Simulation, WorldSource, capacity_of, dispatch};
use crate::scenario::{ScalarKind, Scenario, ScenarioError};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use swirl_kernel::{
    BeadState, EnergyLedger, EnergyTotals, Observables, Resolved, Scalar, StepError, World,
};

/// The ledger file's name.
pub const LEDGER: &str = "ledger.csv";

/// The columns of `ledger.csv` and their units (energies in the scenario's
/// mass, length and time units: erg in CGS).
pub const COLUMNS: [(&str, &str); 15] = [
    ("time", "s"),
    ("steps", "1"),
    ("w_drive", "erg"),
    ("w_elastic", "erg"),
    ("w_bead_dashpot", "erg"),
    ("w_wall_dashpot", "erg"),
    ("w_wall_friction", "erg"),
    ("w_bottom_friction", "erg"),
    ("ke_plate", "erg"),
    ("ke_start", "erg"),
    ("u_elastic", "erg"),
    ("u_start", "erg"),
    ("closing_error", "erg"),
    ("closing_bound", "erg"),
    ("integrator_error", "erg"),
];

/// A world stepped with its energy ledger.
struct Ledgered<S, const N: usize> {
    world: Box<World<S, N>>,
    ledger: Box<EnergyLedger<N>>,
}

impl<S: Scalar + Send, const N: usize> Simulation for Ledgered<S, N> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            self.world.step_with_ledger(&mut self.ledger)?;
        }
        Ok(())
    }
    fn energy(&self) -> Option<EnergyTotals> {
        Some(self.ledger.totals())
    }
    fn observe(&self) -> Observables {
        self.world.observe()
    }
    fn intruder_distances(&self, obs: &Observables) -> Vec<f64> {
        Simulation::intruder_distances(&*self.world, obs)
    }
    fn resolved(&self) -> Resolved {
        *self.world.resolved()
    }
    fn steps(&self) -> u64 {
        self.world.steps()
    }
    fn time(&self) -> f64 {
        self.world.time()
    }
    fn len(&self) -> usize {
        self.world.len()
    }
    fn capacity(&self) -> usize {
        N
    }
    fn scalar_name(&self) -> &'static str {
        S::NAME
    }
    fn state_digest(&self) -> u64 {
        self.world.state_digest()
    }
    fn bead(&self, i: usize) -> Option<BeadState> {
        self.world.bead(i)
    }
    fn write_state(&self) -> Result<Vec<u8>, String> {
        Simulation::write_state(&*self.world)
    }
}

/// A new world with a ledger: a scenario placed from a seed.
struct PlaceLedgered<'a> {
    scenario: &'a Scenario,
    seed: u64,
}

impl WorldSource for PlaceLedgered<'_> {
    type Error = ScenarioError;
    fn make<S: Scalar + Send + 'static, const CAP: usize, const P: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, ScenarioError> {
        let world = super::world::build_world::<S, CAP>(self.scenario, self.seed)?;
        Ok(Box::new(Ledgered {
            world,
            ledger: Box::new(EnergyLedger::new()),
        }))
    }
}

/// The scenario's world for `seed` in `scalar`, stepped with the energy
/// ledger ([`Simulation::energy`] reports it).
pub fn build_ledgered(
    scenario: &Scenario,
    seed: u64,
    scalar: ScalarKind,
) -> Result<Box<dyn Simulation>, ScenarioError> {
    dispatch(
        scalar,
        capacity_of(scenario)?,
        PlaceLedgered { scenario, seed },
    )
}

/// One `ledger.csv` row of the totals `t` at time `time`.
pub fn row(time: f64, t: &EnergyTotals) -> Vec<String> {
    let mut r = vec![number(time), t.steps.to_string()];
    r.extend(t.work.iter().copied().map(number));
    r.extend(
        [
            t.kinetic,
            t.kinetic_start,
            t.elastic,
            t.elastic_start,
            t.closing_error,
            t.closing_bound,
            t.integrator_error,
        ]
        .map(number),
    );
    r
}

/// Hooks `H` that also write `ledger.csv` at every sample.
pub struct WithLedger<'a, H> {
    inner: &'a mut H,
    out: BufWriter<File>,
}

impl<'a, H: Hooks> WithLedger<'a, H> {
    /// `inner`, with `dir/ledger.csv` started (its header line).
    pub fn open(inner: &'a mut H, dir: &Path) -> Result<Self, String> {
        let path = dir.join(LEDGER);
        let failed = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
        let mut out = BufWriter::new(File::create(&path).map_err(failed)?);
        let header = csv_table([COLUMNS.map(|(name, _)| name)])?;
        out.write_all(header.as_bytes()).map_err(failed)?;
        Ok(Self { inner, out })
    }

    /// Flushes `ledger.csv`.
    pub fn flush(&mut self) -> Result<(), String> {
        self.out
            .flush()
            .map_err(|e| format!("cannot write {LEDGER}: {e}"))
    }
}

impl<H: Hooks> Hooks for WithLedger<'_, H> {
    fn sample(&mut self, sim: &dyn Simulation, sample: Sample) -> Result<(), String> {
        if let Some(t) = sim.energy() {
            let line = csv_table([row(sample.obs.time, &t)])?;
            self.out
                .write_all(line.as_bytes())
                .map_err(|e| format!("cannot write {LEDGER}: {e}"))?;
        }
        self.inner.sample(sim, sample)
    }
    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), String> {
        self.inner.frame(sim)
    }
    fn checkpoint(&mut self, sim: &dyn Simulation, next_sample: u64) -> Result<(), String> {
        self.out
            .flush()
            .map_err(|e| format!("cannot write {LEDGER}: {e}"))?;
        self.inner.checkpoint(sim, next_sample)
    }
    fn progress(&mut self, done: u64) {
        self.inner.progress(done);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::world::build;
    use swirl_kernel::Channel;

    #[test]
    fn the_ledgered_world_takes_the_same_steps_and_closes() {
        let s = Scenario::from_toml_str(
            "N = 60\nd = 0.3\nm = 0.39\nR = 3.0\nA = 1.5\nw = 7.54\nmu_b = 2.0\n",
        )
        .unwrap();
        for scalar in [ScalarKind::F64, ScalarKind::F32, ScalarKind::Fixed] {
            let mut plain = build(&s, 3, scalar).unwrap();
            let mut with = build_ledgered(&s, 3, scalar).unwrap();
            plain.run_steps(3000).unwrap();
            with.run_steps(3000).unwrap();
            assert_eq!(plain.state_digest(), with.state_digest(), "{scalar:?}");
            assert!(plain.energy().is_none());
            let t = with.energy().unwrap();
            assert_eq!(t.steps, 3000);
            assert!(t.closing_error.abs() <= t.closing_bound, "{t:?}");
            assert!(t.work[Channel::Drive as usize] != 0.0);
            assert_eq!(row(0.5, &t).len(), COLUMNS.len());
        }
    }
}
