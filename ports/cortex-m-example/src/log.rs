//! The firmware's output lines: formatted text over semihosting, or with
//! feature `defmt` defmt frames over semihosting (the same lines once
//! `defmt-print` has decoded them).

use swirl_kernel::{Error, Observables, StepError};

#[cfg(feature = "defmt")]
use defmt_semihosting as _;

#[cfg(not(feature = "defmt"))]
macro_rules! line {
    ($($t:tt)*) => { cortex_m_semihosting::hprintln!($($t)*) };
}
#[cfg(feature = "defmt")]
macro_rules! line {
    ($($t:tt)*) => { defmt::println!($($t)*) };
}

/// The set-up: scalar, capacity, bytes of the world, time step (s), steps
/// per drive period.
pub fn start(scalar: &str, capacity: usize, bytes: usize, dt: f64, steps: u64) {
    line!(
        "swirl fig1 on {}: {} beads in {}, world {} bytes, dt {} s, {} steps per period",
        env!("SWIRL_BOARD"),
        capacity,
        scalar,
        bytes,
        dt,
        steps
    );
}

/// One drive period's observables (cm, deg, rad/s) and timing.
pub fn period(k: u32, o: &Observables, to_cm: f64, per_step: f64, per_bead_step: f64) {
    line!(
        "period {} t {} s: intruder-CM {} cm, r_cm {} cm, theta {} deg, w_s {} rad/s, {} cycles/step, {} cycles/bead-step",
        k,
        o.time as f32,
        to_cm as f32,
        o.r_cm as f32,
        o.theta_deg as f32,
        o.spin as f32,
        per_step as u32,
        per_bead_step as f32
    );
}

/// The intruder's first and last distance to the CM, the stack peak.
pub fn end(first: f64, last: f64, stack: usize) {
    line!(
        "intruder-CM {} -> {} cm ({}), stack peak {} bytes",
        first as f32,
        last as f32,
        if last < first { "inward" } else { "not inward" },
        stack
    );
}

/// Set-up failed.
pub fn setup_failed(e: &Error) {
    #[cfg(not(feature = "defmt"))]
    line!("set-up failed: {}", e);
    #[cfg(feature = "defmt")]
    line!("set-up failed: {}", defmt::Display2Format(e));
}

/// Step `steps` failed.
pub fn step_failed(e: &StepError, steps: u64) {
    #[cfg(not(feature = "defmt"))]
    line!("step {} failed: {}", steps, e);
    #[cfg(feature = "defmt")]
    line!("step {} failed: {}", steps, defmt::Display2Format(e));
}

/// A panic (the kernel's step has no panic path; this is for user code).
pub fn panicked() {
    line!("panic");
}
