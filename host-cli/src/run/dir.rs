//! The run directory of `swirl run`: the lock a run holds, the default
//! directory (`out/NAME`, then `out/NAME-2`, ...), emptying a directory
//! `--force` replaces, run ids, and the message of a failed write.

use super::Job;
use crate::exit::CliError;
use crate::report::invocation;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use swirl_host::run::atomic;
use swirl_host::run::lock::DirLock;
use swirl_host::run::resume::{self, Verified};
use swirl_host::run::staging::check_target;
use swirl_host::run::{Simulation, output};
use swirl_host::units;

/// What [`Job::claim`] leaves the run: the directory's lock (held to the
/// process's end), the checked prefixes of a resumed run, the directory a
/// fresh run created, and the timing of the summary a run resumed from an
/// untimed (version 2) checkpoint had.
pub(super) struct Claim {
    pub(super) _lock: DirLock,
    pub(super) verified: Option<Verified>,
    pub(super) created: Option<PathBuf>,
    pub(super) earlier: Option<Timing>,
}

/// The timing `summary.json` gives a finished run: its steps, and the
/// seconds of stepping from step `timed_from_step` (0 before that field).
#[derive(Clone, Copy, Debug)]
pub(super) struct Timing {
    pub(super) steps: u64,
    pub(super) wall_time_s: f64,
    pub(super) timed_from_step: u64,
}

/// The timing of the finished run's `summary.json` in `dir`, if it has one
/// (a version 2 checkpoint holds none; its run's summary does).
fn earlier_timing(dir: &Path) -> Option<Timing> {
    let text = fs::read_to_string(dir.join(output::SUMMARY)).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let wall_time_s = v.get("wall_time_s")?.as_f64()?;
    (wall_time_s.is_finite() && wall_time_s >= 0.0).then_some(Timing {
        steps: v.get("steps")?.as_u64()?,
        wall_time_s,
        timed_from_step: v.get("timed_from_step").map_or(Some(0), |t| t.as_u64())?,
    })
}

/// The default directory of a run labelled `label`: `out/LABEL`, or, if an
/// earlier run holds it and `force` is not given, the first free
/// `out/LABEL-2`, `out/LABEL-3`, ... with the taken one.
pub(super) fn default_dir(label: &str, force: bool) -> (PathBuf, Option<PathBuf>) {
    let first = PathBuf::from("out").join(label);
    if force || check_target(&first, false).is_ok() {
        return (first, None);
    }
    let free = (2..10_000)
        .map(|k| PathBuf::from("out").join(format!("{label}-{k}")))
        .find(|d| !d.exists());
    match free {
        Some(d) => (d, Some(first)),
        None => (first, None),
    }
}

/// Removes everything in `dir` (the locked directory itself stays).
pub(super) fn empty(dir: &Path) -> io::Result<()> {
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        if entry.file_type()?.is_dir() {
            fs::remove_dir_all(entry.path())?;
        } else {
            fs::remove_file(entry.path())?;
        }
    }
    atomic::sync_dir(dir)
}

/// A fresh run id: 16 hex digits from the clock, the pid and the directory.
pub(super) fn new_run_id(dir: &Path) -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let seed = format!("{nanos}:{}:{}", std::process::id(), dir.display());
    format!("{:016x}", swirl_kernel::snapshot::fnv1a(seed.as_bytes()))
}

/// A write of the run directory `dir` failed: the directory stays with its
/// checkpoint (exit 1), and the message says how to go on.
pub(super) fn io_failure(dir: &Path, message: String, checkpointed: bool) -> CliError {
    let shown = dir.display();
    CliError::failure(if checkpointed {
        format!(
            "{message}; the run is kept: free space, then `{} run --resume {shown}`",
            invocation()
        )
    } else {
        format!("{message}; free space, then run again with --force")
    })
}

/// `3.2 s`, `4.1 h`, `2.5e3 years`.
pub(super) fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 120.0 => format!("{s:.1} s"),
        s if s < 7200.0 => format!("{:.1} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.1} h", s / 3600.0),
        s if s < 3.2e7 => format!("{:.1} days", s / 86_400.0),
        s => format!("{:.2e} years", s / 3.156e7),
    }
}

impl Job {
    /// Takes the run directory: locks it, and either checks a resumed one
    /// whole (then marks it unfinished) or creates a fresh one
    /// exclusively (with `force`, empties a previous run's); writes
    /// `scenario.toml`. Returns the lock, what the checks found, and the
    /// outermost directory created, which a step error removes.
    pub(super) fn claim(&self, sim: &dyn Simulation, force: bool) -> Result<Claim, CliError> {
        // A resumed directory keeps its checkpoint; a fresh one has none yet.
        let failed = |e: io::Error| {
            let message = format!("cannot write to {}: {e}", self.dir.display());
            io_failure(&self.dir, message, self.resumed.is_some())
        };
        let locked =
            |dir: &Path| DirLock::acquire(dir).map_err(|e| CliError::bad_input(e.to_string()));
        let mut earlier = None;
        let (lock, verified, created) = if let Some(c) = &self.resumed {
            let lock = locked(&self.dir)?;
            let checkpointed = c.scenario().map_err(CliError::bad_input)?;
            let v = resume::verify(
                &self.dir,
                &self.resumed_from,
                c,
                &checkpointed,
                sim.steps(),
                sim.resolved().dt,
            )
            .map_err(|e| CliError::bad_input(e.to_string()))?;
            atomic::sweep_stale(&self.dir).map_err(failed)?;
            if c.timed_from_step.is_none() {
                earlier = earlier_timing(&self.dir);
            }
            atomic::remove(&self.dir.join(output::SUMMARY)).map_err(failed)?;
            (lock, Some(v), None)
        } else {
            let outermost = self
                .dir
                .ancestors()
                .take_while(|a| !a.as_os_str().is_empty() && !a.exists())
                .last()
                .map(PathBuf::from);
            if let Some(parent) = self.dir.parent().filter(|p| !p.as_os_str().is_empty()) {
                fs::create_dir_all(parent).map_err(failed)?;
            }
            let made = match fs::create_dir(&self.dir) {
                Ok(()) => true,
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => false,
                Err(e) => return Err(failed(e)),
            };
            let lock = locked(&self.dir)?;
            // Under the lock: another process may have written it meanwhile.
            check_target(&self.dir, force).map_err(CliError::bad_input)?;
            if force {
                empty(&self.dir).map_err(failed)?;
            }
            if let Some(taken) = &self.taken {
                eprintln!(
                    "swirl: note: {} holds an earlier run; this one goes to {} (--out DIR chooses the directory, --force replaces {})",
                    taken.display(),
                    self.dir.display(),
                    taken.display()
                );
            }
            (lock, None, if made { outermost } else { None })
        };
        atomic::write(
            &self.dir.join(output::SCENARIO),
            self.scenario.to_toml().as_bytes(),
        )
        .map_err(failed)?;
        let columns = units::timeseries_columns(self.scenario.intruders.len());
        let sidecar = units::sidecar(output::TIMESERIES, self.scenario.units, &columns, |_| None);
        atomic::write(&self.dir.join(units::TIMESERIES_UNITS), sidecar.as_bytes())
            .map_err(failed)?;
        Ok(Claim {
            _lock: lock,
            verified,
            created,
            earlier,
        })
    }
}
