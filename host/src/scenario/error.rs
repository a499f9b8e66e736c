//! [`ScenarioError`]: a scenario problem named by its key, and the map
//! from the kernel's set-up errors to the key responsible.

use super::Scenario;
use std::fmt;
use swirl_kernel::{Error, TimeStep};

/// A scenario problem: the key (if one is to blame) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The key as it would be given to `--set` (`eps`, `intruder[0].M`).
    pub key: Option<String>,
    /// What is wrong, one line.
    pub message: String,
}

impl ScenarioError {
    /// An error blamed on `key`.
    pub fn at(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: Some(key.into()),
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
    pub fn kernel_error(&self, e: Error) -> ScenarioError {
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
            Error::TimeStepTooLargeForFriction { .. } => "mu_k".to_owned(),
            Error::TimeStepTooLargeForBottomFriction { .. } => "mu_b".to_owned(),
            Error::CapacityExceeded { .. } | Error::BeadsDoNotFit { .. } => "N".to_owned(),
            Error::TooManySpecies { .. } => "intruder".to_owned(),
            Error::PlateTooLargeForScalar { .. } => "R".to_owned(),
            Error::OutsidePlate { bead } => intruder(bead, "r0"),
            Error::Overlap { j, .. } => intruder(j, "r0"),
            _ => return ScenarioError::general(e.to_string()),
        };
        ScenarioError::at(key, e.to_string())
    }
}
