//! The step: velocity Verlet over every bead, the forces between its two
//! half kicks, and the checks after it.

use super::{World, kick};
use crate::{Scalar, StepError, Vec2};

impl<S: Scalar, const N: usize> World<S, N> {
    /// Evaluates every force at the current positions and velocities into
    /// `force`: the contact forces, then the bottom friction (`bottom.rs`;
    /// skipped when `mu_b = 0`). Returns a bead of a contact that overlaps
    /// by more than the smaller radius, if any.
    pub(super) fn compute_forces(&mut self) -> Option<usize> {
        clear(self.force.get_mut(..self.len).unwrap_or(&mut []));
        self.add_forces()
    }

    /// [`compute_forces`](Self::compute_forces) into a `force` already
    /// zero (as the first half kick leaves it).
    fn add_forces(&mut self) -> Option<usize> {
        let (contacts, force) = self.contacts();
        let through = contacts.for_each(|i, partner, f| add_contact(force, i, partner, f));
        self.add_bottom_friction();
        self.forces_current = true;
        through
    }

    /// Adds the bottom friction to the contact forces (nothing when it is
    /// off): the last part of every force evaluation.
    #[inline]
    pub(super) fn add_bottom_friction(&mut self) {
        let n = self.len;
        self.bottom.add_to(
            self.force.get_mut(..n).unwrap_or(&mut []),
            self.vel.get(..n).unwrap_or(&[]),
            self.species.get(..n).unwrap_or(&[]),
        );
    }

    /// Advances the world by one time step (velocity Verlet: half kick,
    /// drift, new forces, half kick; each kick adds `(F / m + g) / 2`, `F`
    /// the contact forces and the bottom friction).
    ///
    /// Errors, after the step is complete: [`StepError::NonFinite`] if any
    /// position or velocity is no longer finite, [`StepError::Runaway`] if a
    /// bead moved more than [`RUNAWAY_DISPLACEMENT`](crate::RUNAWAY_DISPLACEMENT) `d` in the step,
    /// [`StepError::Overlap`] if a contact overlaps by more than the smaller
    /// radius of its two bodies (a bead's centre crossed into its partner).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, StepError, World};
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
    /// assert_eq!(w.step(), Ok(()));
    /// // Far too fast for the time step: the step says so, no panic.
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0).moving(1e6, 0.0)).unwrap();
    /// assert_eq!(w.step(), Err(StepError::Runaway { bead: 0 }));
    /// ```
    pub fn step(&mut self) -> Result<(), StepError> {
        self.step_with(Self::add_forces)
    }

    /// [`step`](Self::step) with the forces evaluated by `forces`, which
    /// must add to a `force` of zeros what
    /// [`compute_forces`](Self::compute_forces) leaves there, to the bit,
    /// and return the same bead.
    #[inline]
    pub(super) fn step_with(
        &mut self,
        mut forces: impl FnMut(&mut Self) -> Option<usize>,
    ) -> Result<(), StepError> {
        let n = self.len;
        if !self.forces_current {
            clear(self.force.get_mut(..n).unwrap_or(&mut []));
            let _ = forces(self);
        }
        // Leaves every force zero for `forces` to add into.
        let fastest = kick::kick_and_drift(
            self.pos.get_mut(..n).unwrap_or(&mut []),
            self.vel.get_mut(..n).unwrap_or(&mut []),
            self.force.get_mut(..n).unwrap_or(&mut []),
            self.species.get(..n).unwrap_or(&[]),
            &self.inv_mass,
            self.drive.acceleration(),
        );
        #[cfg(feature = "fault-injection")]
        self.fault_drift();
        // NaN is dropped by `max` there; the step reports it below anyway.
        self.drift += fastest + self.drift_rounding;
        self.drive.advance();
        self.steps += 1;
        let through = forces(self);
        let limit = self.runaway;
        // NaN fails every comparison: this catches non-finite values too.
        let all_bounded = kick::kick_within(
            self.vel.get_mut(..n).unwrap_or(&mut []),
            self.force.get(..n).unwrap_or(&[]),
            self.species.get(..n).unwrap_or(&[]),
            &self.inv_mass,
            self.drive.acceleration(),
            limit,
        );
        self.verdict(through, all_bounded)
    }

    /// The result of a step whose forces found `through` (a bead that
    /// crossed into its partner) and whose second kick left every velocity
    /// component within the runaway bound if `all_bounded`.
    pub(super) fn verdict(
        &self,
        through: Option<usize>,
        all_bounded: bool,
    ) -> Result<(), StepError> {
        let limit = self.runaway;
        let bounded = |v: Vec2<S>| v.x.within(limit) & v.y.within(limit);
        let bad = if all_bounded {
            None
        } else {
            (0..self.len).find(|&i| self.velocity(i).is_none_or(|v| !bounded(v)))
        };
        match bad {
            None => through.map_or(Ok(()), |bead| Err(StepError::Overlap { bead })),
            Some(bead) => {
                let finite = self.position(bead).is_some_and(|p| p.is_finite())
                    && self.velocity(bead).is_some_and(|v| v.is_finite());
                Err(if finite {
                    StepError::Runaway { bead }
                } else {
                    StepError::NonFinite { bead }
                })
            }
        }
    }

    /// Runs `steps` steps, stopping at the first error.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
    /// w.run(100).unwrap();
    /// assert_eq!(w.steps(), 100);
    /// ```
    pub fn run(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            self.step()?;
        }
        Ok(())
    }
}

/// Sets every force to zero.
#[inline]
pub(super) fn clear<S: Scalar>(force: &mut [Vec2<S>]) {
    for f in force.iter_mut() {
        *f = Vec2::ZERO;
    }
}

/// Adds contact force `f` to slot `i` and, for a bead-bead contact, its
/// negation to slot `partner`.
#[inline(always)]
pub(super) fn add_contact<S: Scalar>(
    force: &mut [Vec2<S>],
    i: usize,
    partner: Option<usize>,
    f: Vec2<S>,
) {
    if let Some(fi) = force.get_mut(i) {
        *fi += f;
    }
    if let Some(fj) = partner.and_then(|j| force.get_mut(j)) {
        *fj -= f;
    }
}
