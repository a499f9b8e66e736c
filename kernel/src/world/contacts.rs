//! The contact search of one state: every bead-bead contact found through
//! the cell list, and every wall contact, with its force.

use super::{Species, World};
use crate::contact::{NormalLaw, Reach, bead_wall, pair_contact};
use crate::grid::{BACKGROUND, Grid};
use crate::{MAX_SPECIES, Scalar, Vec2};

/// A read-only view of the state and laws the contact search needs.
pub(super) struct Contacts<'a, S, const N: usize> {
    pos: &'a [Vec2<S>],
    vel: &'a [Vec2<S>],
    species: &'a [u8],
    kinds: &'a [Species<S>],
    pair: &'a [[NormalLaw<S>; MAX_SPECIES]; MAX_SPECIES],
    reach_cells: &'a [u8],
    grid: &'a Grid<S, N>,
    plate_radius: S,
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// Rebuilds the cell list and splits the world into the contact view
    /// and the force accumulators of its beads.
    pub(super) fn contacts(&mut self) -> (Contacts<'_, S, N>, &mut [Vec2<S>]) {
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
            plate_radius,
            ..
        } = self;
        let pos = pos.get(..n).unwrap_or(&[]);
        let species = species.get(..n).unwrap_or(&[]);
        grid.rebuild(pos, species);
        let view = Contacts {
            pos,
            vel: vel.get(..n).unwrap_or(&[]),
            species,
            kinds,
            pair,
            reach_cells,
            grid,
            plate_radius: *plate_radius,
        };
        (view, force.get_mut(..n).unwrap_or(&mut []))
    }
}

impl<S: Scalar, const N: usize> Contacts<'_, S, N> {
    fn radius(&self, s: u8) -> S {
        self.kinds.get(s as usize).map_or(S::ONE, |k| k.radius)
    }

    /// Calls `visit(i, partner, force_on_i)` for every contact:
    /// `partner` is `Some(j)` for bead `j` (each pair once; the force on `j`
    /// is the exact negation) and `None` for the wall. Returns a bead of the
    /// first contact whose overlap exceeds the smaller radius of the two
    /// bodies (the bead's own radius at the wall): a centre has crossed into
    /// its partner.
    #[inline]
    pub(super) fn for_each(
        &self,
        mut visit: impl FnMut(usize, Option<usize>, Vec2<S>),
    ) -> Option<usize> {
        let mut through = None;
        let (pos, vel, species) = (self.pos, self.vel, self.species);
        let law_of = |si: u8, sj: u8| {
            self.pair
                .get(si as usize)
                .and_then(|row| row.get(sj as usize))
                .copied()
                .unwrap_or_default()
        };
        let bb_law = law_of(BACKGROUND, BACKGROUND);
        let bb_radius = self.radius(BACKGROUND);
        let bb_reach = Reach::new(bb_radius, bb_radius);
        self.grid
            .for_each_pair(pos, species, self.reach_cells, |i, j, both_background| {
                let (Some(&pi), Some(&pj)) = (pos.get(i), pos.get(j)) else {
                    return;
                };
                let (reach, law, smaller) = if both_background {
                    (bb_reach, bb_law, bb_radius)
                } else {
                    let si = species.get(i).copied().unwrap_or(BACKGROUND);
                    let sj = species.get(j).copied().unwrap_or(BACKGROUND);
                    let (ri, rj) = (self.radius(si), self.radius(sj));
                    (Reach::new(ri, rj), law_of(si, sj), ri.min(rj))
                };
                // Cheap rejection before the velocities are touched.
                let near = (pi - pj).norm2() < reach.sum * reach.sum;
                if !near {
                    return;
                }
                let (Some(&vi), Some(&vj)) = (vel.get(i), vel.get(j)) else {
                    return;
                };
                if let Some((f, overlap)) = pair_contact(pi, pj, vi, vj, reach, law) {
                    if overlap > smaller && through.is_none() {
                        through = Some(i);
                    }
                    visit(i, Some(j), f);
                }
            });
        for (i, ((p, v), s)) in pos.iter().zip(vel).zip(species).enumerate() {
            let Some(kind) = self.kinds.get(*s as usize) else {
                continue;
            };
            if let Some(w) = bead_wall(*p, *v, kind.radius, self.plate_radius, kind.wall) {
                if w.overlap > kind.radius && through.is_none() {
                    through = Some(i);
                }
                visit(i, None, w.total());
            }
        }
        through
    }
}
