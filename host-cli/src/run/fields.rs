//! `swirl run --fields-every P [--fields-width C]`: the fields' set-up
//! checked before the run (a positive width, a grid that fits, at least
//! one sample in the averaging window), and the files written when it
//! finishes (`swirl_host::fields::write`).

use crate::args::RunArgs;
use crate::exit::CliError;
use std::path::Path;
use swirl_host::fields::sampled::{Sampled, samples_between};
use swirl_host::fields::write::{Sampling, WriteError};
use swirl_host::fields::{self, Fields, Spec};
use swirl_host::run::{Plan, Simulation};
use swirl_host::scenario::Scenario;
use swirl_host::text::short;

/// The fields a run takes: empty sums, and when to add to them.
pub(super) struct FieldsPlan {
    /// Empty sums of the run's set-up.
    pub(super) empty: Fields,
    /// Steps between samples.
    pub(super) every: u64,
    /// The first step of the averaging window.
    pub(super) from: u64,
    sampling: Sampling,
}

/// The fields `args` ask for (`None` without `--fields-every`).
pub(super) fn plan(
    args: &RunArgs,
    s: &Scenario,
    dt: f64,
    plan: &Plan,
) -> Result<Option<FieldsPlan>, CliError> {
    let Some(interval) = args.fields_every else {
        return Ok(None);
    };
    let spec = Spec {
        width: args
            .fields_width
            .unwrap_or_else(|| Spec::default_width(s.bead_radius)),
        plate_radius: s.plate_radius,
    };
    let empty = Fields::new(spec).map_err(|e| CliError::bad_input(e.to_string()))?;
    let every = interval.steps(s.period(), dt);
    let from_time = s.average_from();
    let from = ((from_time / dt) * (1.0 - 1e-12)).ceil().max(0.0) as u64;
    if samples_between(from, plan.total_steps, every) == 0 {
        return Err(CliError::bad_input(format!(
            "--fields-every: a sample every {every} steps ({} periods) takes none in the averaging window (from t = {} to {}); give a shorter interval or an earlier --average-from",
            short(every as f64 * dt / s.period()),
            short(from_time),
            short(plan.total_steps as f64 * dt)
        )));
    }
    Ok(Some(FieldsPlan {
        empty,
        every,
        from,
        sampling: Sampling {
            every_steps: every,
            dt,
            period: s.period(),
            from: from_time,
        },
    }))
}

/// `step(sim)`, with `sim` sampled into the fields of `plan` if any; what
/// `step` returns and the fields taken.
pub(super) fn stepped<T, E>(
    sim: &mut dyn Simulation,
    plan: Option<&FieldsPlan>,
    step: impl FnOnce(&mut dyn Simulation) -> Result<T, E>,
) -> Result<(T, Option<Fields>), E> {
    let Some(f) = plan else {
        return step(sim).map(|e| (e, None));
    };
    let mut sampled = Sampled::new(sim, f.empty.clone(), f.every, f.from);
    step(&mut sampled).map(|e| (e, Some(sampled.fields)))
}

/// Writes `dir/fields/` from the fields `taken` under `plan`, if any.
pub(super) fn write(
    plan: Option<&FieldsPlan>,
    taken: Option<Fields>,
    dir: &Path,
    s: &Scenario,
) -> Result<(), WriteError> {
    match (plan, taken) {
        (Some(p), Some(f)) => fields::write::write(dir, &f, s.units, p.sampling).map(|_| ()),
        _ => Ok(()),
    }
}
