//! The swirling drive, seen from the plate.
//!
//! The plate centre moves on `A (cos w t, sin w t)`. In the frame that
//! translates with it (axes not rotating) the wall is still and every bead
//! feels the uniform body force `m A w² (cos w t, sin w t)`. The direction
//! `u = (cos w t, sin w t)` is advanced by a fixed rotation per step, so the
//! step needs no trigonometry.

use crate::{Scalar, Vec2};

/// Steps between two renormalisations of the drive direction.
pub const RENORMALISE_EVERY: u32 = 256;

/// The drive direction and the body acceleration it carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive<S> {
    /// Current direction `(cos w t, sin w t)`.
    pub(crate) dir: Vec2<S>,
    /// `(cos w dt, sin w dt)`.
    turn: Vec2<S>,
    /// Body acceleration magnitude `A w²` (scaled units).
    accel: S,
    /// `1/2` and `3/2`, for the renormalisation.
    half: S,
    three_halves: S,
    pub(crate) since_renormalised: u32,
}

impl<S: Scalar> Drive<S> {
    /// No drive at all, every bit zero: what an unconfigured world holds.
    pub(crate) const fn idle() -> Self {
        Self {
            dir: Vec2::ZERO,
            turn: Vec2::ZERO,
            accel: S::ZERO,
            half: S::ZERO,
            three_halves: S::ZERO,
            since_renormalised: 0,
        }
    }

    /// A drive at phase zero, turning by `angle_per_step` (`w dt`, radians)
    /// per step, with acceleration `accel` (`A w²`). Set-up only: evaluates
    /// `cos` and `sin` once, in `f64`.
    pub fn new(angle_per_step: f64, accel: f64) -> Self {
        Self {
            dir: Vec2::new(S::ONE, S::ZERO),
            turn: Vec2::new(
                S::from_f64(libm::cos(angle_per_step)),
                S::from_f64(libm::sin(angle_per_step)),
            ),
            accel: S::from_f64(accel),
            half: S::from_f64(0.5),
            three_halves: S::from_f64(1.5),
            since_renormalised: 0,
        }
    }

    /// Turns the direction by one step. Every [`RENORMALISE_EVERY`] steps one
    /// Newton step `u *= (3 - |u|²) / 2` pulls `|u|` back to 1 without a
    /// square root or a division.
    #[inline]
    pub fn advance(&mut self) {
        let (u, t) = (self.dir, self.turn);
        self.dir = Vec2::new(u.x * t.x - u.y * t.y, u.x * t.y + u.y * t.x);
        self.since_renormalised += 1;
        if self.since_renormalised >= RENORMALISE_EVERY {
            self.since_renormalised = 0;
            let g = self.three_halves - self.half * self.dir.norm2();
            self.dir = self.dir.scale(g);
        }
    }

    /// The unit direction `(cos w t, sin w t)` of the plate displacement and
    /// of the body force.
    #[inline]
    pub fn direction(&self) -> Vec2<S> {
        self.dir
    }

    /// The body acceleration `A w² u` (scaled units).
    #[inline]
    pub fn acceleration(&self) -> Vec2<S> {
        self.dir.scale(self.accel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_turn_per_step_points_the_acceleration_up() {
        let mut d = Drive::<f64>::new(core::f64::consts::FRAC_PI_2, 2.0);
        d.advance();
        let a = d.acceleration();
        assert!(a.x.abs() < 1e-15 && (a.y - 2.0).abs() < 1e-15);
    }

    #[test]
    fn stays_on_the_unit_circle_and_in_phase() {
        let w_dt = 2.0 * core::f64::consts::PI / 85_000.0;
        let mut d = Drive::<f32>::new(w_dt, 1.0);
        let steps = 1_000_000u32;
        for _ in 0..steps {
            d.advance();
        }
        let u = d.direction();
        let (ux, uy) = (f64::from(u.x), f64::from(u.y));
        let phase = w_dt * f64::from(steps);
        let err = libm::atan2(uy, ux) - libm::atan2(libm::sin(phase), libm::cos(phase));
        assert!(((ux * ux + uy * uy).sqrt() - 1.0).abs() < 1e-6);
        // Phase error of f32 rotation after ~12 periods.
        assert!(err.abs() < 2e-3, "phase error {err}");

        let mut d = Drive::<f64>::new(w_dt, 1.0);
        for _ in 0..steps {
            d.advance();
        }
        let u = d.direction();
        let err = libm::atan2(u.y, u.x) - libm::atan2(libm::sin(phase), libm::cos(phase));
        assert!(err.abs() < 1e-9, "phase error {err}");
    }
}
