//! The paper crate's errors: a section whose jobs, analysis or files fail.

use std::path::PathBuf;
use swirl_host::chart::ChartError;
use swirl_host::scenario::ScenarioError;

/// Why a reproduction could not be built, run or written.
#[derive(Debug, thiserror::Error)]
pub enum PaperError {
    /// `swirl reproduce NAME` with a name that is no section.
    #[error("unknown figure `{0}`")]
    UnknownSection(String),
    /// A job starts from a preset that does not exist.
    #[error("unknown preset `{0}`")]
    UnknownPreset(String),
    /// A job's scenario does not validate.
    #[error("job {label}: {source}")]
    Scenario {
        /// The job's label.
        label: String,
        /// What is wrong with it.
        #[source]
        source: ScenarioError,
    },
    /// A section's analysis found none of its runs.
    #[error("{0}: no runs")]
    NoRuns(&'static str),
    /// A run could not start, or its dump could not be written.
    #[error("{0}")]
    Run(String),
    /// A chart could not be drawn or written.
    #[error(transparent)]
    Chart(#[from] ChartError),
    /// A table could not be encoded or written.
    #[error("{}: {message}", path.display())]
    Table {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
}
