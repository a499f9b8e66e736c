//! [`SweepError`]: what can be wrong with a sweep's definition, one of its
//! runs ([`RunFailure`]), a run's result read back from a shard
//! ([`ResultError`]), or its outputs ([`OutputError`]).

use super::file::TableError;
use super::grid::AxisError;
use crate::chart::ChartError;
use crate::fields::plan::PlanError;
use crate::run::output::TableError as CsvError;
use crate::run::pool::ThreadsError;
use crate::scenario::ScenarioError;
use std::path::PathBuf;

/// Why a run of the sweep could not be run to its end (a runtime failure
/// of the command, not bad input).
#[derive(Debug, thiserror::Error)]
pub enum RunFailure {
    /// Its world could not be built.
    #[error(transparent)]
    Build(ScenarioError),
    /// Its seed is past the largest.
    #[error("run {0}: the seed overflows")]
    SeedOverflow(usize),
    /// Its averaging window holds no sample.
    #[error("run {0}: the averaging window holds no sample")]
    NoSample(usize),
    /// The thread pool could not be made.
    #[error(transparent)]
    Threads(#[from] ThreadsError),
    /// Anything else that stopped a run (under [`super::runs::run_all`]).
    #[error(transparent)]
    Of(Box<SweepError>),
}

/// Why a run's result read back from a shard does not fit its place.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ResultError {
    /// Another seed than its index gives.
    #[error("seed {got} where the sweep gives {want}")]
    Seed {
        /// In the file.
        got: u64,
        /// From the index.
        want: u64,
    },
    /// A value count other than the observables'.
    #[error("{got} values for {want} observables")]
    Values {
        /// In the file.
        got: usize,
        /// The observables.
        want: usize,
    },
    /// A failed run with values.
    #[error("a failed run with {0} values")]
    FailedWithValues(usize),
    /// No state digest (the text, clipped).
    #[error("state digest `{0}` is not 16 hex digits")]
    Digest(String),
    /// A bead-step count that is none.
    #[error("bead_steps {0} is not a count")]
    BeadSteps(f64),
    /// Fields in a sweep without them.
    #[error("fields where the sweep takes none")]
    UnaskedFields,
    /// Fields of a failed run.
    #[error("fields of a failed run")]
    FailedWithFields,
    /// A finished run without fields in a sweep with them.
    #[error("no fields where the sweep takes them")]
    NoFields,
    /// Profiles of other lengths than the point's rings.
    #[error("profiles of {plate} and {cm} rings where the sweep gives {want}")]
    Rings {
        /// About the plate centre.
        plate: usize,
        /// About the CM.
        cm: usize,
        /// The point's rings.
        want: usize,
    },
    /// A map of another grid than the point's.
    #[error(
        "a map of {cells} cells per side with {phi} and {temperature} values where the sweep gives {want} cells per side"
    )]
    Map {
        /// Cells per side in the file.
        cells: usize,
        /// Its `phi` values.
        phi: usize,
        /// Its `T` values.
        temperature: usize,
        /// The point's cells per side.
        want: usize,
    },
}

/// A table, file or plot of the sweep that could not be made.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A CSV table.
    #[error(transparent)]
    Csv(#[from] CsvError),
    /// A directory or file.
    #[error("{}: {source}", path.display())]
    Write {
        /// The directory or file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A chart.
    #[error(transparent)]
    Chart(#[from] ChartError),
}

/// A sweep problem, one line.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// An axis spec (`--grid KEY=VALUES` or a `[sweep]` entry).
    #[error(transparent)]
    Axis(#[from] AxisError),
    /// A `[sweep]` table entry that cannot be read.
    #[error("[sweep] {0}")]
    Table(#[from] TableError),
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
    #[error(transparent)]
    Run(#[from] RunFailure),
    /// A run's result does not fit its place in the sweep.
    #[error(transparent)]
    Result(#[from] ResultError),
    /// A table or plot could not be made.
    #[error(transparent)]
    Output(#[from] OutputError),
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
    pub(crate) fn at(at: &[String], source: ScenarioError) -> Self {
        Self::Scenario {
            at: prefix(at),
            source,
        }
    }

    /// A fields error at point overrides `at`.
    pub(crate) fn fields_at(at: &[String], source: PlanError) -> Self {
        Self::Fields {
            at: prefix(at),
            source,
        }
    }
}

impl From<ThreadsError> for SweepError {
    fn from(e: ThreadsError) -> Self {
        Self::Run(e.into())
    }
}

impl From<CsvError> for SweepError {
    fn from(e: CsvError) -> Self {
        Self::Output(e.into())
    }
}

impl From<ChartError> for SweepError {
    fn from(e: ChartError) -> Self {
        Self::Output(e.into())
    }
}

impl SweepError {
    /// `path` could not be written.
    pub(crate) fn write(path: &std::path::Path, source: std::io::Error) -> Self {
        Self::Output(OutputError::Write {
            path: path.to_path_buf(),
            source,
        })
    }
}
