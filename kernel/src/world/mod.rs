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
use crate::params::{Resolved, damping_factor};
use crate::{Error, MAX_SPECIES, Params, Scalar, Vec2};

mod access;
mod bead;
mod contacts;
#[cfg(feature = "fault-injection")]
mod fault_hook;
mod inspect;
mod kick;
#[cfg(test)]
mod lazy_grid;
mod species;
mod step;

pub use bead::{Bead, BeadState, Kind, Units};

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
}
