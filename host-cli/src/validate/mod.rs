//! `swirl validate`: the kernel against the independent f64
//! [`reference`](crate::reference), in three checks (see
//! `docs/validation.md`):
//!
//! - [`forces`]: contact forces, accelerations and contact sets on random
//!   configurations;
//! - [`horizon`]: RMS divergence of the trajectories from a common state;
//! - [`ensemble`]: long-time means of the two dynamics, Welch at 99 %.

pub mod bridge;
pub mod cli;
pub mod ensemble;
pub mod forces;
pub mod horizon;
pub mod plot;

use crate::scenario::{ScalarKind, Scenario, ScenarioError};
use bridge::{Tamper, no_tamper};
use ensemble::Window;
use indicatif::{ProgressBar, ProgressStyle};
use std::time::Instant;
use swirl_kernel::{Error, Scalar};

/// Unit roundoff of `S`: the largest `u` (a power of two) with
/// `1 + u` rounding to 1... halved once more; `2^-53` for f64, `2^-24` for
/// f32.
pub fn unit_roundoff<S: Scalar>() -> f64 {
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
pub fn force_tolerance<S: Scalar>(typical_force: f64, resolved: &swirl_kernel::Resolved) -> f64 {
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
}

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

/// One check's verdict.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Check {
    /// Short name.
    pub name: String,
    /// `true` when within tolerance.
    pub pass: bool,
    /// What was measured, with its value.
    pub measured: String,
    /// The tolerance it was held to.
    pub tolerance: String,
}

/// Everything `swirl validate` measured.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Report {
    /// Scenario label.
    pub scenario: String,
    /// Kernel scalar.
    pub scalar: &'static str,
    /// Quick mode?
    pub quick: bool,
    /// The verdicts, in order.
    pub checks: Vec<Check>,
    /// Force check measurements.
    pub forces: forces::ForceStats,
    /// Short-horizon measurements.
    pub horizon: horizon::Divergence,
    /// Statistics measurements.
    pub ensembles: ensemble::Ensembles,
    /// Wall time per phase (s): forces, horizon, ensembles.
    pub wall_time_s: [f64; 3],
}

impl Report {
    /// `true` when every check passed.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.pass)
    }

    /// The human-readable report, one line per check and per observable.
    pub fn text(&self) -> String {
        let mut s = format!(
            "swirl validate: {} ({}, {} mode)\n",
            self.scenario,
            self.scalar,
            if self.quick { "quick" } else { "full" }
        );
        for c in &self.checks {
            s += &format!(
                "  [{}] {:<28} {}  (tolerance: {})\n",
                if c.pass { "PASS" } else { "FAIL" },
                c.name,
                c.measured,
                c.tolerance
            );
        }
        let e = &self.ensembles;
        s += &format!(
            "  ensembles: {} seeds each, {} periods, means over periods {}..{}; 99 % intervals\n",
            e.seeds, e.window.periods, e.window.from, e.window.periods
        );
        for c in &e.compared {
            s += &format!(
                "    {:<10} kernel {:>12.5e} ± {:<10.3e} reference {:>12.5e} ± {:<10.3e} diff {:>11.3e} ± {:.3e}\n",
                c.name,
                c.kernel.mean,
                c.kernel.half_width,
                c.reference.mean,
                c.reference.half_width,
                c.difference.diff,
                c.difference.half_width
            );
        }
        s += &format!(
            "  wall time: forces {:.1} s, horizon {:.1} s, ensembles {:.1} s\n",
            self.wall_time_s[0], self.wall_time_s[1], self.wall_time_s[2]
        );
        s += if self.passed() {
            "  all checks passed\n"
        } else {
            "  SOME CHECKS FAILED\n"
        };
        s
    }
}

fn fmt_opt(v: Option<u64>) -> String {
    v.map_or("never".to_owned(), |s| format!("step {s}"))
}

/// The three checks for scalar `S` and capacity `N`, each kernel world
/// passed through `tamper` after it is built.
pub fn run<S: Scalar, const N: usize>(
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
    let f = forces::check::<S, N>(&params, opts.configurations, tamper);
    let t_forces = t0.elapsed().as_secs_f64();

    bar.set_message("horizon");
    let t0 = Instant::now();
    let h = horizon::check::<S, N>(scenario, warm, span, tamper, &tick)?;
    let t_horizon = t0.elapsed().as_secs_f64();

    bar.set_message("ensembles");
    let t0 = Instant::now();
    let e = ensemble::check::<S, N>(scenario, opts.seeds, window, tamper, &tick)?;
    let t_ens = t0.elapsed().as_secs_f64();
    bar.finish_and_clear();

    // f64-class precision (f64, I16F48 fixed point) is held to the f64
    // horizon, anything coarser (f32) to the f32 one.
    let f64_kernel = unit_roundoff::<S>() < 1e-12;
    let force_tol = force_tolerance::<S>(f.typical_force, &params.validate()?);
    let mut checks = vec![
        Check {
            name: "forces: contact force".into(),
            pass: f.configurations >= opts.configurations.min(1000) * 9 / 10
                && f.max_force_error <= force_tol,
            measured: format!(
                "max error {:.2e} over {} contacts ({} wall, {} intruder) in {} configurations",
                f.max_force_error,
                f.contacts,
                f.wall_contacts,
                f.intruder_contacts,
                f.configurations
            ),
            tolerance: format!(
                "{force_tol:.0e} of max(|F|, F_typ = {:.4e})",
                f.typical_force
            ),
        },
        Check {
            name: "forces: per contact kind".into(),
            pass: f
                .max_bead_error
                .max(f.max_wall_error)
                .max(f.max_intruder_error)
                <= force_tol,
            measured: format!(
                "max error bead-bead {:.2e}, bead-wall {:.2e}, with intruder {:.2e}; {} contacts at >= F_typ: {:.2e}",
                f.max_bead_error,
                f.max_wall_error,
                f.max_intruder_error,
                f.strong_contacts,
                f.max_strong_error
            ),
            tolerance: format!("{force_tol:.0e}"),
        },
        Check {
            name: "forces: acceleration".into(),
            pass: f.max_accel_error <= force_tol,
            measured: format!("max error {:.2e}", f.max_accel_error),
            tolerance: format!("{force_tol:.0e} of max(|a|, F_typ / m_i)"),
        },
        Check {
            name: "forces: contact set".into(),
            pass: f.missed == 0 && f.phantom == 0,
            measured: format!(
                "{} missed, {} phantom, {} within rounding of touching",
                f.missed, f.phantom, f.touching
            ),
            tolerance: format!(
                "0 beyond |xi| <= {:.2e} d",
                f.touching_band / params.bead_radius
            ),
        },
    ];
    let (limit, limit_name) = if f64_kernel {
        (h.first_above_close, "1e-9 d")
    } else {
        (h.first_above_parted, "1e-3 d")
    };
    let lyap = h.lyapunov.map_or("n/a".to_owned(), |l| {
        format!("{l:.1} 1/time ({:.2} per period)", l * scenario.period())
    });
    checks.push(Check {
        name: "horizon: divergence".into(),
        pass: limit.map_or(h.steps >= horizon::CLOSE_STEPS, |s| {
            s >= horizon::CLOSE_STEPS
        }),
        measured: format!(
            "RMS > 1e-9 d at {}, > 1e-3 d at {} (of {}); growth rate {lyap}",
            fmt_opt(h.first_above_close),
            fmt_opt(h.first_above_parted),
            h.steps
        ),
        tolerance: format!("within {limit_name} for >= {} steps", horizon::CLOSE_STEPS),
    });
    for c in &e.compared {
        checks.push(Check {
            name: format!("statistics: {}", c.name),
            pass: e.kernel_failures == 0 && c.difference.consistent(),
            measured: format!(
                "kernel - reference = {:.3e} ± {:.3e} (df {:.1})",
                c.difference.diff, c.difference.half_width, c.difference.df
            ),
            tolerance: "0 inside the 99 % Welch interval".into(),
        });
    }
    Ok(Report {
        scenario: scenario.name.clone().unwrap_or_else(|| "scenario".into()),
        scalar: S::NAME,
        quick: opts.quick,
        checks,
        forces: f,
        horizon: h,
        ensembles: e,
        wall_time_s: [t_forces, t_horizon, t_ens],
    })
}

/// Largest scenario `validate` accepts (the reference is O(N²)).
pub const MAX_VALIDATE_BEADS: usize = 1024;

macro_rules! by_capacity {
    ($beads:expr, $f:ident, $s:ty, $($arg:expr),*) => {
        match $beads {
            0..=256 => $f::<$s, 256>($($arg),*),
            257..=512 => $f::<$s, 512>($($arg),*),
            _ => $f::<$s, 1024>($($arg),*),
        }
    };
}

fn untampered<S: Scalar, const N: usize>(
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
    fn one<S: Scalar, const N: usize>(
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
