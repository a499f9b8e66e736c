//! Unit tests of the world that need its private parts: the worlds set up
//! in place, and the lazily rebuilt cell list.

mod in_place;
mod lazy_grid;

use crate::{IntruderAt, Params, Scalar, World, golden::SplitMix64};

/// The default scene's 375 beads at 71 % cover with an intruder that
/// crosses cells (0.95 cm, 3 g, 1.5 cm from the centre) and bottom friction
/// (`mu_b = 2`), launched with random velocities up to 10 cm/s per axis
/// from `SplitMix64::new(seed)`: a dense plate to step worlds against each
/// other.
pub(crate) fn dense_plate<S: Scalar>(seed: u64) -> World<S, 376> {
    let p = Params {
        mu_b: 2.0,
        ..Params::default()
    };
    let mut rng = SplitMix64::new(seed);
    let big = IntruderAt {
        radius: 0.95,
        mass: 3.0,
        distance: 1.5,
        angle: 0.0,
    };
    let placed = World::<S, 376>::place(&p, 375, &[big], &mut rng).unwrap();
    placed
        .launched(|| {
            use rand_core::Rng;
            let mut u = || (rng.next_u32() as f64 / u32::MAX as f64 - 0.5) * 20.0;
            [u(), u()]
        })
        .unwrap()
}
