//! The energy ledger of a [`PairListWorld`]: its step, with the forces
//! and their split both taken through the pair list.

use super::EnergyLedger;
use crate::{PairListWorld, Scalar, StepError};

impl<S: Scalar, const N: usize, const P: usize> PairListWorld<S, N, P> {
    /// [`step`](Self::step) with the energy ledger kept: the same step, to
    /// the bit (so the same as [`World::step_with_ledger`](crate::World::step_with_ledger),
    /// state and ledger alike), and the same errors, after which the step
    /// is accounted too. [`StepError::PairListFull`] leaves a complete,
    /// exact and accounted step, as `step` does.
    ///
    /// ```
    /// use swirl_kernel::{Bead, EnergyLedger, PairListWorld, Params, World};
    /// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(6.5, 0.0)).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0).moving(30.0, 0.0)).unwrap();
    /// let (mut plain, mut listed) = (w.clone(), PairListWorld::<f64, 8, 32>::new(w));
    /// let (mut a, mut b) = (EnergyLedger::<8>::new(), EnergyLedger::<8>::new());
    /// for _ in 0..2_000 {
    ///     plain.step_with_ledger(&mut a).unwrap();
    ///     listed.step_with_ledger(&mut b).unwrap();
    /// }
    /// assert_eq!(listed.state_digest(), plain.state_digest());
    /// assert_eq!(a.totals(), b.totals());
    /// ```
    pub fn step_with_ledger(&mut self, ledger: &mut EnergyLedger<N>) -> Result<(), StepError> {
        let (world, list) = self.parts();
        let mut full = false;
        let stepped = world.step_accounted(ledger, |w, out| {
            let through = list.add_forces(w, &mut full);
            (through, w.split_forces(out, list.slots().as_ref()))
        });
        match stepped {
            Ok(()) if full => Err(StepError::PairListFull { capacity: P }),
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::golden::{self, CAPACITY, STEPS};
    use crate::{Bead, Params, World};

    /// The golden scene, in every scalar: the listed ledger step gives the
    /// committed digest, the plain ledger step's state and totals at every
    /// step, and a ledger that closes.
    fn golden_ledger<S: Scalar>() {
        let mut plain = golden::scene::<S>().unwrap();
        let mut listed = PairListWorld::<S, CAPACITY, { 4 * CAPACITY }>::new(plain.clone());
        let (mut a, mut b) = (EnergyLedger::new(), EnergyLedger::new());
        for step in 0..STEPS {
            plain.step_with_ledger(&mut a).unwrap();
            listed.step_with_ledger(&mut b).unwrap();
            assert_eq!(
                listed.state_digest(),
                plain.state_digest(),
                "{} {step}",
                S::NAME
            );
            assert_eq!(a.totals(), b.totals(), "{} {step}", S::NAME);
        }
        assert_eq!(Some(listed.state_digest()), golden::expected(S::NAME));
        let t = b.totals();
        assert!(
            t.closing_error.abs() <= t.closing_bound,
            "{} {t:?}",
            S::NAME
        );
        assert!(listed.pairs() > CAPACITY / 8, "{} pairs", listed.pairs());
    }

    #[test]
    fn golden_scene_matches_the_plain_ledger_every_step() {
        golden_ledger::<f32>();
        golden_ledger::<f64>();
        #[cfg(feature = "fixed")]
        golden_ledger::<crate::Q16_48>();
    }

    /// The default scene's 375 beads at 71 % cover with an intruder and
    /// bottom friction: the listed ledger step against the plain step
    /// (state) and the plain ledger step (state and totals), step by step,
    /// from a world whose forces are already current (the ledger's first
    /// step only records).
    #[test]
    fn dense_plate_matches_plain_steps_and_the_plain_ledger() {
        let mut bare = crate::world::tests::dense_plate::<f32>(11);
        bare.step().unwrap();
        let mut plain = bare.clone();
        let mut listed = PairListWorld::<f32, 376, 1600>::new(bare.clone());
        let (mut a, mut b) = (EnergyLedger::new(), EnergyLedger::new());
        for step in 0..2000 {
            bare.step().unwrap();
            plain.step_with_ledger(&mut a).unwrap();
            listed.step_with_ledger(&mut b).unwrap();
            let d = bare.state_digest();
            assert_eq!(
                (plain.state_digest(), listed.state_digest()),
                (d, d),
                "step {step}"
            );
            assert_eq!(a.totals(), b.totals(), "step {step}");
        }
        assert_eq!(b.totals().steps, 1999);
        // The list is in use (338 pairs at the end).
        assert!(listed.pairs() > 375 / 4, "{} pairs", listed.pairs());
    }

    #[test]
    fn a_full_list_is_an_error_and_the_step_is_accounted_exactly() {
        let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
        for k in 0..4 {
            // 2.03 d apart: within the skin of touching.
            w.add_bead(Bead::background(2.03 * k as f64 * 0.3, 0.0).moving(1.0, 0.0))
                .unwrap();
        }
        let mut plain = w.clone();
        let mut listed = PairListWorld::<f64, 8, 2>::new(w);
        let (mut a, mut b) = (EnergyLedger::new(), EnergyLedger::new());
        for _ in 0..3 {
            let full = listed.step_with_ledger(&mut b);
            assert_eq!(full, Err(StepError::PairListFull { capacity: 2 }));
            plain.step_with_ledger(&mut a).unwrap();
            assert_eq!(listed.state_digest(), plain.state_digest());
            assert_eq!(a.totals(), b.totals());
        }
        assert_eq!((listed.pairs(), b.totals().steps), (0, 3));
    }
}
