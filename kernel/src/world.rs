//! The world: bead state as structure of arrays, and the step.
//!
//! Units inside: lengths in background bead radii `d`, masses in background
//! bead masses `m`, times in time steps `dt`. So a velocity is the
//! displacement per step and an acceleration the velocity change per step;
//! the integrator has no `dt` in it. Conversions to physical units happen
//! only in accessors and observables.
//!
//! Integrator: velocity Verlet (kick-drift-kick, as LAMMPS's `fix nve`); the
//! dashpot sees the half-step velocity. Its accuracy, measured by the
//! restitution and Jacobi-integral tests (`tests/`, `docs/integrator.md`),
//! is first order in `dt` for damped contacts (rebound error about
//! `-2 ln(eps) / steps_per_contact`: 0.16 % at the default 50 steps and
//! `eps = 0.96`) and second order for elastic ones.

use crate::contact::{NormalLaw, WallLaw};
use crate::drive::Drive;
use crate::grid::{BACKGROUND, Grid};
use crate::params::{Resolved, check_time_step, contact_time, damping_factor, positive};
use crate::{Error, Params, Scalar, StepError, Vec2};

mod contacts;
#[cfg(feature = "fault-injection")]
mod fault_hook;
mod inspect;
mod kick;
#[cfg(test)]
mod lazy_grid;

/// Most distinct (radius, mass) kinds of bead in one world, background
/// included. Intruders of the same kind share an entry.
pub const MAX_SPECIES: usize = 8;

/// A bead that moves more than this many `d` in one step is a runaway (the
/// time step is too large for the forces).
pub const RUNAWAY_DISPLACEMENT: f64 = 0.1;

/// Allowance per step for the rounding of the drift `p + v`, relative to
/// the plate radius (`2^-20`: eight units of roundoff of `f32` at the wall).
const DRIFT_ROUNDING: f64 = 1.0 / 1_048_576.0;

/// Distance (scaled units) by which a background bead in an interior cell
/// of the cell list stays clear of the wall, beyond its drift: far more
/// than the rounding of its cell coordinates (about `1e-6 d` in `f32`).
const WALL_MARGIN: f64 = 1e-3;

/// What a bead is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A background bead: radius `d`, mass `m` of the [`Params`].
    Background,
    /// An intruder with its own radius and mass (physical units).
    Intruder {
        /// Radius `D`.
        radius: f64,
        /// Mass `M`.
        mass: f64,
    },
}

/// A bead to add, in physical units, plate frame (origin at the plate
/// centre).
///
/// ```
/// use swirl_kernel::{Bead, Kind};
/// let b = Bead::intruder(1.0, 0.0, 0.67, 10.04).moving(0.0, 2.0);
/// assert_eq!(b.kind, Kind::Intruder { radius: 0.67, mass: 10.04 });
/// assert_eq!(b.velocity, [0.0, 2.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bead {
    /// Position `(x, y)`.
    pub position: [f64; 2],
    /// Velocity `(v_x, v_y)`.
    pub velocity: [f64; 2],
    /// Background or intruder.
    pub kind: Kind,
}

impl Bead {
    /// A background bead at rest at `(x, y)`.
    pub fn background(x: f64, y: f64) -> Self {
        Self {
            position: [x, y],
            velocity: [0.0, 0.0],
            kind: Kind::Background,
        }
    }
    /// An intruder of radius `radius` and mass `mass` at rest at `(x, y)`.
    pub fn intruder(x: f64, y: f64, radius: f64, mass: f64) -> Self {
        Self {
            position: [x, y],
            velocity: [0.0, 0.0],
            kind: Kind::Intruder { radius, mass },
        }
    }
    /// The same bead with velocity `(vx, vy)`.
    pub fn moving(self, vx: f64, vy: f64) -> Self {
        Self {
            velocity: [vx, vy],
            ..self
        }
    }
}

/// A bead's state read back, physical units, plate frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeadState {
    /// Position.
    pub position: [f64; 2],
    /// Velocity.
    pub velocity: [f64; 2],
    /// Radius.
    pub radius: f64,
    /// Mass.
    pub mass: f64,
    /// `true` for intruders.
    pub intruder: bool,
}

/// The unit system of the scaled state: one length, time and mass unit in
/// physical units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Units {
    /// `d`.
    pub length: f64,
    /// `dt`.
    pub time: f64,
    /// `m`.
    pub mass: f64,
}

/// The per-kind constants, scaled.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Species<S> {
    radius: S,
    inv_mass: S,
    wall: WallLaw<S>,
    /// Physical radius and mass (set-up and accessors).
    pub(crate) radius_phys: f64,
    pub(crate) mass_phys: f64,
}

/// The swirl-plate world: up to `N` beads (background and intruders) in
/// scalar type `S`.
///
/// ```
/// use swirl_kernel::{Bead, Params, World};
/// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
/// w.add_bead(Bead::background(0.61, 0.0).moving(-10.0, 0.0)).unwrap();
/// for _ in 0..200 {
///     w.step().unwrap();
/// }
/// // They collided and separated: the left bead now moves left.
/// assert!(w.bead(0).unwrap().velocity[0] < -5.0);
/// ```
#[derive(Clone, Debug)]
pub struct World<S, const N: usize> {
    pub(crate) resolved: Resolved,
    pub(crate) len: usize,
    pub(crate) pos: [Vec2<S>; N],
    pub(crate) vel: [Vec2<S>; N],
    /// Contact forces of the last evaluation (scaled).
    pub(crate) force: [Vec2<S>; N],
    pub(crate) species: [u8; N],
    pub(crate) kinds: heapless::Vec<Species<S>, MAX_SPECIES>,
    /// Normal law per pair of species (symmetric).
    pair: [[NormalLaw<S>; MAX_SPECIES]; MAX_SPECIES],
    /// Search reach in cells per species.
    reach_cells: [u8; MAX_SPECIES],
    /// Inverse mass per species, for the kicks (copied out of `kinds`).
    inv_mass: kick::InverseMasses<S>,
    pub(crate) grid: Grid<S, N>,
    /// `false` until the cell list holds every bead (after a bead is added).
    pub(crate) grid_valid: bool,
    /// Bound on how far any bead has moved along `x` or `y` since the cell
    /// list was built (scaled units): the sum over the drifts of the
    /// largest velocity component plus [`drift_rounding`](Self::drift_rounding).
    pub(crate) drift: S,
    /// The cell list is rebuilt before the forces once `drift` exceeds
    /// this: [`Grid::slack`] of the background reach, less a margin.
    max_drift: S,
    /// Per-drift allowance for the rounding of `p + v` (scaled units).
    drift_rounding: S,
    pub(crate) drive: Drive<S>,
    plate_radius: S,
    runaway: S,
    stiffness: S,
    damping: f64,
    pub(crate) steps: u64,
    pub(crate) forces_current: bool,
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// An empty world for the given parameters.
    ///
    /// Errors: whatever [`Params::validate`] reports;
    /// [`Error::PlateTooLargeForScalar`] if `S` cannot hold `(2 R / d)²`.
    pub fn new(params: &Params) -> Result<Self, Error> {
        let resolved = params.validate()?;
        let d = params.bead_radius;
        let dt = resolved.dt;
        let plate = params.plate_radius / d;
        // Squared distances between beads in the plate reach (2 R / d)².
        let diameter = S::from_f64(2.0 * plate);
        if !(diameter * diameter).is_finite() {
            return Err(Error::PlateTooLargeForScalar {
                plate_radius: params.plate_radius,
                scalar: S::NAME,
            });
        }
        let mut grid = Grid::new(plate, 2.0);
        // 5 % of the slack covers the rounding of the cell coordinates.
        let max_drift = 0.95 * grid.slack(2.0);
        // A background bead listed inside this disc, having moved at most
        // `max_drift` along each axis since, is still WALL_MARGIN short of
        // touching the wall (the margin covers the rounding of its cell).
        let free = plate - 1.0 - WALL_MARGIN;
        grid.set_interior(free - core::f64::consts::SQRT_2 * max_drift);
        let mut world = Self {
            resolved,
            len: 0,
            pos: [Vec2::ZERO; N],
            vel: [Vec2::ZERO; N],
            force: [Vec2::ZERO; N],
            species: [BACKGROUND; N],
            kinds: heapless::Vec::new(),
            pair: [[NormalLaw::default(); MAX_SPECIES]; MAX_SPECIES],
            reach_cells: [1; MAX_SPECIES],
            inv_mass: kick::InverseMasses([S::ZERO; MAX_SPECIES]),
            grid,
            grid_valid: false,
            drift: S::ZERO,
            max_drift: S::from_f64(max_drift),
            drift_rounding: S::from_f64(plate * DRIFT_ROUNDING),
            drive: Drive::new(
                params.omega * dt,
                params.amplitude * params.omega * params.omega * dt * dt / d,
            ),
            plate_radius: S::from_f64(plate),
            runaway: S::from_f64(RUNAWAY_DISPLACEMENT),
            stiffness: S::from_f64(resolved.stiffness * dt * dt / params.bead_mass),
            damping: damping_factor(params.eps),
            steps: 0,
            forces_current: false,
        };
        world.species_of(d, params.bead_mass)?;
        Ok(world)
    }

    /// The validated parameters with `k` and `dt` resolved.
    pub fn resolved(&self) -> &Resolved {
        &self.resolved
    }

    /// The parameters the world was built with.
    pub fn params(&self) -> &Params {
        &self.resolved.params
    }

    /// The scaled unit system.
    pub fn units(&self) -> Units {
        Units {
            length: self.resolved.params.bead_radius,
            time: self.resolved.dt,
            mass: self.resolved.params.bead_mass,
        }
    }

    /// Number of beads.
    pub fn len(&self) -> usize {
        self.len
    }

    /// `true` if the world holds no beads.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Capacity `N`.
    pub const fn capacity(&self) -> usize {
        N
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Simulated time `steps * dt` (physical units).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.resolved.dt
    }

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

    /// Adds a bead and returns its index.
    ///
    /// Errors: [`Error::CapacityExceeded`] when the world is full;
    /// [`Error::NonFinite`]/[`Error::NonPositive`] for a bad position,
    /// velocity, intruder radius or mass; [`Error::TooManySpecies`];
    /// [`Error::TimeStepTooLargeForContact`] when a light intruder shortens
    /// the contact too much; [`Error::OutsidePlate`]; [`Error::Overlap`]
    /// with a bead already present. The world is unchanged on error, but
    /// for a new species entry kept in the table.
    pub fn add_bead(&mut self, bead: Bead) -> Result<usize, Error> {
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

    /// Bead `i`'s state in physical units (plate frame), if it exists.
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
    pub fn positions(&self) -> impl Iterator<Item = Vec2<S>> + '_ {
        (0..self.len).filter_map(|i| self.position(i))
    }

    /// Scaled velocities of all beads in index order (`d` per step).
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

    /// Bead `i`'s acceleration (contact forces over mass plus the drive) at
    /// the current state, physical units. Evaluates the forces if the state
    /// changed since the last step.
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

    /// FNV-1a hash over the bit patterns of every position and velocity
    /// component, in bead order: equal digests mean bit-identical states.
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

    /// Evaluates every contact force at the current positions and
    /// velocities into `force`; returns a bead of a contact that overlaps
    /// by more than the smaller radius, if any.
    fn compute_forces(&mut self) -> Option<usize> {
        let (contacts, force) = self.contacts();
        for f in force.iter_mut() {
            *f = Vec2::ZERO;
        }
        let through = contacts.for_each(|i, partner, f| {
            if let Some(fi) = force.get_mut(i) {
                *fi += f;
            }
            if let Some(fj) = partner.and_then(|j| force.get_mut(j)) {
                *fj -= f;
            }
        });
        self.forces_current = true;
        through
    }

    /// Advances the world by one time step (velocity Verlet: half kick,
    /// drift, new forces, half kick; each kick adds `(F / m + g) / 2`).
    ///
    /// Errors, after the step is complete: [`StepError::NonFinite`] if any
    /// position or velocity is no longer finite, [`StepError::Runaway`] if a
    /// bead moved more than [`RUNAWAY_DISPLACEMENT`] `d` in the step,
    /// [`StepError::Overlap`] if a contact overlaps by more than the smaller
    /// radius of its two bodies (a bead's centre crossed into its partner).
    pub fn step(&mut self) -> Result<(), StepError> {
        if !self.forces_current {
            let _ = self.compute_forces();
        }
        let n = self.len;
        let fastest = kick::kick_and_drift(
            self.pos.get_mut(..n).unwrap_or(&mut []),
            self.vel.get_mut(..n).unwrap_or(&mut []),
            self.force.get(..n).unwrap_or(&[]),
            self.species.get(..n).unwrap_or(&[]),
            &self.inv_mass,
            self.drive.acceleration(),
        );
        // NaN is dropped by `max` there; the step reports it below anyway.
        self.drift += fastest + self.drift_rounding;
        self.drive.advance();
        self.steps += 1;
        let through = self.compute_forces();
        let limit = self.runaway;
        // NaN fails every comparison: this catches non-finite values too.
        let all_bounded = kick::kick_within(
            self.vel.get_mut(..n).unwrap_or(&mut []),
            self.force.get(..n).unwrap_or(&[]),
            self.species.get(..n).unwrap_or(&[]),
            &self.inv_mass,
            self.drive.acceleration(),
            limit,
        );
        let bounded = |v: Vec2<S>| v.x.within(limit) & v.y.within(limit);
        let bad = if all_bounded {
            None
        } else {
            (0..n).find(|&i| self.velocity(i).is_none_or(|v| !bounded(v)))
        };
        match bad {
            None => through.map_or(Ok(()), |bead| Err(StepError::Overlap { bead })),
            Some(bead) => {
                let finite = self.position(bead).is_some_and(|p| p.is_finite())
                    && self.velocity(bead).is_some_and(|v| v.is_finite());
                Err(if finite {
                    StepError::Runaway { bead }
                } else {
                    StepError::NonFinite { bead }
                })
            }
        }
    }

    /// Runs `steps` steps, stopping at the first error.
    pub fn run(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            self.step()?;
        }
        Ok(())
    }
}
