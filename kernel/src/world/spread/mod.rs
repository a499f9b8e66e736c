//! One world on every core: a world whose step cuts its work into jobs
//! that a host may run on several threads ([`Spread`]), with the bits of
//! [`World::step`] for any number of threads.
//!
//! How the bits stay the same: the pair list is the one
//! [`PairListWorld`](super::PairListWorld) filters from the cell list's
//! sweep, in the sweep's order, which lists the background pairs by first
//! slot. One phase evaluates the force of every listed pair once, each job
//! the background pairs of a stretch of slots (one stretch on one thread,
//! two per thread else; [`Spread::threads`]) plus one job for the pairs
//! with a bead of another species. A bead whose pairs all lie in the job
//! that owns its slot gets them added straight in, in list order; a bead
//! with a pair in another job (*shared*) has its pairs' forces kept in
//! their slots, and then sums them from an index of the list, in list
//! order. Either way `+f` as bead `i` and `-f` as bead `j`, exactly as the
//! world's `add_contact` accumulates them; then its wall force, then its
//! bottom friction, and its second half kick. The first half kick and
//! drift is per bead too. Nothing is summed across jobs except maxima,
//! conjunctions and first/lowest indices, which do not depend on grouping.
//! So the state, its digest and every checkpoint equal those of
//! [`World::step`] to the bit, whichever [`Spread`] runs the jobs, in
//! whatever order and for however many threads.
//!
//! The list is rebuilt when a bead may have moved half its skin (every 15
//! to 20 steps in the dense scenes), in jobs too: each pair job's stretch
//! of slots filters its part of the sweep into its own share of the list's
//! memory, and then indexes its own shared beads in two phases (mark and
//! count; list their entries), between which this thread adds up where
//! each stretch's entries start.
//!
//! Serial parts: the cell-list rebuild (when a bead may have left its
//! cell's reach, every few hundred steps), moving the stretches' shares of
//! the list together, the list of slots at the rim, and the step's checks
//! on failure.

use super::World;
use super::pair_list::stale_skin;
use super::step::{add_contact, clear};
use crate::{Scalar, StepError};
use build::Stretch;
use core::ops::Deref;
use jobs::{BeadForces, BeadLaws, BeadShared, JOBS, KickDrift, PairForces, jobs_for, stretch};
use memory::Cut;

mod build;
mod jobs;
mod memory;
#[cfg(test)]
mod tests;

pub use jobs::{InOrder, Job, Spread};
pub use memory::{ArrayMemory, ListMemory, ListParts};

/// A [`World`] stepped in jobs that may run on several threads, with the
/// memory `M` of its full pair list (see [`ListMemory`]; [`ArrayMemory`]
/// states its bytes).
///
/// It steps exactly as the world inside it, to the bit, for any
/// [`Spread`]. Read the world through [`Deref`]; change it only through
/// [`world_mut`](Self::world_mut), which drops the list.
///
/// ```
/// use swirl_kernel::{ArrayMemory, Bead, InOrder, Params, SpreadWorld, World};
/// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
/// w.add_bead(Bead::background(0.65, 0.0).moving(-10.0, 0.0)).unwrap();
/// let mut plain = w.clone();
/// let mut spread = SpreadWorld::new(w, ArrayMemory::<f64, 8, 32>::new());
/// for _ in 0..400 {
///     plain.step().unwrap();
///     spread.step(&InOrder).unwrap();
/// }
/// assert_eq!(spread.state_digest(), plain.state_digest());
/// ```
#[derive(Clone, Debug)]
pub struct SpreadWorld<S, const N: usize, M> {
    world: World<S, N>,
    memory: M,
    /// Listed pairs: `background` background pairs, then `other`.
    background: usize,
    other: usize,
    /// The world's drift bound when the list was built; `None` when the
    /// list is stale (never built, the world changed, or no room).
    built_at: Option<S>,
    /// How the list was cut into pair jobs when it was built, the index
    /// of each job's stretch, and how many slots are at the rim.
    cut: Cut,
    index: [Stretch; JOBS],
    rim: usize,
}

impl<S: Scalar + Send + Sync, const N: usize, M: ListMemory<S>> SpreadWorld<S, N, M> {
    /// `world` stepped with the list in `memory` (built at the first step).
    pub fn new(world: World<S, N>, memory: M) -> Self {
        Self {
            world,
            memory,
            background: 0,
            other: 0,
            built_at: None,
            cut: Cut { cuts: 1, n: 0 },
            index: [Stretch::default(); JOBS],
            rim: 0,
        }
    }

    /// The world.
    pub fn world(&self) -> &World<S, N> {
        &self.world
    }

    /// The world, to change: drops the pair list (the next step rebuilds
    /// it).
    pub fn world_mut(&mut self) -> &mut World<S, N> {
        self.built_at = None;
        &mut self.world
    }

    /// The world without its list.
    pub fn into_world(self) -> World<S, N> {
        self.world
    }

    /// Pairs in the list (0 until the first step, or when it had no room).
    pub fn pairs(&self) -> usize {
        if self.built_at.is_some() {
            self.background + self.other
        } else {
            0
        }
    }

    /// Advances the world by one step, as [`World::step`] does, with the
    /// same errors and the same bits, its jobs run by `spread`. When the
    /// memory has no room for the list, the step takes its forces from
    /// the cell list alone on this thread (still exact) and tries the list
    /// again next step.
    pub fn step(&mut self, spread: &impl Spread) -> Result<(), StepError> {
        if !self.world.forces_current {
            self.built_at = None;
            let _ = self.world.compute_forces();
        }
        let n = self.world.len;
        let fastest = {
            let World {
                pos,
                vel,
                force,
                species,
                inv_mass,
                drive,
                ..
            } = &mut self.world;
            let size = stretch(n, jobs_for(spread.threads()));
            let g = drive.acceleration();
            let mut jobs = heapless::Vec::<_, JOBS>::new();
            let beads = pos.get_mut(..n).unwrap_or(&mut []).chunks_mut(size);
            let vels = vel.get_mut(..n).unwrap_or(&mut []).chunks_mut(size);
            let forces = force.get_mut(..n).unwrap_or(&mut []).chunks_mut(size);
            let kinds = species.get(..n).unwrap_or(&[]).chunks(size);
            for (((pos, vel), force), species) in beads.zip(vels).zip(forces).zip(kinds) {
                let job = KickDrift {
                    pos,
                    vel,
                    force,
                    species,
                    inv_mass,
                    g,
                    fastest: S::ZERO,
                };
                let _ = jobs.push(job);
            }
            spread.run(&mut jobs);
            jobs.iter().fold(S::ZERO, |m, job| m.max(job.fastest))
        };
        #[cfg(feature = "fault-injection")]
        self.world.fault_drift();
        let world = &mut self.world;
        world.drift += fastest + world.drift_rounding;
        world.drive.advance();
        world.steps += 1;
        let (through, bounded) = self.forces_and_kick(spread);
        self.world.verdict(through, bounded)
    }

    /// Runs `steps` steps, stopping at the first error.
    pub fn run(&mut self, steps: u64, spread: &impl Spread) -> Result<(), StepError> {
        for _ in 0..steps {
            self.step(spread)?;
        }
        Ok(())
    }

    /// The forces at the drifted state and the second half kick; returns
    /// the bead that crossed into its partner, if any, and whether every
    /// velocity component ends within the runaway bound.
    fn forces_and_kick(&mut self, spread: &impl Spread) -> (Option<usize>, bool) {
        let Self {
            world,
            memory,
            background,
            other,
            built_at,
            cut,
            index,
            rim,
        } = self;
        let mut parts = memory.parts();
        let n = world.len;
        let jobs = jobs_for(spread.threads());
        let (contacts, force, rebuilt) = world.contacts_rebuilt();
        let mut indexed = false;
        if let Some(skin) = stale_skin(contacts.drift(), *built_at, rebuilt) {
            *built_at = None;
            let fresh = Cut { cuts: jobs, n };
            if parts.holds(n)
                && let Some((b, o, span)) =
                    build::pairs(&contacts, skin, parts.pairs, fresh, spread)
            {
                *cut = fresh;
                *index = build::index(&mut parts, (b, b + o, span), *cut, spread);
                (*background, *other) = (b, o);
                *built_at = Some(contacts.drift().0);
                indexed = true;
            }
        }
        let listed = *background + *other;
        // The first through a pair (its slot), and the whole search's
        // result (a bead) when the cell list found the contacts.
        let (mut pair_through, mut found) = (None, None);
        if built_at.is_none() {
            clear(force);
            found = contacts.for_each(|i, partner, f| add_contact(force, i, partner, f));
        } else {
            let pairs = parts.pairs.get(..listed).unwrap_or(&[]);
            let (ours, others) = pairs.split_at((*background).min(pairs.len()));
            let mut out = parts.forces.get_mut(..listed).unwrap_or(&mut []);
            let mut own = force;
            let mut jobs = heapless::Vec::<_, JOBS>::new();
            for k in 0..cut.cuts {
                let (slots, range) = (cut.slots(k), cut.pairs(k, ours));
                let (mine, rest) = own.split_at_mut(slots.len().min(own.len()));
                let (slot_out, rest_out) = out.split_at_mut(range.len().min(out.len()));
                (own, out) = (rest, rest_out);
                let job = PairForces {
                    contacts: &contacts,
                    pairs: ours.get(range.clone()).unwrap_or(&[]),
                    background: range.len(),
                    out: slot_out,
                    shared: parts.shared,
                    own: mine,
                    first: slots.start,
                    through: None,
                };
                let _ = jobs.push(job);
            }
            // The pairs with a bead of another species: both beads shared.
            let job = PairForces {
                contacts: &contacts,
                pairs: others,
                background: 0,
                out,
                shared: parts.shared,
                own: &mut [],
                first: n,
                through: None,
            };
            let _ = jobs.push(job);
            spread.run(&mut jobs);
            pair_through = jobs.iter().find_map(|job| job.through);
        }
        if built_at.is_none() {
            world.add_bottom_friction();
        } else if indexed {
            *rim = parts.mark_rim(n, &world.grid);
        }
        let gather = built_at.is_some();
        let World {
            pos,
            vel,
            force,
            species,
            kinds,
            bottom,
            inv_mass,
            plate_radius,
            runaway,
            drive,
            grid,
            forces_current,
            ..
        } = world;
        let shared = BeadShared {
            world: BeadLaws {
                pos: pos.get(..n).unwrap_or(&[]),
                kinds,
                bottom,
                inv_mass,
                plate_radius: *plate_radius,
                g: drive.acceleration(),
                limit: *runaway,
                grid,
            },
            forces: parts.forces,
            entries: parts.entries,
            rim: parts.rim.get(..*rim).unwrap_or(&[]),
        };
        // The stretches of the list's index when gathering from it.
        let beads = if gather { *cut } else { Cut { cuts: jobs, n } };
        let mut jobs = heapless::Vec::<_, JOBS>::new();
        let mut vel = vel.get_mut(..n).unwrap_or(&mut []);
        let mut force = force.get_mut(..n).unwrap_or(&mut []);
        let mut species = species.get(..n).unwrap_or(&[]);
        let (slots, ends) = (&*parts.shared_slots, &*parts.entries_end);
        for (k, here) in index.iter().enumerate().take(beads.cuts) {
            let own = beads.slots(k);
            let len = own.len();
            let (v, v_rest) = vel.split_at_mut(len.min(vel.len()));
            let (f, f_rest) = force.split_at_mut(len.min(force.len()));
            let (s, s_rest) = species.split_at(len.min(species.len()));
            (vel, force, species) = (v_rest, f_rest, s_rest);
            let listed = own.start..own.start + here.shared;
            let job = BeadForces {
                shared: &shared,
                first: own.start,
                vel: v,
                force: f,
                species: s,
                shared_slots: slots.get(listed.clone()).unwrap_or(&[]),
                entries_end: ends.get(listed).unwrap_or(&[]),
                first_entry: here.first_entry,
                gather,
                wall_through: None,
                bounded: true,
            };
            let _ = jobs.push(job);
        }
        spread.run(&mut jobs);
        let bounded = jobs.iter().all(|job| job.bounded);
        let wall_through = jobs.iter().filter_map(|job| job.wall_through).min();
        *forces_current = true;
        let pair_through = pair_through.map(|slot| grid.bead(slot));
        (found.or(pair_through).or(wall_through), bounded)
    }
}

impl<S, const N: usize, M> Deref for SpreadWorld<S, N, M> {
    type Target = World<S, N>;

    fn deref(&self) -> &World<S, N> {
        &self.world
    }
}
