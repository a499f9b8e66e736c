//! `swirl.run`, `swirl.sweep` and `swirl.read_run`'s native halves: the
//! host's run driver and sweep with the host's CSV writers, so the text
//! is `timeseries.csv`'s and `runs.csv`'s byte for byte; the GIL is
//! released while they step.

use crate::error::fail;
use crate::scenario::{NativeScenario, assignment};
use pyo3::prelude::*;
use std::sync::atomic::AtomicBool;
use swirl_host::run::output::write_timeseries;
use swirl_host::run::{Hooks, Plan, RunError, Sample, Schedule, Simulation, build, drive, dump};
use swirl_host::sweep::grid::{Axis, Grid};
use swirl_host::sweep::runs::{Definition, observables, run_all};
use swirl_host::sweep::tables::runs_csv;

/// The driver's hooks of [`run_timeseries`]: every sample, kept.
struct Collect(Vec<Sample>);

impl Hooks for Collect {
    fn sample(&mut self, _sim: &dyn Simulation, sample: Sample) -> Result<(), RunError> {
        self.0.push(sample);
        Ok(())
    }
}

/// Runs the scenario as `swirl run` does (its seed, scalar, periods and
/// sampling) and returns `timeseries.csv`'s text and the final state
/// digest. The GIL is released for the whole run.
#[pyfunction]
pub fn run_timeseries(py: Python<'_>, scenario: &NativeScenario) -> PyResult<(String, u64)> {
    let s = &scenario.inner;
    let mut sim = build(s, s.run.seed, s.run.scalar).map_err(fail)?;
    let plan = Plan::new(s, sim.resolved().dt);
    let intruders = s.intruders.len();
    py.detach(move || {
        let mut hooks = Collect(Vec::new());
        drive(
            sim.as_mut(),
            &plan,
            Schedule::default(),
            &AtomicBool::new(false),
            &mut hooks,
        )
        .map_err(|e| e.to_string())?;
        let mut out = Vec::new();
        write_timeseries(&mut out, &hooks.0, intruders).map_err(|e| e.to_string())?;
        let text = String::from_utf8(out).map_err(|e| e.to_string())?;
        Ok::<_, String>((text, sim.state_digest()))
    })
    .map_err(fail)
}

/// One sweep axis from Python: a `START:STOP:STEP` string or a list of
/// values.
#[derive(FromPyObject)]
pub enum AxisValues<'py> {
    /// `START:STOP:STEP` (inclusive) or `V1,V2,...`, as `--grid` takes it.
    Spec(String),
    /// The values themselves.
    List(Vec<Bound<'py, PyAny>>),
}

/// Runs a sweep as `swirl sweep` does (every grid point times `seeds`
/// seeds from the scenario's, on `jobs` threads, 0: all cores) and
/// returns `runs.csv`'s text. The GIL is released while it runs.
#[pyfunction]
pub fn sweep_runs(
    py: Python<'_>,
    scenario: &NativeScenario,
    grid: Vec<(String, AxisValues<'_>)>,
    seeds: usize,
    jobs: usize,
) -> PyResult<String> {
    if seeds == 0 {
        return Err(fail("seeds: give at least 1"));
    }
    let mut axes = Vec::with_capacity(grid.len());
    for (key, values) in grid {
        let axis = match values {
            AxisValues::Spec(spec) => Axis::parse(&format!("{key}={spec}")).map_err(fail)?,
            AxisValues::List(list) => {
                let texts = list
                    .iter()
                    .map(|v| {
                        let a = assignment(&key, v)?;
                        Ok(a[key.len() + 1..].to_owned())
                    })
                    .collect::<PyResult<Vec<String>>>()?;
                if texts.is_empty() {
                    return Err(fail(format!("grid {key}: no values")));
                }
                Axis::of_texts(&key, &texts).map_err(fail)?
            }
        };
        axes.push(axis);
    }
    let def = Definition {
        scenario: scenario.inner.clone(),
        grid: Grid::new(axes).map_err(fail)?,
        seeds,
        fields: None,
    };
    let intruders = def.check().map_err(fail)?;
    let indices: Vec<usize> = (0..def.runs()).collect();
    py.detach(|| {
        let results = run_all(&def, &indices, jobs, false)?;
        runs_csv(&def, &results, &observables(intruders))
    })
    .map_err(fail)
}

/// The frames of a `trajectory.xyz` text: per frame its time and the
/// beads as `(species, x, y, radius, vx, vy)`.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn parse_trajectory(text: &str) -> PyResult<Vec<(f64, Vec<(char, f64, f64, f64, f64, f64)>)>> {
    let frames = dump::parse(text).map_err(|e| fail(format!("trajectory.xyz: {e}")))?;
    Ok(frames.into_iter().map(|f| (f.time, f.beads)).collect())
}
