//! Reading the state: beads in physical units, scaled positions and
//! velocities in index order, accelerations and the state digest.

use super::{BeadState, Units, World};
use crate::grid::BACKGROUND;
use crate::{Scalar, Vec2};

impl<S: Scalar, const N: usize> World<S, N> {
    /// Bead `i`'s state in physical units (plate frame), if it exists.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::intruder(1.5, 0.0, swirl_kernel::scenes::STEEL.radius, swirl_kernel::scenes::STEEL.mass).moving(0.0, 2.0)).unwrap();
    /// let b = w.bead(0).unwrap();
    /// assert!(b.intruder && b.radius == 0.67);
    /// assert_eq!((b.position, b.velocity), ([1.5, 0.0], [0.0, 2.0]));
    /// assert!(w.bead(1).is_none());
    /// ```
    pub fn bead(&self, i: usize) -> Option<BeadState> {
        if i >= self.len {
            return None;
        }
        let k = self.grid.slot(i);
        let (p, v, species) = (*self.pos.get(k)?, *self.vel.get(k)?, *self.species.get(k)?);
        let s = self.kinds.get(species as usize)?;
        let Units { length, time, .. } = self.units();
        let speed = length / time;
        Some(BeadState {
            position: [p.x.to_f64() * length, p.y.to_f64() * length],
            velocity: [v.x.to_f64() * speed, v.y.to_f64() * speed],
            radius: s.radius_phys,
            mass: s.mass_phys,
            intruder: species != BACKGROUND,
        })
    }

    /// The plate radius the wall contacts use, in physical units: `R / d`
    /// rounded to `S`, times `d` (equal to `params().plate_radius` up to
    /// that rounding).
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let p = Params { plate_radius: 6.9, ..Params::default() };
    /// let w = World::<f32, 8>::new(&p)?;
    /// assert!((w.plate_radius() - 6.9).abs() < 1e-6);
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn plate_radius(&self) -> f64 {
        self.plate_radius.to_f64() * self.resolved.params.bead_radius
    }

    /// Bead `i`'s radius as the contact laws use it, in physical units
    /// (`r_i / d` rounded to `S`, times `d`); [`bead`](Self::bead) reports
    /// the radius it was given.
    pub fn contact_radius(&self, i: usize) -> Option<f64> {
        if i >= self.len {
            return None;
        }
        let s = self
            .kinds
            .get(*self.species.get(self.grid.slot(i))? as usize)?;
        Some(s.radius.to_f64() * self.resolved.params.bead_radius)
    }

    /// Bead `i`'s position in the lab frame: plate frame plus the plate
    /// offset `A (cos w t, sin w t)` (physical units).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f64, 4>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(1.0, 0.0)).unwrap();
    /// assert_eq!(w.drive_direction(), [1.0, 0.0]); // t = 0
    /// assert_eq!(w.lab_position(0), Some([1.0 + 1.8, 0.0])); // A = 1.8 cm
    /// ```
    pub fn lab_position(&self, i: usize) -> Option<[f64; 2]> {
        let b = self.bead(i)?;
        let u = self.drive_direction();
        let a = self.resolved.params.amplitude;
        Some([b.position[0] + a * u[0], b.position[1] + a * u[1]])
    }

    /// The drive direction `(cos w t, sin w t)` as the step holds it.
    pub fn drive_direction(&self) -> [f64; 2] {
        let u = self.drive.direction();
        [u.x.to_f64(), u.y.to_f64()]
    }

    /// Bead `i`'s scaled position (units of `d`), if it exists.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, Vec2, World};
    /// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.3, 0.0)).unwrap(); // d = 0.3 cm
    /// assert_eq!(w.position(0), Some(Vec2::new(1.0, 0.0)));
    /// assert_eq!(w.position(1), None);
    /// ```
    pub fn position(&self, i: usize) -> Option<Vec2<S>> {
        self.scaled(&self.pos, i)
    }

    /// Bead `i`'s scaled velocity (`d` per step), if it exists.
    pub fn velocity(&self, i: usize) -> Option<Vec2<S>> {
        self.scaled(&self.vel, i)
    }

    /// Entry of bead `i` in a per-slot array.
    fn scaled(&self, of: &[Vec2<S>; N], i: usize) -> Option<Vec2<S>> {
        if i >= self.len {
            return None;
        }
        of.get(self.grid.slot(i)).copied()
    }

    /// Scaled positions of all beads in index order (units of `d`).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.6, 0.0)).unwrap(); // d = 0.3 cm
    /// w.add_bead(Bead::background(-0.6, 0.0)).unwrap();
    /// let xs: Vec<f64> = w.positions().map(|p| p.x).collect();
    /// assert_eq!(xs, [2.0, -2.0]);
    /// ```
    pub fn positions(&self) -> impl Iterator<Item = Vec2<S>> + '_ {
        (0..self.len).filter_map(|i| self.position(i))
    }

    /// Scaled velocities of all beads in index order (`d` per step).
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f32, 4>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(1.0, 0.0).moving(2.0, 0.0)).unwrap();
    /// w.add_bead(Bead::intruder(-2.0, 0.0, swirl_kernel::scenes::STEEL.radius, swirl_kernel::scenes::STEEL.mass)).unwrap();
    /// assert!(w.velocities().next().unwrap().x > 0.0);
    /// assert_eq!(w.intruder_flags().collect::<Vec<_>>(), [false, true]);
    /// ```
    pub fn velocities(&self) -> impl Iterator<Item = Vec2<S>> + '_ {
        (0..self.len).filter_map(|i| self.velocity(i))
    }

    /// `true` for the intruders, per bead in index order.
    pub fn intruder_flags(&self) -> impl Iterator<Item = bool> + '_ {
        (0..self.len).map(|i| {
            self.species
                .get(self.grid.slot(i))
                .is_some_and(|&s| s != BACKGROUND)
        })
    }

    /// Bead `i`'s acceleration (contact forces and bottom friction over
    /// mass, plus the drive) at the current state, physical units.
    /// Evaluates the forces if the state changed since the last step.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let p = Params::default();
    /// let mut w = World::<f64, 4>::new(&p).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
    /// // A free bead feels only the drive, A w² along +x at t = 0.
    /// let a = w.acceleration(0).unwrap();
    /// let drive = p.amplitude * p.omega * p.omega;
    /// assert!((a[0] - drive).abs() < 1e-9 * drive && a[1].abs() < 1e-9);
    /// ```
    pub fn acceleration(&mut self, i: usize) -> Option<[f64; 2]> {
        if !self.forces_current {
            self.compute_forces();
        }
        if i >= self.len {
            return None;
        }
        let k = self.grid.slot(i);
        let s = self.kinds.get(*self.species.get(k)? as usize)?;
        let a = self.force.get(k)?.scale(s.inv_mass) + self.drive.acceleration();
        let Units { length, time, .. } = self.units();
        let k = length / (time * time);
        Some([a.x.to_f64() * k, a.y.to_f64() * k])
    }

    /// The total force on bead `i` as the step applies it (contact forces
    /// and bottom friction, not the drive's body force), physical units.
    /// Evaluates the forces if the state changed since the last step.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let p = Params { mu_b: 2.0, ..Params::default() };
    /// let mut w = World::<f64, 4>::new(&p).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0).moving(10.0, 0.0)).unwrap();
    /// // No contact: only the bottom friction, -mu_b m v.
    /// let f = w.force(0).unwrap();
    /// assert!((f[0] + 2.0 * 0.39 * 10.0).abs() < 1e-12 && f[1] == 0.0);
    /// ```
    pub fn force(&mut self, i: usize) -> Option<[f64; 2]> {
        if !self.forces_current {
            self.compute_forces();
        }
        if i >= self.len {
            return None;
        }
        let f = *self.force.get(self.grid.slot(i))?;
        let Units { length, time, mass } = self.units();
        let k = mass * length / (time * time);
        Some([f.x.to_f64() * k, f.y.to_f64() * k])
    }

    /// FNV-1a hash over the bit patterns of every position and velocity
    /// component, in bead order: equal digests mean bit-identical states.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut a = World::<f32, 8>::new(&Params::default()).unwrap();
    /// a.add_bead(Bead::background(0.0, 0.0).moving(3.0, 0.0)).unwrap();
    /// let mut b = a.clone();
    /// a.run(100).unwrap();
    /// b.run(100).unwrap();
    /// assert_eq!(a.state_digest(), b.state_digest()); // deterministic
    /// ```
    pub fn state_digest(&self) -> u64 {
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for (p, v) in self.positions().zip(self.velocities()) {
            for c in [p.x, p.y, v.x, v.y] {
                for byte in c.to_bits_u64().to_le_bytes() {
                    h = (h ^ u64::from(byte)).wrapping_mul(PRIME);
                }
            }
        }
        h
    }
}
