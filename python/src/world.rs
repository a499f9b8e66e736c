//! `swirl.World`'s native half: a host [`Simulation`] (the same world and
//! dispatch as `swirl run`) or the kernel's golden scene, stepped with the
//! GIL released; bead arrays as little-endian `f64` bytes; checkpoints in
//! the CLI's `checkpoint.bin` format.

use crate::error::fail;
use crate::scenario::{NativeScenario, Origin};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::Path;
use std::sync::{Mutex, MutexGuard};
use swirl_host::run::checkpoint::{self, Checkpoint};
use swirl_host::run::{Plan, RunFailure, Simulation, build, world};
use swirl_host::scenario::Scenario;
use swirl_kernel::{Scalar, golden};

/// Steps stepped per release of the GIL: between two such chunks a
/// `KeyboardInterrupt` is noticed (at ~20 ns per bead-step, 65 536 steps
/// of 400 beads take about half a second).
const CHUNK: u64 = 1 << 16;

/// A world and the scenario it came from (none for the golden scene).
#[pyclass(module = "swirl._swirl")]
pub struct NativeWorld {
    /// Behind a mutex only to make the class `Sync` (pyo3 requires it):
    /// Python's borrow checking already keeps access exclusive, so it is
    /// never contended.
    sim: Mutex<Box<dyn Simulation>>,
    scenario: Option<NativeScenario>,
}

/// The golden scene in scalar `S`, as a boxed simulation.
fn golden_scene<S: Scalar + Send + 'static>() -> PyResult<Box<dyn Simulation>> {
    let w = golden::scene::<S>().map_err(fail)?;
    Ok(Box::new(w))
}

/// A little-endian `f64` byte string of `values`.
fn f64_bytes<'py>(py: Python<'py>, values: impl Iterator<Item = f64>) -> Bound<'py, PyBytes> {
    let bytes: Vec<u8> = values.flat_map(f64::to_le_bytes).collect();
    PyBytes::new(py, &bytes)
}

/// The index of the first sample at or after `steps` on the sampling grid
/// of `plan`, `round(i * sample_interval) >= steps` (what the CLI's
/// checkpoints hold as `next_sample`, not capped at the run's end, so that
/// a world stepped past its scenario's length continues with more
/// `--periods`): a run from it samples the state at `steps` if a sample
/// falls there.
fn next_sample(plan: &Plan, steps: u64) -> u64 {
    let at = |i: u64| (i as f64 * plan.sample_interval).round();
    let guess = ((steps as f64 / plan.sample_interval).floor() as u64).saturating_sub(1);
    (guess..).find(|&i| at(i) >= steps as f64).unwrap_or(guess)
}

impl NativeWorld {
    fn new_world(sim: Box<dyn Simulation>, scenario: Option<NativeScenario>) -> Self {
        Self {
            sim: Mutex::new(sim),
            scenario,
        }
    }

    /// The simulation (a poisoned lock, after a panic, still holds it).
    fn sim(&self) -> MutexGuard<'_, Box<dyn Simulation>> {
        self.sim.lock().unwrap_or_else(|p| p.into_inner())
    }

    fn scenario(&self) -> PyResult<&NativeScenario> {
        self.scenario
            .as_ref()
            .ok_or_else(|| fail("the golden scene has no scenario to save with"))
    }
}

#[pymethods]
impl NativeWorld {
    /// The scenario's world, placed from its `seed` in its `scalar`: the
    /// world `swirl run` builds for the same scenario.
    #[new]
    fn new(scenario: &NativeScenario) -> PyResult<Self> {
        let s = &scenario.inner;
        let sim = build(s, s.run.seed, s.run.scalar).map_err(fail)?;
        Ok(Self::new_world(sim, Some(scenario.clone())))
    }

    /// The kernel's golden scene (`swirl_kernel::golden`) before its first
    /// step, in scalar `f32`, `f64`, `I16F48` (`fixed`) or `I32F32`.
    #[staticmethod]
    fn golden(scalar: &str) -> PyResult<Self> {
        let sim = match scalar {
            "f32" => golden_scene::<f32>()?,
            "f64" => golden_scene::<f64>()?,
            "fixed" | "I16F48" => golden_scene::<swirl_kernel::Q16_48>()?,
            "I32F32" => golden_scene::<swirl_kernel::Q32_32>()?,
            other => {
                return Err(fail(format!(
                    "scalar `{other}`: expected f32, f64, fixed (I16F48) or I32F32"
                )));
            }
        };
        Ok(Self::new_world(sim, None))
    }

    /// Steps `n` times with the GIL released; stops at the first step
    /// error (raised as `SwirlError`, the world left at the failing step)
    /// or on a signal such as Ctrl-C (raised as `KeyboardInterrupt`).
    fn step(&mut self, py: Python<'_>, n: u64) -> PyResult<()> {
        let mut left = n;
        while left > 0 {
            let chunk = left.min(CHUNK);
            let sim = self.sim.get_mut().unwrap_or_else(|p| p.into_inner());
            py.detach(|| sim.run_steps(chunk)).map_err(|error| {
                fail(RunFailure {
                    time: sim.time(),
                    error,
                })
            })?;
            left -= chunk;
            if left > 0 {
                py.check_signals()?;
            }
        }
        Ok(())
    }

    /// Steps taken.
    #[getter]
    fn steps(&self) -> u64 {
        self.sim().steps()
    }

    /// Simulated time (scenario time unit, s for the presets).
    #[getter]
    fn time(&self) -> f64 {
        self.sim().time()
    }

    /// The time step `dt` (time unit).
    #[getter]
    fn dt(&self) -> f64 {
        self.sim().resolved().dt
    }

    /// The contact stiffness `k` (mass / time²).
    #[getter]
    fn stiffness(&self) -> f64 {
        self.sim().resolved().stiffness
    }

    /// Beads, intruders included.
    fn __len__(&self) -> usize {
        self.sim().len()
    }

    /// The world's const capacity.
    #[getter]
    fn capacity(&self) -> usize {
        self.sim().capacity()
    }

    /// The kernel scalar's name (`f32`, `f64`, `I16F48`, `I32F32`).
    #[getter]
    fn scalar_name(&self) -> &'static str {
        self.sim().scalar_name()
    }

    /// The FNV-1a digest of the state.
    fn state_digest(&self) -> u64 {
        self.sim().state_digest()
    }

    /// The scenario (none for the golden scene).
    #[getter]
    fn get_scenario(&self) -> Option<NativeScenario> {
        self.scenario.clone()
    }

    /// The beads in physical units, as little-endian `f64` bytes:
    /// positions (x, y per bead), velocities (vx, vy), radii, masses, and
    /// one byte per bead, 1 for an intruder.
    #[allow(clippy::type_complexity)]
    fn beads<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyBytes>,
        Bound<'py, PyBytes>,
        Bound<'py, PyBytes>,
        Bound<'py, PyBytes>,
        Bound<'py, PyBytes>,
    ) {
        let sim = self.sim();
        let beads: Vec<_> = (0..sim.len()).filter_map(|i| sim.bead(i)).collect();
        let flags: Vec<u8> = beads.iter().map(|b| u8::from(b.intruder)).collect();
        (
            f64_bytes(py, beads.iter().flat_map(|b| b.position)),
            f64_bytes(py, beads.iter().flat_map(|b| b.velocity)),
            f64_bytes(py, beads.iter().map(|b| b.radius)),
            f64_bytes(py, beads.iter().map(|b| b.mass)),
            PyBytes::new(py, &flags),
        )
    }

    /// The observables, in the order of `timeseries.csv`'s columns: time,
    /// cm_x, cm_y, r_cm, theta_deg, w_s, e_cm, v_r, kinetic_energy, then
    /// each intruder's distance from the background CM; and the CM
    /// velocity (vx, vy).
    fn observe(&self) -> (Vec<f64>, [f64; 2]) {
        let s = swirl_host::run::Sample::take(self.sim().as_ref());
        let mut row = swirl_host::run::output::observable_row(&s.obs).to_vec();
        row.push(s.obs.kinetic_energy);
        row.extend(s.intruders);
        (row, s.obs.cm_velocity)
    }

    /// The CLI's checkpoint file of this world, written atomically to
    /// `path`: `swirl run --from-checkpoint PATH` continues it in a new run
    /// directory.
    fn save(&self, py: Python<'_>, path: &str) -> PyResult<()> {
        let s = self.scenario()?;
        let sim = self.sim();
        let plan = Plan::new(&s.inner, sim.resolved().dt);
        let Origin {
            label,
            preset,
            file,
        } = s.origin.clone();
        let c = Checkpoint {
            label,
            preset,
            file,
            scenario: s.inner.to_toml(),
            run_id: String::new(),
            next_sample: next_sample(&plan, sim.steps()),
            timeseries_len: 0,
            trajectory_len: 0,
            dump_every: 0,
            checkpoint_every: 0,
            timeseries_digest: None,
            trajectory_digest: None,
            wall_time_s: 0.0,
            first_sample: 0,
            // Python's stepping is not timed: a run from this file times
            // its own steps only.
            timed_from_step: Some(sim.steps()),
            state: sim.write_state().map_err(fail)?,
        };
        let p = Path::new(path);
        py.detach(|| c.save(p))
            .map_err(|e| fail(format!("cannot write checkpoint {path}: {e}")))
    }

    /// The world of a checkpoint file (or of a run directory's
    /// `checkpoint.bin`), with its scenario.
    #[staticmethod]
    fn load(path: &str) -> PyResult<Self> {
        let file = checkpoint::path_for(Path::new(path));
        let c = Checkpoint::load(&file).map_err(fail)?;
        let inner: Scenario = c.scenario().map_err(fail)?;
        let sim = world::restore(&inner, &c.state)
            .map_err(|e| fail(format!("checkpoint {}: {e}", file.display())))?;
        Ok(Self::new_world(
            sim,
            Some(NativeScenario {
                inner,
                origin: Origin {
                    label: c.label,
                    preset: c.preset,
                    file: c.file,
                },
            }),
        ))
    }
}
