//! The run loop: steps a world through a [`Plan`], takes the samples at
//! the planned steps and hands them to [`Hooks`], which also hear of
//! checkpoint steps and progress. Every run goes through [`drive`]: fresh
//! or resumed, with or without checkpoints.

use super::plan::Plan;
use super::world::Simulation;
use swirl_kernel::{Observables, StepError};

/// Steps between progress callbacks, at most.
const CHUNK: u64 = 8192;

/// One sample of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The observables (their `time` is the sample time).
    pub obs: Observables,
    /// Each intruder's distance from the background CM.
    pub intruders: Vec<f64>,
}

impl Sample {
    /// The sample of `sim`'s current state.
    pub fn take(sim: &dyn Simulation) -> Self {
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

/// What [`drive`] calls as the run goes. Errors stop the run and are
/// returned by [`drive`] as they are.
pub trait Hooks {
    /// A sample, in step order.
    fn sample(&mut self, sample: Sample) -> Result<(), String>;
    /// At every multiple of the checkpoint interval before the last step,
    /// after that step's sample; `next_sample` is the index of the next
    /// sample ([`Plan::sample_step`]).
    fn checkpoint(&mut self, _sim: &dyn Simulation, _next_sample: u64) -> Result<(), String> {
        Ok(())
    }
    /// `done` steps taken, at least every 8192 steps.
    fn progress(&mut self, _done: u64) {}
}

/// Runs `sim` to `plan.total_steps` from its current step. `next_sample`
/// is the index of the next sample to take: 0 for a fresh run (the sample
/// at step 0 is taken first), a checkpoint's index when resuming. With
/// `checkpoint_every = Some(k)`, [`Hooks::checkpoint`] is called at every
/// multiple of `k` steps before the end (never at the last step, so a
/// checkpoint always holds a state the run can go on from).
pub fn drive(
    sim: &mut dyn Simulation,
    plan: &Plan,
    next_sample: u64,
    checkpoint_every: Option<u64>,
    hooks: &mut impl Hooks,
) -> Result<(), String> {
    let mut index = next_sample;
    if index == 0 {
        hooks.sample(Sample::take(sim))?;
        index = 1;
    }
    let mut done = sim.steps();
    let mut next = plan.sample_step(index);
    let next_checkpoint =
        |done: u64| checkpoint_every.map_or(u64::MAX, |k| (done / k + 1).saturating_mul(k));
    while done < plan.total_steps {
        let stop = next
            .min(done + CHUNK)
            .min(next_checkpoint(done))
            .min(plan.total_steps);
        sim.run_steps(stop - done).map_err(|error| {
            RunFailure {
                time: sim.time(),
                error,
            }
            .to_string()
        })?;
        done = stop;
        if done == next {
            hooks.sample(Sample::take(sim))?;
            index += 1;
            next = plan.sample_step(index);
        }
        if checkpoint_every.is_some_and(|k| done.is_multiple_of(k)) && done < plan.total_steps {
            hooks.checkpoint(sim, index)?;
        }
        hooks.progress(done);
    }
    Ok(())
}

/// Hooks that keep every sample and pass progress to a closure.
pub struct Collect<F: FnMut(u64)> {
    /// The samples so far.
    pub samples: Vec<Sample>,
    progress: F,
}

impl<F: FnMut(u64)> Collect<F> {
    /// After `samples` (a resumed run's), reporting progress to `progress`.
    pub fn new(samples: Vec<Sample>, progress: F) -> Self {
        Self { samples, progress }
    }
}

impl<F: FnMut(u64)> Hooks for Collect<F> {
    fn sample(&mut self, sample: Sample) -> Result<(), String> {
        self.samples.push(sample);
        Ok(())
    }
    fn progress(&mut self, done: u64) {
        (self.progress)(done);
    }
}

/// A fresh run of `plan` on `sim` without checkpoints: every sample, in
/// order; `progress(steps_done)` at least every 8192 steps.
pub fn run(
    sim: &mut dyn Simulation,
    plan: &Plan,
    progress: impl FnMut(u64),
) -> Result<Vec<Sample>, String> {
    let mut hooks = Collect::new(Vec::new(), progress);
    drive(sim, plan, 0, None, &mut hooks)?;
    Ok(hooks.samples)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::world::build;
    use crate::scenario::{ScalarKind, Scenario};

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
