//! [`ScenarioError`]: a scenario problem named by its key, and the map
//! from the kernel's set-up errors to the key responsible.

use super::Scenario;
use crate::text::{clip, short};
use std::fmt;
use swirl_kernel::{Error, Stiffness, TimeStep};

/// `mu_k`'s default (1/time): a failing friction step with `mu_k` at or
/// below it is the time step's fault, not the friction's.
const DEFAULT_MU_K: f64 = 1.0e4;

/// A scenario problem: the key (if one is to blame) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The key as it would be given to `--set` (`eps`, `intruder[0].M`).
    pub(crate) key: Option<String>,
    /// What is wrong, one line.
    pub(crate) message: String,
}

impl ScenarioError {
    /// An error blamed on `key`.
    pub fn at(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: Some(clip(&key.into())),
            message: message.into(),
        }
    }

    pub(super) fn general(message: impl Into<String>) -> Self {
        Self {
            key: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "scenario key `{k}`: {}", self.message),
            None => write!(f, "scenario: {}", self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

impl Scenario {
    /// Maps a kernel set-up error (from validation or placement) to the
    /// scenario key responsible.
    pub(crate) fn kernel_error(&self, e: Error) -> ScenarioError {
        let intruder = |bead: usize, k: &str| {
            if bead < self.intruders.len() {
                format!("intruder[{bead}].{k}")
            } else {
                "N".to_owned()
            }
        };
        let step_key = match self.time_step {
            TimeStep::Direct(_) => "dt",
            TimeStep::PerContact(_) => "steps_per_contact",
        };
        // What sets the time step: `dt` itself, else the stiffness (a soft
        // `k` gives a long contact and so a long step).
        let step_source = match (self.time_step, self.stiffness) {
            (TimeStep::Direct(_), _) => "dt",
            (_, Stiffness::Direct(_)) => "k",
            (_, Stiffness::MaxOverlap(x)) if x != 0.01 => "max_overlap",
            _ => "steps_per_contact",
        };
        let key = match e {
            Error::NonFinite { name, .. }
            | Error::NonPositive { name, .. }
            | Error::Negative { name, .. } => match name {
                "w" => self.frequency.key().to_owned(),
                "overlap" => "max_overlap".to_owned(),
                "intruder_radius" => "intruder.D".to_owned(),
                "intruder_mass" => "intruder.M".to_owned(),
                "x" | "y" | "vx" | "vy" => "intruder.r0".to_owned(),
                other => other.to_owned(),
            },
            Error::RestitutionOutOfRange { .. } => "eps".to_owned(),
            Error::TimeStepTooLargeForContact { .. } => step_key.to_owned(),
            Error::TimeStepTooLargeForFriction { .. } if self.mu_k <= DEFAULT_MU_K => {
                step_source.to_owned()
            }
            Error::TimeStepTooLargeForFriction { .. } => "mu_k".to_owned(),
            Error::TimeStepTooLargeForBottomFriction { .. } => "mu_b".to_owned(),
            Error::CapacityExceeded { .. } | Error::BeadsDoNotFit { .. } => "N".to_owned(),
            Error::TooManySpecies { .. } => "intruder".to_owned(),
            Error::PlateTooLargeForScalar { .. } => "R".to_owned(),
            Error::OutsidePlate { bead } => intruder(bead, "r0"),
            Error::Overlap { j, .. } => intruder(j, "r0"),
            _ => return ScenarioError::general(e.to_string()),
        };
        ScenarioError::at(key, message(e))
    }
}

/// The kernel error's message with its numbers to 4 significant digits.
fn message(e: Error) -> String {
    match e {
        Error::NonFinite { name, value } => format!("{name} = {} is not finite", short(value)),
        Error::NonPositive { name, value } => {
            format!("{name} = {} must be positive", short(value))
        }
        Error::Negative { name, value } => {
            format!("{name} = {} must not be negative", short(value))
        }
        Error::RestitutionOutOfRange { eps } => format!("eps = {} is outside (0, 1]", short(eps)),
        Error::TimeStepTooLargeForContact { dt, limit } => format!(
            "dt = {} exceeds t_c/10 = {}: the contact would be under-resolved",
            short(dt),
            short(limit)
        ),
        Error::TimeStepTooLargeForFriction { mu_k_dt } => format!(
            "mu_k * dt = {} must be below 1 (the friction step would reverse v_t); raise k or steps_per_contact, or lower dt or mu_k",
            short(mu_k_dt)
        ),
        Error::TimeStepTooLargeForBottomFriction { friction_dt } => format!(
            "(mu_k + mu_b) * dt = {} must be below 1 (the wall and bottom friction would reverse v_t)",
            short(friction_dt)
        ),
        Error::PlateTooLargeForScalar {
            plate_radius,
            scalar,
        } => format!(
            "R = {} is too large for the {scalar} scalar: (2 R / d)^2 overflows it",
            short(plate_radius)
        ),
        other => other.to_string(),
    }
}
