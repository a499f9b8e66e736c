//! What is wrong with one file of a run directory that `--resume` refuses
//! ([`super::resume::DamageError`] names the file; [`Damage`] says why).

use crate::scenario::ScenarioError;
use std::io;

/// Why a file of a run directory does not continue its checkpoint.
#[derive(Debug, thiserror::Error)]
pub enum Damage {
    /// The checkpoint's next sample does not fit its step count.
    #[error("its next sample ({next}) does not fit its step count ({steps})")]
    Counts {
        /// The checkpoint's next sample.
        next: u64,
        /// The restored state's step.
        steps: u64,
    },
    /// The checkpoint's wall time counts from a step after its own.
    #[error("its wall time counts from step {from}, after its step count ({steps})")]
    TimedFrom {
        /// The step the wall time counts from.
        from: u64,
        /// The restored state's step.
        steps: u64,
    },
    /// The checkpoint has trajectory bytes but the run dumps no frames.
    #[error("it has trajectory bytes but no dump interval")]
    TrajectoryWithoutDump,
    /// `scenario.toml` does not parse.
    #[error("not a scenario: {0}")]
    NotScenario(ScenarioError),
    /// The checkpoint's own scenario does not parse.
    #[error("checkpoint's scenario: {0}")]
    CheckpointScenario(ScenarioError),
    /// `scenario.toml` is another scenario.
    #[error("it is not the scenario of the checkpoint")]
    OtherScenario,
    /// The file is absent.
    #[error("missing")]
    Missing,
    /// The file could not be opened or read whole.
    #[error("cannot read it: {0}")]
    Unreadable(io::Error),
    /// The file could not be scanned.
    #[error(transparent)]
    Io(io::Error),
    /// The file is shorter than the prefix the checkpoint continues.
    #[error("{size} bytes, shorter than the {len} its checkpoint continues")]
    Short {
        /// The file's bytes.
        size: u64,
        /// The prefix's bytes.
        len: u64,
    },
    /// The prefix's digest is not the checkpoint's.
    #[error(
        "its first {len} bytes are not the ones its checkpoint continues (edited, or another run's)"
    )]
    Digest {
        /// The prefix's bytes.
        len: u64,
    },
    /// The prefix holds another number of lines, or ends inside one.
    #[error("its first {len} bytes hold {found} lines, the checkpoint's step count needs {needed}")]
    Lines {
        /// The prefix's bytes.
        len: u64,
        /// Lines found.
        found: u64,
        /// Lines the checkpoint needs.
        needed: u64,
    },
    /// `timeseries.csv` has another header.
    #[error("its header is not this run's columns")]
    Header,
    /// `summary.json` is not whole JSON.
    #[error("not a whole summary ({0})")]
    NotSummary(serde_json::Error),
    /// `summary.json` is of another run.
    #[error("it belongs to run {found}, the checkpoint to run {run_id}")]
    OtherRun {
        /// The summary's run id.
        found: String,
        /// The checkpoint's.
        run_id: String,
    },
    /// `summary.json` has no run id but the checkpoint has.
    #[error("it has no run_id")]
    NoRunId,
}

impl Damage {
    /// A file that could not be opened: missing, or unreadable.
    pub(super) fn open(e: io::Error) -> Self {
        match e.kind() {
            io::ErrorKind::NotFound => Self::Missing,
            _ => Self::Unreadable(e),
        }
    }
}
