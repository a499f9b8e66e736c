//! The input's values against the kernel's rules, before any world is
//! touched: each refusal is an [`InputError`] that names the scenario key
//! as the user wrote it (`N`, `intruders[0].r0`) and says why with the
//! numbers and units (`r0 + D = 7.17 cm exceeds R = 6.9 cm`).

use crate::input::{Input, IntruderInput, VERSION, WORLDS, unit_of};
use crate::slots::{CAPACITY, MAX_INTRUDERS, WorldCode};
use core::f64::consts::PI;
use core::fmt;
use swirl_kernel::params::contact_time;
use swirl_kernel::{Error, IntruderAt, Params, Stiffness, TimeStep};

/// A scenario the module refuses, with the key it is about.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputError {
    /// The writer used another layout version.
    Version {
        /// Version written.
        got: u32,
    },
    /// `world` holds no world's code.
    World {
        /// Code written.
        got: u32,
    },
    /// `N` is 0.
    NoBeads,
    /// More intruders than the module holds.
    TooManyIntruders {
        /// Intruders asked for.
        requested: u32,
    },
    /// More beads than a world holds.
    Capacity {
        /// Background beads and intruders.
        total: u64,
    },
    /// Neither or both keys of an alternative pair (`f`/`w`, ...) given.
    OneOf {
        /// The key shown by default.
        key: &'static str,
        /// Its alternative.
        other: &'static str,
        /// `true` if both were given.
        both: bool,
    },
    /// A value outside its range: `what` is "is not finite", "must be
    /// positive", "must not be negative".
    Value {
        /// The key.
        key: &'static str,
        /// Intruder index, for the intruder keys.
        intruder: Option<usize>,
        /// The value given.
        value: f64,
        /// Why it is refused.
        what: &'static str,
    },
    /// An intruder reaches past the rim.
    OutsidePlate {
        /// Intruder index.
        intruder: usize,
        /// `r0 + D` (cm).
        reach: f64,
        /// `R` (cm).
        plate: f64,
    },
    /// An intruder so light that the time step under-resolves its contact.
    TooLight {
        /// Intruder index.
        intruder: usize,
        /// `M` (g).
        mass: f64,
        /// The time step (s).
        dt: f64,
        /// A tenth of its contact time (s).
        limit: f64,
    },
    /// The kernel refused the parameters or the placement.
    Kernel {
        /// The key it is about (`""` if none).
        key: &'static str,
        /// Intruder index, for the intruder keys.
        intruder: Option<usize>,
        /// The kernel's error.
        error: Error,
    },
}

impl InputError {
    /// The scenario key: `intruders[i].` and the key for intruder keys.
    pub fn key(&self) -> (&'static str, Option<usize>) {
        match *self {
            InputError::Version { .. } => ("version", None),
            InputError::World { .. } => ("world", None),
            InputError::NoBeads | InputError::Capacity { .. } => ("N", None),
            InputError::TooManyIntruders { .. } => ("intruders", None),
            InputError::OneOf { key, .. } => (key, None),
            InputError::Value { key, intruder, .. } | InputError::Kernel { key, intruder, .. } => {
                (key, intruder)
            }
            InputError::OutsidePlate { intruder, .. } => ("r0", Some(intruder)),
            InputError::TooLight { intruder, .. } => ("M", Some(intruder)),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            InputError::Version { got } => write!(
                f,
                "input layout version {got}: this module reads version {VERSION} (load the swirl.js built with it)"
            ),
            InputError::World { got } => {
                write!(f, "world code {got} names no world: give ")?;
                for (i, name) in WORLDS.iter().enumerate() {
                    let sep = if i == 0 { "" } else { ", " };
                    write!(f, "{sep}{i} ({name})")?;
                }
                Ok(())
            }
            InputError::NoBeads => write!(f, "N = 0: the plate needs at least 1 background bead"),
            InputError::TooManyIntruders { requested } => write!(
                f,
                "{requested} intruders: a world holds at most {MAX_INTRUDERS}"
            ),
            InputError::Capacity { total } => write!(
                f,
                "N = {total} beads with the intruders exceed the world's capacity of {CAPACITY}"
            ),
            InputError::OneOf { key, other, both } => {
                if both {
                    write!(f, "give {key} or {other}, not both")
                } else {
                    write!(f, "{key} is missing (give {key} or {other})")
                }
            }
            InputError::Value {
                key, value, what, ..
            } => {
                let unit = unit_of(key);
                let sep = if unit.is_empty() || !value.is_finite() {
                    ""
                } else {
                    " "
                };
                let unit = if value.is_finite() { unit } else { "" };
                write!(f, "{key} = {value}{sep}{unit} {what}")
            }
            InputError::OutsidePlate { reach, plate, .. } => {
                write!(f, "r0 + D = {reach} cm exceeds R = {plate} cm")
            }
            InputError::TooLight {
                mass, dt, limit, ..
            } => write!(
                f,
                "M = {mass} g is so light that dt = {dt:e} s exceeds a tenth of its contact time ({limit:e} s); raise M or lower the time step"
            ),
            InputError::Kernel { error, .. } => write!(f, "{error}"),
        }
    }
}

/// What a create needs: the kernel's parameters, the intruders placed,
/// the background beads and the seed.
pub struct Checked {
    /// Parameters, valid ([`Params::validate`] passed).
    pub params: Params,
    /// The intruders; the first `intruders` are used.
    pub at: [IntruderAt; MAX_INTRUDERS],
    /// Intruders used.
    pub intruders: usize,
    /// Background beads.
    pub background: usize,
    /// Placement seed.
    pub seed: u64,
    /// The kernel world that steps it.
    pub world: WorldCode,
}

fn value(
    key: &'static str,
    intruder: Option<usize>,
    v: f64,
    ok: fn(f64) -> bool,
    what: &'static str,
) -> Result<f64, InputError> {
    if !v.is_finite() {
        return Err(InputError::Value {
            key,
            intruder,
            value: v,
            what: "is not a finite number",
        });
    }
    if ok(v) {
        Ok(v)
    } else {
        Err(InputError::Value {
            key,
            intruder,
            value: v,
            what,
        })
    }
}

fn positive(key: &'static str, intruder: Option<usize>, v: f64) -> Result<f64, InputError> {
    value(key, intruder, v, |v| v > 0.0, "must be positive")
}

fn non_negative(key: &'static str, intruder: Option<usize>, v: f64) -> Result<f64, InputError> {
    value(key, intruder, v, |v| v >= 0.0, "must not be negative")
}

/// One of the pair `(key, a)`, `(other, b)`: NaN means not given.
fn one_of(
    (key, a): (&'static str, f64),
    (other, b): (&'static str, f64),
) -> Result<Result<f64, f64>, InputError> {
    match (a.is_nan(), b.is_nan()) {
        (false, true) => positive(key, None, a).map(Ok),
        (true, false) => positive(other, None, b).map(Err),
        (both, _) => Err(InputError::OneOf {
            key,
            other,
            both: !both,
        }),
    }
}

/// The scenario key a kernel error names (the kernel calls `max_overlap`
/// "overlap" and always checks `w`, which the user may have given as `f`).
fn kernel_key(e: &Error, hz: bool) -> &'static str {
    match *e {
        Error::NonFinite { name, .. }
        | Error::NonPositive { name, .. }
        | Error::Negative { name, .. } => match name {
            "overlap" => "max_overlap",
            "w" if hz => "f",
            n => n,
        },
        Error::RestitutionOutOfRange { .. } => "eps",
        Error::TimeStepTooLargeForFriction { .. } => "mu_k",
        Error::TimeStepTooLargeForBottomFriction { .. } => "mu_b",
        Error::CapacityExceeded { .. } => "N",
        Error::BeadsDoNotFit {
            requested: 1,
            fit: 0,
        } => "R",
        Error::BeadsDoNotFit { .. } => "N",
        Error::PlateTooLargeForScalar { .. } => "R",
        _ => "",
    }
}

/// `input` checked: every value in range, the kernel's parameters valid
/// and every intruder inside the plate and resolved by the time step.
pub fn check(input: &Input) -> Result<Checked, InputError> {
    if input.version != VERSION {
        return Err(InputError::Version { got: input.version });
    }
    let world = WorldCode::from_code(input.world).ok_or(InputError::World { got: input.world })?;
    let k = input.intruders as usize;
    if k > MAX_INTRUDERS {
        return Err(InputError::TooManyIntruders {
            requested: input.intruders,
        });
    }
    if input.n == 0 {
        return Err(InputError::NoBeads);
    }
    let total = u64::from(input.n) + k as u64;
    if total > CAPACITY as u64 {
        return Err(InputError::Capacity { total });
    }
    let hz = input.w.is_nan();
    let omega = match one_of(("f", input.f), ("w", input.w))? {
        Ok(f) => 2.0 * PI * f,
        Err(w) => w,
    };
    let stiffness = match one_of(("max_overlap", input.max_overlap), ("k", input.k))? {
        Ok(x) => Stiffness::MaxOverlap(x),
        Err(k) => Stiffness::Direct(k),
    };
    let time_step = match one_of(
        ("steps_per_contact", input.steps_per_contact),
        ("dt", input.dt),
    )? {
        Ok(n) => TimeStep::PerContact(n),
        Err(dt) => TimeStep::Direct(dt),
    };
    let params = Params {
        bead_radius: input.d,
        bead_mass: input.m,
        plate_radius: input.plate_radius,
        amplitude: input.amplitude,
        omega,
        eps: input.eps,
        mu_k: input.mu_k,
        mu_c: input.mu_c,
        mu_b: input.mu_b,
        stiffness,
        time_step,
    };
    let resolved = params.validate().map_err(|error| InputError::Kernel {
        key: kernel_key(&error, hz),
        intruder: None,
        error,
    })?;
    let mut at = [IntruderAt {
        radius: 0.0,
        mass: 0.0,
        distance: 0.0,
        angle: 0.0,
    }; MAX_INTRUDERS];
    for (i, (b, out)) in input.intruder.iter().zip(at.iter_mut()).take(k).enumerate() {
        *out = intruder(i, b, &params, resolved.stiffness, resolved.dt)?;
    }
    Ok(Checked {
        params,
        at,
        intruders: k,
        background: input.n as usize,
        seed: input.seed,
        world,
    })
}

/// Intruder `i` in range, inside the plate and resolved by `dt`.
fn intruder(
    i: usize,
    b: &IntruderInput,
    p: &Params,
    stiffness: f64,
    dt: f64,
) -> Result<IntruderAt, InputError> {
    let at = Some(i);
    let radius = positive("D", at, b.radius)?;
    let mass = positive("M", at, b.mass)?;
    let r0 = non_negative("r0", at, b.r0)?;
    let angle = value("angle_deg", at, b.angle_deg, |_| true, "")?;
    if r0 + radius > p.plate_radius {
        return Err(InputError::OutsidePlate {
            intruder: i,
            reach: r0 + radius,
            plate: p.plate_radius,
        });
    }
    let limit = contact_time(0.5 * mass.min(p.bead_mass), stiffness, p.eps) / 10.0;
    if dt > limit {
        return Err(InputError::TooLight {
            intruder: i,
            mass,
            dt,
            limit,
        });
    }
    Ok(IntruderAt {
        radius,
        mass,
        distance: r0,
        angle: angle.to_radians(),
    })
}

/// The intruder whose placement the kernel refused, by bead index
/// (intruders come first).
pub fn placement_key(e: &Error, intruders: usize) -> (&'static str, Option<usize>) {
    match *e {
        Error::OutsidePlate { bead } if bead < intruders => ("r0", Some(bead)),
        Error::Overlap { j, .. } if j < intruders => ("r0", Some(j)),
        ref e => (kernel_key(e, true), None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::{DEFAULTS, Input};
    use swirl_kernel::scenes;

    fn refused(f: impl FnOnce(&mut Input)) -> (InputError, String) {
        let mut input = Input::of(&scenes::FIG1);
        f(&mut input);
        let e = check(&input).err().expect("refused");
        (e, e.to_string())
    }

    #[test]
    fn the_presets_pass() {
        for s in scenes::SCENES {
            assert!(check(&Input::of(s)).is_ok(), "{}", s.name);
        }
        assert!(check(&DEFAULTS).is_ok());
    }

    #[test]
    fn refusals_name_the_key_with_units() {
        let (e, t) = refused(|i| i.intruder[0].radius = 1.17);
        assert_eq!(e.key(), ("r0", Some(0)));
        assert_eq!(t.as_str(), "r0 + D = 7.17 cm exceeds R = 6.9 cm");
        let (e, t) = refused(|i| i.n = 0);
        assert_eq!(
            (e.key(), t.as_str()),
            (
                ("N", None),
                "N = 0: the plate needs at least 1 background bead"
            )
        );
        let (e, t) = refused(|i| i.f = 0.0);
        assert_eq!(
            (e.key(), t.as_str()),
            (("f", None), "f = 0 Hz must be positive")
        );
        let (e, t) = refused(|i| i.intruder[0].mass = f64::NAN);
        assert_eq!(
            (e.key(), t.as_str()),
            (("M", Some(0)), "M = NaN is not a finite number")
        );
        let (e, t) = refused(|i| i.eps = 0.0);
        assert_eq!(
            (e.key(), t.as_str()),
            (("eps", None), "eps = 0 is outside (0, 1]")
        );
        let (e, _) = refused(|i| i.max_overlap = -1.0);
        assert_eq!(e.key(), ("max_overlap", None));
        let (e, t) = refused(|i| i.w = 7.0);
        assert_eq!(
            (e.key(), t.as_str()),
            (("f", None), "give f or w, not both")
        );
        let (e, _) = refused(|i| i.n = 2000);
        assert_eq!(e.key(), ("N", None));
        let (e, _) = refused(|i| i.version = 0);
        assert_eq!(e.key(), ("version", None));
        let (e, t) = refused(|i| i.world = 2);
        assert_eq!(
            (e.key(), t.as_str()),
            (
                ("world", None),
                "world code 2 names no world: give 0 (pairs), 1 (plain)"
            )
        );
        let (e, _) = refused(|i| i.mu_b = 1e9);
        assert_eq!(e.key(), ("mu_b", None));
    }
}
