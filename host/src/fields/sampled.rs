//! A world that adds a field sample every `every` steps as it steps: at
//! each multiple of `every` from `from` on (the averaging window), the
//! beads and the background CM go to [`Fields::add`]. Stepping is the
//! inner world's, to the bit; the driver, the ledger and the recorder see
//! the inner world through it.

use super::Fields;
use crate::run::{Simulation, StateError};
use swirl_kernel::{BeadState, EnergyTotals, Observables, Resolved, StepError};

/// `inner`, sampled into `fields`.
pub struct Sampled<'a> {
    inner: &'a mut dyn Simulation,
    /// The sums so far.
    pub fields: Fields,
    every: u64,
    from: u64,
    beads: Vec<BeadState>,
}

impl<'a> Sampled<'a> {
    /// `inner` sampled every `every` steps (at least 1) at steps `>=
    /// from`; takes the current state's sample if it is one of those.
    pub fn new(inner: &'a mut dyn Simulation, fields: Fields, every: u64, from: u64) -> Self {
        let mut s = Self {
            inner,
            fields,
            every: every.max(1),
            from,
            beads: Vec::new(),
        };
        s.take_if_due();
        s
    }

    fn take_if_due(&mut self) {
        let step = self.inner.steps();
        if step < self.from || !step.is_multiple_of(self.every) {
            return;
        }
        self.beads.clear();
        self.beads
            .extend((0..self.inner.len()).filter_map(|i| self.inner.bead(i)));
        let cm = self.inner.observe().cm;
        self.fields.add(&self.beads, cm);
    }
}

/// The samples a run from step 0 to `total` takes, every `every` steps at
/// steps `>= from`.
pub(crate) fn samples_between(from: u64, total: u64, every: u64) -> u64 {
    let every = every.max(1);
    let first = from.div_ceil(every);
    (total / every + 1).saturating_sub(first)
}

impl Simulation for Sampled<'_> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        let target = self.inner.steps() + steps;
        while self.inner.steps() < target {
            let at = self.inner.steps();
            let next = (at / self.every + 1).saturating_mul(self.every);
            self.inner.run_steps(next.min(target) - at)?;
            self.take_if_due();
        }
        Ok(())
    }
    fn observe(&self) -> Observables {
        self.inner.observe()
    }
    fn intruder_distances(&self, obs: &Observables) -> Vec<f64> {
        self.inner.intruder_distances(obs)
    }
    fn resolved(&self) -> Resolved {
        self.inner.resolved()
    }
    fn steps(&self) -> u64 {
        self.inner.steps()
    }
    fn time(&self) -> f64 {
        self.inner.time()
    }
    fn len(&self) -> usize {
        self.inner.len()
    }
    fn capacity(&self) -> usize {
        self.inner.capacity()
    }
    fn scalar_name(&self) -> &'static str {
        self.inner.scalar_name()
    }
    fn state_digest(&self) -> u64 {
        self.inner.state_digest()
    }
    fn bead(&self, i: usize) -> Option<BeadState> {
        self.inner.bead(i)
    }
    fn write_state(&self) -> Result<Vec<u8>, StateError> {
        self.inner.write_state()
    }
    fn energy(&self) -> Option<EnergyTotals> {
        self.inner.energy()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fields::Spec;
    use crate::run::build;
    use crate::scenario::{ScalarKind, Scenario};

    #[test]
    fn samples_on_the_multiples_in_the_window_and_steps_the_same() {
        let s = Scenario::from_toml_str("N = 30\nd = 0.3\nm = 0.39\nR = 3.0\nA = 1.5\nw = 7.54\n")
            .unwrap();
        let mut plain = build(&s, 2, ScalarKind::F32).unwrap();
        let mut inner = build(&s, 2, ScalarKind::F32).unwrap();
        let spec = Spec {
            width: 1.2,
            plate_radius: 3.0,
        };
        let mut sampled = Sampled::new(inner.as_mut(), Fields::new(spec).unwrap(), 100, 250);
        for chunk in [7, 300, 93, 401] {
            sampled.run_steps(chunk).unwrap();
            plain.run_steps(chunk).unwrap();
        }
        // Steps 300, 400, ..., 800 of 0..=801.
        assert_eq!(sampled.fields.samples, 6);
        assert_eq!(samples_between(250, 801, 100), 6);
        assert_eq!(samples_between(0, 800, 100), 9);
        assert_eq!(samples_between(900, 800, 100), 0);
        assert_eq!(sampled.state_digest(), plain.state_digest());
        assert_eq!(sampled.steps(), 801);
    }
}
