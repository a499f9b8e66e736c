//! The run loop: steps a world through a [`Plan`], takes the samples at
//! the planned steps and hands them to [`Hooks`], which also hear of
//! checkpoint steps and progress. Every run goes through [`drive`]: fresh
//! or resumed, with or without checkpoints.

use super::error::RunError;
use super::plan::Plan;
use super::world::Simulation;
use std::sync::atomic::{AtomicBool, Ordering};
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
    /// A sample of `sim`, in step order.
    fn sample(&mut self, sim: &dyn Simulation, sample: Sample) -> Result<(), RunError>;
    /// A trajectory frame is due (every [`Schedule::dump_every`] steps,
    /// from step 0), before that step's sample.
    fn frame(&mut self, _sim: &dyn Simulation) -> Result<(), RunError> {
        Ok(())
    }
    /// At every multiple of the checkpoint interval before the last step,
    /// after that step's sample; `next_sample` is the index of the next
    /// sample (`Plan::sample_step`).
    fn checkpoint(&mut self, _sim: &dyn Simulation, _next_sample: u64) -> Result<(), RunError> {
        Ok(())
    }
    /// `done` steps taken, at least every 8192 steps.
    fn progress(&mut self, _done: u64) {}
}

/// When [`drive`] samples, dumps and checkpoints.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Schedule {
    /// Index of the next sample to take: 0 for a fresh run (the sample at
    /// step 0 is taken first), a checkpoint's index when resuming.
    pub next_sample: u64,
    /// Steps between checkpoints, if any.
    pub checkpoint_every: Option<u64>,
    /// Steps between trajectory frames, if any (at least 1).
    pub dump_every: Option<u64>,
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// At the plan's last step; `last_sample` is the index of the sample
    /// taken there.
    Finished {
        /// Index of the last sample.
        last_sample: u64,
    },
    /// `stop` was raised; the run is at `sim.steps()` with `next_sample`
    /// to take next.
    Interrupted {
        /// Index of the next sample.
        next_sample: u64,
    },
}

/// Runs `sim` to `plan.total_steps` from its current step, on `schedule`
/// ([`Hooks::checkpoint`] never at the last step, so a checkpoint always
/// holds a state the run can go on from). Checks `stop` at least every
/// 8192 steps and returns [`Ended::Interrupted`] once it is raised.
pub fn drive(
    sim: &mut dyn Simulation,
    plan: &Plan,
    schedule: Schedule,
    stop: &AtomicBool,
    hooks: &mut impl Hooks,
) -> Result<Ended, RunError> {
    let Schedule {
        next_sample: mut index,
        checkpoint_every,
        dump_every,
    } = schedule;
    let every =
        |k: Option<u64>, done: u64| k.map_or(u64::MAX, |k| (done / k + 1).saturating_mul(k));
    if index == 0 {
        if dump_every.is_some() {
            hooks.frame(sim)?;
        }
        hooks.sample(sim, Sample::take(sim))?;
        index = 1;
    }
    let mut done = sim.steps();
    let mut next = plan.sample_step(index);
    if next < done.min(plan.total_steps) {
        return Err(RunError::Schedule {
            index,
            due: next,
            done,
        });
    }
    while done < plan.total_steps {
        if stop.load(Ordering::Relaxed) {
            return Ok(Ended::Interrupted { next_sample: index });
        }
        let stop = next
            .min(done + CHUNK)
            .min(every(checkpoint_every, done))
            .min(every(dump_every, done))
            .min(plan.total_steps);
        // A resumed run at its last sample's step re-takes that sample, but
        // its frame there is already in the trajectory the run continues.
        let moved = stop > done;
        sim.run_steps(stop - done).map_err(|error| RunFailure {
            time: sim.time(),
            error,
        })?;
        done = stop;
        if moved && dump_every.is_some_and(|k| done.is_multiple_of(k)) {
            hooks.frame(sim)?;
        }
        if done == next {
            hooks.sample(sim, Sample::take(sim))?;
            index += 1;
            next = plan.sample_step(index);
        }
        if checkpoint_every.is_some_and(|k| done.is_multiple_of(k)) && done < plan.total_steps {
            hooks.checkpoint(sim, index)?;
        }
        hooks.progress(done);
    }
    // A resumed run that was already at its end takes its last sample.
    if done == next && plan.sample_step(index.saturating_sub(1)) < done {
        hooks.sample(sim, Sample::take(sim))?;
        index += 1;
    }
    Ok(Ended::Finished {
        last_sample: index - 1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::world::build;
    use crate::scenario::{ScalarKind, Scenario};

    /// Keeps every sample.
    struct Collect(Vec<Sample>);

    impl Hooks for Collect {
        fn sample(&mut self, _sim: &dyn Simulation, sample: Sample) -> Result<(), RunError> {
            self.0.push(sample);
            Ok(())
        }
    }

    #[test]
    fn samples_at_the_planned_steps() {
        let s = Scenario::from_toml_str(
            "N = 20\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\nperiods = 0.01\nsample_every = 0.003\n",
        )
        .unwrap();
        let mut sim = build(&s, 1, ScalarKind::F32).unwrap();
        let plan = Plan::new(&s, sim.resolved().dt);
        let mut hooks = Collect(Vec::new());
        let ended = drive(
            sim.as_mut(),
            &plan,
            Schedule::default(),
            &AtomicBool::new(false),
            &mut hooks,
        )
        .unwrap();
        let samples = hooks.0;
        assert_eq!(
            ended,
            Ended::Finished {
                last_sample: samples.len() as u64 - 1
            }
        );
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
