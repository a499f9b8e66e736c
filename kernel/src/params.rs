//! Physical parameters, their validation, and the contact constants derived
//! from them.
//!
//! Everything here is `f64` and runs once at set-up. The scaling into the
//! step's dimensionless units (lengths in bead radii `d`, masses in bead
//! masses `m`, times in time steps `dt`) lives in [`World`](crate::World).

use crate::Error;
use core::f64::consts::PI;

/// Where to put an intruder (physical units), for
/// [`World::place_into`](crate::World::place_into).
///
/// ```
/// use swirl_kernel::{IntruderAt, Params, World, golden::SplitMix64};
/// // The paper's steel disk, 5 cm from the centre along +y.
/// let steel = IntruderAt { distance: 5.0, angle: core::f64::consts::FRAC_PI_2, ..swirl_kernel::scenes::STEEL };
/// let w = World::<f32, 101>::place(&Params::default(), 100, &[steel], &mut SplitMix64::new(7))?;
/// let p = w.bead(0).unwrap().position;
/// assert!(p[0].abs() < 1e-6 && (p[1] - 5.0).abs() < 1e-6);
/// # Ok::<(), swirl_kernel::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntruderAt {
    /// Radius `D`.
    pub radius: f64,
    /// Mass `M`.
    pub mass: f64,
    /// Distance of its centre from the plate centre.
    pub distance: f64,
    /// Direction from the plate centre, radians counter-clockwise from `+x`
    /// (the drive direction at `t = 0`).
    pub angle: f64,
}

/// How the normal contact stiffness `k` is chosen.
///
/// ```
/// use swirl_kernel::{Params, Stiffness};
/// let p = Params { stiffness: Stiffness::Direct(2.0e5), ..Params::default() };
/// assert_eq!(p.validate()?.stiffness, 2.0e5);
/// # Ok::<(), swirl_kernel::Error>(())
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stiffness {
    /// `k` given directly (force per length, e.g. g/s² in CGS).
    Direct(f64),
    /// The maximum overlap, as a fraction of `d`, of an undamped bead that
    /// hits the wall at the plate speed `A w`: `k = m (A w / (frac d))²`.
    MaxOverlap(f64),
}

/// How the time step `dt` is chosen.
///
/// ```
/// use swirl_kernel::{Params, TimeStep};
/// let p = Params { time_step: TimeStep::Direct(1e-5), ..Params::default() };
/// assert_eq!(p.validate()?.dt, 1e-5);
/// # Ok::<(), swirl_kernel::Error>(())
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimeStep {
    /// `dt` given directly (seconds in CGS).
    Direct(f64),
    /// Steps per bead-bead contact duration `t_c` of two background beads.
    PerContact(f64),
}

/// The swirl-plate system in physical units (any consistent unit system;
/// the presets use CGS like the paper).
///
/// `Params::default()` is the paper's 375-bead set-up (Fig. 1) without its
/// intruder.
///
/// ```
/// use swirl_kernel::Params;
/// let p = Params::default();
/// let r = p.validate().unwrap();
/// assert!(r.dt <= r.contact_time / 10.0);
/// assert!((r.contact_time / r.dt - 50.0).abs() < 1e-9);
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// Background bead radius `d` (the paper calls the radius `d`).
    pub bead_radius: f64,
    /// Background bead mass `m`.
    pub bead_mass: f64,
    /// Plate radius `R`.
    pub plate_radius: f64,
    /// Drive amplitude `A`: radius of the circle the plate centre moves on.
    pub amplitude: f64,
    /// Drive angular frequency `w_p` (rad per time unit), counter-clockwise.
    pub omega: f64,
    /// Normal restitution coefficient `eps` in `(0, 1]`, bead-bead and
    /// bead-wall.
    pub eps: f64,
    /// Viscous wall friction coefficient `mu_k` (1/time): `f = mu_k m |v_t|`
    /// below the Coulomb limit.
    pub mu_k: f64,
    /// Coulomb wall friction coefficient `mu_C`: `f <= mu_C |F_n|`.
    pub mu_c: f64,
    /// Bottom friction coefficient `mu_b` (1/time): every bead feels the
    /// viscous drag `-mu_b m_i (v_i - v_plate)` of the plate bottom, its
    /// velocity relative to the plate (in the kernel's plate frame, its own
    /// velocity). Zero (the default, and the paper's choice) leaves the
    /// term out of the step altogether.
    pub mu_b: f64,
    /// Normal stiffness choice.
    pub stiffness: Stiffness,
    /// Time-step choice.
    pub time_step: TimeStep,
}

impl Default for Params {
    /// [`scenes::FIG1_PLATE`](crate::scenes::FIG1_PLATE).
    fn default() -> Self {
        crate::scenes::FIG1_PLATE
    }
}

/// Most distinct (radius, mass) kinds of bead in one world, background
/// included: the background and up to seven kinds of intruder. Intruders of
/// the same radius and mass share an entry; one more kind is
/// [`Error::TooManySpecies`].
pub const MAX_SPECIES: usize = 8;

/// Validated parameters with `k` and `dt` resolved (physical units), from
/// [`Params::validate`].
///
/// ```
/// use swirl_kernel::Params;
/// let r = Params::default().validate()?;
/// assert_eq!(r.params, Params::default());
/// assert!(r.stiffness > 0.0 && r.dt > 0.0);
/// # Ok::<(), swirl_kernel::Error>(())
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resolved {
    /// The parameters as given.
    pub params: Params,
    /// Normal stiffness `k`.
    pub stiffness: f64,
    /// Time step `dt`.
    pub dt: f64,
    /// Contact duration of two background beads, `t_c = pi / w_d`.
    pub contact_time: f64,
}

impl Resolved {
    /// Every field zero: the parameters of an unconfigured world, which
    /// holds no species and so refuses every bead
    /// ([`Error::Unconfigured`]).
    pub(crate) const UNSET: Resolved = Resolved {
        params: Params {
            bead_radius: 0.0,
            bead_mass: 0.0,
            plate_radius: 0.0,
            amplitude: 0.0,
            omega: 0.0,
            eps: 0.0,
            mu_k: 0.0,
            mu_c: 0.0,
            mu_b: 0.0,
            stiffness: Stiffness::Direct(0.0),
            time_step: TimeStep::Direct(0.0),
        },
        stiffness: 0.0,
        dt: 0.0,
        contact_time: 0.0,
    };
}

/// Largest `mu_k dt` accepted, exclusive: 1 less `2^-20`. At exactly below 1
/// the rounding of `f32` (a few units of `2^-24`) could let one step's
/// friction impulse exceed `|v_t|`; with this margin it cannot (fuzz target
/// `bead_wall`, `docs/robustness.md`).
pub const MU_K_DT_LIMIT: f64 = 1.0 - 1.0 / 1_048_576.0;

/// Largest `(mu_k + mu_b) dt` accepted, exclusive: the same bound as
/// [`MU_K_DT_LIMIT`], for the two viscous frictions together. The bottom
/// friction is evaluated with the half-step velocity, like every
/// velocity-dependent force, so over one step it acts on the half-step
/// velocity as an explicit Euler step, `v <- (1 - mu_b dt) v`: it decays
/// monotonically for `mu_b dt < 1`, reverses `v` above (and grows without
/// bound above 2). A bead at the wall feels both frictions on `v_t`,
/// `v_t <- (1 - (mu_k + mu_b) dt) v_t` at most, hence the sum. Accuracy is
/// a separate matter: the decay rate per step is `mu_b dt` against the
/// exact `-ln(1 - mu_b dt)`, a relative error of about `mu_b dt / 2`
/// (Fig. 1's `dt` with `mu_b = 10 1/s`: `mu_b dt = 1e-4`, error 5e-5).
pub const FRICTION_DT_LIMIT: f64 = MU_K_DT_LIMIT;

/// The largest kinetic-energy gain of one completed two-body collision that
/// the time discretisation causes, in units of `E_n / n²`: `E_n` the normal
/// part of the relative kinetic energy at impact, `n` the pair's steps per
/// contact. Velocity Verlet starts and ends each contact between steps, so
/// even an elastic collision rebounds slightly faster or slower. A scan at
/// `eps = 1` (7 size/mass pairs, 40 impact parameters, 24 entry phases,
/// `n` from 10 to 200) measured at most 3.71 (close to `3 pi² / 8`); this
/// is that with a margin of 1.6 (`docs/robustness.md`).
pub const DISCRETE_COLLISION_GAIN: f64 = 6.0;

/// `true` when a collision of restitution `eps`, resolved by
/// `steps_per_contact` steps, loses more through its dashpot (`1 - eps²` of
/// `E_n`) than the discretisation can add
/// ([`DISCRETE_COLLISION_GAIN`]` / n²` of it): such a collision never gains
/// kinetic energy (fuzz target `collision`). Otherwise it gains at most
/// `DISCRETE_COLLISION_GAIN / n²` of `E_n`.
///
/// ```
/// use swirl_kernel::params::collisions_dissipate;
/// assert!(collisions_dissipate(0.96, 50.0)); // the paper's eps, default resolution
/// assert!(collisions_dissipate(0.998, 50.0));
/// assert!(!collisions_dissipate(0.999, 50.0)); // needs 55 steps per contact
/// assert!(!collisions_dissipate(1.0, 1000.0)); // elastic: no margin at all
/// ```
pub fn collisions_dissipate(eps: f64, steps_per_contact: f64) -> bool {
    1.0 - eps * eps >= DISCRETE_COLLISION_GAIN / (steps_per_contact * steps_per_contact)
        && eps < 1.0
}

/// Bound on the relative kinetic-energy change of one two-body collision
/// that rounding positions to a relative `unit_roundoff` can cause, for
/// beads within `extent` of the origin meeting at relative speed `speed`
/// with `w = sqrt(k / m_eff)` (any consistent units). Each step rounds
/// every coordinate by up to `u |x|`, which moves the overlap by up to `2
/// sqrt(2) u |x|`; over the contact (`pi / w`) the relative speed then
/// drifts by up to `2 sqrt(2) pi w u |x|`, the energy by twice that
/// relative to `speed`. Returned with a margin of 2: `8 sqrt(2) pi w u |x|
/// / speed`. For `f32` near the origin at 150 steps per contact and slow
/// impacts this is ~1e-3 (the `collision` fuzz target met 9e-4); for `f64`
/// it is 1e-12 or less.
///
/// ```
/// use swirl_kernel::params::collision_rounding_gain;
/// let g = collision_rounding_gain(f32::EPSILON as f64 / 2.0, 100.0, 2.0, 1.0);
/// assert!(g > 1e-4 && g < 1e-3);
/// ```
pub fn collision_rounding_gain(unit_roundoff: f64, w: f64, extent: f64, speed: f64) -> f64 {
    8.0 * core::f64::consts::SQRT_2 * PI * w * unit_roundoff * extent / speed
}

fn finite(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite { name, value })
    }
}

/// `value` finite and `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, Error> {
    if finite(name, value)? > 0.0 {
        Ok(value)
    } else {
        Err(Error::NonPositive { name, value })
    }
}

fn non_negative(name: &'static str, value: f64) -> Result<f64, Error> {
    if finite(name, value)? >= 0.0 {
        Ok(value)
    } else {
        Err(Error::Negative { name, value })
    }
}

/// Damping factor `c` of the unclamped linear spring-dashpot,
/// `gamma = c sqrt(m_eff k)`, with `c = -2 ln(eps) / sqrt(pi² + ln² eps)`
/// (docs/physics.md §1, contact ending at zero overlap).
///
/// ```
/// use swirl_kernel::params::damping_factor;
/// assert_eq!(damping_factor(1.0), 0.0);
/// assert!((damping_factor(0.5) - 0.4309).abs() < 1e-4);
/// ```
pub fn damping_factor(eps: f64) -> f64 {
    let l = libm::log(eps);
    -2.0 * l / libm::sqrt(PI * PI + l * l)
}

/// Contact duration `t_c = sqrt(m_eff / k) sqrt(pi² + ln² eps)` of the
/// unclamped law (docs/physics.md §1).
///
/// ```
/// use swirl_kernel::params::contact_time;
/// let t = contact_time(1.0, 1.0, 1.0);
/// assert!((t - core::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn contact_time(m_eff: f64, k: f64, eps: f64) -> f64 {
    let l = libm::log(eps);
    libm::sqrt(m_eff / k) * libm::sqrt(PI * PI + l * l)
}

impl Params {
    /// Checks every value and resolves `k` and `dt`.
    ///
    /// Errors: [`Error::NonFinite`], [`Error::NonPositive`],
    /// [`Error::Negative`] (friction coefficients),
    /// [`Error::RestitutionOutOfRange`], [`Error::TimeStepTooLargeForContact`]
    /// (`dt > t_c / 10` for two background beads; lighter intruders are
    /// checked when they are added), [`Error::TimeStepTooLargeForFriction`]
    /// (`mu_k dt`), [`Error::TimeStepTooLargeForBottomFriction`]
    /// (`(mu_k + mu_b) dt`, [`FRICTION_DT_LIMIT`]).
    ///
    /// ```
    /// use swirl_kernel::{Error, Params};
    /// let p = Params { mu_b: 5.0, ..Params::default() };
    /// assert_eq!(p.validate()?.params.mu_b, 5.0);
    /// let p = Params { mu_b: 1e6, ..Params::default() };
    /// assert!(matches!(p.validate(), Err(Error::TimeStepTooLargeForBottomFriction { .. })));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn validate(&self) -> Result<Resolved, Error> {
        let d = positive("d", self.bead_radius)?;
        let m = positive("m", self.bead_mass)?;
        let plate = positive("R", self.plate_radius)?;
        let a = positive("A", self.amplitude)?;
        let w = positive("w", self.omega)?;
        let eps = finite("eps", self.eps)?;
        if !(eps > 0.0 && eps <= 1.0) {
            return Err(Error::RestitutionOutOfRange { eps });
        }
        let mu_k = non_negative("mu_k", self.mu_k)?;
        non_negative("mu_c", self.mu_c)?;
        let mu_b = non_negative("mu_b", self.mu_b)?;
        if plate <= d {
            return Err(Error::BeadsDoNotFit {
                requested: 1,
                fit: 0,
            });
        }
        let k = match self.stiffness {
            Stiffness::Direct(k) => positive("k", k)?,
            Stiffness::MaxOverlap(frac) => {
                let frac = positive("overlap", frac)?;
                let v = a * w / (frac * d);
                positive("k", m * v * v)?
            }
        };
        let contact = contact_time(0.5 * m, k, eps);
        let dt = match self.time_step {
            TimeStep::Direct(dt) => positive("dt", dt)?,
            TimeStep::PerContact(n) => contact / positive("steps_per_contact", n)?,
        };
        check_time_step(dt, contact)?;
        let mu_k_dt = mu_k * dt;
        if mu_k_dt >= MU_K_DT_LIMIT {
            return Err(Error::TimeStepTooLargeForFriction { mu_k_dt });
        }
        let friction_dt = (mu_k + mu_b) * dt;
        if friction_dt >= FRICTION_DT_LIMIT {
            return Err(Error::TimeStepTooLargeForBottomFriction { friction_dt });
        }
        Ok(Resolved {
            params: *self,
            stiffness: k,
            dt,
            contact_time: contact,
        })
    }
}

/// `dt <= t_c / 10`, or the typed error.
pub(crate) fn check_time_step(dt: f64, contact_time: f64) -> Result<(), Error> {
    let limit = contact_time / 10.0;
    if dt > limit {
        Err(Error::TimeStepTooLargeForContact { dt, limit })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn base() -> Params {
        Params::default()
    }

    #[test]
    fn defaults_resolve_like_physics_md() {
        let r = base().validate().unwrap();
        // k = m (A w / (0.01 d))^2
        let v = 1.8 * 2.0 * PI * 1.2 / 0.003;
        assert!((r.stiffness / (0.39 * v * v) - 1.0).abs() < 1e-12);
        assert!((r.contact_time / r.dt - 50.0).abs() < 1e-9);
    }

    #[test]
    fn closed_forms_agree() {
        // docs/physics.md §1: k = m_eff (pi^2 + ln^2 eps) / t_c^2.
        for eps in [0.3, 0.6, 0.9, 0.96, 1.0] {
            let (m_eff, k) = (0.195, 7.9e6);
            let t = contact_time(m_eff, k, eps);
            let l = libm::log(eps);
            assert!((m_eff * (PI * PI + l * l) / (t * t) / k - 1.0).abs() < 1e-12);
            // gamma = -2 m_eff ln(eps) / t_c
            let gamma = damping_factor(eps) * libm::sqrt(m_eff * k);
            assert!((gamma - (-2.0 * m_eff * l / t)).abs() <= 1e-9 * (1.0 + gamma));
        }
    }

    #[test]
    fn each_bad_value_names_its_key() {
        type Case = (fn(&mut Params), &'static str);
        let cases: [Case; 14] = [
            (|p| p.bead_radius = -1.0, "d"),
            (|p| p.bead_mass = 0.0, "m"),
            (|p| p.plate_radius = f64::NAN, "R"),
            (|p| p.amplitude = f64::INFINITY, "A"),
            (|p| p.omega = -2.0, "w"),
            (|p| p.mu_k = -1.0, "mu_k"),
            (|p| p.mu_c = f64::NAN, "mu_c"),
            (|p| p.mu_b = -1e-3, "mu_b"),
            (|p| p.mu_b = f64::INFINITY, "mu_b"),
            (|p| p.stiffness = Stiffness::Direct(0.0), "k"),
            (|p| p.stiffness = Stiffness::MaxOverlap(-0.01), "overlap"),
            (|p| p.time_step = TimeStep::Direct(0.0), "dt"),
            (
                |p| p.time_step = TimeStep::PerContact(f64::NAN),
                "steps_per_contact",
            ),
            (|p| p.eps = f64::NAN, "eps"),
        ];
        for (set, key) in cases {
            let mut p = base();
            set(&mut p);
            let e = p.validate().unwrap_err();
            let named = match e {
                Error::NonFinite { name, .. }
                | Error::NonPositive { name, .. }
                | Error::Negative { name, .. } => name,
                other => panic!("{key}: unexpected {other:?}"),
            };
            assert_eq!(named, key);
        }
    }

    #[test]
    fn eps_outside_unit_interval() {
        for eps in [0.0, -0.1, 1.0000001, 2.0] {
            let mut p = base();
            p.eps = eps;
            assert_eq!(
                p.validate().unwrap_err(),
                Error::RestitutionOutOfRange { eps }
            );
        }
        let mut p = base();
        p.eps = 1.0;
        assert!(p.validate().is_ok());
    }

    #[test]
    fn time_step_limits() {
        let mut p = base();
        p.time_step = TimeStep::PerContact(9.0);
        assert!(matches!(
            p.validate(),
            Err(Error::TimeStepTooLargeForContact { .. })
        ));
        let mut p = base();
        p.time_step = TimeStep::PerContact(10.0);
        assert!(p.validate().is_ok());
        let mut p = base();
        p.mu_k = 1.0e6;
        assert!(matches!(
            p.validate(),
            Err(Error::TimeStepTooLargeForFriction { .. })
        ));
    }

    #[test]
    fn bottom_friction_limit_counts_both_frictions() {
        let dt = base().validate().unwrap().dt;
        // Alone, just below and at the limit.
        let below = Params {
            mu_k: 0.0,
            mu_b: 0.999 / dt,
            ..base()
        };
        assert!(below.validate().is_ok());
        let at = Params {
            mu_k: 0.0,
            mu_b: 1.0 / dt,
            ..base()
        };
        assert!(matches!(
            at.validate(),
            Err(Error::TimeStepTooLargeForBottomFriction { .. })
        ));
        // Each fine alone, too much together (mu_k dt = 0.098 by default).
        let both = Params {
            mu_b: 0.95 / dt,
            ..base()
        };
        let Err(Error::TimeStepTooLargeForBottomFriction { friction_dt }) = both.validate() else {
            panic!("{:?}", both.validate());
        };
        assert!((friction_dt - (1.0e4 * dt + 0.95)).abs() < 1e-12);
    }

    #[test]
    fn plate_smaller_than_a_bead() {
        let mut p = base();
        p.plate_radius = 0.2;
        assert!(matches!(p.validate(), Err(Error::BeadsDoNotFit { .. })));
    }
}
