//! The species table (one entry per kind of bead, with its scaled laws)
//! and adding beads.

use super::{Bead, Kind, Species, World};
use crate::contact::{NormalLaw, WallLaw};
use crate::params::{check_time_step, contact_time, positive};
use crate::{Error, MAX_SPECIES, Scalar, Vec2};

impl<S: Scalar, const N: usize> World<S, N> {
    /// Index of the species of kind `(radius, mass)` (physical), adding it
    /// if new, and re-deriving the pair table and search reaches.
    pub(crate) fn species_of(&mut self, radius: f64, mass: f64) -> Result<u8, Error> {
        if let Some(s) = self
            .kinds
            .iter()
            .position(|k| k.radius_phys == radius && k.mass_phys == mass)
        {
            return Ok(s as u8);
        }
        let p = self.resolved.params;
        let (d, m, dt) = (p.bead_radius, p.bead_mass, self.resolved.dt);
        let k = self.resolved.stiffness;
        // The lightest pair (this kind with itself) has the shortest contact.
        let light = self.kinds.iter().map(|s| s.mass_phys).fold(mass, f64::min);
        check_time_step(dt, contact_time(0.5 * light, k, p.eps))?;
        let ms = mass / m;
        let (stiffness, damping) = (self.stiffness, self.damping);
        let law = |m_eff: f64| NormalLaw {
            k: stiffness,
            gamma: S::from_f64(damping * libm::sqrt(m_eff * stiffness.to_f64())),
        };
        let species = Species {
            radius: S::from_f64(radius / d),
            inv_mass: S::from_f64(1.0 / ms),
            wall: WallLaw {
                normal: law(ms),
                viscous: S::from_f64(p.mu_k * dt * ms),
                coulomb: S::from_f64(p.mu_c),
            },
            radius_phys: radius,
            mass_phys: mass,
        };
        let new = self.kinds.len();
        if let Some(inv) = self.inv_mass.0.get_mut(new) {
            *inv = species.inv_mass;
        }
        if let Some(c) = self.bottom.per_species.get_mut(new) {
            *c = S::from_f64(p.mu_b * dt * ms);
        }
        self.kinds
            .push(species)
            .map_err(|_| Error::TooManySpecies { limit: MAX_SPECIES })?;
        for (other, o) in self.kinds.iter().enumerate() {
            let mo = o.mass_phys / m;
            let l = law(ms * mo / (ms + mo));
            if let Some(cell) = self.pair.get_mut(new).and_then(|row| row.get_mut(other)) {
                *cell = l;
            }
            if let Some(cell) = self.pair.get_mut(other).and_then(|row| row.get_mut(new)) {
                *cell = l;
            }
        }
        let r_max = self
            .kinds
            .iter()
            .map(|s| s.radius_phys / d)
            .fold(1.0, f64::max);
        // Background beads may have drifted up to `max_drift` from the
        // cells they are listed in.
        let stale = self.max_drift.to_f64();
        for (reach, s) in self.reach_cells.iter_mut().zip(self.kinds.iter()) {
            let cells = self.grid.cells_for_reach(s.radius_phys / d + r_max + stale);
            *reach = cells.min(u8::MAX as usize) as u8;
        }
        Ok(new as u8)
    }

    /// Adds a bead and returns its index (beads keep their index for the
    /// world's life).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Error, Params, World};
    /// let mut w = World::<f32, 2>::new(&Params::default())?;
    /// assert_eq!(w.add_bead(Bead::intruder(0.0, 0.0, swirl_kernel::scenes::STEEL.radius, swirl_kernel::scenes::STEEL.mass))?, 0);
    /// assert_eq!(w.add_bead(Bead::background(1.0, 0.0).moving(0.0, 5.0))?, 1);
    /// assert_eq!(
    ///     w.add_bead(Bead::background(-1.0, 0.0)),
    ///     Err(Error::CapacityExceeded { requested: 3, capacity: 2 })
    /// );
    /// # Ok::<(), Error>(())
    /// ```
    ///
    /// Errors: [`Error::Unconfigured`] before the world is set up;
    /// [`Error::CapacityExceeded`] when the world is full;
    /// [`Error::NonFinite`]/[`Error::NonPositive`] for a bad position,
    /// velocity, intruder radius or mass; [`Error::TooManySpecies`];
    /// [`Error::TimeStepTooLargeForContact`] when a light intruder shortens
    /// the contact too much; [`Error::OutsidePlate`]; [`Error::Overlap`]
    /// with a bead already present. The world is unchanged on error: every
    /// check that can fail runs before anything is written, and a new
    /// species is added only once the bead itself has passed them (a
    /// failed species check adds nothing either).
    pub fn add_bead(&mut self, bead: Bead) -> Result<usize, Error> {
        if self.kinds.is_empty() {
            return Err(Error::Unconfigured);
        }
        let i = self.len;
        if i >= N {
            return Err(Error::CapacityExceeded {
                requested: i + 1,
                capacity: N,
            });
        }
        let p = self.resolved.params;
        for (name, v) in [
            ("x", bead.position[0]),
            ("y", bead.position[1]),
            ("vx", bead.velocity[0]),
            ("vy", bead.velocity[1]),
        ] {
            if !v.is_finite() {
                return Err(Error::NonFinite { name, value: v });
            }
        }
        let (radius, mass) = match bead.kind {
            Kind::Background => (p.bead_radius, p.bead_mass),
            Kind::Intruder { radius, mass } => (
                positive("intruder_radius", radius)?,
                positive("intruder_mass", mass)?,
            ),
        };
        let (d, dt) = (p.bead_radius, self.resolved.dt);
        let at = Vec2::new(
            S::from_f64(bead.position[0] / d),
            S::from_f64(bead.position[1] / d),
        );
        let (x, y) = (at.x.to_f64() * d, at.y.to_f64() * d);
        if libm::sqrt(x * x + y * y) + radius > p.plate_radius {
            return Err(Error::OutsidePlate { bead: i });
        }
        for j in 0..self.len {
            if let Some(other) = self.bead(j) {
                let (dx, dy) = (x - other.position[0], y - other.position[1]);
                if libm::sqrt(dx * dx + dy * dy) < radius + other.radius {
                    return Err(Error::Overlap { i: j, j: i });
                }
            }
        }
        let s = self.species_of(radius, mass)?;
        let scale = dt / d;
        // Slots from `len` on hold the beads of the same index.
        let k = self.grid.slot(i);
        if let (Some(ps), Some(vs), Some(ss)) = (
            self.pos.get_mut(k),
            self.vel.get_mut(k),
            self.species.get_mut(k),
        ) {
            *ps = at;
            *vs = Vec2::new(
                S::from_f64(bead.velocity[0] * scale),
                S::from_f64(bead.velocity[1] * scale),
            );
            *ss = s;
        }
        self.len = i + 1;
        self.forces_current = false;
        self.grid_valid = false;
        Ok(i)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Bead, Error, MAX_SPECIES, Params, World};

    /// The state bytes of `w` (they cover the species table).
    fn bytes(w: &World<f64, 16>) -> ([u8; World::<f64, 16>::MAX_STATE_LEN], usize) {
        let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        let n = w.write_state(&mut buf).unwrap();
        (buf, n)
    }

    #[test]
    fn a_failed_add_bead_changes_nothing_not_even_the_species_table() {
        let mut w = World::<f64, 16>::new(&Params::default()).unwrap();
        w.add_bead(Bead::background(0.0, 0.0)).unwrap();
        let before = bytes(&w);
        // A new kind that overlaps, one outside the plate, one too light
        // for the time step: each fails after the kind was looked up or
        // before, and none may leave its kind behind.
        let failures = [
            (Bead::intruder(0.5, 0.0, 0.67, 10.04), "overlap"),
            (Bead::intruder(6.5, 0.0, 0.67, 10.04), "outside"),
            (Bead::intruder(3.0, 0.0, 0.3, 1e-4), "too light"),
        ];
        for (bead, why) in failures {
            assert!(w.add_bead(bead).is_err(), "{why}");
            assert_eq!(w.len(), 1, "{why}");
            let after = bytes(&w);
            assert_eq!(after.0[..after.1], before.0[..before.1], "{why}");
        }
        assert!(matches!(
            w.add_bead(Bead::intruder(3.0, 0.0, 0.3, 1e-4)),
            Err(Error::TimeStepTooLargeForContact { .. })
        ));
        // Fill the table, then one kind more is refused without a trace.
        for s in 1..MAX_SPECIES {
            let x = -5.0 + 1.4 * s as f64;
            w.add_bead(Bead::intruder(x, 3.0, 0.3, 1.0 + s as f64))
                .unwrap();
        }
        let full = bytes(&w);
        assert_eq!(
            w.add_bead(Bead::intruder(0.0, -3.0, 0.3, 99.0)),
            Err(Error::TooManySpecies { limit: MAX_SPECIES })
        );
        let after = bytes(&w);
        assert_eq!(after.0[..after.1], full.0[..full.1]);
        // A known kind still goes in.
        w.add_bead(Bead::intruder(0.0, -3.0, 0.3, 2.0)).unwrap();
    }
}
