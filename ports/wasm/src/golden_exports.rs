//! The golden-digest scene ([`swirl_kernel::golden`]) in every scalar the
//! module has, for `run.mjs` and the browser test to compare with the
//! committed digests.
//!
//! The scene is rebuilt here in a world of the slots' capacity
//! ([`CAPACITY`]) rather than taken from `golden::digest` (capacity 65):
//! that is the very code the slots run, not a second copy of the kernel
//! compiled for another `N`, and it keeps the module half the size. The
//! digest does not depend on the capacity, so the committed values apply.
//!
//! Scalar indices run over `0..swirl_golden_count()` in
//! [`golden::GOLDEN`]'s order, skipping scalars not compiled in.

use crate::slots::CAPACITY;
use rand_core::Rng;
use swirl_kernel::golden::{self, SplitMix64};
use swirl_kernel::{Bead, IntruderAt, Scalar, World, scenes};

/// A golden run: the digest, `None` on any error.
type Run = fn() -> Option<u64>;

/// The scalars compiled in: name and golden run.
const RUNS: &[(&str, Run)] = &[
    ("f32", digest::<f32>),
    #[cfg(feature = "f64")]
    ("f64", digest::<f64>),
    #[cfg(feature = "fixed")]
    ("I16F48", digest::<swirl_kernel::Q16_48>),
    #[cfg(feature = "fixed")]
    ("I32F32", digest::<swirl_kernel::Q32_32>),
];

/// Uniform in `[-1, 1)` from 53 bits, as the golden scene draws velocities.
fn symmetric(rng: &mut SplitMix64) -> f64 {
    let u = (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
    2.0 * u - 1.0
}

/// The golden scene (`golden::scene`: the steel intruder 5 d out at 0.5
/// rad, [`golden::BACKGROUND`] beads placed from [`golden::SEED`], then
/// every bead launched at up to [`golden::SPEED`] per component) in scalar
/// `S`, stepped [`golden::STEPS`] times: its digest, `None` on any error.
#[inline(never)]
fn digest<S: Scalar>() -> Option<u64> {
    let p = golden::params();
    let mut rng = SplitMix64::new(golden::SEED);
    let steel = IntruderAt {
        distance: 5.0 * p.bead_radius,
        angle: 0.5,
        ..scenes::STEEL
    };
    let placed = World::<S, CAPACITY>::place(&p, golden::BACKGROUND, &[steel], &mut rng).ok()?;
    let mut world = World::<S, CAPACITY>::new(&p).ok()?;
    for b in (0..placed.len()).filter_map(|i| placed.bead(i)) {
        let [x, y] = b.position;
        let bead = if b.intruder {
            Bead::intruder(x, y, b.radius, b.mass)
        } else {
            Bead::background(x, y)
        };
        let (vx, vy) = (symmetric(&mut rng), symmetric(&mut rng));
        world
            .add_bead(bead.moving(vx * golden::SPEED, vy * golden::SPEED))
            .ok()?;
    }
    world.run(golden::STEPS).ok()?;
    Some(world.state_digest())
}

/// The name of scalar `i` (empty past the end).
fn name(i: u32) -> &'static str {
    RUNS.get(i as usize).map_or("", |&(n, _)| n)
}

/// Number of scalars compiled in.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_count() -> u32 {
    RUNS.len() as u32
}

/// Runs the golden scene in scalar `i`; its digest, or 0 if the run failed
/// or `i` is out of range.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_digest(i: u32) -> u64 {
    RUNS.get(i as usize)
        .and_then(|&(_, run)| run())
        .unwrap_or(0)
}

/// The committed digest of scalar `i` (0 past the end).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_expected(i: u32) -> u64 {
    golden::expected(name(i)).unwrap_or(0)
}

/// Address of scalar `i`'s name (UTF-8).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_name_ptr(i: u32) -> u32 {
    name(i).as_ptr() as u32
}

/// Length in bytes of scalar `i`'s name.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_name_len(i: u32) -> u32 {
    name(i).len() as u32
}

/// `size_of::<World<S, N>>()` for scalar index `i` and `n` in {64, 375};
/// 0 otherwise.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_world_bytes(i: u32, n: u32) -> u32 {
    use core::mem::size_of;
    use swirl_kernel::World;
    fn bytes<S>(n: u32) -> usize {
        match n {
            64 => size_of::<World<S, 64>>(),
            375 => size_of::<World<S, 375>>(),
            _ => 0,
        }
    }
    let size = match name(i) {
        "f32" => bytes::<f32>(n),
        #[cfg(feature = "f64")]
        "f64" => bytes::<f64>(n),
        #[cfg(feature = "fixed")]
        "I16F48" => bytes::<swirl_kernel::Q16_48>(n),
        #[cfg(feature = "fixed")]
        "I32F32" => bytes::<swirl_kernel::Q32_32>(n),
        _ => 0,
    };
    size as u32
}
