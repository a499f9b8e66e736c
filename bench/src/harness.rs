//! What every measurement shares: this executable (re-run as the pinned
//! worker), the pinning, the scratch directory, the seed and the warm-up.

use crate::cases::Case;
use crate::pin::{Pinning, run_captured};
use crate::sample::Sample;
use crate::worker::Precision;
use std::path::{Path, PathBuf};

/// The shared settings of one benchmark session.
pub struct Bench {
    /// This executable; its hidden `worker` subcommand does the swirl runs.
    pub exe: PathBuf,
    /// How children are pinned.
    pub pinning: Pinning,
    /// Scratch directory for data files and dumps.
    pub dir: PathBuf,
    /// Placement seed of every case.
    pub seed: u64,
    /// Untimed steps before each timed window (the session default).
    pub warmup: u64,
}

/// One swirl measurement to make.
pub struct SwirlRun<'a> {
    /// The system.
    pub case: &'a Case,
    /// Scalar type.
    pub precision: Precision,
    /// Cores to pin the worker to (`"0"`, `"0,1"`).
    pub cpus: &'a str,
    /// Independent worlds in parallel threads.
    pub threads: usize,
    /// Worlds stepped in turn on the one thread, and whether they are
    /// copies of one world (see the worker's `--in-turn`).
    pub in_turn: (usize, bool),
    /// Untimed steps before the timed window.
    pub warmup: u64,
    /// Timed steps.
    pub steps: u64,
    /// Start from this state file instead of placing with the seed.
    pub initial: Option<&'a Path>,
    /// Where to write the end state, if wanted.
    pub dump: Option<&'a Path>,
}

impl Bench {
    /// Runs the worker for `run` in a pinned child process.
    pub fn swirl(&self, run: &SwirlRun<'_>) -> Result<Sample, String> {
        let mut cmd = self.pinning.command(run.cpus, &self.exe);
        cmd.arg("worker")
            .args(["--case", &run.case.name])
            .args(["--scalar", run.precision.label()])
            .args(["--seed", &self.seed.to_string()])
            .args(["--warmup", &run.warmup.to_string()])
            .args(["--steps", &run.steps.to_string()])
            .args(["--threads", &run.threads.to_string()])
            .args(["--in-turn", &run.in_turn.0.to_string()]);
        if run.in_turn.1 {
            cmd.arg("--copies");
        }
        if let Some(path) = run.initial {
            cmd.arg("--initial").arg(path);
        }
        if let Some(path) = run.dump {
            cmd.arg("--dump").arg(path);
        }
        let what = format!("swirl {} {}", run.case.name, run.precision.name());
        Sample::parse(&run_captured(cmd, &what)?)
    }

    /// Path of a swirl end-state dump in the scratch directory; `tag`
    /// tells the runs of one case apart.
    pub fn dump_path(&self, case: &Case, precision: Precision, tag: &str) -> PathBuf {
        self.dir
            .join(format!("{}.{tag}.{}.dump", case.name, precision.label()))
    }
}
