//! The pieces of a spread step: each job reads shared state and writes
//! only its own stretch of beads or pairs, so the jobs of one phase may
//! run in any order, on any threads, with the same result.

use super::super::Species;
use super::super::bottom::BottomFriction;
use super::super::contacts::Contacts;
use super::super::kick::{self, InverseMasses};
use crate::contact::bead_wall;
use crate::grid::Grid;
use crate::{Scalar, Vec2};

/// Most jobs of one phase.
pub(super) const JOBS: usize = 32;

/// The jobs a phase is cut into for a [`Spread`] of `threads` threads: one
/// on one thread, else two per thread (room for a thread that another
/// process holds up), at most `JOBS - 1`. Any cut gives the same bits.
pub(super) fn jobs_for(threads: usize) -> usize {
    if threads <= 1 {
        1
    } else {
        threads.saturating_mul(2).min(JOBS - 1)
    }
}

/// A piece of work that [`Spread::run`] may run on any thread.
pub trait Job: Send {
    /// Does the work (once).
    fn run(&mut self);
}

/// How the jobs of one phase are run: [`InOrder`] on the calling thread,
/// or a host's thread pool. Every job must have run once when
/// [`run`](Self::run) returns; the order does not matter.
pub trait Spread {
    /// Runs every job of `jobs` once.
    fn run<J: Job>(&self, jobs: &mut [J]);

    /// How many threads run the jobs (the step cuts its work into about
    /// twice as many jobs; the bits do not depend on it). One by default.
    fn threads(&self) -> usize {
        1
    }
}

/// Every job on the calling thread, in order.
#[derive(Clone, Copy, Debug, Default)]
pub struct InOrder;

impl Spread for InOrder {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        for job in jobs {
            job.run();
        }
    }
}

/// The stretch length that cuts `len` items into at most `jobs`
/// stretches (at least 1).
pub(super) fn stretch(len: usize, jobs: usize) -> usize {
    len.div_ceil(jobs.max(1)).max(1)
}

/// First half kick and drift of a stretch of beads; its largest velocity
/// component afterwards (NaN dropped).
pub(super) struct KickDrift<'a, S> {
    pub(super) pos: &'a mut [Vec2<S>],
    pub(super) vel: &'a mut [Vec2<S>],
    /// Left zero by the kick.
    pub(super) force: &'a mut [Vec2<S>],
    pub(super) species: &'a [u8],
    pub(super) inv_mass: &'a InverseMasses<S>,
    pub(super) g: Vec2<S>,
    pub(super) fastest: S,
}

impl<S: Scalar + Send + Sync> Job for KickDrift<'_, S> {
    fn run(&mut self) {
        self.fastest = kick::kick_and_drift(
            self.pos,
            self.vel,
            self.force,
            self.species,
            self.inv_mass,
            self.g,
        );
    }
}

/// The pairs of one stretch of the list: each force added straight into
/// the beads of the job's own slots that are not shared, and kept in its
/// pair's slot where a bead is shared.
pub(super) struct PairForces<'a, 'c, S, const N: usize> {
    pub(super) contacts: &'c Contacts<'a, S, N>,
    pub(super) pairs: &'c [[u16; 2]],
    /// How many of `pairs` are background pairs (they come first).
    pub(super) background: usize,
    /// Each pair's force on its first bead where a bead is shared.
    pub(super) out: &'c mut [Vec2<S>],
    /// Whether each slot is shared (see [`ListParts`](super::ListParts)).
    pub(super) shared: &'c [bool],
    /// The forces of the slots this job owns, from slot `first`.
    pub(super) own: &'c mut [Vec2<S>],
    pub(super) first: usize,
    /// Slot of the first pair that overlaps by more than the smaller radius.
    pub(super) through: Option<usize>,
}

impl<S: Scalar + Send + Sync, const N: usize> Job for PairForces<'_, '_, S, N> {
    fn run(&mut self) {
        let Self {
            contacts,
            pairs,
            background,
            out,
            shared,
            own,
            first,
            ..
        } = self;
        let first = *first;
        // A bead that is not shared has all its pairs here, in list order,
        // and only this job adds to it: `add_contact`'s sums, to the bit.
        self.through = contacts.for_each_listed_force(pairs, *background, |k, i, j, f| {
            let si = shared.get(i).copied().unwrap_or(true);
            let sj = shared.get(j).copied().unwrap_or(true);
            if let Some(f) = f {
                if !si && let Some(fi) = own.get_mut(i.wrapping_sub(first)) {
                    *fi += f;
                }
                if !sj && let Some(fj) = own.get_mut(j.wrapping_sub(first)) {
                    *fj -= f;
                }
            }
            if (si | sj)
                && let Some(slot) = out.get_mut(k)
            {
                *slot = f.unwrap_or(Vec2::ZERO);
            }
        });
    }
}

/// What every bead job reads: the forces of the pairs with a shared bead,
/// the entries of the shared beads, and the slots at the rim (see
/// [`ListParts`](super::ListParts); the rim as long as it is filled).
pub(super) struct BeadShared<'a, S, const N: usize> {
    pub(super) world: BeadLaws<'a, S, N>,
    pub(super) forces: &'a [Vec2<S>],
    pub(super) entries: &'a [u32],
    pub(super) rim: &'a [u16],
}

/// The world's constants a bead job needs.
pub(super) struct BeadLaws<'a, S, const N: usize> {
    pub(super) pos: &'a [Vec2<S>],
    pub(super) kinds: &'a [Species<S>],
    pub(super) bottom: &'a BottomFriction<S>,
    pub(super) inv_mass: &'a InverseMasses<S>,
    pub(super) plate_radius: S,
    pub(super) g: Vec2<S>,
    pub(super) limit: S,
    pub(super) grid: &'a Grid<S, N>,
}

/// The forces on a stretch of beads (their pairs in list order, the wall,
/// the bottom friction: the order of [`World::step`]) and their second
/// half kick.
pub(super) struct BeadForces<'a, 'c, S, const N: usize> {
    pub(super) shared: &'c BeadShared<'a, S, N>,
    /// Slot of `vel[0]`.
    pub(super) first: usize,
    pub(super) vel: &'c mut [Vec2<S>],
    pub(super) force: &'c mut [Vec2<S>],
    pub(super) species: &'c [u8],
    /// The shared slots of the stretch, ascending, where each one's
    /// entries end, and where the first one's start.
    pub(super) shared_slots: &'c [u16],
    pub(super) entries_end: &'c [u32],
    pub(super) first_entry: usize,
    /// `false`: `force` holds the forces already; only the kick is left.
    pub(super) gather: bool,
    /// Lowest index (not slot) of a bead that overlaps the wall by more
    /// than its radius.
    pub(super) wall_through: Option<usize>,
    /// Every velocity component within the runaway bound after the kick.
    pub(super) bounded: bool,
}

impl<S: Scalar + Send + Sync, const N: usize> BeadForces<'_, '_, S, N> {
    /// The forces of the shared beads of the stretch into `force`, then
    /// the wall forces of its beads at the rim.
    ///
    /// Each shared bead's pairs in list order, as `add_contact` adds them.
    /// A pair that does not touch adds zero, which leaves the sum's bits as
    /// they are (in IEEE arithmetic `x - 0 = x`, and `x + 0 = x` but for
    /// `x = -0`, which a sum that starts at `+0` never is; fixed point adds
    /// zero exactly), so nothing branches on touching.
    fn gather(&mut self) {
        let shared = self.shared;
        let (forces, entries) = (shared.forces, shared.entries);
        let (first, n) = (self.first, self.force.len());
        let within = |slots: &[u16]| {
            let at = |s: usize| slots.partition_point(|&x| (x as usize) < s);
            at(first)..at(first + n)
        };
        // A running start: each shared slot's entries follow the previous
        // one's.
        let mut at = self.first_entry;
        for (&slot, &end) in self.shared_slots.iter().zip(self.entries_end) {
            let end = end as usize;
            let mut f = Vec2::ZERO;
            for &e in entries.get(at..end).unwrap_or(&[]) {
                let fk = forces.get((e >> 1) as usize).copied();
                let fk = fk.unwrap_or(Vec2::ZERO);
                let (plus, minus) = (f + fk, f - fk);
                f = if e & 1 == 0 { plus } else { minus };
            }
            at = end;
            if let Some(to) = self.force.get_mut((slot as usize).wrapping_sub(first)) {
                *to = f;
            }
        }
        let rim = shared.rim.get(within(shared.rim)).unwrap_or(&[]);
        for &slot in rim {
            self.add_wall((slot as usize).wrapping_sub(first));
        }
    }

    /// Adds the wall force on the bead `vel[k]` to `force[k]`, as the
    /// world's wall search evaluates it.
    #[inline]
    fn add_wall(&mut self, k: usize) {
        let laws = &self.shared.world;
        let i = self.first + k;
        let (Some(&p), Some(&v), Some(kind)) = (
            laws.pos.get(i),
            self.vel.get(k),
            self.species
                .get(k)
                .and_then(|&s| laws.kinds.get(s as usize)),
        ) else {
            return;
        };
        if !S::may_touch_wall(p, kind.radius, laws.plate_radius) {
            return;
        }
        if let Some(w) = bead_wall(p, v, kind.radius, laws.plate_radius, kind.wall) {
            if w.overlap > kind.radius {
                let bead = laws.grid.bead(i);
                self.wall_through = Some(self.wall_through.map_or(bead, |t| t.min(bead)));
            }
            if let Some(f) = self.force.get_mut(k) {
                *f += w.total();
            }
        }
    }
}

impl<S: Scalar + Send + Sync, const N: usize> Job for BeadForces<'_, '_, S, N> {
    fn run(&mut self) {
        if self.gather {
            self.gather();
            let laws = &self.shared.world;
            laws.bottom.add_to(self.force, self.vel, self.species);
        }
        let laws = &self.shared.world;
        self.bounded = kick::kick_within(
            self.vel,
            self.force,
            self.species,
            laws.inv_mass,
            laws.g,
            laws.limit,
        );
    }
}
