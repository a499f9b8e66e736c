//! Check (b): the short horizon. Kernel and reference start from the same
//! state and step side by side; the RMS position difference (units of `d`)
//! grows from rounding at an exponential rate, the largest Lyapunov
//! exponent of the dynamics.
//!
//! The common start is the kernel's own state after a warm-up from the
//! scenario's placement (so that contacts are active from the first step;
//! from the lattice at rest nothing collides for a while), read back and
//! handed to the reference with its clock.

use super::bridge::{Tamper, placed, reference_of, rms_difference};
use super::stepped::Stepped;
use crate::scenario::Scenario;
use crate::stats::line_fit;
use swirl_kernel::{Error, Scalar};

/// RMS threshold that counts as "the trajectories have parted", in `d`.
pub(crate) const PARTED: f64 = 1e-3;
/// The f64 kernel must stay within this many `d` ...
pub(crate) const CLOSE: f64 = 1e-9;
/// ... for at least this many steps.
pub(crate) const CLOSE_STEPS: u64 = 1000;

/// The divergence curve and what is read off it.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Divergence {
    /// Kernel scalar.
    pub(crate) scalar: &'static str,
    /// Time step (scenario time units).
    pub(crate) dt: f64,
    /// Warm-up steps before the common start.
    pub(crate) warmup_steps: u64,
    /// `(steps since the start, RMS difference in d)`, every few steps.
    pub(crate) curve: Vec<(u64, f64)>,
    /// First step with RMS above [`CLOSE`], if any.
    pub(crate) first_above_close: Option<u64>,
    /// First step with RMS above [`PARTED`], if any.
    pub(crate) first_above_parted: Option<u64>,
    /// Fitted growth rate of `ln RMS` (1 / time unit), over RMS between
    /// `100 u` (`u` the scalar's unit roundoff) and [`PARTED`].
    pub(crate) lyapunov: Option<f64>,
    /// Steps stepped side by side.
    pub(crate) steps: u64,
}

/// Runs the two side by side for at most `max_steps`, stopping soon after
/// the RMS passes [`PARTED`] (at 10 × [`PARTED`]) or the kernel stops.
/// `on_steps` is told how many steps were taken, for progress.
pub(crate) fn check<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    warmup_steps: u64,
    max_steps: u64,
    tamper: Tamper<'_, S, N>,
    on_steps: &(dyn Fn(u64) + Sync),
) -> Result<Divergence, Error> {
    let mut world = Stepped::new(
        scenario.run.world,
        placed::<S, N>(scenario, scenario.run.seed)?,
    );
    tamper(world.world_mut());
    let warm = world.run(warmup_steps).is_ok();
    // The kernel's stored forces saw the half-step velocities; the common
    // start is the state as read back, so both evaluate it afresh.
    world.world_mut().reevaluate_forces();
    let mut reference = reference_of(world.world());
    let mut out = Divergence {
        scalar: S::NAME,
        dt: reference.constants.dt,
        warmup_steps,
        ..Divergence::default()
    };
    if !warm {
        out.first_above_close = Some(0);
        out.first_above_parted = Some(0);
        return Ok(out);
    }
    const EVERY: u64 = 10;
    for step in 1..=max_steps {
        let ok = world.step().is_ok();
        reference.step();
        let rms = if ok {
            rms_difference(world.world(), &reference)
        } else {
            f64::INFINITY
        };
        if rms > CLOSE && out.first_above_close.is_none() {
            out.first_above_close = Some(step);
        }
        if rms > PARTED && out.first_above_parted.is_none() {
            out.first_above_parted = Some(step);
        }
        if step % EVERY == 0 || !ok {
            out.curve.push((step, rms));
            on_steps(EVERY);
        }
        out.steps = step;
        if !ok || rms > 10.0 * PARTED {
            break;
        }
    }
    let floor = 100.0 * super::unit_roundoff::<S>();
    let (ts, logs): (Vec<f64>, Vec<f64>) = out
        .curve
        .iter()
        .filter(|(_, r)| *r > floor && *r < PARTED)
        .map(|&(s, r)| (s as f64 * out.dt, r.ln()))
        .unzip();
    if ts.len() >= 10 {
        out.lyapunov = Some(line_fit(&ts, &logs).1);
    }
    Ok(out)
}
