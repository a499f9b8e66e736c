//! Helpers shared by the CLI test crates (each uses a subset of them).
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs the `swirl` binary with `args` (in `dir` if given): exit code and
/// stderr.
pub fn swirl_in<S: AsRef<OsStr>>(dir: Option<&Path>, args: &[S]) -> (i32, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_swirl"));
    if let Some(dir) = dir {
        cmd.current_dir(dir);
    }
    let out = cmd.args(args).output().expect("swirl runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A fresh, empty scratch directory `swirl-PREFIX-PID-NAME` under the
/// system's temporary directory.
pub fn scratch(prefix: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("swirl-{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
