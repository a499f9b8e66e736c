//! Typed errors: everything that can go wrong at set-up or in a step.

use core::fmt;

/// Why a parameter set, a bead or a world could not be built.
///
/// Every variant names the offending quantity; `Display` gives a one-line
/// message a CLI can print as it is.
///
/// ```
/// use swirl_kernel::{Error, Params};
/// let mut p = Params::default();
/// p.eps = 1.5;
/// assert!(matches!(p.validate(), Err(Error::RestitutionOutOfRange { .. })));
/// assert_eq!(
///     p.validate().unwrap_err().to_string(),
///     "eps = 1.5 is outside (0, 1]"
/// );
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A quantity that must be finite is NaN or infinite.
    NonFinite {
        /// Parameter name (the scenario key).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be strictly positive is zero or negative.
    NonPositive {
        /// Parameter name (the scenario key).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be non-negative is negative.
    Negative {
        /// Parameter name (the scenario key).
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// The restitution coefficient is outside `(0, 1]`.
    RestitutionOutOfRange {
        /// The value given.
        eps: f64,
    },
    /// The time step exceeds a tenth of the shortest contact duration.
    TimeStepTooLargeForContact {
        /// The time step given.
        dt: f64,
        /// The largest allowed time step, `t_c / 10`.
        limit: f64,
    },
    /// `mu_k * dt >= 1`: the viscous friction branch would reverse `v_t`.
    TimeStepTooLargeForFriction {
        /// The product `mu_k * dt`.
        mu_k_dt: f64,
    },
    /// `(mu_k + mu_b) * dt >= 1`: the wall and bottom friction together
    /// would reverse `v_t` in one step
    /// ([`FRICTION_DT_LIMIT`](crate::params::FRICTION_DT_LIMIT)).
    TimeStepTooLargeForBottomFriction {
        /// The product `(mu_k + mu_b) * dt`.
        friction_dt: f64,
    },
    /// More beads than the world's const capacity.
    CapacityExceeded {
        /// Beads requested.
        requested: usize,
        /// The world's capacity `N`.
        capacity: usize,
    },
    /// More distinct (radius, mass) kinds of bead than the kernel tabulates.
    TooManySpecies {
        /// The limit, [`crate::MAX_SPECIES`].
        limit: usize,
    },
    /// The beads cannot be placed in the plate.
    BeadsDoNotFit {
        /// Background beads requested.
        requested: usize,
        /// Background beads the lattice could hold.
        fit: usize,
    },
    /// A bead lies (partly) outside the plate.
    OutsidePlate {
        /// Index of the bead.
        bead: usize,
    },
    /// Two beads of the initial state overlap.
    Overlap {
        /// First bead.
        i: usize,
        /// Second bead.
        j: usize,
    },
    /// The scalar type cannot hold the squared plate diameter `(2 R / d)²`
    /// that the step's squared distances can reach (a fixed-point format
    /// with few integer bits).
    PlateTooLargeForScalar {
        /// The plate radius `R` given.
        plate_radius: f64,
        /// [`Scalar::NAME`](crate::Scalar::NAME) of the scalar.
        scalar: &'static str,
    },
    /// The world has no parameters yet: it was made by
    /// [`World::empty`](crate::World::empty) and not set up since (by
    /// [`World::init`](crate::World::init), [`World::place_into`](crate::World::place_into)
    /// or [`World::read_state_into`](crate::World::read_state_into)).
    Unconfigured,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { name, value } => write!(f, "{name} = {value} is not finite"),
            Error::NonPositive { name, value } => write!(f, "{name} = {value} must be positive"),
            Error::Negative { name, value } => write!(f, "{name} = {value} must not be negative"),
            Error::RestitutionOutOfRange { eps } => write!(f, "eps = {eps} is outside (0, 1]"),
            Error::TimeStepTooLargeForContact { dt, limit } => write!(
                f,
                "dt = {dt:e} exceeds t_c/10 = {limit:e}: the contact would be under-resolved"
            ),
            Error::TimeStepTooLargeForFriction { mu_k_dt } => write!(
                f,
                "mu_k * dt = {mu_k_dt} must be below 1 (the friction step would reverse v_t)"
            ),
            Error::TimeStepTooLargeForBottomFriction { friction_dt } => write!(
                f,
                "(mu_k + mu_b) * dt = {friction_dt} must be below 1 (the wall and bottom friction would reverse v_t)"
            ),
            Error::CapacityExceeded {
                requested,
                capacity,
            } => write!(
                f,
                "{requested} beads exceed the world's capacity of {capacity}"
            ),
            Error::TooManySpecies { limit } => {
                write!(f, "more than {limit} distinct (radius, mass) kinds of bead")
            }
            Error::BeadsDoNotFit { requested: 1, fit } => write!(
                f,
                "1 bead does not fit in the plate (at most {fit} lattice sites)"
            ),
            Error::BeadsDoNotFit { requested, fit } => write!(
                f,
                "{requested} beads do not fit in the plate (at most {fit} lattice sites)"
            ),
            Error::OutsidePlate { bead } => write!(f, "bead {bead} lies outside the plate"),
            Error::Overlap { i, j } => write!(f, "beads {i} and {j} overlap in the initial state"),
            Error::PlateTooLargeForScalar {
                plate_radius,
                scalar,
            } => write!(
                f,
                "R = {plate_radius} is too large for the {scalar} scalar: (2 R / d)^2 overflows it"
            ),
            Error::Unconfigured => write!(
                f,
                "the world has no parameters yet (set it up with init, place_into or read_state_into)"
            ),
        }
    }
}

impl core::error::Error for Error {}

/// Why a step stopped. The state is left as it was when the problem was
/// seen; stepping again is allowed but pointless.
///
/// ```
/// use swirl_kernel::StepError;
/// let e = StepError::Runaway { bead: 3 };
/// assert!(e.to_string().contains("smaller time step"));
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum StepError {
    /// A position or velocity became NaN or infinite.
    NonFinite {
        /// The first bead found.
        bead: usize,
    },
    /// A bead moved more than its [runaway bound](crate::RUNAWAY_DISPLACEMENT)
    /// in one step: the time step is too large for the forces.
    Runaway {
        /// The first bead found.
        bead: usize,
    },
    /// A contact overlapped by more than the smaller radius of its two
    /// bodies (the bead's own at the wall): a centre crossed into its
    /// partner, beads are passing through each other or the wall (a spring
    /// too soft for the impacts, or a time step too large for it).
    Overlap {
        /// A bead of the first such contact found.
        bead: usize,
    },
    /// More pairs (and beads near the wall) lie within the skin of a
    /// [`PairListWorld`](crate::PairListWorld) than its list holds (the
    /// step itself is complete and exact).
    PairListFull {
        /// Pairs the list holds.
        capacity: usize,
    },
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            StepError::NonFinite { bead } => write!(
                f,
                "bead {bead} has a non-finite position or velocity; try a smaller time step"
            ),
            StepError::Runaway { bead } => write!(
                f,
                "bead {bead} moved more than a tenth of its radius in one step; try a smaller time step"
            ),
            StepError::Overlap { bead } => write!(
                f,
                "bead {bead} overlaps a neighbour or the wall by more than a radius; try a stiffer spring or a smaller time step"
            ),
            StepError::PairListFull { capacity } => write!(
                f,
                "more bead pairs lie within the skin than the pair list's {capacity}; give it more room"
            ),
        }
    }
}

impl core::error::Error for StepError {}
