//! The contact search of one state: every bead-bead contact found through
//! the cell list, and every wall contact, with its force.

use super::{Species, World};
use crate::contact::{NormalLaw, Reach, pair_contact};
use crate::grid::{BACKGROUND, Grid, swap_in};
use crate::{MAX_SPECIES, Scalar, Vec2};

/// A read-only view of the state and laws the contact search needs.
pub(super) struct Contacts<'a, S, const N: usize> {
    pub(super) pos: &'a [Vec2<S>],
    pub(super) vel: &'a [Vec2<S>],
    pub(super) species: &'a [u8],
    pub(super) kinds: &'a [Species<S>],
    pair: &'a [[NormalLaw<S>; MAX_SPECIES]; MAX_SPECIES],
    reach_cells: &'a [u8],
    pub(super) grid: &'a Grid<S, N>,
    pub(super) plate_radius: S,
    /// The world's drift bound since the cell list was built, and its
    /// limit (scaled units).
    drift: S,
    max_drift: S,
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// Rebuilds the cell list if a bead may have left the reach of its
    /// listed cell (or one is missing from it), and splits the world into
    /// the contact view and the force accumulators of its beads.
    pub(super) fn contacts(&mut self) -> (Contacts<'_, S, N>, &mut [Vec2<S>]) {
        let (view, force, _) = self.contacts_rebuilt();
        (view, force)
    }

    /// [`contacts`](Self::contacts), also saying whether the cell list was
    /// rebuilt (the slots permuted) just now.
    pub(super) fn contacts_rebuilt(&mut self) -> (Contacts<'_, S, N>, &mut [Vec2<S>], bool) {
        let n = self.len;
        let Self {
            pos,
            vel,
            force,
            species,
            kinds,
            pair,
            reach_cells,
            grid,
            grid_valid,
            drift,
            max_drift,
            plate_radius,
            ..
        } = self;
        let pos = pos.get_mut(..n).unwrap_or(&mut []);
        let species = species.get_mut(..n).unwrap_or(&mut []);
        let vel = vel.get_mut(..n).unwrap_or(&mut []);
        let force = force.get_mut(..n).unwrap_or(&mut []);
        // Reused only while the drift is known to be small (a NaN drift
        // rebuilds too).
        let within = matches!(
            (*drift).partial_cmp(max_drift),
            Some(core::cmp::Ordering::Less | core::cmp::Ordering::Equal)
        );
        let rebuilt = !*grid_valid || !within;
        if rebuilt {
            grid.rebuild(pos, species, |a, b| {
                swap_in(vel, a, b);
                swap_in(force, a, b);
            });
            *grid_valid = true;
            *drift = S::ZERO;
        }
        let view = Contacts {
            pos,
            vel,
            species,
            kinds,
            pair,
            reach_cells,
            grid,
            plate_radius: *plate_radius,
            drift: *drift,
            max_drift: *max_drift,
        };
        (view, force, rebuilt)
    }
}

impl<S: Scalar, const N: usize> Contacts<'_, S, N> {
    /// The positions, velocities and species the search reads, by slot.
    pub(super) fn state(&self) -> (&[Vec2<S>], &[Vec2<S>], &[u8]) {
        (self.pos, self.vel, self.species)
    }

    /// The index of the bead in slot `slot`.
    pub(super) fn bead(&self, slot: usize) -> usize {
        self.grid.bead(slot)
    }

    fn radius(&self, s: u8) -> S {
        self.kinds.get(s as usize).map_or(S::ONE, |k| k.radius)
    }

    /// The law, reach and smaller radius of the pair of species `si`, `sj`.
    fn pair_of(&self, si: u8, sj: u8) -> (NormalLaw<S>, Reach<S>, S) {
        let law = self
            .pair
            .get(si as usize)
            .and_then(|row| row.get(sj as usize))
            .copied()
            .unwrap_or_default();
        let (ri, rj) = (self.radius(si), self.radius(sj));
        (law, Reach::new(ri, rj), ri.min(rj))
    }

    /// Evaluates the candidate pair `(i, j)` and calls `visit` if it
    /// touches, noting `i` in `through` if their overlap exceeds the smaller
    /// radius. A pair of other species than the background's first takes
    /// the cheap preselection with its own contact distance (the sweep
    /// makes it for background pairs), so that only those that may touch
    /// go out of line.
    #[inline(always)]
    fn touch(
        &self,
        (i, j): (usize, usize),
        background: Option<&(NormalLaw<S>, Reach<S>, S)>,
        through: &mut Option<usize>,
        visit: &mut impl FnMut(usize, Option<usize>, Vec2<S>),
    ) {
        if background.is_none() {
            let of = |k: usize| self.species.get(k).copied().unwrap_or(BACKGROUND);
            let (Some(&pi), Some(&pj)) = (self.pos.get(i), self.pos.get(j)) else {
                return;
            };
            // `Reach::new(r_i, r_j).sum`, the distance `pair_contact` tests.
            let reach = self.radius(of(i)) + self.radius(of(j));
            if !S::may_touch(pi, pj, reach) {
                return;
            }
        }
        self.touch_pair((i, j), background, through, visit);
    }

    /// [`touch`](Self::touch) after the preselection. Kept out of line: the
    /// candidate sweep inlines only the cheap preselection, where most
    /// candidates stop.
    #[inline(never)]
    fn touch_pair(
        &self,
        (i, j): (usize, usize),
        background: Option<&(NormalLaw<S>, Reach<S>, S)>,
        through: &mut Option<usize>,
        visit: &mut impl FnMut(usize, Option<usize>, Vec2<S>),
    ) {
        let (law, reach, smaller) = match background {
            Some(pair) => *pair,
            None => {
                let of = |k: usize| self.species.get(k).copied().unwrap_or(BACKGROUND);
                self.pair_of(of(i), of(j))
            }
        };
        let (Some(&pi), Some(&pj), Some(&vi), Some(&vj)) = (
            self.pos.get(i),
            self.pos.get(j),
            self.vel.get(i),
            self.vel.get(j),
        ) else {
            return;
        };
        if let Some((f, overlap)) = pair_contact(pi, pj, vi, vj, reach, law) {
            if overlap > smaller && through.is_none() {
                *through = Some(i);
            }
            visit(i, Some(j), f);
        }
    }

    /// Calls `visit(i, partner, force_on_i)` for every contact, `i` a
    /// slot: `partner` is `Some(j)` for the bead in slot `j` (each pair
    /// once; the force on `j` is the exact negation) and `None` for the
    /// wall. Returns the index (not the slot) of a bead of the first
    /// contact whose overlap exceeds the smaller radius of the two bodies
    /// (the bead's own radius at the wall): a centre has crossed into its
    /// partner.
    #[inline]
    pub(super) fn for_each(
        &self,
        mut visit: impl FnMut(usize, Option<usize>, Vec2<S>),
    ) -> Option<usize> {
        let mut through = None;
        let pos = self.pos;
        let background = self.pair_of(BACKGROUND, BACKGROUND);
        let bb_reach = background.1.sum;
        self.grid.for_each_run(
            pos,
            self.species,
            self.reach_cells,
            |i, run, both_background| {
                let (Some(&pi), first) = (pos.get(i), run.start) else {
                    return;
                };
                let Some(candidates) = pos.get(run) else {
                    return;
                };
                for (k, &pj) in candidates.iter().enumerate() {
                    // Cheap rejection before anything else is loaded.
                    if both_background && !S::may_touch(pi, pj, bb_reach) {
                        continue;
                    }
                    let pair = both_background.then_some(&background);
                    self.touch((i, first + k), pair, &mut through, &mut visit);
                }
            },
        );
        let wall_through = self.for_each_wall(&mut visit);
        through.map(|slot| self.grid.bead(slot)).or(wall_through)
    }

    /// The force on `i` of the listed background pair `(i, j)` if it
    /// touches (`i` noted in `through` past the smaller radius): `touch`,
    /// inline (most listed pairs that pass the preselection touch).
    #[inline(always)]
    fn background_contact(
        &self,
        (i, j): (usize, usize),
        &(law, reach, smaller): &(NormalLaw<S>, Reach<S>, S),
        through: &mut Option<usize>,
    ) -> Option<Vec2<S>> {
        // One bounds test for both slots: the compiler drops those below.
        if i.max(j) >= self.pos.len().min(self.vel.len()) {
            return None;
        }
        let (Some(&pi), Some(&pj)) = (self.pos.get(i), self.pos.get(j)) else {
            return None;
        };
        if !S::may_touch(pi, pj, reach.sum) {
            return None;
        }
        let (Some(&vi), Some(&vj)) = (self.vel.get(i), self.vel.get(j)) else {
            return None;
        };
        let (f, overlap) = pair_contact(pi, pj, vi, vj, reach, law)?;
        if overlap > smaller && through.is_none() {
            *through = Some(i);
        }
        Some(f)
    }

    /// [`for_each`](Self::for_each) with the bead-bead candidates taken
    /// from `pairs` ([`build_pairs`](Self::build_pairs) of this cell
    /// layout, with a skin the beads have not outrun): the same contacts,
    /// found in the same order, so the same forces to the bit.
    #[inline]
    pub(super) fn for_each_listed(
        &self,
        pairs: &PairSlots,
        mut visit: impl FnMut(usize, Option<usize>, Vec2<S>),
    ) -> Option<usize> {
        let mut through = None;
        let background = self.pair_of(BACKGROUND, BACKGROUND);
        for &[i, j] in pairs.background {
            let (i, j) = (i as usize, j as usize);
            if let Some(f) = self.background_contact((i, j), &background, &mut through) {
                visit(i, Some(j), f);
            }
        }
        for &[i, j] in pairs.other {
            self.touch((i as usize, j as usize), None, &mut through, &mut visit);
        }
        let wall_through = self.for_each_wall_listed(pairs.wall, &mut visit);
        through.map(|slot| self.grid.bead(slot)).or(wall_through)
    }

    /// Calls `visit(k, i, j, f)` for each pair `[i, j]` of `pairs` (a
    /// stretch of a [`build_pairs`](Self::build_pairs) list, `background`
    /// background pairs first), `k` its place in `pairs` and `f` its force
    /// on `i` as `for_each_listed` finds it (`None` where it does not
    /// touch); returns the slot `i` of the first that crossed, if any.
    #[inline(always)]
    pub(super) fn for_each_listed_force(
        &self,
        pairs: &[[u16; 2]],
        background: usize,
        mut visit: impl FnMut(usize, usize, usize, Option<Vec2<S>>),
    ) -> Option<usize> {
        let mut through = None;
        let law = self.pair_of(BACKGROUND, BACKGROUND);
        let (ours, others) = pairs.split_at(background.min(pairs.len()));
        for (k, &[i, j]) in ours.iter().enumerate() {
            let (i, j) = (i as usize, j as usize);
            let f = self.background_contact((i, j), &law, &mut through);
            visit(k, i, j, f);
        }
        for (k, &[i, j]) in others.iter().enumerate() {
            let (i, j) = (i as usize, j as usize);
            let mut f = None;
            self.touch((i, j), None, &mut through, &mut |_, _, g| f = Some(g));
            visit(ours.len() + k, i, j, f);
        }
        through
    }

    /// Writes into `out`, in the order [`for_each`](Self::for_each) tests
    /// them, every candidate pair of slots closer than its contact distance
    /// plus `skin` (scaled units): first the background pairs, then those
    /// with a bead of another species. Returns how many of each, or `None`
    /// if `out` is too short. Background beads may then move `skin / (2
    /// sqrt 2)` along each axis, and the others as far within one cell of
    /// their listed search, before a contact could be missing.
    pub(super) fn build_pairs(&self, skin: S, out: &mut [[u16; 2]]) -> Option<(usize, usize)> {
        self.build_pairs_in(skin, 0..usize::MAX, out)
    }

    /// [`build_pairs`](Self::build_pairs) of the pairs whose first slot is
    /// in `slots`: the stretch of the whole list that they form.
    pub(super) fn build_pairs_in(
        &self,
        skin: S,
        slots: core::ops::Range<usize>,
        out: &mut [[u16; 2]],
    ) -> Option<(usize, usize)> {
        let pos = self.pos;
        let background = self.pair_of(BACKGROUND, BACKGROUND);
        let bb_cut = background.1.sum + skin;
        let mut len = 0usize;
        let mut background_len = None;
        let mut full = false;
        let of = |k: usize| self.species.get(k).copied().unwrap_or(BACKGROUND);
        // One more cell around every larger bead: it may move up to
        // the skin before the list is rebuilt, and a cell side is at
        // least the background reach, more than the skin.
        self.grid.for_each_run_with(
            pos,
            self.species,
            self.reach_cells,
            1,
            slots,
            |i, run, both_background| {
                if !both_background && background_len.is_none() {
                    background_len = Some(len);
                }
                let (Some(&pi), first) = (pos.get(i), run.start) else {
                    return;
                };
                let Some(candidates) = pos.get(run) else {
                    return;
                };
                for (k, &pj) in candidates.iter().enumerate() {
                    let j = first + k;
                    let cut = if both_background {
                        bb_cut
                    } else {
                        self.pair_of(of(i), of(j)).1.sum + skin
                    };
                    if !S::may_touch(pi, pj, cut) {
                        continue;
                    }
                    match out.get_mut(len) {
                        Some(slot) => *slot = [i as u16, j as u16],
                        None => full = true,
                    }
                    len += 1;
                }
            },
        );
        if full {
            return None;
        }
        let background_len = background_len.unwrap_or(len);
        Some((background_len, len - background_len))
    }

    /// The drift bound since the cell list was built, and the bound at
    /// which the next step rebuilds it (scaled units).
    pub(super) fn drift(&self) -> (S, S) {
        (self.drift, self.max_drift)
    }
}

/// The listed candidate pairs of slots: background pairs, then the rest;
/// and the wall candidates (`[slot, 0]`, see
/// [`build_wall_candidates`](Contacts::build_wall_candidates)).
pub(super) struct PairSlots<'a> {
    pub(super) background: &'a [[u16; 2]],
    pub(super) other: &'a [[u16; 2]],
    pub(super) wall: &'a [[u16; 2]],
}
