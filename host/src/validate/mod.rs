//! `swirl validate`: the kernel against the independent f64
//! `reference`, in three checks (see
//! `docs/validation.md`):
//!
//! - [`forces`]: contact forces, accelerations and contact sets on random
//!   configurations;
//! - `horizon`: RMS divergence of the trajectories from a common state;
//! - [`ensemble`]: long-time means of the two dynamics, Welch at 99 %;
//! - [`ledger`]: the two energy ledgers over a window from a common state.

pub(crate) mod bridge;
pub mod ensemble;
pub mod forces;
pub(crate) mod horizon;
pub mod ledger;
pub mod plot;
pub mod power;
pub mod report;
mod stepped;
pub mod verdicts;

pub use report::{Check, Report};

use crate::scenario::{ScalarKind, Scenario, ScenarioError};
use bridge::{Tamper, no_tamper};
use ensemble::Window;
use indicatif::{ProgressBar, ProgressStyle};
use std::time::Instant;
use swirl_kernel::{Error, Scalar};

/// Unit roundoff of `S`: the largest `u` (a power of two) with
/// `1 + u` rounding to 1... halved once more; `2^-53` for f64, `2^-24` for
/// f32.
pub(crate) fn unit_roundoff<S: Scalar>() -> f64 {
    let mut u = 1.0;
    while S::from_f64(1.0 + u).to_f64() > 1.0 {
        u *= 0.5;
    }
    u
}

/// The force tolerance for scalar `S`: the 1e-12 for f64 and
/// 1e-5 for f32, and for any other format the f32 tolerance scaled to its
/// resolution. That resolution is relative for floats (the unit roundoff
/// `u`) but absolute for fixed point (the smallest step `q` of the scaled
/// state), so it is taken at the typical force: `r = max(u, q / F_typ)`
/// with `F_typ` in the kernel's scaled units; f64 (`r < 1e-12`) keeps 1e-12;
/// f32 has `r = 2^-24`, so the rule is `1e-5 * r / 2^-24` (about 170 units
/// of resolution). For I16F48 at the default stiffness this is ~3e-8: its
/// forces are ~2e-5 in scaled units, where `q = 2^-48` leaves only ~2e-10
/// relative precision.
pub(crate) fn force_tolerance<S: Scalar>(
    typical_force: f64,
    resolved: &swirl_kernel::Resolved,
) -> f64 {
    let p = resolved.params;
    let scaled = typical_force * resolved.dt * resolved.dt / (p.bead_mass * p.bead_radius);
    let u = unit_roundoff::<S>();
    let resolution = u.max(S::from_bits_u64(1).to_f64() / scaled);
    if resolution < 1e-12 {
        1e-12
    } else {
        1e-5 * resolution / f64::from(f32::EPSILON / 2.0)
    }
}

/// What to run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Labels the report (CI length).
    pub quick: bool,
    /// Seeds per ensemble (>= 2).
    pub seeds: usize,
    /// Random configurations for the force check.
    pub configurations: usize,
    /// Ensemble run length and averaging window.
    pub window: Window,
    /// Short horizon: warm-up and maximum length, in drive periods.
    pub horizon: (f64, f64),
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Grow the ensembles until the statistics check detects a relative
    /// difference of this size in `w_s`, `theta` and `E_CM` (at 99 %, 80 %
    /// power), up to `max_seeds` seeds.
    pub resolve: Option<f64>,
    /// Largest ensemble `resolve` grows to (default
    /// [`MAX_RESOLVE_SEEDS`]); where it is not enough, the `resolution`
    /// checks fail.
    pub max_seeds: usize,
}

/// Default largest ensemble `resolve` grows to.
pub const MAX_RESOLVE_SEEDS: usize = 256;

impl Options {
    /// Full mode: ensembles of 10 periods, means over the last 5; horizon
    /// up to 1 period after a kernel warm-up of half a period.
    pub fn full() -> Self {
        Self {
            quick: false,
            seeds: 8,
            configurations: 1000,
            window: Window {
                periods: 10.0,
                from: 5.0,
            },
            horizon: (0.5, 1.0),
            progress: true,
            resolve: None,
            max_seeds: MAX_RESOLVE_SEEDS,
        }
    }

    /// Quick (CI) mode: ensembles of 2 periods, means over the second;
    /// horizon up to 0.3 periods after the same warm-up.
    pub fn quick() -> Self {
        Self {
            quick: true,
            window: Window {
                periods: 2.0,
                from: 1.0,
            },
            horizon: (0.5, 0.3),
            ..Self::full()
        }
    }
}

/// The checks for scalar `S` and capacity `N` on the scenario's `world`
/// (the pair list by default), each kernel world passed through `tamper`
/// after it is built.
pub fn run<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    opts: &Options,
    tamper: Tamper<'_, S, N>,
) -> Result<Report, Error> {
    let params = scenario.params();
    let dt = params.validate()?.dt;
    let per = scenario.period() / dt;
    let window = opts.window;
    let (warm, span) = opts.horizon;
    let (warm, span) = ((warm * per).round() as u64, (span * per).round() as u64);
    let bar = if opts.progress {
        ProgressBar::new(span + ensemble::total_steps(scenario, dt, opts.seeds, window))
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template("{msg:>10} [{bar:40}] {percent:>3}% eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let tick = |n: u64| bar.inc(n);

    bar.set_message("forces");
    let t0 = Instant::now();
    let world = scenario.run.world;
    let f = forces::check_on::<S, N>(&params, world, opts.configurations, tamper);
    let t_forces = t0.elapsed().as_secs_f64();

    bar.set_message("horizon");
    let t0 = Instant::now();
    let h = horizon::check::<S, N>(scenario, warm, span, tamper, &tick)?;
    bar.set_message("ledger");
    let l = ledger::check::<S, N>(scenario, warm, tamper)?;
    let t_horizon = t0.elapsed().as_secs_f64();

    bar.set_message("ensembles");
    let t0 = Instant::now();
    let mut e = ensemble::check::<S, N>(scenario, opts.seeds, window, tamper, &tick)?;
    if let Some(rel) = opts.resolve {
        // The pilot's spread sets the size; one rerun at that size.
        let need = e
            .compared
            .iter()
            .filter(|c| verdicts::RESOLVED.contains(&c.name))
            .filter_map(|c| power::seeds_needed(&c.difference, c.reference.mean, e.seeds, rel))
            .max()
            .unwrap_or(e.seeds)
            .min(opts.max_seeds);
        if need > e.seeds {
            bar.inc_length(ensemble::total_steps(scenario, dt, need, window));
            e = ensemble::check::<S, N>(scenario, need, window, tamper, &tick)?;
        }
    }
    let t_ens = t0.elapsed().as_secs_f64();
    bar.finish_and_clear();

    let checks = verdicts::checks::<S>(scenario, opts, &f, &h, &l, &e)?;
    Ok(Report {
        scenario: scenario.name.clone().unwrap_or_else(|| "scenario".into()),
        scalar: S::NAME,
        world: world.name(),
        ledger_world: crate::run::ledger::ledger_world(world).name(),
        quick: opts.quick,
        checks,
        forces: f,
        horizon: h,
        ledger: l,
        ensembles: e,
        wall_time_s: [t_forces, t_horizon, t_ens],
    })
}

/// Largest scenario `validate` accepts (the reference is O(N²)).
pub(crate) const MAX_VALIDATE_BEADS: usize = 1024;

macro_rules! by_capacity {
    ($beads:expr, $f:ident, $s:ty, $($arg:expr),*) => {
        match $beads {
            0..=256 => $f::<$s, 256>($($arg),*),
            257..=512 => $f::<$s, 512>($($arg),*),
            _ => $f::<$s, 1024>($($arg),*),
        }
    };
}

fn untampered<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    opts: &Options,
) -> Result<Report, Error> {
    run::<S, N>(scenario, opts, &no_tamper::<S, N>)
}

/// `swirl validate` on one scenario and scalar, the capacity chosen like
/// `swirl run` chooses it.
pub fn validate(
    scenario: &Scenario,
    scalar: ScalarKind,
    opts: &Options,
) -> Result<Report, ScenarioError> {
    let beads = scenario.total_beads();
    if beads > MAX_VALIDATE_BEADS {
        return Err(ScenarioError::at(
            "N",
            format!(
                "validate handles at most {MAX_VALIDATE_BEADS} beads (the reference is O(N^2)), got {beads}"
            ),
        ));
    }
    if opts.seeds < 2 {
        return Err(ScenarioError::at(
            "--seeds",
            "needs at least 2 seeds per ensemble",
        ));
    }
    if opts.resolve.is_some() && opts.max_seeds < opts.seeds {
        return Err(ScenarioError::at(
            "--max-seeds",
            format!(
                "the ensembles start at --seeds {} and cannot be capped below it, got {}",
                opts.seeds, opts.max_seeds
            ),
        ));
    }
    let result = match scalar {
        ScalarKind::F64 => by_capacity!(beads, untampered, f64, scenario, opts),
        ScalarKind::F32 => by_capacity!(beads, untampered, f32, scenario, opts),
        ScalarKind::Fixed => by_capacity!(beads, untampered, swirl_kernel::Fixed, scenario, opts),
    };
    result.map_err(|e| scenario.kernel_error(e))
}

/// The short-horizon curves of both scalars, for the plot.
pub fn divergence_curves(
    scenario: &Scenario,
    opts: &Options,
) -> Result<Vec<horizon::Divergence>, ScenarioError> {
    let per = scenario.period() / scenario.resolved()?.dt;
    let (warm, span) = opts.horizon;
    let (warm, span) = ((warm * per).round() as u64, (span * per).round() as u64);
    let beads = scenario.total_beads();
    let quiet = |_: u64| {};
    fn one<S: Scalar + Send + Sync, const N: usize>(
        s: &Scenario,
        warm: u64,
        span: u64,
        quiet: &(dyn Fn(u64) + Sync),
    ) -> Result<horizon::Divergence, Error> {
        horizon::check::<S, N>(s, warm, span, &no_tamper::<S, N>, quiet)
    }
    let mut out = Vec::new();
    for r in [
        by_capacity!(beads, one, f64, scenario, warm, span, &quiet),
        by_capacity!(beads, one, f32, scenario, warm, span, &quiet),
    ] {
        out.push(r.map_err(|e| scenario.kernel_error(e))?);
    }
    Ok(out)
}

#[cfg(test)]
mod tolerance_tests {
    use super::force_tolerance;
    use crate::scenario::Scenario;

    #[test]
    fn force_tolerance_per_scalar() {
        let s = Scenario::preset("swirl375").expect("preset");
        let r = s.resolved().expect("resolved");
        let p = r.params;
        let f_typ = (r.stiffness * p.bead_mass).sqrt() * p.amplitude * p.omega;
        assert_eq!(force_tolerance::<f64>(f_typ, &r), 1e-12);
        assert_eq!(force_tolerance::<f32>(f_typ, &r), 1e-5);
        let fixed = force_tolerance::<swirl_kernel::Fixed>(f_typ, &r);
        assert!(fixed > 1e-8 && fixed < 1e-7, "{fixed}");
    }
}
