//! Proof by the linker that the kernel code a firmware calls keeps no panic
//! path: set-up ([`World::new`], [`World::add_bead`], [`World::place`]),
//! the step, the observables and snapshots ([`World::write_state`],
//! [`World::read_state`]).
//!
//! The panic handler calls `swirl_kernel_panic_path_survived`, a symbol no
//! library defines. After optimisation (release: LTO, one codegen unit,
//! `panic = "abort"`) the handler is linked only if some call below can
//! still reach a panic — an index out of bounds, an `unwrap`, an overflow
//! check, a division by zero, a formatting path — and then the link fails
//! with "undefined symbol: swirl_kernel_panic_path_survived". Every input
//! passes through [`black_box`], so nothing is folded at compile time.
//!
//! Never run: `check.sh` only builds it, for `thumbv7em-none-eabihf` and
//! `thumbv6m-none-eabi`, in `f32` and (feature `fixed`) fixed-point.
#![no_std]
#![no_main]

use core::hint::black_box;
use core::panic::PanicInfo;
use swirl_kernel::golden::SplitMix64;
use swirl_kernel::{Bead, IntruderAt, Params, World};

#[cfg(not(feature = "fixed"))]
type S = f32;
#[cfg(feature = "fixed")]
type S = swirl_kernel::Fixed;

/// Capacity of the checked world.
const N: usize = 64;

/// Everything a firmware does with the kernel, on opaque inputs.
fn exercise() -> u64 {
    let mut p = black_box(Params::default());
    p.plate_radius = black_box(p.plate_radius);
    let mut acc = 0u64;
    if let Ok(mut w) = World::<S, N>::new(&p) {
        let x = black_box(1.0);
        let _ = w.add_bead(Bead::background(x, 0.0).moving(black_box(3.0), 0.0));
        let _ = w.add_bead(Bead::intruder(-x, 0.2, 0.67, 10.04));
        let _ = w.run(black_box(100));
        acc ^= w.state_digest();
    }
    let steel = black_box(IntruderAt {
        radius: 0.67,
        mass: 10.04,
        distance: 5.0,
        angle: 0.5,
    });
    let mut rng = SplitMix64::new(black_box(7));
    let background = black_box(40);
    if let Ok(mut w) = World::<S, N>::place(&p, background, &[steel], &mut rng) {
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
        let mut buf = [0u8; World::<S, N>::MAX_STATE_LEN];
        if let Ok(n) = w.write_state(&mut buf) {
            let cut = black_box(n);
            if let Ok(mut back) = World::<S, N>::read_state(buf.get(..cut).unwrap_or(&[])) {
                let _ = back.step();
                acc ^= back.state_digest();
            }
        }
        acc ^= w.state_digest() ^ w.steps();
    }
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
    black_box(exercise());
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
