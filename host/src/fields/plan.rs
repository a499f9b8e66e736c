//! The fields a run is asked for ([`Request`]: `--fields-every P
//! [--fields-width C]`) and what they come to for one scenario
//! ([`Plan`]): empty sums, the steps between samples, the first step of
//! the averaging window. Checked before the first step: a width that
//! gives a usable grid, and at least one sample in the window.

use super::write::Sampling;
use super::{Fields, FieldsError, Spec};
use crate::run::dump::dump_steps;
use crate::scenario::Scenario;
use crate::text::short;
use serde::{Deserialize, Serialize};

/// The interval between samples, as given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Every {
    /// Every this many drive periods (`> 0`).
    Periods(f64),
    /// Every this many steps (`> 0`).
    Steps(u64),
}

impl Every {
    /// `0.5` (periods) or `5000steps`, positive; `None` otherwise.
    pub(crate) fn parse(text: &str) -> Option<Self> {
        let t = text.trim();
        if let Some(k) = t.strip_suffix("steps") {
            return k
                .trim()
                .parse::<u64>()
                .ok()
                .filter(|&k| k > 0)
                .map(Every::Steps);
        }
        t.parse::<f64>()
            .ok()
            .filter(|p| p.is_finite() && *p > 0.0)
            .map(Every::Periods)
    }

    /// In steps (at least 1) for drive period `period` and time step `dt`.
    pub(crate) fn steps(self, period: f64, dt: f64) -> u64 {
        match self {
            Every::Periods(p) => dump_steps(p, period, dt),
            Every::Steps(k) => k.max(1),
        }
    }
}

impl std::fmt::Display for Every {
    /// As `--fields-every` takes it: `0.05` or `5000steps`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Every::Periods(p) => write!(f, "{p}"),
            Every::Steps(k) => write!(f, "{k}steps"),
        }
    }
}

/// The fields asked for: the interval and the kernel's cutoff (`None`:
/// [`Spec::default_width`] of the scenario's beads).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Request {
    /// Between samples.
    pub every: Every,
    /// Lucy's cutoff `c` (length), if given.
    pub width: Option<f64>,
}

/// The fields of one run: empty sums, when to add to them, and how the
/// samples are described in `fields.json`.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Empty sums of the run's set-up.
    pub empty: Fields,
    /// Steps between samples.
    pub every: u64,
    /// The first step of the averaging window.
    pub from: u64,
    /// For `fields.json`.
    pub sampling: Sampling,
}

/// Fields that cannot be taken of a run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The width gives no usable grid.
    #[error(transparent)]
    Fields(#[from] FieldsError),
    /// No sample falls in the averaging window.
    #[error(
        "--fields-every: a sample every {every} steps ({} periods) takes none in the averaging window (from t = {} to {}); give a shorter interval or an earlier --average-from",
        short(*periods),
        short(*from),
        short(*to)
    )]
    NoSample {
        /// Steps between samples.
        every: u64,
        /// The same in periods.
        periods: f64,
        /// The window's start (time).
        from: f64,
        /// The run's end (time).
        to: f64,
    },
}

impl Request {
    /// The plan of this request for a run of `s` with time step `dt` and
    /// `total_steps` steps.
    pub fn plan(&self, s: &Scenario, dt: f64, total_steps: u64) -> Result<Plan, PlanError> {
        let spec = Spec {
            width: self
                .width
                .unwrap_or_else(|| Spec::default_width(s.bead_radius)),
            plate_radius: s.plate_radius,
        };
        let empty = Fields::new(spec)?;
        let every = self.every.steps(s.period(), dt);
        let from_time = s.average_from();
        let from = ((from_time / dt) * (1.0 - 1e-12)).ceil().max(0.0) as u64;
        if super::sampled::samples_between(from, total_steps, every) == 0 {
            return Err(PlanError::NoSample {
                every,
                periods: every as f64 * dt / s.period(),
                from: from_time,
                to: total_steps as f64 * dt,
            });
        }
        Ok(Plan {
            empty,
            every,
            from,
            sampling: Sampling {
                every_steps: every,
                dt,
                period: s.period(),
                from: from_time,
            },
        })
    }
}
