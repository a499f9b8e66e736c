//! The parameter input of the next create: a `repr(C)` struct of named
//! fields in linear memory, and a table that tells JavaScript each key's
//! name, type and offset, so that `pkg/swirl.js` writes and reads keys by
//! name, never by position. The defaults and presets come from
//! [`swirl_kernel::scenes`].

use crate::local::Local;
use crate::slots::{MAX_INTRUDERS, WorldCode};
use core::f64::consts::PI;
use core::mem::{offset_of, size_of};
use swirl_kernel::scenes::{self, Frequency, Scene};
use swirl_kernel::{IntruderAt, Stiffness, TimeStep};

/// Layout version: bumped whenever a field moves or changes meaning.
/// JavaScript writes the version it was written for into
/// [`Input::version`]; a create refuses any other.
pub const VERSION: u32 = 2;

/// One intruder, in the scenario files' keys and units.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntruderInput {
    /// `D`: radius (cm).
    pub radius: f64,
    /// `M`: mass (g).
    pub mass: f64,
    /// `r0`: start distance from the plate centre (cm).
    pub r0: f64,
    /// `angle_deg`: start direction (degrees from +x).
    pub angle_deg: f64,
}

/// A scenario, in the scenario files' keys and units (CGS). Of each
/// alternative pair (`f`/`w`, `k`/`max_overlap`, `dt`/`steps_per_contact`)
/// exactly one is a number, the other NaN.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Input {
    /// [`VERSION`] of the layout the writer used.
    pub version: u32,
    /// `N`: background beads.
    pub n: u32,
    /// Intruders used, `0..=MAX_INTRUDERS`.
    pub intruders: u32,
    /// `world`: the kernel world that steps it, by its index in
    /// [`WORLDS`] (0 `pairs`, the default; 1 `plain`). Same bits either
    /// way.
    pub world: u32,
    /// `seed` of the placement (`0 ..= 2^63 - 1`, as `swirl run --seed`).
    pub seed: u64,
    /// `d`: background bead radius (cm).
    pub d: f64,
    /// `m`: background bead mass (g).
    pub m: f64,
    /// `R`: plate radius (cm).
    pub plate_radius: f64,
    /// `A`: drive amplitude (cm).
    pub amplitude: f64,
    /// `f`: drive frequency (Hz), or NaN when `w` is given.
    pub f: f64,
    /// `w`: drive angular frequency (rad/s), or NaN when `f` is given.
    pub w: f64,
    /// `eps`: normal restitution, in `(0, 1]`.
    pub eps: f64,
    /// `mu_k`: viscous wall friction (1/s).
    pub mu_k: f64,
    /// `mu_c`: Coulomb wall friction coefficient.
    pub mu_c: f64,
    /// `mu_b`: bottom friction (1/s).
    pub mu_b: f64,
    /// `k`: normal stiffness (g/s²), or NaN when `max_overlap` is given.
    pub k: f64,
    /// `max_overlap`: stiffness as the overlap (fraction of `d`) of a bead
    /// hitting the wall at `A w`, or NaN.
    pub max_overlap: f64,
    /// `dt`: time step (s), or NaN when `steps_per_contact` is given.
    pub dt: f64,
    /// `steps_per_contact`: time step as steps per contact time, or NaN.
    pub steps_per_contact: f64,
    /// The intruders; the first [`Input::intruders`] are used.
    pub intruder: [IntruderInput; MAX_INTRUDERS],
}

const NO_INTRUDER: IntruderInput = IntruderInput {
    radius: f64::NAN,
    mass: f64::NAN,
    r0: f64::NAN,
    angle_deg: 0.0,
};

impl Input {
    /// `scene` as input, seed 1.
    pub const fn of(scene: &Scene) -> Self {
        let p = &scene.params;
        let (f, w) = match scene.frequency {
            Frequency::Hz(f) => (f, f64::NAN),
            Frequency::Angular(w) => (f64::NAN, w),
        };
        let (k, max_overlap) = match p.stiffness {
            Stiffness::Direct(k) => (k, f64::NAN),
            Stiffness::MaxOverlap(x) => (f64::NAN, x),
        };
        let (dt, steps_per_contact) = match p.time_step {
            TimeStep::Direct(dt) => (dt, f64::NAN),
            TimeStep::PerContact(n) => (f64::NAN, n),
        };
        let mut intruder = [NO_INTRUDER; MAX_INTRUDERS];
        let mut i = 0;
        while i < scene.intruders.len() && i < MAX_INTRUDERS {
            let IntruderAt {
                radius,
                mass,
                distance,
                angle,
            } = scene.intruders[i];
            intruder[i] = IntruderInput {
                radius,
                mass,
                r0: distance,
                angle_deg: angle * (180.0 / PI),
            };
            i += 1;
        }
        Self {
            version: VERSION,
            n: scene.beads as u32,
            intruders: i as u32,
            world: WorldCode::Pairs as u32,
            seed: 1,
            d: p.bead_radius,
            m: p.bead_mass,
            plate_radius: p.plate_radius,
            amplitude: p.amplitude,
            f,
            w,
            eps: p.eps,
            mu_k: p.mu_k,
            mu_c: p.mu_c,
            mu_b: p.mu_b,
            k,
            max_overlap,
            dt,
            steps_per_contact,
            intruder,
        }
    }
}

/// The defaults: the Fig. 1 plate without its intruder (`swirl375`).
pub const DEFAULTS: Input = Input::of(&scenes::SWIRL375);

/// The parameter input of the next create.
pub static INPUT: Local<Input> = Local::new(DEFAULTS);

/// How a key is stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Kind {
    /// `f64`.
    F64 = 0,
    /// `u32`.
    U32 = 1,
    /// `u64`.
    U64 = 2,
    /// A name: a `u32` index into the key's list of names ([`WORLDS`]
    /// for `world`, the one such key).
    Name = 3,
}

/// A key of the input: its name (the scenario files'), unit, type, byte
/// offset (in [`Input`], or in each [`IntruderInput`] when `per_intruder`).
#[derive(Clone, Copy, Debug)]
pub struct Key {
    /// The scenario key.
    pub name: &'static str,
    /// Its unit, as the page shows it ("" for none).
    pub unit: &'static str,
    /// Its type.
    pub kind: Kind,
    /// Byte offset.
    pub offset: usize,
    /// `true` for the intruder keys.
    pub per_intruder: bool,
}

const fn key(name: &'static str, unit: &'static str, kind: Kind, offset: usize) -> Key {
    Key {
        name,
        unit,
        kind,
        offset,
        per_intruder: false,
    }
}

const fn intruder_key(name: &'static str, unit: &'static str, offset: usize) -> Key {
    Key {
        name,
        unit,
        kind: Kind::F64,
        offset,
        per_intruder: true,
    }
}

/// Every key, in the order of `swirl presets --show`.
pub const KEYS: [Key; 23] = [
    key("version", "", Kind::U32, offset_of!(Input, version)),
    key("N", "beads", Kind::U32, offset_of!(Input, n)),
    key("intruders", "", Kind::U32, offset_of!(Input, intruders)),
    key("world", "", Kind::Name, offset_of!(Input, world)),
    key("seed", "", Kind::U64, offset_of!(Input, seed)),
    key("d", "cm", Kind::F64, offset_of!(Input, d)),
    key("m", "g", Kind::F64, offset_of!(Input, m)),
    key("R", "cm", Kind::F64, offset_of!(Input, plate_radius)),
    key("A", "cm", Kind::F64, offset_of!(Input, amplitude)),
    key("f", "Hz", Kind::F64, offset_of!(Input, f)),
    key("w", "rad/s", Kind::F64, offset_of!(Input, w)),
    key("eps", "", Kind::F64, offset_of!(Input, eps)),
    key("mu_k", "1/s", Kind::F64, offset_of!(Input, mu_k)),
    key("mu_c", "", Kind::F64, offset_of!(Input, mu_c)),
    key("mu_b", "1/s", Kind::F64, offset_of!(Input, mu_b)),
    key("k", "g/s²", Kind::F64, offset_of!(Input, k)),
    key("max_overlap", "", Kind::F64, offset_of!(Input, max_overlap)),
    key("dt", "s", Kind::F64, offset_of!(Input, dt)),
    key(
        "steps_per_contact",
        "",
        Kind::F64,
        offset_of!(Input, steps_per_contact),
    ),
    intruder_key("D", "cm", offset_of!(IntruderInput, radius)),
    intruder_key("M", "g", offset_of!(IntruderInput, mass)),
    intruder_key("r0", "cm", offset_of!(IntruderInput, r0)),
    intruder_key("angle_deg", "°", offset_of!(IntruderInput, angle_deg)),
];

/// Byte offset of the first intruder in [`Input`].
pub const INTRUDER_OFFSET: usize = offset_of!(Input, intruder);

/// Bytes between two intruders in [`Input::intruder`].
pub const INTRUDER_STRIDE: usize = size_of::<IntruderInput>();

/// The key called `name` (not per intruder).
pub fn unit_of(name: &str) -> &'static str {
    KEYS.iter().find(|k| k.name == name).map_or("", |k| k.unit)
}

/// The names of `world`'s values, by the code [`Input::world`] holds
/// (the host's `world` key: `pairs` is `PairListWorld`, `plain` the cell
/// list alone; the host's `threads` has no counterpart in one thread).
pub const WORLDS: [&str; 2] = ["pairs", "plain"];
