//! The paper's set-ups and the defaults, in CGS (cm, g, s): the one place
//! each of their values is written.
//!
//! Everything here is a `const`, so a firmware can build a `static` world
//! from it. [`Params::default`] is [`FIG1_PLATE`]; the host's presets, the
//! benches, the golden scene and the example firmware read their numbers
//! from here.
//!
//! ```
//! use swirl_kernel::{Params, scenes};
//! assert_eq!(Params::default(), scenes::FIG1.params);
//! let fig7 = scenes::by_name("fig7").unwrap();
//! assert_eq!(fig7.beads, 185);
//! assert!(fig7.params.validate().is_ok());
//! ```

use crate::{IntruderAt, Params, Stiffness, TimeStep};
use core::f64::consts::PI;

/// Background bead radius `d` of every paper set-up (cm): the glass beads
/// of Fig. 1 (the paper calls the radius `d`).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::BEAD_RADIUS, 0.3);
/// ```
pub const BEAD_RADIUS: f64 = 0.3;

/// Background bead mass `m` of every paper set-up (g).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::BEAD_MASS, 0.39);
/// ```
pub const BEAD_MASS: f64 = 0.39;

/// Default normal restitution `eps`, bead-bead and bead-wall (the paper's).
///
/// ```
/// assert_eq!(swirl_kernel::Params::default().eps, swirl_kernel::scenes::EPS);
/// ```
pub const EPS: f64 = 0.96;

/// Default viscous wall friction `mu_k` (1/s).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::MU_K, 1.0e4);
/// ```
pub const MU_K: f64 = 1.0e4;

/// Default Coulomb wall friction `mu_C` (dimensionless).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::MU_C, 0.5);
/// ```
pub const MU_C: f64 = 0.5;

/// Default bottom friction `mu_b` (1/s): none, as in the paper.
///
/// ```
/// assert_eq!(swirl_kernel::scenes::MU_B, 0.0);
/// ```
pub const MU_B: f64 = 0.0;

/// Default stiffness: the maximum overlap, as a fraction of `d`, of a bead
/// hitting the wall at the plate speed `A w` (1 %).
///
/// ```
/// use swirl_kernel::{Stiffness, scenes};
/// assert_eq!(scenes::STIFFNESS, Stiffness::MaxOverlap(scenes::MAX_OVERLAP));
/// ```
pub const STIFFNESS: Stiffness = Stiffness::MaxOverlap(MAX_OVERLAP);

/// [`STIFFNESS`]'s overlap, as a fraction of `d` (dimensionless).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::MAX_OVERLAP, 0.01);
/// ```
pub const MAX_OVERLAP: f64 = 0.01;

/// Default time step: steps per bead-bead contact duration `t_c`.
///
/// ```
/// use swirl_kernel::{TimeStep, scenes};
/// assert_eq!(scenes::TIME_STEP, TimeStep::PerContact(scenes::STEPS_PER_CONTACT));
/// ```
pub const TIME_STEP: TimeStep = TimeStep::PerContact(STEPS_PER_CONTACT);

/// [`TIME_STEP`]'s steps per contact (dimensionless).
///
/// ```
/// assert_eq!(swirl_kernel::scenes::STEPS_PER_CONTACT, 50.0);
/// ```
pub const STEPS_PER_CONTACT: f64 = 50.0;

/// A drive frequency as a set-up states it: in Hz (`f`) or as the angular
/// frequency (`w = 2 pi f`, rad/s).
///
/// ```
/// use swirl_kernel::scenes::Frequency;
/// assert_eq!(Frequency::Hz(1.0).omega(), 2.0 * core::f64::consts::PI);
/// assert_eq!(Frequency::Angular(7.54).omega(), 7.54);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Frequency {
    /// `f` in Hz (1/s).
    Hz(f64),
    /// `w` in rad/s.
    Angular(f64),
}

impl Frequency {
    /// The angular frequency `w` (rad/s): `2 pi f` for [`Frequency::Hz`].
    pub const fn omega(self) -> f64 {
        match self {
            Frequency::Hz(f) => 2.0 * PI * f,
            Frequency::Angular(w) => w,
        }
    }
}

/// Drive frequency of the Fig. 1 plate.
///
/// ```
/// use swirl_kernel::scenes::{FIG1_FREQUENCY, Frequency};
/// assert_eq!(FIG1_FREQUENCY, Frequency::Hz(1.2));
/// ```
pub const FIG1_FREQUENCY: Frequency = Frequency::Hz(1.2);

/// The Fig. 1 plate: the paper's beads ([`BEAD_RADIUS`], [`BEAD_MASS`]) in
/// a plate of radius `R` = 6.9 cm (23 `d`) swirled on a circle of radius
/// `A` = 1.8 cm at [`FIG1_FREQUENCY`], with the default contact and
/// friction constants. [`Params::default`] is this.
///
/// ```
/// use swirl_kernel::scenes::FIG1_PLATE;
/// assert_eq!(FIG1_PLATE.plate_radius, 6.9);
/// assert_eq!(FIG1_PLATE.amplitude, 1.8);
/// let r = FIG1_PLATE.validate()?;
/// assert!((r.contact_time / r.dt - 50.0).abs() < 1e-9);
/// # Ok::<(), swirl_kernel::Error>(())
/// ```
pub const FIG1_PLATE: Params = Params {
    bead_radius: BEAD_RADIUS,
    bead_mass: BEAD_MASS,
    plate_radius: 6.9,
    amplitude: 1.8,
    omega: FIG1_FREQUENCY.omega(),
    eps: EPS,
    mu_k: MU_K,
    mu_c: MU_C,
    mu_b: MU_B,
    stiffness: STIFFNESS,
    time_step: TIME_STEP,
};

/// The steel intruder of Fig. 1: radius `D` = 0.67 cm, mass `M` = 10.04 g
/// (`p = (1 + D/d) / (1 + M/m)` = 0.12 < 1: it migrates inward), started
/// near the rim, 6.0 cm from the plate centre in the drive direction at
/// `t = 0` (angle 0 rad).
///
/// ```
/// use swirl_kernel::scenes::{BEAD_MASS, BEAD_RADIUS, STEEL};
/// let p = (1.0 + STEEL.radius / BEAD_RADIUS) / (1.0 + STEEL.mass / BEAD_MASS);
/// assert!((p - 0.1209).abs() < 1e-4);
/// assert_eq!(STEEL.distance, 6.0);
/// ```
pub const STEEL: IntruderAt = IntruderAt {
    radius: 0.67,
    mass: 10.04,
    distance: 6.0,
    angle: 0.0,
};

/// One of the paper's set-ups: the plate, its background beads and its
/// intruders, in CGS.
///
/// ```
/// use swirl_kernel::scenes::SCENES;
/// for s in SCENES {
///     assert!(s.params.validate().is_ok(), "{}", s.name);
///     assert_eq!(s.params.omega, s.frequency.omega());
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    /// Its name (the host's `--preset`).
    pub name: &'static str,
    /// Number of background beads `N`.
    pub beads: usize,
    /// The plate, drive and contact constants (`params.omega` is
    /// `frequency.omega()`).
    pub params: Params,
    /// The drive frequency as the paper states it.
    pub frequency: Frequency,
    /// The intruders (radius cm, mass g, start distance cm, angle rad).
    pub intruders: &'static [IntruderAt],
}

/// Paper Fig. 1: 375 beads in [`FIG1_PLATE`] with the [`STEEL`] intruder.
///
/// ```
/// use swirl_kernel::scenes::{FIG1, STEEL};
/// assert_eq!((FIG1.beads, FIG1.intruders), (375, &[STEEL][..]));
/// ```
pub const FIG1: Scene = Scene {
    name: "fig1",
    beads: 375,
    params: FIG1_PLATE,
    frequency: FIG1_FREQUENCY,
    intruders: &[STEEL],
};

/// The Fig. 1 set-up without the intruder: the collective swirling
/// cluster (70.9 % of the plate covered, `N d² / R²`).
///
/// ```
/// use swirl_kernel::scenes::{FIG1, SWIRL375};
/// assert_eq!((SWIRL375.beads, SWIRL375.params), (FIG1.beads, FIG1.params));
/// assert!(SWIRL375.intruders.is_empty());
/// ```
pub const SWIRL375: Scene = Scene {
    name: "swirl375",
    intruders: &[],
    ..FIG1
};

/// Drive frequency of the Figs. 4/5 sweeps.
///
/// ```
/// assert_eq!(swirl_kernel::scenes::FIG45_FREQUENCY.omega(), 7.54);
/// ```
pub const FIG45_FREQUENCY: Frequency = Frequency::Angular(7.54);

/// Base of the Figs. 4/5 sweeps (which vary `N` and `A`): `N` = 100 beads
/// in a plate of `R` = 4.5 cm, `A` = 1.5 cm, [`FIG45_FREQUENCY`], no
/// intruder.
///
/// ```
/// use swirl_kernel::scenes::FIG45;
/// assert_eq!((FIG45.beads, FIG45.params.plate_radius, FIG45.params.amplitude), (100, 4.5, 1.5));
/// ```
pub const FIG45: Scene = Scene {
    name: "fig45",
    beads: 100,
    params: Params {
        plate_radius: 4.5,
        amplitude: 1.5,
        omega: FIG45_FREQUENCY.omega(),
        ..FIG1_PLATE
    },
    frequency: FIG45_FREQUENCY,
    intruders: &[],
};

/// Drive frequency of Figs. 7/8 (period `T` = 1 s).
///
/// ```
/// use swirl_kernel::scenes::{FIG7_FREQUENCY, Frequency};
/// assert_eq!(FIG7_FREQUENCY, Frequency::Hz(1.0));
/// ```
pub const FIG7_FREQUENCY: Frequency = Frequency::Hz(1.0);

/// The Fig. 7 intruder, assumed (the paper gives only `p > 1`): radius
/// `D` = 2 `d`, mass `M` = `m` (`p` = 1.5 > 1: it migrates outward),
/// started near the centre, `d` from it.
///
/// ```
/// use swirl_kernel::scenes::{BEAD_MASS, BEAD_RADIUS, FIG7_INTRUDER};
/// let p = (1.0 + FIG7_INTRUDER.radius / BEAD_RADIUS) / (1.0 + FIG7_INTRUDER.mass / BEAD_MASS);
/// assert!((p - 1.5).abs() < 1e-12);
/// ```
pub const FIG7_INTRUDER: IntruderAt = IntruderAt {
    radius: 2.0 * BEAD_RADIUS,
    mass: BEAD_MASS,
    distance: BEAD_RADIUS,
    angle: 0.0,
};

/// Paper Fig. 7 (from its caption): `N` = 185, `R` = 17 `d`, `A` = 1 cm,
/// [`FIG7_FREQUENCY`], `eps` = 0.96, with [`FIG7_INTRUDER`]. Assumed, not
/// in the paper: the Fig. 1 beads.
///
/// ```
/// use swirl_kernel::scenes::{BEAD_RADIUS, FIG7};
/// assert_eq!(FIG7.params.plate_radius, 17.0 * BEAD_RADIUS);
/// assert_eq!(FIG7.params.omega, 2.0 * core::f64::consts::PI);
/// ```
pub const FIG7: Scene = Scene {
    name: "fig7",
    beads: 185,
    params: Params {
        plate_radius: 17.0 * BEAD_RADIUS,
        amplitude: 1.0,
        omega: FIG7_FREQUENCY.omega(),
        ..FIG1_PLATE
    },
    frequency: FIG7_FREQUENCY,
    intruders: &[FIG7_INTRUDER],
};

/// Every scene, in the order the host's `swirl presets` lists them.
///
/// ```
/// let names = swirl_kernel::scenes::SCENES.map(|s| s.name);
/// assert_eq!(names, ["fig1", "swirl375", "fig45", "fig7"]);
/// ```
pub const SCENES: [&Scene; 4] = [&FIG1, &SWIRL375, &FIG45, &FIG7];

/// The scene called `name`, if there is one.
///
/// ```
/// use swirl_kernel::scenes;
/// assert_eq!(scenes::by_name("fig45"), Some(&scenes::FIG45));
/// assert_eq!(scenes::by_name("fig8"), None);
/// ```
pub fn by_name(name: &str) -> Option<&'static Scene> {
    SCENES.into_iter().find(|s| s.name == name)
}
