//! The verdicts of `swirl validate` and their text.

use super::{ensemble, forces, horizon, ledger};

/// One check's verdict.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Check {
    /// Short name.
    pub name: String,
    /// `true` when within tolerance.
    pub pass: bool,
    /// What was measured, with its value.
    pub(crate) measured: String,
    /// The tolerance it was held to.
    pub(crate) tolerance: String,
}

/// Everything `swirl validate` measured.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Report {
    /// Scenario label.
    pub scenario: String,
    /// Kernel scalar.
    pub(crate) scalar: &'static str,
    /// The world stepped (the scenario's `world` key: `pairs`, `plain` or
    /// `threads`).
    pub(crate) world: &'static str,
    /// The world the ledger check stepped (`threads` steps as `pairs`).
    pub(crate) ledger_world: &'static str,
    /// Quick mode?
    pub(crate) quick: bool,
    /// The verdicts, in order.
    pub checks: Vec<Check>,
    /// Force check measurements.
    pub forces: forces::ForceStats,
    /// Short-horizon measurements.
    pub(crate) horizon: horizon::Divergence,
    /// The two energy ledgers over a common window.
    pub ledger: ledger::Comparison,
    /// Statistics measurements.
    pub ensembles: ensemble::Ensembles,
    /// Wall time per phase (s): forces, horizon, ensembles.
    pub(crate) wall_time_s: [f64; 3],
}

impl Report {
    /// `true` when every check passed.
    pub fn passed(&self) -> bool {
        self.checks.iter().all(|c| c.pass)
    }

    /// The human-readable report, one line per check and per observable.
    pub fn text(&self) -> String {
        let mut s = format!(
            "swirl validate: {} ({}, world {}, {} mode)\n",
            self.scenario,
            self.scalar,
            self.world,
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
        let l = &self.ledger;
        s += &format!(
            "  ledgers over {} steps from a common state (world {}), relative to the injected work:\n",
            l.steps, self.ledger_world
        );
        for x in &l.entries {
            s += &format!(
                "    {:<18} kernel {:>13.6e} reference {:>13.6e} diff / W_drive {:.2e}\n",
                x.name, x.kernel, x.reference, x.relative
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
