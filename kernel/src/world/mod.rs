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
mod bottom;
mod contacts;
#[cfg(feature = "fault-injection")]
mod fault_hook;
mod inspect;
mod kick;
mod ledger;
mod pair_list;
mod species;
mod spread;
mod step;
#[cfg(test)]
mod tests;
mod wall;

pub use bead::{Bead, BeadState, Kind, Units};
pub use ledger::{CHANNELS, Channel, EnergyLedger, EnergyTotals};
pub use pair_list::PairListWorld;
pub use spread::{ArrayMemory, InOrder, Job, ListMemory, ListParts, Spread, SpreadWorld};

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

/// Smallest cell side of the cell list (scaled units): the background
/// contact distance 2 plus room for each bead to drift 0.2 before a
/// rebuild. Cells of side exactly 2 (a plate of a whole number of bead
/// radii in a world whose capacity does not cap the cells, such as
/// Fig. 1's `R = 23 d` at `N = 1024`) leave no slack, and the list is then
/// rebuilt every step.
const MIN_CELL_SIDE: f64 = 2.4;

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
    /// Bottom friction per species, and whether it is on (`mu_b > 0`).
    bottom: bottom::BottomFriction<S>,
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
    /// Fault `IntruderExtraDrift` is on (feature `fault-injection`).
    #[cfg(feature = "fault-injection")]
    pub(crate) extra_drift: bool,
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// An unconfigured world: no parameters, no beads, every bit zero, so
    /// that it can be the initialiser of a `static` (which then takes no
    /// flash: it lands in `.bss`) and be set up there in place with
    /// [`init`](Self::init), [`place_into`](Self::place_into) or
    /// [`read_state_into`](Self::read_state_into), without the world ever
    /// passing through the stack. Until then [`add_bead`](Self::add_bead)
    /// returns [`Error::Unconfigured`], [`params`](Self::params) reports
    /// zeros, and [`step`](Self::step) and [`observe`](Self::observe) find
    /// no bead.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Error, Params, World};
    ///
    /// // `empty` is `const`, so it can initialise a `static` (on a board:
    /// // behind `cortex_m::singleton!`, a `StaticCell` or a mutex).
    /// const EMPTY: World<f32, 400> = World::empty();
    ///
    /// let mut world = EMPTY;
    /// assert_eq!(world.add_bead(Bead::background(0.0, 0.0)), Err(Error::Unconfigured));
    /// world.init(&Params::default())?;
    /// world.add_bead(Bead::background(0.0, 0.0))?;
    /// world.step().unwrap();
    /// assert_eq!(world.steps(), 1);
    /// # Ok::<(), Error>(())
    /// ```
    pub const fn empty() -> Self {
        Self {
            resolved: Resolved::UNSET,
            len: 0,
            pos: [Vec2::ZERO; N],
            vel: [Vec2::ZERO; N],
            force: [Vec2::ZERO; N],
            species: [BACKGROUND; N],
            kinds: heapless::Vec::new(),
            pair: [[NormalLaw::ZERO; MAX_SPECIES]; MAX_SPECIES],
            reach_cells: [0; MAX_SPECIES],
            inv_mass: kick::InverseMasses([S::ZERO; MAX_SPECIES]),
            bottom: bottom::BottomFriction::OFF,
            grid: Grid::empty(),
            grid_valid: false,
            drift: S::ZERO,
            max_drift: S::ZERO,
            drift_rounding: S::ZERO,
            drive: Drive::idle(),
            plate_radius: S::ZERO,
            runaway: S::ZERO,
            stiffness: S::ZERO,
            damping: 0.0,
            steps: 0,
            forces_current: false,
            #[cfg(feature = "fault-injection")]
            extra_drift: false,
        }
    }

    /// Sets this world up, in place, as an empty world for `params`: no
    /// beads, no steps taken, whatever it held before dropped (test-only
    /// faults too). Nothing the size of the world is built on the stack.
    ///
    /// Errors (the world unchanged): whatever [`Params::validate`]
    /// reports; [`Error::PlateTooLargeForScalar`] if `S` cannot hold
    /// `(2 R / d)²`.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Error, Params, World};
    /// let mut w = World::<f64, 8>::empty();
    /// w.init(&Params::default())?;
    /// w.add_bead(Bead::background(0.0, 0.0))?;
    /// // Set up again: the bead is gone.
    /// w.init(&Params { plate_radius: 5.0, ..Params::default() })?;
    /// assert!(w.is_empty());
    /// assert_eq!(w.init(&Params { eps: 2.0, ..Params::default() }),
    ///            Err(Error::RestitutionOutOfRange { eps: 2.0 }));
    /// assert_eq!(w.params().plate_radius, 5.0); // unchanged by the error
    /// # Ok::<(), Error>(())
    /// ```
    pub fn init(&mut self, params: &Params) -> Result<(), Error> {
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
        self.grid.init(plate, MIN_CELL_SIDE);
        // 5 % of the slack covers the rounding of the cell coordinates.
        let max_drift = 0.95 * self.grid.slack(2.0);
        // A background bead listed inside this disc, having moved at most
        // `max_drift` along each axis since, is still WALL_MARGIN short of
        // touching the wall (the margin covers the rounding of its cell).
        let free = plate - 1.0 - WALL_MARGIN;
        self.grid
            .set_interior(free - core::f64::consts::SQRT_2 * max_drift);
        self.resolved = resolved;
        self.len = 0;
        self.pos.fill(Vec2::ZERO);
        self.vel.fill(Vec2::ZERO);
        self.force.fill(Vec2::ZERO);
        self.species.fill(BACKGROUND);
        self.kinds.clear();
        for row in self.pair.iter_mut() {
            row.fill(NormalLaw::ZERO);
        }
        self.reach_cells.fill(1);
        self.inv_mass.0.fill(S::ZERO);
        self.bottom = bottom::BottomFriction::OFF;
        self.bottom.on = params.mu_b > 0.0;
        self.grid_valid = false;
        self.drift = S::ZERO;
        self.max_drift = S::from_f64(max_drift);
        self.drift_rounding = S::from_f64(plate * DRIFT_ROUNDING);
        self.drive = Drive::new(
            params.omega * dt,
            params.amplitude * params.omega * params.omega * dt * dt / d,
        );
        self.plate_radius = S::from_f64(plate);
        self.runaway = S::from_f64(RUNAWAY_DISPLACEMENT);
        self.stiffness = S::from_f64(resolved.stiffness * dt * dt / params.bead_mass);
        self.damping = damping_factor(params.eps);
        self.steps = 0;
        self.forces_current = false;
        // Cannot fail: `validate` checked the background's contact time.
        self.species_of(d, params.bead_mass).map(|_| ())
    }

    /// An empty world for the given parameters, by value (for the host;
    /// on a microcontroller prefer [`empty`](Self::empty) and
    /// [`init`](Self::init) in place).
    ///
    /// Errors: as [`init`](Self::init).
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let w = World::<f32, 64>::new(&Params::default())?;
    /// assert_eq!((w.len(), w.capacity()), (0, 64));
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn new(params: &Params) -> Result<Self, Error> {
        let mut world = Self::empty();
        world.init(params)?;
        Ok(world)
    }

    /// The validated parameters with `k` and `dt` resolved.
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let w = World::<f32, 8>::new(&Params::default())?;
    /// let r = w.resolved();
    /// assert!((r.contact_time / r.dt - 50.0).abs() < 1e-9); // 50 steps per contact
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn resolved(&self) -> &Resolved {
        &self.resolved
    }

    /// The parameters the world was set up with (all zero before it is).
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let p = Params { plate_radius: 5.0, ..Params::default() };
    /// assert_eq!(World::<f32, 8>::new(&p)?.params(), &p);
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn params(&self) -> &Params {
        &self.resolved.params
    }

    /// The scaled unit system: the state holds lengths in `d`, times in
    /// `dt`, masses in `m`.
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let w = World::<f64, 8>::new(&Params::default())?;
    /// let u = w.units();
    /// assert_eq!((u.length, u.mass), (0.3, 0.39));
    /// assert_eq!(u.time, w.resolved().dt);
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
    pub fn units(&self) -> Units {
        Units {
            length: self.resolved.params.bead_radius,
            time: self.resolved.dt,
            mass: self.resolved.params.bead_mass,
        }
    }

    /// Number of beads.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f32, 8>::new(&Params::default())?;
    /// assert!(w.is_empty());
    /// w.add_bead(Bead::background(0.0, 0.0))?;
    /// assert_eq!((w.len(), w.capacity()), (1, 8));
    /// # Ok::<(), swirl_kernel::Error>(())
    /// ```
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
    ///
    /// ```
    /// use swirl_kernel::{Params, World};
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.run(50).unwrap();
    /// assert_eq!(w.steps(), 50);
    /// assert_eq!(w.time(), 50.0 * w.resolved().dt);
    /// ```
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Simulated time `steps * dt` (physical units).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.resolved.dt
    }
}
