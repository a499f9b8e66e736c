//! Proof by the linker that the kernel code a firmware calls keeps no panic
//! path: set-up by value ([`World::new`], [`World::add_bead`],
//! [`World::place`]) and in place ([`World::empty`], [`World::init`],
//! [`World::place_into`]), the step, the observables and snapshots
//! ([`World::write_state`], [`World::read_state`],
//! [`World::read_state_into`]), and the step of a [`PairListWorld`].
//!
//! The panic handler calls `swirl_kernel_panic_path_survived`, a symbol no
//! library defines. After optimisation (release: LTO, one codegen unit,
//! `panic = "abort"`) the handler is linked only if some call below can
//! still reach a panic — an index out of bounds, an `unwrap`, an overflow
//! check, a division by zero, a formatting path — and then the link fails
//! with "undefined symbol: swirl_kernel_panic_path_survived". Every input
//! passes through [`black_box`], so nothing is folded at compile time.
//!
//! Every scalar is checked: `f32`, `f64`, `Q16_48` and `Q32_32`, at
//! capacity 64 and at the example firmware's 376.
//!
//! A proof covers only the code its target compiles. The fixed-point
//! roots and quotients take another path where `f64` is in hardware
//! (`kernel/src/fixed/exact.rs`: an `f64` estimate corrected exactly), so
//! `check.sh` links this proof for x86_64 Linux as well; other hosts
//! (AArch64, which takes that path too) are not linked here. The proof
//! also says nothing about results: that the estimate path gives the same
//! bits as the integer path is the kernel's unit tests' job (edge values
//! and random inputs) and the golden digests'.
//!
//! Never run: `check.sh` only builds it, for `thumbv7em-none-eabihf`,
//! `thumbv7m-none-eabi`, `thumbv6m-none-eabi` and x86_64 Linux.
#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;
use swirl_kernel::golden::SplitMix64;
use swirl_kernel::scenes::STEEL;
use swirl_kernel::{Bead, IntruderAt, PairListWorld, Params, Q16_48, Q32_32, Scalar, World};

/// Everything a firmware does with the kernel, on opaque inputs, in scalar
/// `S` at capacity `N`; `B` is `World::<S, N>::MAX_STATE_LEN` (a generic
/// array length cannot be computed from `N` on stable Rust).
#[inline(never)]
fn exercise<S: Scalar, const N: usize, const B: usize, const P: usize>() -> u64 {
    let mut p = black_box(Params::default());
    p.plate_radius = black_box(p.plate_radius);
    let mut acc = 0u64;
    if let Ok(mut w) = World::<S, N>::new(&p) {
        let x = black_box(1.0);
        let _ = w.add_bead(Bead::background(x, 0.0).moving(black_box(3.0), 0.0));
        let _ = w.add_bead(Bead::intruder(-x, 0.2, STEEL.radius, STEEL.mass));
        let _ = w.run(black_box(100));
        acc ^= w.state_digest();
    }
    let steel = black_box(IntruderAt {
        distance: 5.0,
        angle: 0.5,
        ..STEEL
    });
    let mut rng = SplitMix64::new(black_box(7));
    let background = black_box(40);
    if let Ok(mut w) = World::<S, N>::place(&p, background, &[steel], &mut rng) {
        acc ^= listed::<S, N, P>(w.clone());
        for _ in 0..black_box(1000) {
            if w.step().is_err() {
                break;
            }
        }
        let o = w.observe();
        acc ^= o.r_cm.to_bits() ^ o.theta_deg.to_bits() ^ o.spin.to_bits();
        for (i, r) in w.intruder_distances(&o) {
            acc ^= i as u64 ^ r.to_bits();
        }
        if let Some(b) = w.bead(black_box(3)) {
            acc ^= b.position[0].to_bits();
        }
        if let Some(a) = w.acceleration(black_box(2)) {
            acc ^= a[1].to_bits();
        }
        let mut buf = [0u8; B];
        if let Ok(n) = w.write_state(&mut buf) {
            let cut = black_box(n);
            if let Ok(mut back) = World::<S, N>::read_state(buf.get(..cut).unwrap_or(&[])) {
                let _ = back.step();
                acc ^= back.state_digest();
            }
        }
        acc ^= w.state_digest() ^ w.steps();
        // The in-place set-up over a used world: restore, re-initialise,
        // place again, step.
        let mut again = World::<S, N>::empty();
        let _ = again.add_bead(Bead::background(black_box(1.0), 0.0));
        if let Ok(n) = w.write_state(&mut buf) {
            let _ = again.read_state_into(buf.get(..black_box(n)).unwrap_or(&[]));
            let _ = again.step();
            acc ^= again.state_digest();
        }
        let _ = again.init(&p);
        let _ = again.add_bead(Bead::background(black_box(0.5), 0.0));
        if again.place_into(&p, background, &[steel], &mut rng).is_ok() {
            let _ = again.run(black_box(10));
        }
        acc ^= again.state_digest() ^ again.observe().r_cm.to_bits();
    }
    acc
}

/// `world` stepped with a pair list of room for `P` pairs (its own frame:
/// the list is not on [`exercise`]'s stack).
#[inline(never)]
fn listed<S: Scalar, const N: usize, const P: usize>(world: World<S, N>) -> u64 {
    let mut w = PairListWorld::<S, N, P>::new(world);
    for _ in 0..black_box(1000) {
        if w.step().is_err() {
            break;
        }
    }
    w.state_digest() ^ w.pairs() as u64
}

/// [`exercise`] in scalar `$s` at capacity `$n`, with a pair list of
/// room for `4 $n` pairs.
macro_rules! exercise {
    ($s:ty, $n:literal) => {
        exercise::<$s, $n, { World::<$s, $n>::MAX_STATE_LEN }, { 4 * $n }>()
    };
}

/// [`exercise`] for every scalar and capacity checked.
fn exercise_all() -> u64 {
    let mut acc = exercise!(f32, 64);
    acc ^= exercise!(f64, 64);
    acc ^= exercise!(Q16_48, 64);
    acc ^= exercise!(Q32_32, 64);
    acc ^= exercise!(f32, 376);
    acc ^= exercise!(Q16_48, 376);
    #[cfg(feature = "canary")]
    {
        // A deliberate panic path (index out of bounds): this build must
        // fail to link, or the check proves nothing.
        let table = black_box([1u64, 2, 3]);
        acc ^= table[black_box(7usize)];
    }
    acc
}

/// The entry point (never run: the binary only has to link).
#[unsafe(no_mangle)]
pub extern "C" fn _start() -> ! {
    black_box(exercise_all());
    loop {
        core::hint::spin_loop();
    }
}

unsafe extern "C" {
    /// Defined nowhere: referencing it fails the link.
    fn swirl_kernel_panic_path_survived() -> !;
}

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    // SAFETY: never executed; the link fails if this is reachable at all.
    unsafe { swirl_kernel_panic_path_survived() }
}

/// The x86_64 Linux build (`check.sh`: the fixed-point exact path) links
/// without `std`; its prebuilt `compiler_builtins` still names an unwinding
/// personality, which `panic = "abort"` never calls.
#[cfg(target_os = "linux")]
#[unsafe(no_mangle)]
pub extern "C" fn rust_eh_personality() {}
