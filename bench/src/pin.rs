//! Child processes pinned to chosen cores with `taskset`, and their
//! captured output.

use std::ffi::OsStr;
use std::process::Command;

/// How children are pinned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pinning {
    /// Through `taskset -c <cpus>`.
    Taskset,
    /// `taskset` is missing or refused: children run unpinned.
    None,
}

impl Pinning {
    /// `Taskset` if `taskset` can read this process's affinity here.
    pub fn detect() -> Self {
        let ok = Command::new("taskset")
            .args(["-c", "-p", &std::process::id().to_string()])
            .output()
            .is_ok_and(|o| o.status.success());
        if ok { Pinning::Taskset } else { Pinning::None }
    }

    /// Where children asked to run on `cpus` run: `core(s) <cpus>` or
    /// `not pinned`.
    pub fn describe(self, cpus: &str) -> String {
        match self {
            Pinning::Taskset if cpus.contains(',') => format!("cores {cpus}"),
            Pinning::Taskset => format!("core {cpus}"),
            Pinning::None => "not pinned".into(),
        }
    }

    /// A command running `program` on the cores `cpus` (`"0"`, `"0,1"`).
    pub fn command(self, cpus: &str, program: impl AsRef<OsStr>) -> Command {
        match self {
            Pinning::Taskset => {
                let mut c = Command::new("taskset");
                c.arg("-c").arg(cpus).arg(program);
                c
            }
            Pinning::None => Command::new(program),
        }
    }
}

/// Runs `cmd` to completion; its stdout on success, otherwise a one-line
/// error naming `what` with the child's last error line.
pub fn run_captured(mut cmd: Command, what: &str) -> Result<String, String> {
    let out = cmd
        .output()
        .map_err(|e| format!("{what}: cannot start: {e}"))?;
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    if out.status.success() {
        return Ok(stdout);
    }
    let stderr = String::from_utf8_lossy(&out.stderr);
    let last = stderr
        .lines()
        .chain(stdout.lines())
        .rfind(|l| l.contains("ERROR") || l.contains("error"))
        .or_else(|| stderr.lines().next_back())
        .unwrap_or("no output");
    Err(format!("{what}: failed ({}): {last}", out.status))
}
