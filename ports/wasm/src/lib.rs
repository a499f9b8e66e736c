//! swirl-kernel as a WebAssembly module (`wasm32-unknown-unknown`, no_std,
//! no allocator) with plain `extern "C"` exports. `pkg/swirl.js` wraps them
//! in an ES-module API; `run.mjs` checks the golden digests under Node.js.
//!
//! - [`input`]: the parameter input, a struct of named keys with a
//!   version, and the table of their names, types and offsets; defaults
//!   and presets from [`swirl_kernel::scenes`]. [`check`] holds it to the
//!   kernel's rules with errors that name the key.
//! - [`slots`]: up to [`slots::SLOTS`] worlds of up to [`slots::CAPACITY`]
//!   beads in static memory, each with its own `f32` views of positions and
//!   radii, a species byte per bead and the observables as `f64`.
//! - [`exports`]: create, step, read and free those worlds; a failed call
//!   returns a status and leaves the kernel's one-line message in
//!   [`message`]'s buffer.
//! - [`golden_exports`]: the golden-digest scene in every compiled scalar.
//!
//! Features: `f64` and `fixed` (both default) add those scalars; built
//! with `--no-default-features` the module has `f32` only.
#![cfg_attr(not(test), no_std)]

pub mod check;
pub mod exports;
pub mod golden_exports;
pub mod input;
mod local;
pub mod message;
pub mod slots;

#[cfg(target_arch = "wasm32")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    core::arch::wasm32::unreachable()
}
