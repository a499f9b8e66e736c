//! The step counts of a run: its length and when it samples.

use crate::scenario::Scenario;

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
    pub(crate) fn sample_step(&self, i: u64) -> u64 {
        ((i as f64 * self.sample_interval).round() as u64).min(self.total_steps)
    }
}
