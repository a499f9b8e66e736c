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
/// between two lines.
pub fn start(scalar: &str, capacity: usize, bytes: usize, dt: f64, steps: u64) {
    line!(
        "swirl fig1 on {}: {} beads in {}, world {} bytes, dt {} s, a line every {} steps",
        env!("SWIRL_BOARD"),
        capacity,
        scalar,
        bytes,
        dt,
        steps
    );
}

/// The observables after `steps` steps (cm, deg, rad/s) and the cycles
/// per step since the last line.
pub fn report(steps: u64, o: &Observables, to_cm: f64, per_step: f64, per_bead_step: f64) {
    #[cfg(not(feature = "defmt"))]
    line!(
        "step {} t {:.3} s: intruder-CM {:.3} cm, r_cm {:.3} cm, theta {:.1} deg, w_s {:.3} rad/s, {:.0} cycles/step, {:.1} cycles/bead-step",
        steps,
        o.time,
        to_cm,
        o.r_cm,
        o.theta_deg,
        o.spin,
        per_step,
        per_bead_step
    );
    #[cfg(feature = "defmt")]
    line!(
        "step {} t {} s: intruder-CM {} cm, r_cm {} cm, theta {} deg, w_s {} rad/s, {} cycles/step, {} cycles/bead-step",
        steps,
        o.time as f32,
        to_cm as f32,
        o.r_cm as f32,
        o.theta_deg as f32,
        o.spin as f32,
        per_step as u32,
        per_bead_step as f32
    );
}

/// The intruder's first and last distance to the CM, the cycles of one
/// `observe`, the stack peak.
pub fn end(first: f64, last: f64, observe: f64, stack: usize) {
    line!(
        "intruder-CM {} -> {} cm, observe {} cycles, stack peak {} bytes",
        first as f32,
        last as f32,
        observe as u32,
        stack
    );
}

/// Set-up failed.
pub fn setup_failed(e: &Error) {
    line!("set-up failed: {}", e);
}

/// Step `steps` failed.
pub fn step_failed(e: &StepError, steps: u64) {
    line!("step {} failed: {}", steps, e);
}

/// A panic (the kernel's step has no panic path; this is for user code).
pub fn panicked() {
    line!("panic");
}
