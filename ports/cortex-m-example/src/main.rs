//! Example firmware: the paper's Fig. 1 plate on a Cortex-M.
//!
//! 375 glass beads (radius 0.3 cm, 0.39 g) and one steel intruder (radius
//! 0.67 cm, 10.04 g, placed 6 cm from the centre) in a plate of radius
//! 6.9 cm swirled on a circle of radius 1.8 cm at 1.2 Hz: the intruder
//! migrates towards the cluster's centre of mass. The scalar is `f32` on a
//! Cortex-M4F (`thumbv7em-none-eabihf`) and the fixed-point `Q16_48` on a
//! Cortex-M3 (`thumbv7m-none-eabi`), whose 64 KiB of RAM hold the world.
//!
//! After every drive period it prints the intruder's distance to the
//! background's centre of mass, `r_cm`, `theta`, `w_s` and the cycles per
//! step (see [`cycles`]); after [`PERIODS`] periods, the stack peak (see
//! [`stack`]), then it exits QEMU. `cargo run --release --target
//! thumbv7m-none-eabi` boots QEMU's lm3s6965evb board,
//! `--target thumbv7em-none-eabihf` the mps2-an386 board
//! (`.cargo/config.toml`).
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
use swirl_kernel::{IntruderAt, Params, Scalar, World};

/// The scalar of the step: `f32` where there is an FPU.
#[cfg(target_abi = "eabihf")]
pub type S = f32;
/// The scalar of the step: fixed point `Q16.48` without an FPU.
#[cfg(not(target_abi = "eabihf"))]
pub type S = swirl_kernel::Q16_48;

/// Background beads.
const BACKGROUND: usize = 375;
/// The world's capacity: the background and the intruder. RAM grows
/// linearly with it (`size_of::<World<S, N>>()`).
const N: usize = BACKGROUND + 1;
/// Drive periods to run before exiting: 4, or `SWIRL_PERIODS` at build
/// time.
const PERIODS: u32 = match option_env!("SWIRL_PERIODS") {
    Some(s) => parse(s),
    None => 4,
};

/// A decimal number at compile time (a build error on anything else).
const fn parse(s: &str) -> u32 {
    let (b, mut i, mut n) = (s.as_bytes(), 0, 0u32);
    assert!(!b.is_empty(), "SWIRL_PERIODS: empty");
    while i < b.len() {
        assert!(b[i].is_ascii_digit(), "SWIRL_PERIODS: not a number");
        n = n * 10 + (b[i] - b'0') as u32;
        i += 1;
    }
    n
}
/// Seed of the placement of the background beads.
const SEED: u64 = 1;
/// The steel intruder near the rim (cm, g, rad).
const STEEL: IntruderAt = IntruderAt {
    radius: 0.67,
    mass: 10.04,
    distance: 6.0,
    angle: 0.0,
};

/// The Fig. 1 plate in CGS: `Params::default()` is that set-up.
fn params() -> Params {
    Params::default()
}

#[entry]
fn main() -> ! {
    stack::paint();
    let clock = cycles::Clock::start();
    let p = params();
    let mut rng = SplitMix64::new(SEED);
    let mut world = match World::<S, N>::place(&p, BACKGROUND, &[STEEL], &mut rng) {
        Ok(w) => w,
        Err(e) => {
            log::setup_failed(&e);
            exit(false);
        }
    };
    let r = *world.resolved();
    let period = 2.0 * core::f64::consts::PI / p.omega;
    // Whole steps per drive period, rounded (positive: `as` is exact here).
    let steps_per_period = (period / r.dt + 0.5) as u64;
    log::start(
        S::NAME,
        N,
        core::mem::size_of::<World<S, N>>(),
        r.dt,
        steps_per_period,
    );
    let o = world.observe();
    let first = world
        .intruder_distances(&o)
        .next()
        .map_or(f64::NAN, |(_, d)| d);
    log::period(0, &o, first, 0.0, 0.0);
    let mut last = first;
    for k in 1..=PERIODS {
        let mut ticks = 0u64;
        for _ in 0..steps_per_period {
            let t0 = clock.now();
            let stepped = world.step();
            ticks += clock.since(t0);
            if let Err(e) = stepped {
                log::step_failed(&e, world.steps());
                exit(false);
            }
        }
        let o = world.observe();
        let to_cm = world
            .intruder_distances(&o)
            .next()
            .map_or(f64::NAN, |(_, d)| d);
        last = to_cm;
        let per_step = clock.cycles(ticks) / steps_per_period as f64;
        log::period(k, &o, to_cm, per_step, per_step / N as f64);
    }
    log::end(first, last, stack::peak());
    exit(true);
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
