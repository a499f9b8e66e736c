//! The checks' verdicts from the measurements of [`super::forces`],
//! `super::horizon` and [`super::ensemble`], with the tolerance each is
//! held to and, for the statistics, the smallest difference it detects.

use super::power::{POWER, detectable};
use super::report::Check;
use super::{Options, ensemble, force_tolerance, forces, horizon, ledger, unit_roundoff};
use crate::scenario::Scenario;
use swirl_kernel::{Error, Scalar};

/// The observables `--resolve` sizes the ensembles for.
pub const RESOLVED: [&str; 3] = ["w_s", "theta_deg", "E_CM"];

fn fmt_opt(v: Option<u64>) -> String {
    v.map_or("never".to_owned(), |s| format!("step {s}"))
}

/// Every check of one validation, in report order.
pub(crate) fn checks<S: Scalar>(
    scenario: &Scenario,
    opts: &Options,
    f: &forces::ForceStats,
    h: &horizon::Divergence,
    l: &ledger::Comparison,
    e: &ensemble::Ensembles,
) -> Result<Vec<Check>, Error> {
    let params = scenario.params();
    // f64-class precision (f64, I16F48 fixed point) is held to the f64
    // horizon, anything coarser (f32) to the f32 one.
    let f64_kernel = unit_roundoff::<S>() < 1e-12;
    let force_tol = force_tolerance::<S>(f.typical_force, &params.validate()?);
    let mut checks = vec![
        // One check for every contact kind: the worst error over all of
        // them, and each kind (bead-bead, bead-wall, with an intruder; the
        // generated configurations contain all three) compared at least
        // once, so that a kind the comparison never reached cannot pass.
        Check {
            name: "forces: contact force".into(),
            pass: f.configurations >= opts.configurations.min(1000) * 9 / 10
                && f.bead_contacts > 0
                && f.wall_contacts > 0
                && f.intruder_contacts > 0
                && f.max_force_error <= force_tol,
            measured: format!(
                "max error {:.2e} over {} contacts in {} configurations: bead-bead {:.2e} ({}), bead-wall {:.2e} ({}), with intruder {:.2e} ({}); {} at >= F_typ: {:.2e}",
                f.max_force_error,
                f.contacts,
                f.configurations,
                f.max_bead_error,
                f.bead_contacts,
                f.max_wall_error,
                f.wall_contacts,
                f.max_intruder_error,
                f.intruder_contacts,
                f.strong_contacts,
                f.max_strong_error
            ),
            tolerance: format!(
                "{force_tol:.0e} of max(|F|, F_typ = {:.4e}), every kind compared",
                f.typical_force
            ),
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
    if params.mu_b > 0.0 {
        let tol = force_tolerance::<S>(f.typical_bottom_force, &params.validate()?);
        checks.push(Check {
            name: "forces: bottom friction".into(),
            pass: f.bottom_beads > 0 && f.max_bottom_error <= tol,
            measured: format!(
                "max error {:.2e} over {} beads without a contact",
                f.max_bottom_error, f.bottom_beads
            ),
            tolerance: format!(
                "{tol:.0e} of max(|F|, F_b = mu_b m A w = {:.4e})",
                f.typical_bottom_force
            ),
        });
    }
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
    checks.push(ledger_check(l));
    for c in &e.compared {
        let mdd = detectable(&c.difference);
        checks.push(Check {
            name: format!("statistics: {}", c.name),
            pass: e.kernel_failures == 0 && c.difference.consistent(),
            measured: format!(
                "kernel - reference = {:.3e} ± {:.3e} (df {:.1}); detects a difference >= {mdd:.2e} ({:.1} % of |reference|) with {:.0} % power",
                c.difference.diff,
                c.difference.half_width,
                c.difference.df,
                100.0 * mdd / c.reference.mean.abs().max(1e-300),
                100.0 * POWER
            ),
            tolerance: "0 inside the 99 % Welch interval".into(),
        });
    }
    if let Some(rel) = opts.resolve {
        for c in e.compared.iter().filter(|c| RESOLVED.contains(&c.name)) {
            let mdd = detectable(&c.difference);
            let target = rel * c.reference.mean.abs();
            checks.push(Check {
                name: format!("resolution: {}", c.name),
                pass: mdd <= target,
                measured: format!("detectable difference {mdd:.2e} with {} seeds", e.seeds),
                tolerance: format!("<= {:.0} % of |reference| = {target:.2e}", 100.0 * rel),
            });
        }
    }
    Ok(checks)
}

/// The ledgers' verdict: every channel's work, `ΔKE` and `ΔU` of the
/// kernel within the tolerance of the reference's, relative to the
/// injected work.
pub(crate) fn ledger_check(l: &ledger::Comparison) -> Check {
    let worst = l
        .entries
        .iter()
        .max_by(|a, b| a.relative.total_cmp(&b.relative))
        .map_or("none", |e| e.name);
    Check {
        name: "ledger: energy channels".into(),
        pass: l.pass(),
        measured: format!(
            "worst {:.2e} ({worst}) of the injected work {:.4e} over {} steps; closing error kernel {:.1e}, reference {:.1e}; RMS parted {:.1e} d",
            l.worst, l.injected, l.steps, l.closing[0], l.closing[1], l.parted
        ),
        tolerance: format!(
            "{:.1e} = (e_F + delta / x) G / W_drive, G = {:.3e}; delta <= {:.0e} d",
            l.tolerance, l.gross, l.parted_limit
        ),
    }
}
