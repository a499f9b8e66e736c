//! Bottom friction: the viscous drag of the plate bottom on every bead,
//! `F_b = -mu_b m_i (v_i - v_plate)` (`mu_b` in 1/time, scenario key
//! `mu_b`).
//!
//! The kernel's velocities are relative to the plate already (plate frame,
//! `drive.rs`), so `v_i - v_plate` is the bead's own `v_i`, and in scaled
//! units (lengths in `d`, masses in `m`, times in `dt`) the force is
//! `-c_s v_i` with `c_s = mu_b dt m_s / m` per species: a dimensionless
//! drag per step, which the kick's `F / m` turns back into the
//! acceleration `-mu_b dt v_i`.
//!
//! Where it sits in the step: among the forces, added after the contact
//! forces when they are evaluated (after the drift), so that, like the
//! dashpot and the wall friction, it sees the half-step velocity
//! `v(t + dt/2)` and enters both half kicks of velocity Verlet. Over one
//! step the half-step velocity then follows `v <- (1 - mu_b dt) v` plus the
//! other forces: explicit Euler for the drag, stable and monotone for
//! `mu_b dt < 1` (`params::FRICTION_DT_LIMIT`), with a relative error of
//! the decay rate of about `mu_b dt / 2` (`docs/physics.md` §2f measures
//! the whole step against the exact single-bead solution). With `mu_b = 0`
//! the step skips the term entirely: not even `-0` is added, so every
//! digest stays what it was without it.

use crate::{MAX_SPECIES, Scalar, Vec2};

/// The drag coefficients `c_s = mu_b dt m_s / m` by species (scaled), and
/// whether the term is on at all (`mu_b > 0`).
#[derive(Clone, Copy, Debug)]
pub(super) struct BottomFriction<S> {
    pub(super) on: bool,
    pub(super) per_species: [S; MAX_SPECIES],
}

impl<S: Scalar> BottomFriction<S> {
    /// No bottom friction, every bit zero.
    pub(super) const OFF: Self = Self {
        on: false,
        per_species: [S::ZERO; MAX_SPECIES],
    };

    /// Subtracts `c_s v` from the force of every bead (`force`, `vel` and
    /// `species` in the same slot order). Species indices are below
    /// [`MAX_SPECIES`], a power of two: the mask keeps any other value in
    /// the table too, so the lookup has no failure path.
    #[inline]
    pub(super) fn add_to(&self, force: &mut [Vec2<S>], vel: &[Vec2<S>], species: &[u8]) {
        if !self.on {
            return;
        }
        for ((f, v), &s) in force.iter_mut().zip(vel).zip(species) {
            let k = s as usize & (MAX_SPECIES - 1);
            let c = self.per_species.get(k).copied().unwrap_or(S::ZERO);
            *f -= v.scale(c);
        }
    }
}
