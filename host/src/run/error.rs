//! The run layer's errors: a run stopped before its end ([`RunError`]),
//! and a kernel state that could not be saved or restored ([`StateError`]).

use super::driver::RunFailure;
use super::ledger::LedgerError;
use super::record::RecordError;
use crate::scenario::ScenarioError;
use std::io;
use std::path::PathBuf;
use swirl_kernel::snapshot::SnapshotError;

/// Why [`super::drive`] (or a hook it called) stopped a run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A kernel step failed.
    #[error(transparent)]
    Step(#[from] RunFailure),
    /// The schedule's next sample lies before the state's step.
    #[error("sample {index} is due at step {due}, before the state's step {done}")]
    Schedule {
        /// The sample's index.
        index: u64,
        /// Its step.
        due: u64,
        /// The state's step.
        done: u64,
    },
    /// The run directory could not be written (`record`).
    #[error(transparent)]
    Record(#[from] RecordError),
    /// `ledger.csv` could not be started.
    #[error(transparent)]
    Ledger(#[from] LedgerError),
    /// Another output of the run (`ledger.csv`, a trajectory dump) could
    /// not be written; `path` as the message names it.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
}

/// A kernel state that could not be saved or restored.
#[derive(Debug, thiserror::Error)]
pub enum StateError {
    /// The simulation has no state encoding.
    #[error("this simulation cannot be checkpointed")]
    Unsupported,
    /// The kernel refused to encode its state.
    #[error(transparent)]
    Encode(SnapshotError),
    /// The state's scenario has no capacity that holds it.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The kernel refused the bytes.
    #[error("kernel state: {0}")]
    Decode(SnapshotError),
    /// The state is of another scenario (parameters or bead count).
    #[error("the kernel state does not belong to the checkpoint's scenario")]
    Foreign,
}
