//! Check (a): the kernel's contact forces and accelerations against the
//! reference's, on many random configurations, at identical states.
//!
//! Each configuration is built without overlaps (the kernel refuses
//! overlapping beads), given random velocities of the order of the plate
//! speed `A w`, and stepped by the kernel for 0..=40 steps, so that beads
//! overlap each other, the intruders and the wall. The kernel state is then
//! read back and handed to the reference, and both evaluate the forces at
//! that same state (the kernel's forces re-evaluated with the full-step
//! velocities).
//!
//! Force error of a contact: `|F_kernel - F_ref| / max(|F_ref|, F_typ)`,
//! with `F_typ = sqrt(k m) A w`, the peak force of a background bead
//! hitting the wall undamped at the plate speed (for the default stiffness,
//! the force at an overlap of 1 % of `d`). A contact force below `F_typ`
//! counts as small, and its error is measured against `F_typ` instead of
//! against itself: the kernel's overlap `r_i + r_j - |p_i - p_j|` cancels,
//! so its absolute rounding is fixed (about `u (r_i + r_j)`, `u` the unit
//! roundoff) and its relative error grows without bound as the overlap goes
//! to zero. Acceleration errors are measured the same way, against
//! `max(|a_ref|, F_typ / m_i)`, leaving out beads with a contact inside the
//! rounding band below (the dashpot term makes the force jump at `xi = 0`,
//! so a contact seen on one side only changes the acceleration by a finite
//! amount; the contact-set check judges those).
//!
//! Contact sets: a contact present on one side only is a miss (or a phantom)
//! unless its reference overlap is within the rounding band
//! `|xi| <= 8 u (R + 2 r_max)` of the exact touching distance.
//!
//! Bottom friction (scenarios with `mu_b > 0`): on every bead without a
//! contact on either side the kernel's total force is the drag alone, and
//! is compared with the reference's `-mu_b m (v_lab - v_plate)`, relative
//! to `max(|F_ref|, F_b)` with `F_b = mu_b m_i A w`, the drag at the plate
//! speed (the drag is far weaker than the contact forces, so `F_typ` would
//! hide its errors).

use super::bridge::{Tamper, bead_of, bodies};
use super::stepped::Stepped;
use crate::reference::{Body, Partner, Reference};
use crate::scenario::WorldKind;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use swirl_kernel::{Params, Scalar, World};

/// Measured results of the force check.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct ForceStats {
    /// Configurations compared.
    pub(crate) configurations: usize,
    /// Configurations skipped because the kernel stopped (runaway) while
    /// preparing them.
    pub(crate) skipped: usize,
    /// Generated beads the kernel refused as overlapping or outside the
    /// plate after rounding (exactly touching ones); left out.
    pub(crate) refused_beads: usize,
    /// Contacts present on both sides and compared.
    pub(crate) contacts: usize,
    /// Of those, background bead-bead contacts.
    pub(crate) bead_contacts: usize,
    /// Of those, bead-wall contacts.
    pub(crate) wall_contacts: usize,
    /// Of those, contacts involving an intruder.
    pub(crate) intruder_contacts: usize,
    /// Contacts at or above `F_typ`.
    pub(crate) strong_contacts: usize,
    /// Contacts on one side only, within the rounding band.
    pub(crate) touching: usize,
    /// Beads left out of the acceleration comparison because one of their
    /// contacts is within the rounding band of touching.
    pub(crate) borderline_beads: usize,
    /// Contacts the kernel missed beyond rounding.
    pub missed: usize,
    /// Contacts only the kernel has, beyond rounding.
    pub(crate) phantom: usize,
    /// Max contact force error (see the module docs).
    pub max_force_error: f64,
    /// Max contact force error, background bead-bead contacts.
    pub(crate) max_bead_error: f64,
    /// Max contact force error, bead-wall contacts.
    pub(crate) max_wall_error: f64,
    /// Max contact force error, contacts involving an intruder.
    pub(crate) max_intruder_error: f64,
    /// Max contact force error among contacts at or above `F_typ`.
    pub(crate) max_strong_error: f64,
    /// Max bead acceleration error.
    pub(crate) max_accel_error: f64,
    /// Beads without a contact whose bottom friction was compared (0 when
    /// `mu_b = 0`).
    pub bottom_beads: usize,
    /// Max bottom friction error (see the module docs).
    pub(crate) max_bottom_error: f64,
    /// `F_b = mu_b m A w` of a background bead (0 when `mu_b = 0`).
    pub(crate) typical_bottom_force: f64,
    /// `F_typ`.
    pub(crate) typical_force: f64,
    /// The rounding band of the contact sets (length units).
    pub(crate) touching_band: f64,
}

/// Uniform in `[0, 1)`.
fn uniform(rng: &mut Pcg64Mcg) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// A random non-overlapping configuration: up to three intruders of
/// `D/d` in 1.5..4 (some touching the wall), background beads on a randomly
/// rotated hexagonal lattice with a small random gap (a random fraction of
/// the sites, up to the wall), random velocities up to `1.5 A w`. Every
/// tenth configuration adds a pair at exactly `2 d` and a bead exactly at
/// the wall.
fn configuration(p: &Params, index: u64) -> Vec<Body> {
    let mut rng = Pcg64Mcg::seed_from_u64(0x5eed_f0ce ^ index);
    let (d, m, plate) = (p.bead_radius, p.bead_mass, p.plate_radius);
    let speed = p.amplitude * p.omega;
    let mut out: Vec<Body> = Vec::new();
    let clear = |out: &[Body], x: f64, y: f64, r: f64| {
        x.hypot(y) + r <= plate
            && out
                .iter()
                .all(|b| (b.pos[0] - x).hypot(b.pos[1] - y) >= b.radius + r)
    };
    let velocity = |rng: &mut Pcg64Mcg| {
        let (s, a) = (1.5 * speed * uniform(rng), 2.0 * PI * uniform(rng));
        [s * a.cos(), s * a.sin()]
    };
    for _ in 0..(rng.next_u64() % 4) {
        let ratio = [1.5, 2.0, 3.0, 4.0][(rng.next_u64() % 4) as usize];
        let radius = ratio * d;
        let mass = m * ratio * ratio * [0.5, 1.0, 3.0][(rng.next_u64() % 3) as usize];
        let at_wall = uniform(&mut rng) < 0.3;
        let r = if at_wall {
            plate - radius
        } else {
            uniform(&mut rng) * (plate - radius)
        };
        let a = 2.0 * PI * uniform(&mut rng);
        let (x, y) = (r * a.cos(), r * a.sin());
        if clear(&out, x, y, radius) {
            let vel = velocity(&mut rng);
            out.push(Body {
                pos: [x, y],
                vel,
                radius,
                mass,
                intruder: true,
            });
        }
    }
    let special = index.is_multiple_of(10);
    if special {
        for (x, y) in [(0.0, 0.0), (2.0 * d, 0.0), (plate - d, 0.0)] {
            if clear(&out, x, y, d) {
                out.push(Body {
                    pos: [x, y],
                    vel: velocity(&mut rng),
                    radius: d,
                    mass: m,
                    intruder: false,
                });
            }
        }
    }
    let spacing = 2.0 * d * (1.0 + 0.02 * uniform(&mut rng));
    let (turn, fill) = (PI * uniform(&mut rng), 0.3 + 0.7 * uniform(&mut rng));
    let (ox, oy) = (spacing * uniform(&mut rng), spacing * uniform(&mut rng));
    let rows = (plate / (spacing * 0.75)) as i64 + 2;
    for j in -rows..=rows {
        for i in -rows..=rows {
            let u = (i as f64 + 0.5 * (j & 1) as f64) * spacing + ox;
            let v = j as f64 * spacing * 3f64.sqrt() / 2.0 + oy;
            let (x, y) = (
                u * turn.cos() - v * turn.sin(),
                u * turn.sin() + v * turn.cos(),
            );
            if uniform(&mut rng) < fill && clear(&out, x, y, d) {
                out.push(Body {
                    pos: [x, y],
                    vel: velocity(&mut rng),
                    radius: d,
                    mass: m,
                    intruder: false,
                });
            }
        }
    }
    out
}

/// Contacts keyed by (bead, partner) with the lower bead first; the force
/// is the one on that bead.
type ContactMap = BTreeMap<(usize, Partner), [f64; 2]>;

fn key(i: usize, partner: Partner, f: [f64; 2]) -> ((usize, Partner), [f64; 2]) {
    match partner {
        Partner::Bead(j) if j < i => ((j, Partner::Bead(i)), [-f[0], -f[1]]),
        _ => ((i, partner), f),
    }
}

fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

fn diff(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Runs the check on `count` configurations of the scenario's physics,
/// each stepped a few times by the pair-list world (`swirl run`'s
/// default).
pub fn check<S: Scalar + Send + Sync, const N: usize>(
    params: &Params,
    count: usize,
    tamper: Tamper<'_, S, N>,
) -> ForceStats {
    check_on(params, WorldKind::default(), count, tamper)
}

/// [`check`], each configuration stepped by the world `kind`; the contacts
/// and forces compared are those of the world inside, re-evaluated at the
/// state reached.
pub(crate) fn check_on<S: Scalar + Send + Sync, const N: usize>(
    params: &Params,
    kind: WorldKind,
    count: usize,
    tamper: Tamper<'_, S, N>,
) -> ForceStats {
    let unit_roundoff = super::unit_roundoff::<S>();
    let r = Reference::new(params, Vec::new());
    let c = r.constants;
    let typical = (c.k * params.bead_mass).sqrt() * params.amplitude * params.omega;
    let bottom_typical = params.mu_b * params.bead_mass * params.amplitude * params.omega;
    let mut st = ForceStats {
        typical_force: typical,
        typical_bottom_force: bottom_typical,
        ..ForceStats::default()
    };
    for index in 0..count as u64 {
        let Ok(mut world) = World::<S, N>::new(params) else {
            st.skipped += 1;
            continue;
        };
        for b in &configuration(params, index) {
            // Beads generated exactly touching may be refused after the
            // kernel's rounding into its units: leave those out.
            if world.add_bead(bead_of(params, b)).is_err() {
                st.refused_beads += 1;
            }
        }
        let mut stepped = Stepped::new(kind, world);
        tamper(stepped.world_mut());
        let steps = index % 41;
        if stepped.run(steps).is_err() {
            st.skipped += 1;
            continue;
        }
        let world = stepped.world_mut();
        world.reevaluate_forces();
        // The reference evaluates the kernel's own geometry: plate and bead
        // radii as rounded into `S`. (In `f32` that rounding moves the wall
        // by up to half an ulp of `R`, 1e-4 of a typical overlap: part of
        // representing the inputs, not of the contact arithmetic measured
        // here; the horizon and statistics checks see it.)
        let mut state = bodies(world);
        for (i, b) in state.iter_mut().enumerate() {
            b.radius = world.contact_radius(i).unwrap_or(b.radius);
        }
        let geometry = Params {
            plate_radius: world.plate_radius(),
            ..*params
        };
        let r_max = state.iter().map(|b| b.radius).fold(0.0, f64::max);
        let band = 8.0 * unit_roundoff * (geometry.plate_radius + 2.0 * r_max);
        st.touching_band = st.touching_band.max(band);
        let reference = Reference::new(&geometry, state.clone()).at_step(world.steps());
        let mut theirs = ContactMap::new();
        let mut overlap = BTreeMap::new();
        for ct in reference.contacts() {
            let (k, f) = key(ct.i, ct.partner, ct.force);
            theirs.insert(k, f);
            overlap.insert(k, ct.overlap);
        }
        // Beads with a contact at the exact touching distance: the dashpot
        // makes the force jump there, so their accelerations are compared
        // only through the contact-set check.
        let mut borderline = vec![false; state.len()];
        let mut mark = |(i, partner): (usize, Partner)| {
            borderline[i] = true;
            if let Partner::Bead(j) = partner {
                borderline[j] = true;
            }
        };
        let mut ours = ContactMap::new();
        world.for_each_contact(|i, j, f| {
            let partner = j.map_or(Partner::Wall, Partner::Bead);
            let (k, f) = key(i, partner, f);
            ours.insert(k, f);
        });
        for (k, f_ref) in &theirs {
            let Some(f_ker) = ours.get(k) else {
                if overlap.get(k).copied().unwrap_or(0.0) <= band {
                    st.touching += 1;
                    mark(*k);
                } else {
                    st.missed += 1;
                }
                continue;
            };
            let size = norm(*f_ref);
            let e = diff(*f_ker, *f_ref) / size.max(typical);
            st.contacts += 1;
            st.max_force_error = st.max_force_error.max(e);
            if size >= typical {
                st.strong_contacts += 1;
                st.max_strong_error = st.max_strong_error.max(e);
            }
            let (i, partner) = *k;
            let (count, max) = match partner {
                Partner::Wall => (&mut st.wall_contacts, &mut st.max_wall_error),
                Partner::Bead(j) if state[i].intruder || state[j].intruder => {
                    (&mut st.intruder_contacts, &mut st.max_intruder_error)
                }
                Partner::Bead(_) => (&mut st.bead_contacts, &mut st.max_bead_error),
            };
            *count += 1;
            *max = max.max(e);
        }
        for k in ours.keys().filter(|k| !theirs.contains_key(k)) {
            let (i, partner) = *k;
            let gap = match partner {
                Partner::Wall => geometry.plate_radius - state[i].radius - norm(state[i].pos),
                Partner::Bead(j) => {
                    diff(state[i].pos, state[j].pos) - state[i].radius - state[j].radius
                }
            };
            if gap <= band {
                st.touching += 1;
                mark(*k);
            } else {
                st.phantom += 1;
            }
        }
        if params.mu_b > 0.0 {
            let mut touched = vec![false; state.len()];
            for (i, partner) in theirs.keys().chain(ours.keys()) {
                touched[*i] = true;
                if let Partner::Bead(j) = partner {
                    touched[*j] = true;
                }
            }
            let drag = reference.bottom_friction();
            for (i, f_ref) in drag.iter().enumerate() {
                if touched[i] {
                    continue;
                }
                if let Some(f) = world.force(i) {
                    let scale = bottom_typical * state[i].mass / params.bead_mass;
                    let e = diff(f, *f_ref) / norm(*f_ref).max(scale);
                    st.bottom_beads += 1;
                    st.max_bottom_error = st.max_bottom_error.max(e);
                }
            }
        }
        let acc = reference.accelerations();
        for (i, (a_ref, b)) in acc.iter().zip(&state).enumerate() {
            if borderline[i] {
                st.borderline_beads += 1;
                continue;
            }
            if let Some(a) = world.acceleration(i) {
                let e = diff(a, *a_ref) / norm(*a_ref).max(typical / b.mass);
                st.max_accel_error = st.max_accel_error.max(e);
            }
        }
        st.configurations += 1;
    }
    st
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn configurations_do_not_overlap_and_reach_the_wall() {
        let p = Params::default();
        let mut at_wall = 0;
        for index in 0..20 {
            let cfg = configuration(&p, index);
            assert!(
                super::super::bridge::world_of::<f64, 1024>(&p, &cfg).is_ok(),
                "config {index}"
            );
            at_wall += cfg
                .iter()
                .filter(|b| norm(b.pos) + b.radius > p.plate_radius - 0.05 * p.bead_radius)
                .count();
        }
        assert!(at_wall > 20, "{at_wall}");
    }
}
