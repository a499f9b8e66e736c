//! Prints `size_of::<World<S, N>>()` for N = 64 and N = 375 in every scalar
//! on the target it runs on, in the Cortex-M firmware's format
//! (`ram NAME 64 BYTES 375 BYTES`, `ports/cortex-m/src/main.rs`), after a
//! line naming the target's architecture and pointer width.
//! `bash ports/embedded-counts.sh` runs it on the host and writes its lines
//! to `docs/data/embedded.json` beside the 32-bit ones:
//! `cargo run -p swirl-kernel --features fixed --example world_bytes`.

use core::mem::size_of;
use swirl_kernel::{Q16_48, Q32_32, Scalar, World};

fn ram<S: Scalar>() {
    println!(
        "ram {} 64 {} 375 {}",
        S::NAME,
        size_of::<World<S, 64>>(),
        size_of::<World<S, 375>>()
    );
}

fn main() {
    println!(
        "world sizes on {} ({}-bit pointers)",
        std::env::consts::ARCH,
        usize::BITS
    );
    ram::<f32>();
    ram::<f64>();
    ram::<Q16_48>();
    ram::<Q32_32>();
}
