//! [`SweepError`]: what can be wrong with a sweep's definition, one of its
//! runs, or a run's result read back from a shard.

use super::grid::AxisError;
use crate::fields::plan::PlanError;
use crate::run::pool::ThreadsError;
use crate::scenario::ScenarioError;

/// A sweep problem, one line.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// An axis spec (`--grid KEY=VALUES` or a `[sweep]` entry).
    #[error(transparent)]
    Axis(#[from] AxisError),
    /// A `[sweep]` table entry that is not an axis list or a seed count.
    #[error("[sweep] {0}")]
    Table(String),
    /// An axis of a `[sweep]` table.
    #[error("[sweep] {0}")]
    TableAxis(AxisError),
    /// The same key on two axes.
    #[error("the axis `{0}` is given twice")]
    AxisTwice(String),
    /// The grid is too large.
    #[error("the grid has more than {limit} points")]
    TooManyPoints {
        /// The largest grid.
        limit: usize,
    },
    /// Too many runs in all.
    #[error("the sweep has more than {limit} runs")]
    TooManyRuns {
        /// The most runs.
        limit: usize,
    },
    /// `seeds = 0`.
    #[error("a sweep needs at least 1 seed per point")]
    NoSeeds,
    /// A point's scenario is invalid; `at` is its `KEY=VALUE` overrides.
    #[error("{at}{source}")]
    Scenario {
        /// `N=40 A=1.5: `, or empty for the base scenario.
        at: String,
        /// What is wrong with it.
        source: ScenarioError,
    },
    /// A point's fields cannot be taken; `at` as for `Scenario`.
    #[error("{at}{source}")]
    Fields {
        /// `N=40 A=1.5: `, or empty without axes.
        at: String,
        /// Why not.
        source: PlanError,
    },
    /// Points with different numbers of intruders.
    #[error("the sweep changes the number of intruders between points")]
    IntruderCount,
    /// A run could not be set up or stepped to its end.
    #[error("{0}")]
    Run(String),
    /// A run's result does not fit its place in the sweep.
    #[error("{0}")]
    Result(String),
    /// A table or plot could not be made.
    #[error("{0}")]
    Output(String),
}

/// `N=40 A=1.5: ` of point overrides `at`, or empty for none.
fn prefix(at: &[String]) -> String {
    if at.is_empty() {
        String::new()
    } else {
        format!("{}: ", at.join(" "))
    }
}

impl SweepError {
    /// A scenario error at point overrides `at` (`["N=40", "A=1.5"]`).
    pub fn at(at: &[String], source: ScenarioError) -> Self {
        Self::Scenario {
            at: prefix(at),
            source,
        }
    }

    /// A fields error at point overrides `at`.
    pub fn fields_at(at: &[String], source: PlanError) -> Self {
        Self::Fields {
            at: prefix(at),
            source,
        }
    }
}

impl From<ThreadsError> for SweepError {
    fn from(e: ThreadsError) -> Self {
        Self::Run(e.to_string())
    }
}
