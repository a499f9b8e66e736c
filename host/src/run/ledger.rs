//! `swirl run --ledger`: the scenario's world stepped with the kernel's
//! energy ledger ([`swirl_kernel::EnergyLedger`], `docs/physics.md` §4b),
//! the same steps to the bit, and `ledger.csv` beside `timeseries.csv`: a
//! row per sample with the ledger's totals since the start.
//!
//! The ledger steps the scenario's `world`: the pair list
//! ([`PairListWorld::step_with_ledger`]) or the plain world
//! ([`World::step_with_ledger`]), the same bits either way. `world =
//! "threads"` is stepped as `pairs` (the same bits again): the kernel's
//! threaded step has no ledger, whose split and accounting are serial
//! passes over every bead and contact that would stay on one core anyway.
//!
//! A resumed run continues without its ledger (the ledger is not part of
//! the checkpoint): `--ledger` is for fresh runs.

use super::driver::{Hooks, Sample};
use super::error::RunError;
use super::output::{TableError, csv_table, number};
use super::world::{Simulation, WorldSource, capacity_of, dispatch};
use crate::scenario::{ScalarKind, Scenario, ScenarioError, WorldKind};
use crate::units::{Column, Dim, UnitSystem, sidecar};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use swirl_kernel::{EnergyLedger, EnergyTotals, PairListWorld, Scalar, StepError, World};

/// The ledger file's name.
pub const LEDGER: &str = "ledger.csv";

/// The sidecar of `ledger.csv`.
pub(crate) const LEDGER_UNITS: &str = "ledger.units.json";

/// The columns of `ledger.csv`: name, dimension (energies in the
/// scenario's mass, length and time units: erg in CGS, J in SI) and
/// meaning. Works and energies are totals since the run started.
pub(crate) const COLUMNS: [(&str, Dim, &str); 15] = [
    ("time", Dim::Time, "simulated time"),
    ("steps", Dim::One, "steps accounted since the start"),
    (
        "w_drive",
        Dim::Energy,
        "work of the drive's body force m A w^2 u(t) in the plate frame: the injected work",
    ),
    (
        "w_elastic",
        Dim::Energy,
        "work of the contact springs k xi, bead-bead and wall",
    ),
    (
        "w_bead_dashpot",
        Dim::Energy,
        "work of the bead-bead dashpots (dissipated, <= 0)",
    ),
    (
        "w_wall_dashpot",
        Dim::Energy,
        "work of the wall's dashpot (dissipated, <= 0)",
    ),
    (
        "w_wall_friction",
        Dim::Energy,
        "work of the wall friction min(mu_k m |v_t|, mu_C |F_n|) (dissipated, <= 0)",
    ),
    (
        "w_bottom_friction",
        Dim::Energy,
        "work of the bottom friction -mu_b m v (dissipated, <= 0)",
    ),
    (
        "ke_plate",
        Dim::Energy,
        "kinetic energy sum m v^2 / 2 in the plate frame, now",
    ),
    ("ke_start", Dim::Energy, "that kinetic energy at the start"),
    (
        "u_elastic",
        Dim::Energy,
        "elastic energy sum k xi^2 / 2 of every contact, now",
    ),
    ("u_start", Dim::Energy, "that elastic energy at the start"),
    (
        "closing_error",
        Dim::Energy,
        "(ke_plate - ke_start) - sum of the works: zero in exact arithmetic",
    ),
    (
        "closing_bound",
        Dim::Energy,
        "bound on |closing_error| from the rounding of every kick (docs/physics.md 4b)",
    ),
    (
        "integrator_error",
        Dim::Energy,
        "w_elastic + (u_elastic - u_start): energy the integrator made in the springs, O(dt^2)",
    ),
];

/// The text of `ledger.units.json` for a scenario in `system`.
pub(crate) fn units_sidecar(system: UnitSystem) -> String {
    let columns: Vec<Column> = COLUMNS
        .iter()
        .map(|&(name, dim, meaning)| Column::new(name, dim, meaning))
        .collect();
    sidecar(LEDGER, system, &columns, |_| None)
}

/// The worlds that step with a ledger (`P`: the pair list's room).
enum LedgerWorld<S, const N: usize, const P: usize> {
    Plain(Box<World<S, N>>),
    Pairs(Box<PairListWorld<S, N, P>>),
}

/// A world stepped with its energy ledger.
struct Ledgered<S, const N: usize, const P: usize> {
    world: LedgerWorld<S, N, P>,
    ledger: Box<EnergyLedger<N>>,
}

impl<S: Scalar, const N: usize, const P: usize> Ledgered<S, N, P> {
    fn world(&self) -> &World<S, N> {
        match &self.world {
            LedgerWorld::Plain(w) => w,
            LedgerWorld::Pairs(w) => w.world(),
        }
    }
}

/// A full pair list is no failure: that step is complete, exact and
/// accounted (its forces from the cell list alone).
impl<S: Scalar + Send, const N: usize, const P: usize> Simulation for Ledgered<S, N, P> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        let ledger = &mut self.ledger;
        for _ in 0..steps {
            match &mut self.world {
                LedgerWorld::Plain(w) => w.step_with_ledger(ledger)?,
                LedgerWorld::Pairs(w) => match w.step_with_ledger(ledger) {
                    Ok(()) | Err(StepError::PairListFull { .. }) => {}
                    Err(e) => return Err(e),
                },
            }
        }
        Ok(())
    }
    fn energy(&self) -> Option<EnergyTotals> {
        Some(self.ledger.totals())
    }
    super::world::reads_through!(self => self.world());
}

/// The world a ledgered run of the world `kind` steps: `kind`, but
/// `threads` steps as `pairs` (the same bits; see the module docs).
pub(crate) const fn ledger_world(kind: WorldKind) -> WorldKind {
    match kind {
        WorldKind::Threads => WorldKind::Pairs,
        other => other,
    }
}

/// A new world with a ledger: a scenario placed from a seed.
struct PlaceLedgered<'a> {
    scenario: &'a Scenario,
    seed: u64,
}

impl WorldSource for PlaceLedgered<'_> {
    type Error = ScenarioError;
    #[inline(never)]
    fn make<S: Scalar + Send + Sync + 'static, const CAP: usize, const P: usize>(
        self,
    ) -> Result<Box<dyn Simulation>, ScenarioError> {
        let s = self.scenario;
        let world = match s.run.world {
            WorldKind::Plain => {
                LedgerWorld::Plain(super::world::build_world::<S, CAP>(s, self.seed)?)
            }
            WorldKind::Pairs | WorldKind::Threads => {
                // Set up in place: nothing the size of the world on the stack.
                let mut w = Box::new(PairListWorld::<S, CAP, P>::empty());
                w.world_mut()
                    .place_into(
                        &s.params(),
                        s.n_beads,
                        &s.intruder_placements(),
                        &mut super::world::placement_rng(self.seed),
                    )
                    .map_err(|e| s.kernel_error(e))?;
                LedgerWorld::Pairs(w)
            }
        };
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
pub(crate) fn row(time: f64, t: &EnergyTotals) -> Vec<String> {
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

/// `ledger.csv` could not be started.
#[derive(Debug, thiserror::Error)]
pub enum LedgerError {
    /// The file could not be created or written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: std::io::Error,
    },
    /// The header could not be formatted.
    #[error(transparent)]
    Table(#[from] TableError),
}

/// A write of `ledger.csv` during the run failed (named as the file, as
/// the run directory holds it).
fn write_failed(source: std::io::Error) -> RunError {
    RunError::Write {
        path: PathBuf::from(LEDGER),
        source,
    }
}

impl<'a, H: Hooks> WithLedger<'a, H> {
    /// `inner`, with `dir/ledger.units.json` written (the units of a
    /// scenario in `system`) and `dir/ledger.csv` started (its header line).
    pub fn open(inner: &'a mut H, dir: &Path, system: UnitSystem) -> Result<Self, LedgerError> {
        let units = dir.join(LEDGER_UNITS);
        super::atomic::write(&units, units_sidecar(system).as_bytes()).map_err(|source| {
            LedgerError::Write {
                path: units.clone(),
                source,
            }
        })?;
        let path = dir.join(LEDGER);
        let failed = |source| LedgerError::Write {
            path: path.clone(),
            source,
        };
        let mut out = BufWriter::new(File::create(&path).map_err(failed)?);
        let header = csv_table([COLUMNS.map(|(name, _, _)| name)])?;
        out.write_all(header.as_bytes()).map_err(failed)?;
        Ok(Self { inner, out })
    }

    /// Flushes `ledger.csv`.
    pub fn flush(&mut self) -> Result<(), RunError> {
        self.out.flush().map_err(write_failed)
    }
}

impl<H: Hooks> Hooks for WithLedger<'_, H> {
    fn sample(&mut self, sim: &dyn Simulation, sample: Sample) -> Result<(), RunError> {
        if let Some(t) = sim.energy() {
            let line = csv_table([row(sample.obs.time, &t)])
                .map_err(|e| write_failed(std::io::Error::other(e)))?;
            self.out.write_all(line.as_bytes()).map_err(write_failed)?;
        }
        self.inner.sample(sim, sample)
    }
    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), RunError> {
        self.inner.frame(sim)
    }
    fn checkpoint(&mut self, sim: &dyn Simulation, next_sample: u64) -> Result<(), RunError> {
        self.out.flush().map_err(write_failed)?;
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
            plain.run_steps(3000).unwrap();
            assert!(plain.energy().is_none());
            let mut totals = Vec::new();
            for world in [WorldKind::Pairs, WorldKind::Plain, WorldKind::Threads] {
                let mut s = s.clone();
                s.run.world = world;
                let mut with = build_ledgered(&s, 3, scalar).unwrap();
                with.run_steps(3000).unwrap();
                assert_eq!(
                    plain.state_digest(),
                    with.state_digest(),
                    "{scalar:?} {world:?}"
                );
                let t = with.energy().unwrap();
                assert_eq!(t.steps, 3000);
                assert!(t.closing_error.abs() <= t.closing_bound, "{t:?}");
                assert!(t.work[Channel::Drive as usize] != 0.0);
                assert_eq!(row(0.5, &t).len(), COLUMNS.len());
                totals.push(t);
            }
            // Every world keeps the same ledger, to the bit.
            assert!(totals.iter().all(|t| *t == totals[0]), "{scalar:?}");
        }
    }

    /// The sidecar names every column in order, with the scenario's units:
    /// erg for the works and energies in CGS, J in SI.
    #[test]
    fn the_sidecar_gives_every_column_its_unit_in_the_scenarios_system() {
        for (system, energy) in [(UnitSystem::Cgs, "erg"), (UnitSystem::Si, "J")] {
            let doc: serde_json::Value = serde_json::from_str(&units_sidecar(system)).unwrap();
            assert_eq!(doc["file"], LEDGER);
            assert_eq!(doc["unit_system"], system.name());
            let cols = doc["columns"].as_array().unwrap();
            let names: Vec<&str> = cols.iter().map(|c| c["name"].as_str().unwrap()).collect();
            assert_eq!(names, COLUMNS.map(|(n, _, _)| n));
            let units: Vec<&str> = cols.iter().map(|c| c["unit"].as_str().unwrap()).collect();
            assert_eq!(&units[..2], ["s", "1"]);
            assert!(units[2..].iter().all(|u| *u == energy), "{units:?}");
            assert!(
                cols.iter()
                    .all(|c| !c["meaning"].as_str().unwrap().is_empty())
            );
        }
    }
}
