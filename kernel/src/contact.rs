//! Contact laws as pure functions of the two bodies' states.
//!
//! Convention (docs/physics.md §1, "contact ends when `xi = 0`"): the normal
//! force is `F = k xi + gamma xi_dot` with overlap `xi > 0` and its rate
//! `xi_dot`, **not** clamped at zero, so the force may turn slightly
//! attractive at the end of a damped contact. The rebound then follows
//! `eps = exp(-b pi / w_d)` exactly, and the contact lasts `t_c = pi / w_d`.
//!
//! All quantities are in the kernel's scaled units (lengths in `d`, masses
//! in `m`, times in `dt`), but the functions do not depend on that choice.

use crate::{Scalar, Vec2};

/// The normal spring-dashpot law of one pair of bead kinds (or a kind and
/// the wall).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NormalLaw<S> {
    /// Spring constant `k`.
    pub k: S,
    /// Dashpot coefficient `gamma = c(eps) sqrt(m_eff k)`.
    pub gamma: S,
}

impl<S: Scalar> NormalLaw<S> {
    /// No spring, no dashpot.
    pub(crate) const ZERO: Self = Self {
        k: S::ZERO,
        gamma: S::ZERO,
    };

    /// Normal force magnitude `k xi + gamma xi_dot` (repulsive positive).
    #[inline]
    pub fn force(self, overlap: S, overlap_rate: S) -> S {
        self.k * overlap + self.gamma * overlap_rate
    }
}

/// Unit normal `delta / |delta|`; when `|delta|²` underflows to zero, the
/// axis of `delta`'s larger component with its sign (so swapping the two
/// bodies still flips the normal: Newton's third law stays exact), and `+x`
/// only when the centres coincide: a defined, deterministic fallback that
/// still pushes the two bodies apart.
#[inline]
fn unit_or_x<S: Scalar>(delta: Vec2<S>, dist: S) -> Vec2<S> {
    let sign = |c: S| if c < S::ZERO { -S::ONE } else { S::ONE };
    if dist > S::ZERO {
        Vec2::new(delta.x / dist, delta.y / dist)
    } else if delta.x.abs() >= delta.y.abs() {
        Vec2::new(sign(delta.x), S::ZERO)
    } else {
        Vec2::new(S::ZERO, sign(delta.y))
    }
}

/// The contact distance `r_i + r_j` of a pair as the exact sum `sum + err`
/// of two scalars (`err` is the rounding of `sum`, zero in fixed point and
/// whenever the sum is representable).
///
/// ```
/// use swirl_kernel::contact::Reach;
/// assert_eq!(Reach::new(1.0_f32, 1.0), Reach::from(2.0));
/// let r = Reach::new(1.0_f32, 1e-8);
/// assert_eq!((r.sum, r.err), (1.0, 1e-8)); // the sum rounds to 1; err keeps the rest
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reach<S> {
    /// `r_i + r_j` rounded.
    pub sum: S,
    /// `(r_i + r_j) - sum`, exactly.
    pub err: S,
}

impl<S: Scalar> Reach<S> {
    /// The reach of radii `r_i` and `r_j` (Knuth's two-sum: exact for any
    /// two floats that do not overflow).
    #[inline]
    pub fn new(r_i: S, r_j: S) -> Self {
        let sum = r_i + r_j;
        let t = sum - r_i;
        Self {
            sum,
            err: (r_i - (sum - t)) + (r_j - t),
        }
    }
}

impl<S: Scalar> From<S> for Reach<S> {
    /// An exactly known reach.
    fn from(sum: S) -> Self {
        Self { sum, err: S::ZERO }
    }
}

/// Force on bead `i` from bead `j` (the force on `j` is its exact negation),
/// or `None` when they do not overlap (`|p_i - p_j| >= r_i + r_j`).
///
/// `reach` is the contact distance `r_i + r_j` ([`Reach`], or a scalar
/// known exactly). The overlap is the scalar's own (a private hook): compensated in
/// `f32`, `reach - dist` otherwise.
///
/// ```
/// use swirl_kernel::{Vec2, contact::{bead_bead, NormalLaw}};
/// let law = NormalLaw { k: 2.0_f64, gamma: 0.0 };
/// let f = bead_bead(Vec2::new(0.0, 0.0), Vec2::new(1.5, 0.0), Vec2::ZERO, Vec2::ZERO, 2.0, law);
/// assert_eq!(f, Some(Vec2::new(-1.0, 0.0))); // overlap 0.5, pushed to -x
/// assert_eq!(bead_bead(Vec2::new(0.0, 0.0), Vec2::new(2.0, 0.0), Vec2::ZERO, Vec2::ZERO, 2.0, law), None);
/// ```
#[inline]
pub fn bead_bead<S: Scalar>(
    p_i: Vec2<S>,
    p_j: Vec2<S>,
    v_i: Vec2<S>,
    v_j: Vec2<S>,
    reach: impl Into<Reach<S>>,
    law: NormalLaw<S>,
) -> Option<Vec2<S>> {
    pair_contact(p_i, p_j, v_i, v_j, reach.into(), law).map(|(f, _)| f)
}

/// [`bead_bead`]'s force together with the overlap `xi > 0`.
#[inline(always)]
pub(crate) fn pair_contact<S: Scalar>(
    p_i: Vec2<S>,
    p_j: Vec2<S>,
    v_i: Vec2<S>,
    v_j: Vec2<S>,
    reach: Reach<S>,
    law: NormalLaw<S>,
) -> Option<(Vec2<S>, S)> {
    let Reach { sum: reach, err } = reach;
    let delta = p_i - p_j;
    let dist2 = delta.norm2();
    // NaN compares false, so a non-finite state never touches.
    let touching = dist2 < reach * reach;
    if !touching {
        return None;
    }
    let dist = dist2.sqrt();
    // The rounded test above only preselects: the overlap decides.
    let overlap = S::pair_overlap(p_i, p_j, delta, dist, reach, err);
    if overlap <= S::ZERO {
        return None;
    }
    let n = unit_or_x(delta, dist);
    // Approaching (v_i - v_j against n) increases the overlap.
    let overlap_rate = -(v_i - v_j).dot(n);
    Some((n.scale(law.force(overlap, overlap_rate)), overlap))
}

/// The wall law of one bead kind.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallLaw<S> {
    /// Normal spring-dashpot law with `m_eff` the bead's mass.
    pub normal: NormalLaw<S>,
    /// Viscous friction coefficient `mu_k m` (in scaled units `mu_k dt m`).
    pub viscous: S,
    /// Coulomb coefficient `mu_C`.
    pub coulomb: S,
}

/// Force of the plate wall on a bead.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallForce<S> {
    /// Normal part, `-(k xi + gamma xi_dot) n` with `n` the outward normal.
    pub normal: Vec2<S>,
    /// Friction, `-min(mu_k m |v_t|, mu_C |F_n|) v_t / |v_t|`.
    pub friction: Vec2<S>,
    /// The overlap `xi > 0` with the wall.
    pub overlap: S,
}

impl<S: Scalar> WallForce<S> {
    /// Normal plus friction.
    #[inline]
    pub fn total(self) -> Vec2<S> {
        self.normal + self.friction
    }
}

/// Force of the static circular wall of radius `plate_radius` (centred at
/// the origin) on a bead of radius `radius` at `p` moving with `v`, or
/// `None` when the bead does not touch it.
///
/// The friction opposes the tangential velocity `v_t` and is at most
/// `viscous |v_t|`; with `viscous / m < 1` (validated at set-up as
/// `mu_k dt` below [`MU_K_DT_LIMIT`](crate::params::MU_K_DT_LIMIT), 1 less a
/// margin for rounding) one step's friction impulse can never reverse `v_t`.
///
/// ```
/// use swirl_kernel::{Vec2, contact::{bead_wall, NormalLaw, WallLaw}};
/// let law = WallLaw { normal: NormalLaw { k: 1.0_f64, gamma: 0.0 }, viscous: 0.5, coulomb: 0.5 };
/// // Overlap 0.5 on the +x axis, sliding along +y.
/// let f = bead_wall(Vec2::new(9.5, 0.0), Vec2::new(0.0, 1.0), 1.0, 10.0, law).unwrap();
/// assert_eq!(f.normal, Vec2::new(-0.5, 0.0));
/// assert_eq!(f.friction, Vec2::new(0.0, -0.25)); // Coulomb: 0.5 * 0.5
/// ```
#[inline]
pub fn bead_wall<S: Scalar>(
    p: Vec2<S>,
    v: Vec2<S>,
    radius: S,
    plate_radius: S,
    law: WallLaw<S>,
) -> Option<WallForce<S>> {
    let free = plate_radius - radius;
    let dist2 = p.norm2();
    let touching = dist2 > free * free && free >= S::ZERO;
    if !touching {
        return None;
    }
    let dist = dist2.sqrt();
    // The rounded test above only preselects: the compensated overlap
    // decides (NaN goes on, so that a non-finite state is reported).
    let overlap = S::wall_overlap(p.x, p.y, dist, radius, plate_radius);
    if overlap <= S::ZERO {
        return None;
    }
    let n = unit_or_x(p, dist);
    let v_n = v.dot(n);
    let f_n = law.normal.force(overlap, v_n);
    let normal = n.scale(-f_n);
    let v_t = v - n.scale(v_n);
    let speed = S::hypot(v_t.x, v_t.y);
    let friction = if speed > S::ZERO {
        let limit = (law.viscous * speed).min(law.coulomb * f_n.abs());
        v_t.scale(-(limit / speed))
    } else {
        Vec2::ZERO
    };
    Some(WallForce {
        normal,
        friction,
        overlap,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const LAW: NormalLaw<f64> = NormalLaw { k: 3.0, gamma: 0.7 };

    #[test]
    fn bead_bead_matches_spring_dashpot() {
        // Overlap 0.2 along +x, approaching at 0.5.
        let f = bead_bead(
            Vec2::new(0.0, 0.0),
            Vec2::new(1.8, 0.0),
            Vec2::new(0.5, 0.0),
            Vec2::ZERO,
            2.0,
            LAW,
        )
        .unwrap();
        let want = -(3.0 * 0.2 + 0.7 * 0.5);
        assert!((f.x - want).abs() < 1e-15 && f.y == 0.0);
    }

    #[test]
    fn newton_third_law_is_bit_exact() {
        let (a, b) = (Vec2::new(0.3_f32, -0.1), Vec2::new(1.1_f32, 1.2));
        let (va, vb) = (Vec2::new(0.01_f32, 0.2), Vec2::new(-0.3_f32, 0.05));
        let law = NormalLaw {
            k: 0.01_f32,
            gamma: 0.002,
        };
        let fab = bead_bead(a, b, va, vb, 2.0, law).unwrap();
        let fba = bead_bead(b, a, vb, va, 2.0, law).unwrap();
        assert_eq!(fab, -fba);
    }

    #[test]
    fn coincident_centres_push_along_x() {
        let f = bead_bead(Vec2::ZERO, Vec2::ZERO, Vec2::ZERO, Vec2::ZERO, 2.0, LAW).unwrap();
        assert_eq!(f, Vec2::new(6.0, 0.0));
        let w = WallLaw {
            normal: LAW,
            viscous: 0.0,
            coulomb: 0.0,
        };
        // A bead as large as the plate, at its centre: defined and finite.
        let f = bead_wall(Vec2::ZERO, Vec2::ZERO, 1.0, 1.0, w);
        assert_eq!(f, None);
    }

    #[test]
    fn wall_friction_is_the_smaller_branch() {
        let mk = |viscous, coulomb| WallLaw {
            normal: NormalLaw {
                k: 1.0_f64,
                gamma: 0.0,
            },
            viscous,
            coulomb,
        };
        let (p, v) = (Vec2::new(0.0, 9.9), Vec2::new(2.0, 0.0));
        // Viscous branch: 0.01 * 2 = 0.02 < 0.5 * 0.9.
        let f = bead_wall(p, v, 1.0, 10.0, mk(0.01, 0.5)).unwrap();
        assert!((f.friction.x + 0.02).abs() < 1e-15);
        // Coulomb branch: 0.5 * 0.9 = 0.45 < 0.9 * 2.
        let f = bead_wall(p, v, 1.0, 10.0, mk(0.9, 0.5)).unwrap();
        assert!((f.friction.x + 0.45).abs() < 1e-12);
        assert!(f.normal.y < 0.0 && f.normal.x == 0.0);
    }

    #[test]
    fn no_force_when_apart() {
        let w = WallLaw {
            normal: LAW,
            viscous: 0.1,
            coulomb: 0.5,
        };
        assert_eq!(
            bead_wall(Vec2::new(8.99, 0.0), Vec2::ZERO, 1.0, 10.0, w),
            None
        );
        assert!(bead_wall(Vec2::new(9.01, 0.0), Vec2::ZERO, 1.0, 10.0, w).is_some());
    }
}
