//! The slow fault loops of issue 26 on run directories, `#[ignore]`d so
//! that `cargo test --workspace` stays short; `.ci/run` runs them with
//! `cargo test -p swirl-cli --test run_dir_faults -- --ignored`:
//!
//! - every byte of a real checkpoint flipped in turn: `--resume` exits 2
//!   and leaves the directory byte for byte as it was;
//! - `kill -9` at random points, then `--resume`: the files equal one
//!   uninterrupted run's, byte for byte, and no temporary is left;
//! - two processes on one directory at once (two `--resume`, two fresh
//!   runs with one `--out`): one runs, the other exits 2 with one line
//!   naming the holder's pid, and the result equals one run's;
//! - a full disk (a small tmpfs; needs root, skipped with a message
//!   otherwise): exit 1 with "free space, then `swirl run --resume DIR`",
//!   the checkpoint and directory kept, and after space is freed the
//!   resumed run equals one uninterrupted run.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

fn swirl(dir: &Path, args: &[&str]) -> (i32, String) {
    common::swirl_in(Some(dir), args)
}

fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

/// The data files two equal runs share byte for byte.
fn same_data(a: &Path, b: &Path, what: &str) {
    for f in ["timeseries.csv", "trajectory.xyz", "scenario.toml"] {
        let read = |d: &Path| std::fs::read(d.join(f)).unwrap_or_default();
        assert!(read(a) == read(b), "{what}: {f} differs");
    }
    let digest = |d: &Path| {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap();
        v["state_digest"].clone()
    };
    assert_eq!(digest(a), digest(b), "{what}: state_digest");
}

const SCENE: [&str; 12] = [
    "run",
    "--preset",
    "fig45",
    "--set",
    "N=60",
    "--set",
    "eps=0.9",
    "--dump-every",
    "0.02",
    "--checkpoint-every",
    "40steps",
    "-q",
];

fn run(base: &Path, out: &str, periods: &str) -> (i32, String) {
    swirl(
        base,
        &[&SCENE[..], &["--periods", periods, "--out", out]].concat(),
    )
}

/// A small xorshift for the kill delays (no dependency, fixed seed).
fn delays(n: usize, max_ms: u64) -> Vec<u64> {
    let mut x = 0x9e37_79b9_7f4a_7c15u64;
    (0..n)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x % max_ms
        })
        .collect()
}

#[test]
#[ignore = "slow: run by .ci/run"]
fn every_flipped_checkpoint_byte_is_refused_and_changes_nothing() {
    let base = common::scratch("faults", "flip");
    let (code, err) = run(&base, "run", "0.05");
    assert_eq!(code, 0, "{err}");
    let dir = base.join("run");
    let good = std::fs::read(dir.join("checkpoint.bin")).unwrap();
    let before = snapshot(&dir);
    let mut failures = Vec::new();
    for i in 0..good.len() {
        let mut bad = good.clone();
        bad[i] ^= 1 << (i % 8);
        std::fs::write(dir.join("checkpoint.bin"), &bad).unwrap();
        let (code, err) = swirl(&base, &["run", "--resume", "run", "--periods", "0.1", "-q"]);
        let mut now = snapshot(&dir);
        now.insert("checkpoint.bin".into(), good.clone());
        if code != 2 || now != before || err.trim_end().lines().count() != 1 {
            failures.push(format!("byte {i}: exit {code}: {err}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {}:\n{}",
        failures.len(),
        good.len(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
#[ignore = "slow: run by .ci/run"]
fn killed_at_random_points_a_run_resumes_bit_for_bit() {
    let base = common::scratch("faults", "kill");
    let started = std::time::Instant::now();
    let (code, err) = run(&base, "whole", "0.4");
    assert_eq!(code, 0, "{err}");
    // Kills anywhere in a run's time (mostly syncs of its checkpoints).
    let span = started.elapsed().as_millis() as u64 + 1;
    let exe = env!("CARGO_BIN_EXE_swirl");
    let mut resumed = 0;
    for (k, ms) in delays(25, span).into_iter().enumerate() {
        let out = format!("k{k}");
        let mut child = Command::new(exe)
            .current_dir(&base)
            .args(SCENE)
            .args(["--periods", "0.4", "--out", &out])
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(ms));
        let _ = child.kill();
        let _ = child.wait();
        let dir = base.join(&out);
        let (code, err) = if dir.join("checkpoint.bin").is_file() {
            resumed += 1;
            swirl(&base, &["run", "--resume", &out, "-q"])
        } else {
            // Killed before its first checkpoint: replaced with --force.
            let forced = [&SCENE[..], &["--periods", "0.4", "--out", &out, "--force"]].concat();
            swirl(&base, &forced)
        };
        assert_eq!(code, 0, "kill after {ms} ms: {err}");
        same_data(&base.join("whole"), &dir, &format!("kill after {ms} ms"));
        let hidden: Vec<String> = snapshot(&dir)
            .into_keys()
            .filter(|n| n.starts_with('.'))
            .collect();
        assert!(hidden.is_empty(), "kill after {ms} ms left {hidden:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
    assert!(
        resumed >= 10,
        "only {resumed} of 25 kills left a checkpoint"
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
#[ignore = "slow: run by .ci/run"]
fn two_processes_on_one_directory_never_both_write() {
    let base = common::scratch("faults", "two");
    let (code, err) = run(&base, "whole", "0.3");
    assert_eq!(code, 0, "{err}");
    let exe = env!("CARGO_BIN_EXE_swirl");
    let spawn = |args: &[&str]| {
        Command::new(exe)
            .current_dir(&base)
            .args(args)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    };
    for round in 0..12 {
        // Two fresh runs with one --out.
        let out = format!("fresh{round}");
        let args = [&SCENE[..], &["--periods", "0.3", "--out", &out]].concat();
        let (a, b) = (spawn(&args), spawn(&args));
        let pids = [a.id(), b.id()];
        let codes: Vec<(i32, String)> = [a, b]
            .into_iter()
            .map(|c| {
                let o = c.wait_with_output().unwrap();
                (
                    o.status.code().unwrap_or(-1),
                    String::from_utf8_lossy(&o.stderr).into_owned(),
                )
            })
            .collect();
        let ok = codes.iter().filter(|(c, _)| *c == 0).count();
        assert_eq!(ok, 1, "round {round}: {codes:?}");
        // The loser says, on one line, which process holds the directory.
        let (winner, loser) = if codes[0].0 == 0 { (0, 1) } else { (1, 0) };
        let (code, err) = &codes[loser];
        assert_eq!(*code, 2, "round {round}: {codes:?}");
        let holder = format!("{out} is in use by process {}", pids[winner]);
        assert!(err.contains(&holder), "round {round}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "round {round}: {err}");
        same_data(&base.join("whole"), &base.join(&out), "fresh");
        // Two resumes of one directory stopped early.
        let part = format!("part{round}");
        let (code, err) = run(&base, &part, "0.1");
        assert_eq!(code, 0, "{err}");
        let resume = ["run", "--resume", &part, "--periods", "0.3", "-q"];
        let (a, b) = (spawn(&resume), spawn(&resume));
        let codes: Vec<i32> = [a, b]
            .into_iter()
            .map(|c| c.wait_with_output().unwrap().status.code().unwrap_or(-1))
            .collect();
        assert!(codes.contains(&0), "round {round}: {codes:?}");
        assert!(
            codes.iter().all(|c| *c == 0 || *c == 2),
            "round {round}: {codes:?}"
        );
        same_data(&base.join("whole"), &base.join(&part), "resume");
    }
    let _ = std::fs::remove_dir_all(&base);
}

/// `mount -t tmpfs -o size=SIZE`; `false` if that is not possible here.
fn mount_tmpfs(at: &Path, size: &str) -> bool {
    Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
        .arg(at)
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
#[ignore = "slow: run by .ci/run"]
fn a_full_disk_keeps_the_run_and_resume_finishes_it() {
    let base = common::scratch("faults", "full");
    let (code, err) = run(&base, "whole", "0.6");
    assert_eq!(code, 0, "{err}");
    let disk: PathBuf = base.join("disk");
    std::fs::create_dir(&disk).unwrap();
    // A disk that holds half of what the run writes.
    let total: usize = snapshot(&base.join("whole")).values().map(Vec::len).sum();
    if !mount_tmpfs(&disk, &format!("{}k", total / 2048)) {
        eprintln!(
            "SKIPPED a_full_disk_keeps_the_run_and_resume_finishes_it: mounting a tmpfs needs root"
        );
        let _ = std::fs::remove_dir_all(&base);
        return;
    }
    let out = disk.join("run").display().to_string();
    let (code, err) = swirl(
        &base,
        &[&SCENE[..], &["--periods", "0.6", "--out", &out]].concat(),
    );
    let ok = || {
        assert_eq!(code, 1, "{err}");
        assert!(err.contains("No space left on device"), "{err}");
        assert!(
            err.contains("free space, then `") && err.contains(&format!(" run --resume {out}`")),
            "{err}"
        );
        let dir = disk.join("run");
        assert!(
            dir.join("checkpoint.bin").is_file(),
            "the checkpoint is kept"
        );
        assert!(!dir.join("summary.json").exists());
        let hidden: Vec<String> = snapshot(&dir)
            .into_keys()
            .filter(|n| n.starts_with('.'))
            .collect();
        assert!(hidden.is_empty(), "{hidden:?}");
        // Free space (a larger disk), then resume.
        assert!(
            Command::new("mount")
                .args(["-o", &format!("remount,size={}k", 4 * total / 1024 + 1024)])
                .arg(&disk)
                .status()
                .unwrap()
                .success()
        );
        let (code, err) = swirl(&base, &["run", "--resume", &out, "-q"]);
        assert_eq!(code, 0, "{err}");
        same_data(&base.join("whole"), &dir, "after a full disk");
    };
    let result = std::panic::catch_unwind(ok);
    let _ = Command::new("umount").arg(&disk).status();
    let _ = std::fs::remove_dir_all(&base);
    if let Err(e) = result {
        std::panic::resume_unwind(e);
    }
}
