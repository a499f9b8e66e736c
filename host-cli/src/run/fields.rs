//! `swirl run --fields-every P [--fields-width C]`: the fields' set-up
//! checked before the run (a positive width, a grid that fits, at least
//! one sample in the averaging window), and the files written when it
//! finishes (`swirl_host::fields::write`).

use crate::args::RunArgs;
use crate::exit::CliError;
use std::path::Path;
use swirl_host::fields::plan::{Plan, Request};
use swirl_host::fields::sampled::Sampled;
use swirl_host::fields::write::WriteError;
use swirl_host::fields::{self, Fields};
use swirl_host::run::{Plan as RunPlan, Simulation};
use swirl_host::scenario::Scenario;

/// The fields `args` ask for (`None` without `--fields-every`).
pub(super) fn plan(
    args: &RunArgs,
    s: &Scenario,
    dt: f64,
    plan: &RunPlan,
) -> Result<Option<Plan>, CliError> {
    let Some(interval) = args.fields_every else {
        return Ok(None);
    };
    let request = Request {
        every: interval.into(),
        width: args.fields_width,
    };
    request
        .plan(s, dt, plan.total_steps)
        .map(Some)
        .map_err(CliError::bad_input)
}

/// `step(sim)`, with `sim` sampled into the fields of `plan` if any; what
/// `step` returns and the fields taken.
pub(super) fn stepped<T, E>(
    sim: &mut dyn Simulation,
    plan: Option<&Plan>,
    step: impl FnOnce(&mut dyn Simulation) -> Result<T, E>,
) -> Result<(T, Option<Fields>), E> {
    let Some(f) = plan else {
        return step(sim).map(|e| (e, None));
    };
    let mut sampled = Sampled::new(sim, f.empty.clone(), f.every, f.from);
    step(&mut sampled).map(|e| (e, Some(sampled.fields)))
}

/// Writes `dir/fields/` from the fields `taken` under `plan`, if any;
/// returns the files written, relative to `dir`.
pub(super) fn write(
    plan: Option<&Plan>,
    taken: Option<Fields>,
    dir: &Path,
    s: &Scenario,
) -> Result<Vec<String>, WriteError> {
    match (plan, taken) {
        (Some(p), Some(f)) => fields::write::write(dir, &f, s.units, p.sampling),
        _ => Ok(Vec::new()),
    }
}
