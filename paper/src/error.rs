//! The paper crate's errors: a section whose jobs, analysis or files fail.

use std::io;
use std::path::PathBuf;
use swirl_host::chart::ChartError;
use swirl_host::run::RunError;
use swirl_host::run::output::TableError;
use swirl_host::run::pool::ThreadsError;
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
    /// A job's world could not be built from its scenario.
    #[error(transparent)]
    Build(ScenarioError),
    /// A job's dump file could not be created.
    #[error("{}: {source}", path.display())]
    DumpCreate {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
    /// A job's dump could not be flushed to its file.
    #[error("cannot write {}: {source}", path.display())]
    DumpFlush {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: io::Error,
    },
    /// A job's run could not write its dump (a failure of the step itself
    /// is the job's result, not an error).
    #[error(transparent)]
    Write(RunError),
    /// The worker threads could not start.
    #[error(transparent)]
    Threads(#[from] ThreadsError),
    /// A chart could not be drawn or written.
    #[error(transparent)]
    Chart(#[from] ChartError),
    /// A table could not be encoded or written.
    #[error("{}: {source}", path.display())]
    Table {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: TableFailure,
    },
}

/// Why a section's table could not be written.
#[derive(Debug, thiserror::Error)]
pub enum TableFailure {
    /// A row of another length than the columns (nothing written).
    #[error("row {row} has {values} values for {columns} columns")]
    Row {
        /// The row.
        row: usize,
        /// Its values.
        values: usize,
        /// The columns.
        columns: usize,
    },
    /// The CSV could not be encoded.
    #[error(transparent)]
    Encode(TableError),
    /// The file could not be written.
    #[error(transparent)]
    Write(io::Error),
}

/// Why a reproduction's definition or a job's result read from a shard is
/// not a valid one.
#[derive(Debug, thiserror::Error)]
pub enum InvalidShard {
    /// More sections than there are.
    #[error("{0} figures")]
    Figures(usize),
    /// More jobs than a shard list holds.
    #[error("{0} jobs, more than {max}", max = swirl_host::shard::MAX_ITEMS)]
    Jobs(usize),
    /// An index past the list.
    #[error("beyond the {0} jobs")]
    Beyond(usize),
    /// Another job (or seed) than the list's at that index.
    #[error("`{found}` seed {found_seed} where the reproduction has `{want}` seed {want_seed}")]
    OtherJob {
        /// The file's job label, clipped.
        found: String,
        /// Its seed.
        found_seed: u64,
        /// The list's job label.
        want: String,
        /// Its seed.
        want_seed: u64,
    },
    /// A row of another length than the columns.
    #[error("row {row} has {values} values for {columns} columns")]
    Row {
        /// The row.
        row: usize,
        /// Its values.
        values: usize,
        /// The columns.
        columns: usize,
    },
    /// The job has no kernel state digest.
    #[error("no state digest of 16 hex digits")]
    NoDigest,
}
