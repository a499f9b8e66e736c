//! Driving a world through a run: how many steps, when to sample, and the
//! samples taken.

use crate::scenario::Scenario;
use crate::world::Simulation;
use swirl_kernel::{Observables, StepError};

/// Steps between progress callbacks, at most.
const CHUNK: u64 = 8192;

/// The step counts of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plan {
    /// Steps in the whole run, `round(periods T / dt)`, at least 1.
    pub total_steps: u64,
    /// Steps between samples, `sample_every T / dt`, at least 1 (not
    /// rounded: sample `i` is taken at step `round(i * sample_interval)`,
    /// so a run of whole sampling intervals ends on a regular sample).
    pub sample_interval: f64,
}

impl Plan {
    /// The plan for a scenario whose resolved time step is `dt`.
    pub fn new(scenario: &Scenario, dt: f64) -> Self {
        let steps = |periods: f64| periods * scenario.period() / dt;
        Self {
            total_steps: (steps(scenario.run.periods).round() as u64).max(1),
            sample_interval: steps(scenario.run.sample_every).max(1.0),
        }
    }

    /// The step of sample `i`: `round(i * sample_interval)`, capped at the
    /// last step.
    pub fn sample_step(&self, i: u64) -> u64 {
        ((i as f64 * self.sample_interval).round() as u64).min(self.total_steps)
    }

    /// Samples the run takes: at step 0, at every [`Plan::sample_step`]
    /// before the end, and at the last step.
    pub fn samples(&self) -> u64 {
        let mut i = 1;
        while self.sample_step(i) < self.total_steps {
            i += 1;
        }
        i + 1
    }
}

/// One sample of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The observables (their `time` is the sample time).
    pub obs: Observables,
    /// Each intruder's distance from the background CM.
    pub intruders: Vec<f64>,
}

impl Sample {
    fn take(sim: &dyn Simulation) -> Self {
        let obs = sim.observe();
        let intruders = sim.intruder_distances(&obs);
        Self { obs, intruders }
    }
}

/// A step failed: when, and why.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunFailure {
    /// Simulated time of the failed step.
    pub time: f64,
    /// The kernel's report.
    pub error: StepError,
}

impl std::fmt::Display for RunFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the run failed at t = {:.6}: {} (set dt or steps_per_contact, e.g. --set steps_per_contact=200)",
            self.time, self.error
        )
    }
}

impl std::error::Error for RunFailure {}

/// Runs `plan` on `sim`, sampling at step 0, every `plan.sample_steps` and
/// at the end; calls `progress(steps_done)` at least every 8192 steps.
pub fn run(
    sim: &mut dyn Simulation,
    plan: &Plan,
    mut progress: impl FnMut(u64),
) -> Result<Vec<Sample>, RunFailure> {
    let mut samples = Vec::with_capacity(usize::try_from(plan.samples()).unwrap_or(0));
    samples.push(Sample::take(sim));
    let (mut done, mut index) = (0, 1);
    let mut next_sample = plan.sample_step(index);
    while done < plan.total_steps {
        let stop = next_sample.min(done + CHUNK);
        sim.run_steps(stop - done).map_err(|error| RunFailure {
            time: sim.time(),
            error,
        })?;
        done = stop;
        if done == next_sample {
            samples.push(Sample::take(sim));
            index += 1;
            next_sample = plan.sample_step(index);
        }
        progress(done);
    }
    Ok(samples)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::ScalarKind;
    use crate::world::build;

    #[test]
    fn samples_at_the_planned_steps() {
        let s = Scenario::from_toml_str(
            "N = 20\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\nperiods = 0.01\nsample_every = 0.003\n",
        )
        .unwrap();
        let mut sim = build(&s, 1, ScalarKind::F32).unwrap();
        let plan = Plan::new(&s, sim.resolved().dt);
        let samples = run(sim.as_mut(), &plan, |_| {}).unwrap();
        assert_eq!(samples.len() as u64, plan.samples());
        assert_eq!(sim.steps(), plan.total_steps);
        let dt = sim.resolved().dt;
        let steps: Vec<u64> = samples
            .iter()
            .map(|x| (x.obs.time / dt).round() as u64)
            .collect();
        let expected: Vec<u64> = (0..samples.len() as u64)
            .map(|i| plan.sample_step(i))
            .collect();
        assert_eq!(steps, expected);
        assert_eq!(*steps.last().unwrap(), plan.total_steps);
        assert!(steps.windows(2).all(|w| w[1] > w[0]));
    }
}
