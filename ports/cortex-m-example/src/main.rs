//! Example firmware: the paper's Fig. 1 plate on a Cortex-M.
//!
//! `swirl_kernel::scenes::FIG1`: 375 glass beads (radius 0.3 cm, 0.39 g)
//! and the steel intruder (radius 0.67 cm, placed 6 cm from the centre)
//! in a plate of radius 6.9 cm swirled on a circle of radius 1.8 cm at
//! 1.2 Hz: the intruder migrates towards the cluster's centre of mass. The scalar is `f32` on a
//! Cortex-M4F (`thumbv7em-none-eabihf`) and the fixed-point `Q16_48` on a
//! Cortex-M3 (`thumbv7m-none-eabi`), whose 64 KiB of RAM hold the world.
//!
//! The world is a static, set up and stepped in place. After every drive
//! period it prints the intruder's distance to the background's centre of
//! mass, `r_cm`, `theta`, `w_s` and the cycles per step (see [`cycles`]);
//! after [`REPORTS`] periods, the stack peak (see [`stack`]), then it
//! exits QEMU. `cargo run --release --target thumbv7m-none-eabi` boots
//! QEMU's lm3s6965evb board, `--target thumbv7em-none-eabihf` the
//! mps2-an386 board (`.cargo/config.toml`).
//!
//! With feature `defmt` the lines go out as defmt frames over semihosting:
//! pipe QEMU's output into `defmt-print -e target/.../swirl-cortex-m-example`.

#![no_std]
#![no_main]

mod cycles;
mod log;
mod stack;

use cortex_m_rt::entry;
use cortex_m_semihosting::debug;
use swirl_kernel::golden::SplitMix64;
use swirl_kernel::{Scalar, World, scenes};

/// The scalar of the step: `f32` where there is an FPU.
#[cfg(target_abi = "eabihf")]
pub type S = f32;
/// The scalar of the step: fixed point `Q16.48` without an FPU.
#[cfg(not(target_abi = "eabihf"))]
pub type S = swirl_kernel::Q16_48;

/// Background beads: those of Fig. 1.
const BACKGROUND: usize = scenes::FIG1.beads;
/// The world's capacity: the background and the intruder. RAM grows
/// linearly with it (`size_of::<World<S, N>>()`).
const N: usize = BACKGROUND + 1;
/// Seed of the placement of the background beads.
const SEED: u64 = 1;
/// Lines printed after the one at the start: 4, or `SWIRL_REPORTS` at
/// build time.
const REPORTS: u64 = match option_env!("SWIRL_REPORTS") {
    Some(s) => parse(s),
    None => 4,
};
/// Steps between two lines: one drive period, or `SWIRL_REPORT_STEPS` at
/// build time.
const REPORT_STEPS: Option<u64> = match option_env!("SWIRL_REPORT_STEPS") {
    Some(s) => Some(parse(s)),
    None => None,
};

#[entry]
fn main() -> ! {
    // cortex-m-rt turns this into a `&'static mut`: the world lives in RAM
    // beside the other statics, built at compile time (`World::empty` is
    // `const`), and is set up and stepped in place, never on the stack.
    static mut WORLD: World<S, N> = World::empty();
    stack::paint();
    let clock = cycles::Clock::start();
    let world = WORLD;
    let p = scenes::FIG1.params;
    if let Err(e) = world.place_into(
        &p,
        BACKGROUND,
        scenes::FIG1.intruders,
        &mut SplitMix64::new(SEED),
    ) {
        log::setup_failed(&e);
        exit(false);
    }
    let period = 2.0 * core::f64::consts::PI / p.omega;
    // Whole steps per drive period, rounded (positive: `as` is exact here).
    let every = REPORT_STEPS.unwrap_or((period / world.resolved().dt + 0.5) as u64);
    log::start(
        S::NAME,
        N,
        core::mem::size_of::<World<S, N>>(),
        world.resolved().dt,
        every,
    );
    let (first, _) = report(world, &clock, 0.0);
    let mut last = first;
    let mut observe = 0.0;
    for _ in 0..REPORTS {
        let mut ticks = 0u64;
        for _ in 0..every {
            let t0 = clock.now();
            let stepped = world.step();
            ticks += clock.since(t0);
            if let Err(e) = stepped {
                log::step_failed(&e, world.steps());
                exit(false);
            }
        }
        (last, observe) = report(world, &clock, clock.cycles(ticks) / every as f64);
    }
    log::end(first, last, observe, stack::peak());
    exit(true);
}

/// Prints one line: the observables and `per_step` cycles; returns the
/// intruder's distance to the CM and the cycles `observe` took.
fn report(world: &World<S, N>, clock: &cycles::Clock, per_step: f64) -> (f64, f64) {
    let t0 = clock.now();
    let o = world.observe();
    let observe = clock.cycles(clock.since(t0));
    let to_cm = world
        .intruder_distances(&o)
        .next()
        .map_or(f64::NAN, |(_, d)| d);
    log::report(world.steps(), &o, to_cm, per_step, per_step / N as f64);
    (to_cm, observe)
}

/// A decimal number at compile time (a build error on anything else).
const fn parse(s: &str) -> u64 {
    let (b, mut i, mut n) = (s.as_bytes(), 0, 0u64);
    assert!(!b.is_empty(), "not a number");
    while i < b.len() {
        assert!(b[i].is_ascii_digit(), "not a number");
        n = n * 10 + (b[i] - b'0') as u64;
        i += 1;
    }
    n
}

/// Ends the QEMU session (semihosting) with status 0 or 1.
fn exit(ok: bool) -> ! {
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
fn panic(_: &core::panic::PanicInfo) -> ! {
    log::panicked();
    exit(false);
}
