//! The checks a run directory passes before `--resume` changes it: the
//! checkpoint's counts against its step count, `scenario.toml` against the
//! checkpoint's scenario, `timeseries.csv` and `trajectory.xyz` beginning
//! with the bytes the checkpoint continues (length, FNV-1a digest, rows
//! and frames), and `summary.json` of the same run. Nothing is written
//! here: a directory that fails is left byte for byte as it was.

use super::checkpoint::{Checkpoint, Digest};
use super::damage::Damage;
use super::dump::TRAJECTORY;
use super::output::{SCENARIO, SUMMARY, TIMESERIES, csv_columns, record};
use super::plan::Plan;
use crate::scenario::{Scenario, parse_table};
use crate::units::TIMESERIES_UNITS;
use std::fs::File;
use std::io::{self, BufRead, BufReader, Read};
use std::path::{Path, PathBuf};

/// A run directory that cannot be resumed as it is.
#[derive(Debug, thiserror::Error)]
pub enum DamageError {
    /// A file of the directory is damaged, missing or another run's.
    #[error("{}: {why} (nothing was changed)", file.display())]
    Damaged {
        /// The file at fault.
        file: PathBuf,
        /// What is wrong with it.
        why: Damage,
    },
    /// The run was stopped before its first checkpoint.
    #[error(
        "{} never reached its first checkpoint (no checkpoint.bin): start the run again with --force",
        dir.display()
    )]
    NeverCheckpointed {
        /// The run directory.
        dir: PathBuf,
    },
}

/// The part of a file a resumed run keeps: its length and FNV-1a digest.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Prefix {
    /// Bytes kept.
    pub(crate) len: u64,
    /// FNV-1a 64 of them.
    pub(crate) digest: u64,
}

/// What [`verify`] found: the prefixes the resumed run appends to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Verified {
    /// Of `timeseries.csv`.
    pub(crate) timeseries: Prefix,
    /// Of `trajectory.xyz`, if the run dumps frames.
    pub(crate) trajectory: Option<Prefix>,
}

/// `true` if `dir` is a run stopped before its first checkpoint: not
/// empty, and holding nothing but `scenario.toml`, `timeseries.csv`, its
/// units sidecar, `trajectory.xyz` and temporaries
/// (`super::atomic::is_temporary`).
pub fn never_checkpointed(dir: &Path) -> bool {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return false;
    };
    let mut any = false;
    for e in entries {
        let Ok(e) = e else { return false };
        let name = e.file_name().to_string_lossy().into_owned();
        let ours = [SCENARIO, TIMESERIES, TIMESERIES_UNITS, TRAJECTORY].contains(&name.as_str())
            || super::atomic::is_temporary(&name);
        if !ours || !e.file_type().is_ok_and(|t| t.is_file()) {
            return false;
        }
        any = true;
    }
    any
}

/// What a prefix holds: its digest, its lines and whether it ends a line.
struct Scan {
    prefix: Prefix,
    lines: u64,
    first_line: String,
    whole_lines: bool,
}

/// Reads the first `len` bytes of `path` (the file may be longer).
fn scan(path: &Path, len: u64) -> Result<Scan, Damage> {
    let file = File::open(path).map_err(|e| match e.kind() {
        io::ErrorKind::NotFound => Damage::Missing,
        _ => Damage::Io(e),
    })?;
    let size = file.metadata().map_err(Damage::Io)?.len();
    if size < len {
        return Err(Damage::Short { size, len });
    }
    let mut r = BufReader::with_capacity(1 << 16, file.take(len));
    let mut digest = Digest::default();
    let (mut lines, mut last, mut first_line) = (0u64, b'\n', Vec::new());
    loop {
        let buf = r.fill_buf().map_err(Damage::Io)?;
        if buf.is_empty() {
            break;
        }
        if lines == 0 && first_line.len() < 4096 {
            let head = buf.split(|&b| b == b'\n').next().unwrap_or_default();
            first_line.extend_from_slice(&head[..head.len().min(4096 - first_line.len())]);
        }
        digest.update(buf);
        lines += buf.iter().filter(|&&b| b == b'\n').count() as u64;
        last = buf[buf.len() - 1];
        let n = buf.len();
        r.consume(n);
    }
    Ok(Scan {
        prefix: Prefix {
            len,
            digest: digest.0,
        },
        lines,
        first_line: String::from_utf8_lossy(&first_line).into_owned(),
        whole_lines: last == b'\n',
    })
}

/// Checks the run directory `dir` of checkpoint `c` (read from
/// `checkpoint_file`), whose scenario is `scenario` and whose restored
/// state is at step `steps` with time step `dt`.
pub fn verify(
    dir: &Path,
    checkpoint_file: &Path,
    c: &Checkpoint,
    scenario: &Scenario,
    steps: u64,
    dt: f64,
) -> Result<Verified, DamageError> {
    let damaged = |file: &Path, why: Damage| DamageError::Damaged {
        file: file.to_path_buf(),
        why,
    };
    check_checkpoint(checkpoint_file, c, scenario, steps, dt)?;
    let scenario_file = dir.join(SCENARIO);
    check_scenario(&scenario_file, &c.scenario).map_err(|why| damaged(&scenario_file, why))?;
    let csv = dir.join(TIMESERIES);
    let rows = c.next_sample - c.first_sample;
    let header = record(csv_columns(scenario.intruders.len())).unwrap_or_default();
    let header = String::from_utf8_lossy(&header).trim_end().to_owned();
    let timeseries = check_file(
        &csv,
        c.timeseries_len,
        c.timeseries_digest,
        rows.saturating_add(1),
        |s| (s.first_line == header).then_some(()).ok_or(Damage::Header),
    )
    .map_err(|why| damaged(&csv, why))?;
    let xyz = dir.join(TRAJECTORY);
    // A frame at step 0 and every `dump_every` steps, once the run began.
    let trajectory = match steps.checked_div(c.dump_every) {
        Some(whole) => {
            let frames = if c.next_sample == 0 { 0 } else { whole + 1 };
            let lines = frames.saturating_mul(scenario.total_beads() as u64 + 2);
            if c.trajectory_len == 0 && frames == 0 && !xyz.exists() {
                Some(Prefix {
                    len: 0,
                    digest: Digest::default().0,
                })
            } else {
                let p = check_file(&xyz, c.trajectory_len, c.trajectory_digest, lines, |_| {
                    Ok(())
                })
                .map_err(|why| damaged(&xyz, why))?;
                Some(p)
            }
        }
        None if c.trajectory_len != 0 => {
            return Err(damaged(checkpoint_file, Damage::TrajectoryWithoutDump));
        }
        None => None,
    };
    let summary = dir.join(SUMMARY);
    check_summary(&summary, &c.run_id).map_err(|why| damaged(&summary, why))?;
    Ok(Verified {
        timeseries,
        trajectory,
    })
}

/// The checkpoint `c` (read from `file`) alone: its counts fit the step
/// count `steps` of its restored state (time step `dt`) in `scenario`, so
/// that a run may continue from it (what `swirl run --from-checkpoint`
/// checks of a bare checkpoint file).
pub fn check_checkpoint(
    file: &Path,
    c: &Checkpoint,
    scenario: &Scenario,
    steps: u64,
    dt: f64,
) -> Result<(), DamageError> {
    check_counts(c, &Plan::new(scenario, dt), steps).map_err(|why| DamageError::Damaged {
        file: file.to_path_buf(),
        why,
    })
}

/// `next_sample` against the step count: sample `n - 1` was taken at or
/// before this step and sample `n` is not yet (`n = 0`: nothing run yet);
/// the wall time counted from a step not after it.
fn check_counts(c: &Checkpoint, plan: &Plan, steps: u64) -> Result<(), Damage> {
    if let Some(from) = c.timed_from_step.filter(|&t| t > steps) {
        return Err(Damage::TimedFrom { from, steps });
    }
    let at = |i: u64| (i as f64 * plan.sample_interval).round();
    let n = c.next_sample;
    let fits = if n == 0 {
        steps == 0
    } else {
        at(n - 1) <= steps as f64 && steps as f64 <= at(n)
    };
    if fits {
        Ok(())
    } else {
        Err(Damage::Counts { next: n, steps })
    }
}

/// `scenario.toml` is the checkpoint's scenario, but for `periods` (which
/// `--resume --periods` changes).
fn check_scenario(path: &Path, checkpointed: &str) -> Result<(), Damage> {
    let text = read_small(path)?;
    let mut here = parse_table(&text).map_err(Damage::NotScenario)?;
    let mut there = parse_table(checkpointed).map_err(Damage::CheckpointScenario)?;
    here.remove("periods");
    there.remove("periods");
    (here == there).then_some(()).ok_or(Damage::OtherScenario)
}

/// Reads a small text file (at most 1 MiB).
fn read_small(path: &Path) -> Result<String, Damage> {
    let mut text = String::new();
    File::open(path)
        .map_err(Damage::open)?
        .take(1 << 20)
        .read_to_string(&mut text)
        .map_err(Damage::Unreadable)?;
    Ok(text)
}

/// A data file's first `len` bytes: their digest (if recorded), `lines`
/// whole lines, and `more` checks.
fn check_file(
    path: &Path,
    len: u64,
    digest: Option<u64>,
    lines: u64,
    more: impl Fn(&Scan) -> Result<(), Damage>,
) -> Result<Prefix, Damage> {
    let s = scan(path, len)?;
    if digest.is_some_and(|d| d != s.prefix.digest) {
        return Err(Damage::Digest { len });
    }
    if s.lines != lines || !s.whole_lines {
        return Err(Damage::Lines {
            len,
            found: s.lines,
            needed: lines,
        });
    }
    more(&s)?;
    Ok(s.prefix)
}

/// A `summary.json`, if present, is whole JSON of the checkpoint's run.
fn check_summary(path: &Path, run_id: &str) -> Result<(), Damage> {
    if !path.exists() {
        return Ok(());
    }
    let text = read_small(path)?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(Damage::NotSummary)?;
    match v.get("run_id").and_then(|x| x.as_str()) {
        Some(id) if id != run_id => Err(Damage::OtherRun {
            found: id.to_owned(),
            run_id: run_id.to_owned(),
        }),
        None if !run_id.is_empty() => Err(Damage::NoRunId),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plan(interval: f64) -> Plan {
        Plan {
            total_steps: 1000,
            sample_interval: interval,
        }
    }

    fn at(next_sample: u64) -> Checkpoint {
        Checkpoint {
            label: String::new(),
            preset: None,
            file: None,
            scenario: String::new(),
            run_id: String::new(),
            next_sample,
            timeseries_len: 0,
            trajectory_len: 0,
            dump_every: 0,
            checkpoint_every: 0,
            timeseries_digest: None,
            trajectory_digest: None,
            wall_time_s: 0.0,
            first_sample: 0,
            timed_from_step: Some(0),
            state: Vec::new(),
        }
    }

    #[test]
    fn next_sample_must_fit_the_step_count() {
        let p = plan(10.0);
        assert!(check_counts(&at(0), &p, 0).is_ok());
        assert!(
            check_counts(&at(0), &p, 5).is_err(),
            "a forged next_sample = 0"
        );
        assert!(check_counts(&at(3), &p, 25).is_ok());
        assert!(
            check_counts(&at(3), &p, 30).is_ok(),
            "a run that ended at a sample"
        );
        assert!(check_counts(&at(3), &p, 31).is_err());
        assert!(check_counts(&at(3), &p, 19).is_err());
        assert!(check_counts(&at(u64::MAX), &p, 25).is_err());
        let late = Checkpoint {
            timed_from_step: Some(26),
            ..at(3)
        };
        assert!(
            check_counts(&late, &p, 25).is_err(),
            "timed from the future"
        );
        let untimed = Checkpoint {
            timed_from_step: None,
            ..at(3)
        };
        assert!(check_counts(&untimed, &p, 25).is_ok());
    }

    #[test]
    fn scans_a_prefix() {
        let dir = std::env::temp_dir().join(format!("swirl-resume-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("t.csv");
        std::fs::write(&f, "a,b\n1,2\n3,4\n").unwrap();
        let s = scan(&f, 8).unwrap();
        assert_eq!((s.lines, s.whole_lines), (2, true));
        assert_eq!(s.first_line, "a,b");
        assert_eq!(
            s.prefix.digest,
            swirl_kernel::snapshot::fnv1a(b"a,b\n1,2\n")
        );
        assert!(scan(&f, 100).is_err());
        assert!(check_file(&f, 8, Some(1), 2, |_| Ok(())).is_err());
        assert!(check_file(&f, 8, None, 3, |_| Ok(())).is_err());
        assert!(check_file(&f, 8, Some(s.prefix.digest), 2, |_| Ok(())).is_ok());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
