//! The golden-digest scene: one fixed set-up whose state after [`STEPS`]
//! steps must hash to the same [`World::state_digest`] on every target, in
//! debug and release builds, for each scalar type.
//!
//! The scene: the paper's bead and drive ([`Params::default`]) in a smaller
//! plate (`R = 11 d`, so that the beads touch: 57 % covered), the steel
//! intruder ([`scenes::STEEL`]) 5 `d` from the centre and [`BACKGROUND`] background beads placed
//! by [`World::place`] with [`SplitMix64`] seeded with [`SEED`], then every
//! bead given a random velocity of up to [`SPEED`] per component. Set-up
//! runs in `f64` (libm), the steps in the scalar under test.
//!
//! The host test (`kernel/tests/golden.rs`), the Cortex-M firmware
//! (`ports/cortex-m`) and the WASM module (`ports/wasm`) all call
//! [`for_each`] and compare with [`GOLDEN`].
//!
//! ```
//! use swirl_kernel::golden;
//! assert_eq!(golden::expected("f64"), Some(golden::digest::<f64>().unwrap()));
//! ```

use crate::{Bead, BeadState, Error, IntruderAt, Params, Scalar, StepError, World, scenes};
use core::convert::Infallible;
use rand_core::{Rng, TryRng};

/// Background beads in the scene.
pub const BACKGROUND: usize = 64;
/// World capacity: the background beads and the intruder.
pub const CAPACITY: usize = BACKGROUND + 1;
/// Steps run before hashing.
pub const STEPS: u64 = 2000;
/// Seed of the scene's [`SplitMix64`].
pub const SEED: u64 = 0x5157_1e2b_0a11_2026;
/// Largest initial velocity component (physical units: cm/s), about the
/// plate speed `A w`.
pub const SPEED: f64 = 15.0;

/// The committed digests, by [`Scalar::NAME`]. A change to the step that
/// changes any bit of the trajectory changes these; update them only on
/// purpose (and say why in the commit).
pub const GOLDEN: [(&str, u64); 4] = [
    ("f32", 0x81c1_639d_bd4e_52c4),
    ("f64", 0x7840_4856_4e2c_f6c1),
    ("I16F48", 0xac1b_bb00_9188_b231),
    ("I32F32", 0xb10d_611c_740f_3f72),
];

/// The committed digest of scalar `name`, if there is one.
pub fn expected(name: &str) -> Option<u64> {
    GOLDEN.iter().find(|(n, _)| *n == name).map(|&(_, d)| d)
}

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny, fast, portable 64-bit
/// generator, ample for a test scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator with the given state.
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }
}

impl TryRng for SplitMix64 {
    type Error = Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        Ok((self.try_next_u64()? >> 32) as u32)
    }

    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        Ok(z ^ (z >> 31))
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        for chunk in dst.chunks_mut(8) {
            let bytes = self.try_next_u64()?.to_le_bytes();
            for (d, b) in chunk.iter_mut().zip(bytes) {
                *d = b;
            }
        }
        Ok(())
    }
}

/// Why the scene could not be hashed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// The set-up failed (cannot happen for the committed scene).
    Setup(Error),
    /// A step failed.
    Step(StepError),
}

/// The scene's parameters: [`Params::default`] with a plate of 11 `d`.
pub fn params() -> Params {
    Params {
        plate_radius: 3.3,
        ..Params::default()
    }
}

/// Uniform in `[-1, 1)` from 53 random bits.
fn symmetric(rng: &mut SplitMix64) -> f64 {
    let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    2.0 * u - 1.0
}

/// The scene before its first step, built in place by [`scene_into`].
pub fn scene<S: Scalar>() -> Result<World<S, CAPACITY>, Error> {
    let mut world = World::empty();
    scene_into(&mut world)?;
    Ok(world)
}

/// Sets `world` up as the scene before its first step, in place (any
/// earlier state is replaced): the same bits as [`scene`] without a second
/// world on the stack. The beads are placed ([`World::place_into`]), then
/// re-added in bead order, each with its random velocity, to the world set
/// up afresh, as the by-value `launched` of `World` builds them.
pub fn scene_into<S: Scalar>(world: &mut World<S, CAPACITY>) -> Result<(), Error> {
    let p = params();
    let mut rng = SplitMix64::new(SEED);
    let steel = IntruderAt {
        distance: 5.0 * p.bead_radius,
        angle: 0.5,
        ..scenes::STEEL
    };
    world.place_into(&p, BACKGROUND, &[steel], &mut rng)?;
    // About 3 KB of bead states in physical units: what `launched` reads
    // from the placed world, a fraction of a world.
    let placed: [Option<BeadState>; CAPACITY] = core::array::from_fn(|i| world.bead(i));
    let set_up = *world.params();
    world.init(&set_up)?;
    for b in placed.iter().flatten() {
        let [x, y] = b.position;
        let bead = if b.intruder {
            Bead::intruder(x, y, b.radius, b.mass)
        } else {
            Bead::background(x, y)
        };
        let [vx, vy] = [symmetric(&mut rng) * SPEED, symmetric(&mut rng) * SPEED];
        world.add_bead(bead.moving(vx, vy))?;
    }
    Ok(())
}

/// The scene's digest after [`STEPS`] steps in scalar `S`.
///
/// Not inlined, so that the worlds of the different scalars in
/// [`for_each`] do not share one stack frame (on a 64 KiB Cortex-M3).
#[inline(never)]
pub fn digest<S: Scalar>() -> Result<u64, Failure> {
    let mut world = World::empty();
    scene_into::<S>(&mut world).map_err(Failure::Setup)?;
    world.run(STEPS).map_err(Failure::Step)?;
    Ok(world.state_digest())
}

/// One scalar's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// [`Scalar::NAME`].
    pub name: &'static str,
    /// The digest computed here.
    pub digest: Result<u64, Failure>,
    /// The committed digest.
    pub expected: Option<u64>,
}

impl Outcome {
    /// `true` if the computed digest equals the committed one.
    pub fn matches(&self) -> bool {
        matches!((self.digest, self.expected), (Ok(d), Some(e)) if d == e)
    }
}

fn outcome<S: Scalar>() -> Outcome {
    Outcome {
        name: S::NAME,
        digest: digest::<S>(),
        expected: expected(S::NAME),
    }
}

/// The scalars compiled in (`f32`, `f64`, and with feature `fixed` each
/// fixed-point format), in [`GOLDEN`]'s order.
#[cfg(feature = "fixed")]
const RUNS: [fn() -> Outcome; 4] = [
    outcome::<f32>,
    outcome::<f64>,
    outcome::<crate::Q16_48>,
    outcome::<crate::Q32_32>,
];
#[cfg(not(feature = "fixed"))]
const RUNS: [fn() -> Outcome; 2] = [outcome::<f32>, outcome::<f64>];

/// How many scalars [`run`] and [`for_each`] cover.
pub const fn count() -> usize {
    RUNS.len()
}

/// Runs the scene in the `i`-th scalar compiled in (`None` past
/// [`count`]).
pub fn run(i: usize) -> Option<Outcome> {
    RUNS.get(i).map(|f| f())
}

/// Runs the scene in every scalar compiled in, in [`GOLDEN`]'s order.
pub fn for_each(mut visit: impl FnMut(Outcome)) {
    for f in RUNS {
        visit(f());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // First outputs for seed 0 (Vigna's splitmix64.c).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let mut b = [0u8; 3];
        r.fill_bytes(&mut b);
        assert_eq!(b, 0x06c4_5d18_8009_454fu64.to_le_bytes()[..3]);
    }

    /// The state bytes of `w`.
    fn state<S: Scalar>(
        w: &World<S, CAPACITY>,
    ) -> ([u8; World::<f64, CAPACITY>::MAX_STATE_LEN], usize) {
        let mut buf = [0u8; World::<f64, CAPACITY>::MAX_STATE_LEN];
        let n = w.write_state(&mut buf).unwrap();
        (buf, n)
    }

    /// The scene as `World::launched` builds it (by value), which
    /// [`scene_into`] reproduces in place.
    fn launched<S: Scalar>() -> World<S, CAPACITY> {
        let p = params();
        let mut rng = SplitMix64::new(SEED);
        let steel = IntruderAt {
            distance: 5.0 * p.bead_radius,
            angle: 0.5,
            ..scenes::STEEL
        };
        let placed = World::<S, CAPACITY>::place(&p, BACKGROUND, &[steel], &mut rng).unwrap();
        placed
            .launched(|| [symmetric(&mut rng) * SPEED, symmetric(&mut rng) * SPEED])
            .unwrap()
    }

    fn same_in_place<S: Scalar>() {
        let want = state(&launched::<S>());
        // Over an empty world and over a used one.
        let mut w = World::<S, CAPACITY>::empty();
        for _ in 0..2 {
            scene_into(&mut w).unwrap();
            let got = state(&w);
            assert_eq!(got.0[..got.1], want.0[..want.1], "{}", S::NAME);
            w.run(10).unwrap();
        }
    }

    #[test]
    fn scene_into_gives_the_bits_of_the_launched_world() {
        same_in_place::<f32>();
        same_in_place::<f64>();
        #[cfg(feature = "fixed")]
        {
            same_in_place::<crate::Q16_48>();
            same_in_place::<crate::Q32_32>();
        }
    }

    #[test]
    fn scene_is_full_and_touching() {
        let w = scene::<f64>().unwrap();
        assert_eq!(w.len(), CAPACITY);
        assert!(w.bead(0).unwrap().intruder);
    }
}
