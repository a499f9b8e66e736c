//! The wall contacts of one state: those of every bead the cell list keeps
//! at its rim, or of the wall candidates a pair list keeps (the rim beads
//! that can reach the wall before the list is rebuilt), found in the same
//! order, so with the same forces to the bit.

use super::contacts::Contacts;
use crate::contact::bead_wall;
use crate::{Scalar, Vec2};

impl<S: Scalar, const N: usize> Contacts<'_, S, N> {
    /// Calls `visit(i, None, force_on_i)` for every wall contact; returns
    /// the lowest index of a bead whose wall overlap exceeds its radius.
    #[inline]
    pub(super) fn for_each_wall(
        &self,
        visit: &mut impl FnMut(usize, Option<usize>, Vec2<S>),
    ) -> Option<usize> {
        // The lowest such bead at the wall, as a search in bead order finds.
        let mut wall_through: Option<usize> = None;
        self.grid
            .for_each_rim_bead(|i| self.wall_contact(i, &mut wall_through, visit));
        wall_through
    }

    /// [`for_each_wall`](Self::for_each_wall) over the slots of
    /// `candidates` alone ([`build_wall_candidates`](Self::build_wall_candidates)
    /// of this cell layout, with a skin the beads have not outrun): the
    /// same contacts in the same order.
    #[inline]
    pub(super) fn for_each_wall_listed(
        &self,
        candidates: &[[u16; 2]],
        visit: &mut impl FnMut(usize, Option<usize>, Vec2<S>),
    ) -> Option<usize> {
        let mut wall_through: Option<usize> = None;
        for &[i, _] in candidates {
            self.wall_contact(i as usize, &mut wall_through, visit);
        }
        wall_through
    }

    /// The wall contact of the bead in slot `i`, if it touches: `visit`ed,
    /// its bead noted in `wall_through` (the lowest) past its radius.
    #[inline(always)]
    fn wall_contact(
        &self,
        i: usize,
        wall_through: &mut Option<usize>,
        visit: &mut impl FnMut(usize, Option<usize>, Vec2<S>),
    ) {
        let (Some(p), Some(v), Some(kind)) = (
            self.pos.get(i),
            self.vel.get(i),
            self.species
                .get(i)
                .and_then(|&s| self.kinds.get(s as usize)),
        ) else {
            return;
        };
        if !S::may_touch_wall(*p, kind.radius, self.plate_radius) {
            return;
        }
        if let Some(w) = bead_wall(*p, *v, kind.radius, self.plate_radius, kind.wall) {
            if w.overlap > kind.radius {
                let bead = self.grid.bead(i);
                *wall_through = Some(wall_through.map_or(bead, |t| t.min(bead)));
            }
            visit(i, None, w.total());
        }
    }

    /// Writes into `out`, as `[slot, 0]` in the order
    /// [`for_each_wall`](Self::for_each_wall) visits them, every rim slot
    /// whose bead is closer than `skin` (scaled units) to touching the wall
    /// (or whose distance is not a number); returns how many, or `None` if
    /// `out` is too short. The others stay clear of the wall until the
    /// cell list is rebuilt (which may change the rim) while every bead
    /// moves at most `skin / (2 sqrt 2)` along each axis, as the pair
    /// list's beads do: that is a displacement of at most `skin / 2`, and
    /// the other half of the skin is far above the rounding of `|p|²`.
    pub(super) fn build_wall_candidates(&self, skin: S, out: &mut [[u16; 2]]) -> Option<usize> {
        let mut len = 0usize;
        let mut full = false;
        self.grid.for_each_rim_bead(|i| {
            let (Some(p), Some(kind)) = (
                self.pos.get(i),
                self.species
                    .get(i)
                    .and_then(|&s| self.kinds.get(s as usize)),
            ) else {
                return;
            };
            // Clear of the wall by `skin`: `|p| <= R - r - skin`.
            let free = self.plate_radius - (kind.radius + skin);
            if free >= S::ZERO && p.norm2() <= free * free {
                return;
            }
            match out.get_mut(len) {
                Some(slot) => *slot = [i as u16, 0],
                None => full = true,
            }
            len += 1;
        });
        (!full).then_some(len)
    }
}
