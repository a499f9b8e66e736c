//! WebAssembly module (`wasm32-unknown-unknown`, no_std, no allocator)
//! exporting swirl-kernel's golden-digest scene, one scalar at a time, for
//! `run.mjs` (Node.js) to compare with the committed digests.
//!
//! Exports (scalar indices `0..swirl_golden_count()`, in
//! `swirl_kernel::golden::GOLDEN`'s order):
//! - `swirl_golden_count() -> u32`;
//! - `swirl_golden_digest(i) -> u64`: runs the scene in scalar `i` and
//!   returns its digest (0 if the run failed);
//! - `swirl_golden_expected(i) -> u64`: the committed digest;
//! - `swirl_golden_name_ptr(i)`, `swirl_golden_name_len(i)`: the scalar's
//!   name (UTF-8 in linear memory);
//! - `swirl_world_bytes(i, n) -> u32`: `size_of::<World<S, N>>()` for
//!   N = 64 or 375 (0 otherwise).
#![no_std]

use core::mem::size_of;
use swirl_kernel::{Q16_48, Q32_32, World, golden};

/// The committed name of scalar `i` (empty past the end).
fn name(i: u32) -> &'static str {
    golden::GOLDEN.get(i as usize).map_or("", |&(n, _)| n)
}

/// Number of scalars compiled in.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_count() -> u32 {
    golden::count() as u32
}

/// Runs the golden scene in scalar `i`; its digest, or 0 if the run failed,
/// `i` is out of range or the scalar is not the one `GOLDEN` names there.
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_digest(i: u32) -> u64 {
    match golden::run(i as usize) {
        Some(o) if o.name == name(i) => o.digest.unwrap_or(0),
        _ => 0,
    }
}

/// The committed digest of scalar `i` (0 past the end).
#[unsafe(no_mangle)]
pub extern "C" fn swirl_golden_expected(i: u32) -> u64 {
    golden::expected(name(i)).unwrap_or(0)
}

/// Address of scalar `i`'s name.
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
    let bytes = match (i, n) {
        (0, 64) => size_of::<World<f32, 64>>(),
        (0, 375) => size_of::<World<f32, 375>>(),
        (1, 64) => size_of::<World<f64, 64>>(),
        (1, 375) => size_of::<World<f64, 375>>(),
        (2, 64) => size_of::<World<Q16_48, 64>>(),
        (2, 375) => size_of::<World<Q16_48, 375>>(),
        (3, 64) => size_of::<World<Q32_32, 64>>(),
        (3, 375) => size_of::<World<Q32_32, 375>>(),
        _ => 0,
    };
    bytes as u32
}

#[cfg(target_arch = "wasm32")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
