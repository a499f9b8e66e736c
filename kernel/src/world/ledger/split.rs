//! One force evaluation split by energy channel: every bead's acceleration
//! from the drive, the contact springs, the bead-bead dashpots, the wall
//! dashpot, the wall friction and the bottom friction (scaled units, `f64`),
//! and the elastic energy of every contact.
//!
//! The split reads the forces the step has just evaluated and takes their
//! values as they are: each contact's total is the scalar's own (converted
//! to `f64` exactly), its spring part `k xi n` is recomputed in `f64`, and
//! the dashpot part is the rest. So the channels of a bead add up to the
//! force its kick used, up to the rounding of that force's own accumulation
//! (bounded in [`Split::abs`]).

use super::super::World;
use super::super::contacts::PairSlots;
use crate::contact::bead_wall;
use crate::{MAX_SPECIES, Scalar, Vec2};

/// Number of energy channels ([`Channel`](super::Channel)).
pub const CHANNELS: usize = 6;

/// One bead's accelerations by channel at one force evaluation (scaled
/// units: `d` per step per step), and what their rounding is bounded by.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Split {
    /// Acceleration by channel, in the order of [`Channel`](super::Channel).
    pub(super) a: [Vec2<f64>; CHANNELS],
    /// Componentwise sum of the magnitudes of every term the kick's
    /// acceleration was summed from (each contact, the bottom friction, the
    /// drive).
    pub(super) abs: Vec2<f64>,
    /// How many terms were summed (contacts, plus one for the bottom
    /// friction and one for the drive).
    pub(super) terms: u32,
}

/// `v` in `f64` (exact for floats and for fixed-point values of at most 53
/// significant bits, which velocities and forces are).
#[inline]
pub(super) fn wide<S: Scalar>(v: Vec2<S>) -> Vec2<f64> {
    Vec2::new(v.x.to_f64(), v.y.to_f64())
}

#[inline]
fn abs(v: Vec2<f64>) -> Vec2<f64> {
    Vec2::new(v.x.abs(), v.y.abs())
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// Splits the forces of the last evaluation by channel into `out`
    /// (indexed by bead, not slot) and returns the elastic energy
    /// `sum k xi² / 2` of every contact (scaled units). Call it only right
    /// after [`compute_forces`](Self::compute_forces), with the velocities
    /// that evaluation saw; it changes nothing in the world (the cell list
    /// is current, so the contact search does not rebuild it). The contacts
    /// come from `listed` (a pair list of this cell layout that holds every
    /// contact) or, if `None`, from the cell list: the same contacts in the
    /// same order.
    pub(super) fn split_forces(&mut self, out: &mut [Split; N], listed: Option<&PairSlots>) -> f64 {
        let n = self.len;
        let g = wide(self.drive.acceleration());
        let inv: [f64; MAX_SPECIES] = self.inv_mass.0.map(|x| x.to_f64());
        let inv_of = |s: u8| inv.get(s as usize).copied().unwrap_or(0.0);
        let pair = self.pair;
        let kinds = self.kinds.clone();
        let bottom = self.bottom;
        let plate = self.plate_radius;
        let plate64 = plate.to_f64();
        let (view, _) = self.contacts();
        let (pos, vel, species) = view.state();
        let species_of = |slot: usize| species.get(slot).copied().unwrap_or(0);
        for slot in 0..n {
            if let Some(o) = out.get_mut(view.bead(slot)) {
                let mut a = [Vec2::ZERO; CHANNELS];
                a[0] = g;
                *o = Split {
                    a,
                    abs: abs(g),
                    terms: 2,
                };
            }
        }
        let mut elastic = 0.0;
        let split = |i: usize, partner: Option<usize>, f: Vec2<S>| {
            let si = species_of(i);
            let (Some(kind), Some(&p), Some(&v)) = (kinds.get(si as usize), pos.get(i), vel.get(i))
            else {
                return;
            };
            let f = wide(f);
            let inv_i = inv_of(si);
            // The spring part of the contact's normal force, the normal
            // force itself and the dashpot's channel.
            let (spring, normal, dashpot) = match partner {
                Some(j) => {
                    let sj = species_of(j);
                    let (Some(kj), Some(&pj)) = (kinds.get(sj as usize), pos.get(j)) else {
                        return;
                    };
                    let k = pair
                        .get(si as usize)
                        .and_then(|row| row.get(sj as usize))
                        .map_or(0.0, |law| law.k.to_f64());
                    let delta = wide(p) - wide(pj);
                    let dist = libm::sqrt(delta.norm2());
                    let xi = kind.radius.to_f64() + kj.radius.to_f64() - dist;
                    elastic += 0.5 * k * xi * xi;
                    let spring = unit(delta, dist).scale(k * xi);
                    let inv_j = inv_of(sj);
                    if let Some(o) = out.get_mut(view.bead(j)) {
                        o.a[1] -= spring.scale(inv_j);
                        o.a[2] -= (f - spring).scale(inv_j);
                        o.abs += abs(f).scale(inv_j);
                        o.terms += 1;
                    }
                    (spring, f, 2)
                }
                None => {
                    let Some(w) = bead_wall(p, v, kind.radius, plate, kind.wall) else {
                        return;
                    };
                    let p = wide(p);
                    let dist = libm::sqrt(p.norm2());
                    let xi = dist + kind.radius.to_f64() - plate64;
                    let k = kind.wall.normal.k.to_f64();
                    elastic += 0.5 * k * xi * xi;
                    let spring = unit(p, dist).scale(-k * xi);
                    if let Some(o) = out.get_mut(view.bead(i)) {
                        o.a[4] += wide(w.friction).scale(inv_i);
                        // The normal and the friction were added first.
                        o.terms += 1;
                    }
                    (spring, wide(w.normal), 3)
                }
            };
            if let Some(o) = out.get_mut(view.bead(i)) {
                o.a[1] += spring.scale(inv_i);
                o.a[dashpot] += (normal - spring).scale(inv_i);
                o.abs += abs(f).scale(inv_i);
                o.terms += 1;
            }
        };
        let _ = match listed {
            Some(pairs) => view.for_each_listed(pairs, split),
            None => view.for_each(split),
        };
        if bottom.on {
            for slot in 0..n {
                let s = species_of(slot);
                let c = bottom
                    .per_species
                    .get(s as usize)
                    .copied()
                    .unwrap_or(S::ZERO);
                let v = vel.get(slot).copied().unwrap_or(Vec2::ZERO);
                let drag = wide(v.scale(c)).scale(-inv_of(s));
                if let Some(o) = out.get_mut(view.bead(slot)) {
                    o.a[5] += drag;
                    o.abs += abs(drag);
                }
            }
        }
        elastic
    }
}

/// `delta / dist`, or `+x` where the centres coincide (as the kernel's own
/// normal there).
#[inline]
fn unit(delta: Vec2<f64>, dist: f64) -> Vec2<f64> {
    if dist > 0.0 {
        delta.scale(1.0 / dist)
    } else {
        Vec2::new(1.0, 0.0)
    }
}
