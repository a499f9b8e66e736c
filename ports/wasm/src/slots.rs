//! Worlds in static slots, and the views JavaScript reads them through.
//!
//! A slot holds one world of any compiled scalar with capacity
//! [`CAPACITY`]. After every create and step the slot's [`Views`] hold the
//! beads in physical units (plate frame, bead index order: intruders first)
//! and the observables, so JavaScript reads typed-array views of linear
//! memory instead of copies.

use crate::local::Local;
use rand_core::SeedableRng;
use rand_pcg::Pcg64Mcg;
use swirl_kernel::snapshot::SnapshotError;
use swirl_kernel::{Error, IntruderAt, PairListWorld, Params, Scalar, StepError, World};

/// Beads per world, intruders included.
pub const CAPACITY: usize = 1024;
/// Worlds that can exist at once.
pub const SLOTS: usize = 4;
/// Intruders per world.
pub const MAX_INTRUDERS: usize = 4;
/// Room in a world's pair list: 4 pairs per bead (the dense plates list
/// about 2.6).
pub const PAIRS: usize = 4 * CAPACITY;
/// Room for one world's kernel state (`World::write_state`'s bytes): the
/// state of [`CAPACITY`] beads, whatever the scalar.
pub const STATE_BYTES: usize = World::<f64, CAPACITY>::MAX_STATE_LEN;

/// A slot's world: the kernel's world with a pair list, which steps to the
/// same bits as the plain world and faster (docs/web.md, Speed).
pub type Listed<S> = PairListWorld<S, CAPACITY, PAIRS>;

/// Names of the observables, in the order of the views (`f64` each, plate
/// frame, CGS; docs/physics.md §4): `steps`, `dt` (s), `k` (g/s²) and
/// `t_c` (s) are the world's; after them each intruder's distance from
/// the CM (cm), as `intruder_distance`, [`MAX_INTRUDERS`] values (NaN
/// past the last intruder).
pub const OBSERVABLES: [&str; 18] = [
    "time",
    "cm_x",
    "cm_y",
    "cm_vx",
    "cm_vy",
    "r_cm",
    "theta_deg",
    "w_s",
    "e_cm",
    "v_r_mean",
    "kinetic_energy",
    "drive_x",
    "drive_y",
    "steps",
    "dt",
    "k",
    "t_c",
    "intruder_distance",
];

/// Observables in the views: the named ones, the last repeated per
/// intruder.
pub const OBS_LEN: usize = OBSERVABLES.len() - 1 + MAX_INTRUDERS;

/// A scalar type, by the code JavaScript passes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarCode {
    /// `f32`, code 0.
    F32,
    /// `f64`, code 1.
    #[cfg(feature = "f64")]
    F64,
    /// `I16F48`, code 2.
    #[cfg(feature = "fixed")]
    Q16,
    /// `I32F32`, code 3.
    #[cfg(feature = "fixed")]
    Q32,
}

impl ScalarCode {
    /// The scalar of `code`, if this build has it.
    pub fn from_code(code: u32) -> Option<Self> {
        match code {
            0 => Some(Self::F32),
            #[cfg(feature = "f64")]
            1 => Some(Self::F64),
            #[cfg(feature = "fixed")]
            2 => Some(Self::Q16),
            #[cfg(feature = "fixed")]
            3 => Some(Self::Q32),
            _ => None,
        }
    }
}

/// The kernel world that steps a slot's world, by the code the input's
/// `world` key holds ([`crate::input::WORLDS`] names them). Both step to
/// the same bits: a slot always holds a [`Listed`] world, and `Plain`
/// steps its inner [`World`] without the list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum WorldCode {
    /// `pairs`, code 0: [`PairListWorld`], the faster (docs/web.md, Speed).
    Pairs = 0,
    /// `plain`, code 1: the plain [`World`] (the cell list alone).
    Plain = 1,
}

impl WorldCode {
    /// The world of `code`, if there is one.
    pub const fn from_code(code: u32) -> Option<Self> {
        match code {
            0 => Some(Self::Pairs),
            1 => Some(Self::Plain),
            _ => None,
        }
    }
}

/// A world in one of the compiled scalars.
// The variants are tens of kilobytes each, and all live in statics.
#[allow(clippy::large_enum_variant)]
pub enum AnyWorld {
    /// `f32`.
    F32(Listed<f32>),
    /// `f64`.
    #[cfg(feature = "f64")]
    F64(Listed<f64>),
    /// `I16F48`.
    #[cfg(feature = "fixed")]
    Q16(Listed<swirl_kernel::Q16_48>),
    /// `I32F32`.
    #[cfg(feature = "fixed")]
    Q32(Listed<swirl_kernel::Q32_32>),
}

/// `$body` with `$w` bound to the world inside `$any`, whatever its scalar.
macro_rules! each {
    ($any:expr, $w:ident => $body:expr) => {
        match $any {
            AnyWorld::F32($w) => $body,
            #[cfg(feature = "f64")]
            AnyWorld::F64($w) => $body,
            #[cfg(feature = "fixed")]
            AnyWorld::Q16($w) => $body,
            #[cfg(feature = "fixed")]
            AnyWorld::Q32($w) => $body,
        }
    };
}

/// What a slot shows JavaScript (`repr(C)`: fixed offsets).
#[repr(C)]
pub struct Views {
    /// `x, y` per bead (cm, plate frame).
    pub positions: [f32; 2 * CAPACITY],
    /// Contact radius per bead (cm).
    pub radii: [f32; CAPACITY],
    /// Observables, [`OBS_LEN`] values.
    pub observables: [f64; OBS_LEN],
    /// 1 for an intruder, 0 for a background bead.
    pub species: [u8; CAPACITY],
}

const EMPTY_VIEWS: Views = Views {
    positions: [0.0; 2 * CAPACITY],
    radii: [0.0; CAPACITY],
    observables: [0.0; OBS_LEN],
    species: [0; CAPACITY],
};

/// A slot's content. `repr(u32)` with `Empty` = 0 makes an empty slot
/// all zero bytes, so the statics start in `.bss`, not as a quarter
/// megabyte of data segment in the module (as `Option`'s tag would).
#[repr(u32)]
#[allow(clippy::large_enum_variant)] // it lives in a static: no copies to spare
pub enum Slot {
    /// No world.
    Empty = 0,
    /// A world, and the kernel world that steps it.
    World(AnyWorld, WorldCode),
}

/// The worlds.
pub static WORLDS: Local<[Slot; SLOTS]> = Local::new([const { Slot::Empty }; SLOTS]);
/// Their views.
pub static VIEWS: Local<[Views; SLOTS]> = Local::new([EMPTY_VIEWS; SLOTS]);
impl AnyWorld {
    /// An unconfigured world in `scalar` (every bit zero).
    pub const fn empty(scalar: ScalarCode) -> Self {
        match scalar {
            ScalarCode::F32 => AnyWorld::F32(PairListWorld::empty()),
            #[cfg(feature = "f64")]
            ScalarCode::F64 => AnyWorld::F64(PairListWorld::empty()),
            #[cfg(feature = "fixed")]
            ScalarCode::Q16 => AnyWorld::Q16(PairListWorld::empty()),
            #[cfg(feature = "fixed")]
            ScalarCode::Q32 => AnyWorld::Q32(PairListWorld::empty()),
        }
    }

    /// Sets the world up in place with `background` beads and `intruders`,
    /// placed from `seed` with the host's RNG (`Pcg64Mcg::seed_from_u64`),
    /// so that a seed gives the same initial state as `swirl run --seed`.
    /// On error the world is left unusable (the caller empties the slot).
    pub fn place(
        &mut self,
        params: &Params,
        background: usize,
        intruders: &[IntruderAt],
        seed: u64,
    ) -> Result<(), Error> {
        let rng = &mut Pcg64Mcg::seed_from_u64(seed);
        each!(self, w => w.world_mut().place_into(params, background, intruders, rng))
    }

    /// Steps `steps` times with the world `kind`, stopping at the first
    /// error.
    pub fn run(&mut self, steps: u64, kind: WorldCode) -> Result<(), StepError> {
        match kind {
            WorldCode::Pairs => each!(self, w => run(w, steps)),
            WorldCode::Plain => each!(self, w => run_plain(w.world_mut(), steps)),
        }
    }

    /// Writes the kernel state (a checkpoint: the same bytes whichever
    /// world steps it) into `out`; its length.
    pub fn save(&self, out: &mut [u8]) -> Result<usize, SnapshotError> {
        each!(self, w => w.write_state(out))
    }

    /// Reads the kernel state `bytes` into this world (of the scalar the
    /// state was written in); on error the world is unusable.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        each!(self, w => w.world_mut().read_state_into(bytes))
    }

    /// Beads in the world.
    pub fn len(&self) -> usize {
        each!(self, w => w.len())
    }

    /// `true` without beads.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The kernel's state digest.
    pub fn digest(&self) -> u64 {
        each!(self, w => w.state_digest())
    }

    /// Writes the beads and observables into `views`.
    pub fn show(&self, views: &mut Views) {
        each!(self, w => show(w.world(), views))
    }
}

/// Steps `steps` times. A full pair list is no error here: that step is
/// still complete and exact (from the cell list), and the next tries the
/// list again.
fn run<S: Scalar>(w: &mut Listed<S>, steps: u64) -> Result<(), StepError> {
    for _ in 0..steps {
        match w.step() {
            Ok(()) | Err(StepError::PairListFull { .. }) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(())
}

/// Steps the plain world `steps` times (the list beside it is never
/// built).
fn run_plain<S: Scalar, const N: usize>(w: &mut World<S, N>, steps: u64) -> Result<(), StepError> {
    for _ in 0..steps {
        w.step()?;
    }
    Ok(())
}

fn show<S: Scalar, const N: usize>(w: &World<S, N>, v: &mut Views) {
    let beads = (0..w.len()).filter_map(|i| w.bead(i));
    let out = v
        .positions
        .chunks_exact_mut(2)
        .zip(v.radii.iter_mut())
        .zip(v.species.iter_mut());
    for (b, ((p, r), s)) in beads.zip(out) {
        p[0] = b.position[0] as f32;
        p[1] = b.position[1] as f32;
        *r = b.radius as f32;
        *s = u8::from(b.intruder);
    }
    let o = w.observe();
    let res = w.resolved();
    let [ux, uy] = w.drive_direction();
    let head = [
        o.time,
        o.cm[0],
        o.cm[1],
        o.cm_velocity[0],
        o.cm_velocity[1],
        o.r_cm,
        o.theta_deg,
        o.spin,
        o.e_cm,
        o.v_r_mean,
        o.kinetic_energy,
        ux,
        uy,
        w.steps() as f64,
        res.dt,
        res.stiffness,
        res.contact_time,
    ];
    let (first, rest) = v.observables.split_at_mut(head.len());
    first.copy_from_slice(&head);
    rest.fill(f64::NAN);
    for (slot, (_, r)) in rest.iter_mut().zip(w.intruder_distances(&o)) {
        *slot = r;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::check;
    use crate::input::Input;
    use swirl_kernel::scenes;

    /// Fig. 1's dense plate stepped by either world ends on the same bits.
    #[test]
    fn pairs_and_plain_step_to_the_same_digest() {
        let c = check(&Input::of(&scenes::FIG1)).unwrap();
        let digest = |kind| {
            let mut w = Box::new(AnyWorld::empty(ScalarCode::F32));
            let at = c.at.get(..c.intruders).unwrap();
            w.place(&c.params, c.background, at, 4).unwrap();
            w.run(2000, kind).unwrap();
            w.digest()
        };
        assert_eq!(digest(WorldCode::Pairs), digest(WorldCode::Plain));
    }
}
