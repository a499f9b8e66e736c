//! Cortex-M firmware for QEMU: runs swirl-kernel's golden-digest scene
//! (`swirl_kernel::golden`) in every scalar and prints, over semihosting:
//! - `digest NAME 0x... ok|MISMATCH` per scalar, against the committed table;
//! - `ram NAME N BYTES` = `size_of::<World<S, N>>()` for N = 64 and 375;
//! - `ipbs NAME X` = instructions per bead-step, counted by SysTick under
//!   QEMU `-icount` (calibrated against a loop of known length);
//! - `stack peak N` = the most stack used, from a painted stack.
//!
//! Exits QEMU with status 0 when every digest matches, 1 otherwise (and on
//! panic). `cargo run --release --target thumbv7em-none-eabihf` boots the
//! Cortex-M4F board; see `.cargo/config.toml` for the others.
//!
//! The `swirl_step_*` functions are the step of each scalar as a symbol of
//! its own: `ports/check-no-float.py` walks the call graph from
//! `swirl_step_i16f48` and `swirl_step_i32f32` and fails on any soft-float
//! routine. It also sizes the code reachable from them and from the
//! `swirl_scene_*` functions (one scalar's set-up, steps and digest).

#![no_std]
#![no_main]

use core::mem::size_of;
use cortex_m::peripheral::{SYST, syst::SystClkSource};
use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use swirl_kernel::{Q16_48, Q32_32, Scalar, StepError, World, golden};

/// Pattern painted over the free stack.
const PAINT: u32 = 0x5717_1e55;
/// Bytes left unpainted below the stack pointer at start (this frame).
const MARGIN: usize = 256;

unsafe extern "C" {
    /// Initial stack pointer: the top of RAM (cortex-m-rt's `link.x`).
    static _stack_start: u32;
}

/// The free RAM between the statics (cortex-m-rt's heap start) and
/// [`MARGIN`] bytes below the current stack pointer, as 4-byte aligned
/// addresses `(low, high)`.
fn free_stack() -> (usize, usize) {
    let low = cortex_m_rt::heap_start() as usize;
    let high = (cortex_m::register::msp::read() as usize).saturating_sub(MARGIN) & !3;
    (low.next_multiple_of(4), high)
}

/// Fills the free stack with [`PAINT`].
fn paint_stack() {
    let (low, high) = free_stack();
    for a in (low..high).step_by(4) {
        // SAFETY: `a` is aligned and lies between the end of the statics
        // and MARGIN bytes below this frame: RAM no live object uses.
        unsafe { core::ptr::write_volatile(a as *mut u32, PAINT) };
    }
}

/// Bytes of stack used since [`paint_stack`] (called from the same
/// frame): from the top of RAM down to the lowest word no longer painted.
fn stack_peak() -> usize {
    let (low, high) = free_stack();
    let mut lowest = high;
    for a in (low..high).step_by(4) {
        // SAFETY: as in `paint_stack`; only reads.
        if unsafe { core::ptr::read_volatile(a as *const u32) } != PAINT {
            lowest = a;
            break;
        }
    }
    ((&raw const _stack_start) as usize).saturating_sub(lowest)
}

/// The golden scene's world.
type Scene<S> = World<S, { golden::CAPACITY }>;

/// One step in `f32`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_step_f32(w: &mut Scene<f32>) -> Result<(), StepError> {
    w.step()
}

/// One step in `f64`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_step_f64(w: &mut Scene<f64>) -> Result<(), StepError> {
    w.step()
}

/// One step in `I16F48`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_step_i16f48(w: &mut Scene<Q16_48>) -> Result<(), StepError> {
    w.step()
}

/// One step in `I32F32`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_step_i32f32(w: &mut Scene<Q32_32>) -> Result<(), StepError> {
    w.step()
}

/// The whole golden scene (set-up, steps, digest) in `f32`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_scene_f32() -> Result<u64, golden::Failure> {
    golden::digest::<f32>()
}

/// The whole golden scene in `f64`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_scene_f64() -> Result<u64, golden::Failure> {
    golden::digest::<f64>()
}

/// The whole golden scene in `I16F48`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_scene_i16f48() -> Result<u64, golden::Failure> {
    golden::digest::<Q16_48>()
}

/// The whole golden scene in `I32F32`.
#[unsafe(no_mangle)]
#[inline(never)]
pub fn swirl_scene_i32f32() -> Result<u64, golden::Failure> {
    golden::digest::<Q32_32>()
}

/// SysTick's 24-bit down-counter.
const WRAP: u32 = 1 << 24;

/// Ticks elapsed while `f` runs (assumes fewer than 2^24).
fn ticks(f: impl FnOnce()) -> u32 {
    let start = SYST::get_current();
    f();
    let end = SYST::get_current();
    start.wrapping_sub(end) % WRAP
}

/// Executes `n` times the two instructions `subs; bne` (plus a constant
/// call overhead).
#[inline(never)]
fn spin(n: u32) {
    // SAFETY: a register-only countdown loop: no memory, no stack.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {0}, #1",
            "bne 2b",
            inout(reg) n => _,
            options(nomem, nostack),
        );
    }
}

/// Instructions per SysTick tick: the difference of two spin loops cancels
/// the call overhead.
fn instructions_per_tick() -> f64 {
    let (short, long) = (100_000u32, 1_100_000u32);
    let a = ticks(|| spin(short));
    let b = ticks(|| spin(long));
    2.0 * f64::from(long - short) / f64::from(b.saturating_sub(a).max(1))
}

/// Runs the scene through `step`, timing each step; prints instructions per
/// bead-step and returns whether the digest still matches.
#[inline(never)]
fn measure<S: Scalar>(step: fn(&mut Scene<S>) -> Result<(), StepError>, per_tick: f64) -> bool {
    let mut w = Scene::<S>::empty();
    if golden::scene_into(&mut w).is_err() {
        hprintln!("ipbs {} set-up failed", S::NAME);
        return false;
    }
    let mut total: u64 = 0;
    let mut failed = false;
    for _ in 0..golden::STEPS {
        total += u64::from(ticks(|| failed |= step(&mut w).is_err()));
    }
    let bead_steps = (golden::STEPS * w.len() as u64) as f64;
    let same = !failed && golden::expected(S::NAME) == Some(w.state_digest());
    hprintln!(
        "ipbs {} {:.0} (digest {})",
        S::NAME,
        total as f64 * per_tick / bead_steps,
        if same { "ok" } else { "MISMATCH" }
    );
    same
}

/// Prints the static RAM of the world for N = 64 and N = 375.
fn ram<S: Scalar>() {
    hprintln!(
        "ram {} 64 {} 375 {}",
        S::NAME,
        size_of::<World<S, 64>>(),
        size_of::<World<S, 375>>()
    );
}

#[entry]
fn main() -> ! {
    hprintln!(
        "swirl golden scene on {} ({}): {} beads, {} steps",
        env!("SWIRL_TARGET"),
        env!("SWIRL_BOARD"),
        golden::CAPACITY,
        golden::STEPS
    );
    paint_stack();
    let mut ok = true;
    golden::for_each(|o| {
        let matches = o.matches();
        ok &= matches;
        match o.digest {
            Ok(d) => hprintln!(
                "digest {} {:#018x} {}",
                o.name,
                d,
                if matches { "ok" } else { "MISMATCH" }
            ),
            Err(e) => hprintln!("digest {} failed: {:?}", o.name, e),
        }
    });
    for (name, digest) in [
        ("f32", swirl_scene_f32()),
        ("f64", swirl_scene_f64()),
        ("I16F48", swirl_scene_i16f48()),
        ("I32F32", swirl_scene_i32f32()),
    ] {
        let same = digest
            .ok()
            .is_some_and(|d| golden::expected(name) == Some(d));
        ok &= same;
        if !same {
            hprintln!("scene {} MISMATCH", name);
        }
    }
    ram::<f32>();
    ram::<f64>();
    ram::<Q16_48>();
    ram::<Q32_32>();
    if let Some(mut p) = cortex_m::Peripherals::take() {
        p.SYST.set_clock_source(SystClkSource::Core);
        p.SYST.set_reload(WRAP - 1);
        p.SYST.clear_current();
        p.SYST.enable_counter();
        let per_tick = instructions_per_tick();
        hprintln!("instructions per SysTick tick {:.3}", per_tick);
        ok &= measure::<f32>(swirl_step_f32, per_tick);
        ok &= measure::<f64>(swirl_step_f64, per_tick);
        ok &= measure::<Q16_48>(swirl_step_i16f48, per_tick);
        ok &= measure::<Q32_32>(swirl_step_i32f32, per_tick);
    }
    hprintln!("stack peak {} bytes", stack_peak());
    hprintln!(
        "{}",
        if ok {
            "all digests match"
        } else {
            "DIGEST MISMATCH"
        }
    );
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
