//! Checkpoints, restarts and signals (`swirl run --checkpoint-every`,
//! `--resume DIR [--periods P]`, SIGINT/SIGTERM): a run extended with
//! `--resume --periods` and a run stopped by a signal and resumed write the
//! same files (`timeseries.csv`, `trajectory.xyz`, `scenario.toml`) byte
//! for byte, and end in the same state (`state_digest`), as one run of the
//! whole length, in every scalar type; an interrupted run directory is
//! complete up to its checkpoint and holds no hidden file.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use swirl_host::run::checkpoint::{self, Checkpoint};
use swirl_host::run::world;

fn swirl(args: &[&str]) -> (i32, String) {
    common::swirl_in(None, args)
}

fn scratch(name: &str) -> PathBuf {
    common::scratch("ckpt", name)
}

/// `"key": value` of a summary.json, as text.
fn field(dir: &Path, key: &str) -> String {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v[key].to_string()
}

/// A small, busy scene: 60 beads, eps 0.9.
const SCENE: [&str; 6] = ["--preset", "fig45", "--set", "N=60", "--set", "eps=0.9"];

/// Runs `swirl run SCENE extra -q`.
fn run(extra: &[&str]) -> (i32, String) {
    let mut a: Vec<&str> = vec!["run"];
    a.extend_from_slice(&SCENE);
    a.extend_from_slice(extra);
    a.push("-q");
    swirl(&a)
}

/// The files of `a` and `b` are equal byte for byte, and so are their
/// final states and means.
fn same_run(a: &Path, b: &Path, what: &str) {
    for f in ["timeseries.csv", "trajectory.xyz", "scenario.toml"] {
        let read = |d: &Path| std::fs::read(d.join(f)).unwrap();
        assert!(read(a) == read(b), "{what}: {f} differs");
    }
    for key in [
        "state_digest",
        "steps",
        "samples",
        "r_cm",
        "theta_deg",
        "w_s",
    ] {
        assert_eq!(field(a, key), field(b, key), "{what}: {key}");
    }
}

/// Every file name under `dir`, recursively.
fn names(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        out.push(e.file_name().to_string_lossy().into_owned());
        if e.file_type().unwrap().is_dir() {
            out.extend(names(&e.path()));
        }
    }
    out
}

fn extended(scalar: &str) {
    let dir = scratch(scalar);
    let out = |s: &str| dir.join(s).display().to_string();
    let flags = ["--scalar", scalar, "--dump-every", "0.04"];
    // 0.3 periods in one go.
    let whole = out("whole");
    let (code, err) = run(&[&flags[..], &["--periods", "0.3", "--out", &whole]].concat());
    assert_eq!(code, 0, "{err}");
    // 0.13 periods (ending between two samples), extended to 0.3 with
    // checkpoints every 0.05 periods on the way.
    let part = out("part");
    let (code, err) = run(&[&flags[..], &["--periods", "0.13", "--out", &part]].concat());
    assert_eq!(code, 0, "{err}");
    let c = Checkpoint::load(&dir.join("part").join(checkpoint::FILE)).unwrap();
    let sim = world::restore(&c.scenario().unwrap(), &c.state).unwrap();
    let steps: u64 = field(&dir.join("part"), "steps").parse().unwrap();
    assert_eq!(
        sim.steps(),
        steps,
        "the final checkpoint holds the last step"
    );
    let (code, err) = swirl(&[
        "run",
        "--resume",
        &part,
        "--periods",
        "0.3",
        "--checkpoint-every",
        "0.05",
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    same_run(&dir.join("whole"), &dir.join("part"), scalar);
    let c = Checkpoint::load(&dir.join("part").join(checkpoint::FILE)).unwrap();
    let period = 2.0 * std::f64::consts::PI / 7.54;
    let dt: f64 = field(&dir.join("part"), "dt").parse().unwrap();
    assert_eq!(c.checkpoint_every, (0.05 * period / dt).round() as u64);
    assert!(
        names(&dir).iter().all(|n| !n.starts_with('.')),
        "{:?}",
        names(&dir)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_extended_run_is_one_long_run_in_f64() {
    extended("f64");
}

#[test]
fn an_extended_run_is_one_long_run_in_f32() {
    extended("f32");
}

#[test]
fn an_extended_run_is_one_long_run_in_fixed_point() {
    extended("fixed");
}

/// Sends `signal` (`-INT`, `-TERM`) to a long run once it has written a
/// few samples: it stops with exit code 128 + the signal's number and its
/// directory complete up to its checkpoint; resumed to a length past where
/// it stopped, it equals a run of that length made in one go.
fn stopped_by(signal: &str, code: i32) {
    let dir = scratch(signal.trim_start_matches('-'));
    let out = dir.join("long");
    let child = Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args(["run"])
        .args(SCENE)
        .args([
            "--periods",
            "1000",
            "--dump-every",
            "0.05",
            "--checkpoint-every",
            "0.1",
        ])
        .arg("--out")
        .arg(&out)
        .arg("-q")
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let rows =
        || std::fs::read_to_string(out.join("timeseries.csv")).map_or(0, |t| t.lines().count());
    while rows() < 4 {
        assert!(started.elapsed() < Duration::from_secs(120), "no samples");
        std::thread::sleep(Duration::from_millis(20));
    }
    let pid = child.id().to_string();
    assert!(
        Command::new("kill")
            .args([signal, &pid])
            .status()
            .unwrap()
            .success()
    );
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert_eq!(done.status.code(), Some(code), "{err}");
    assert!(err.contains(" run --resume "), "{err}");
    let mut left = names(&dir);
    left.sort();
    assert_eq!(
        left,
        [
            "checkpoint.bin",
            "long",
            "scenario.toml",
            "timeseries.csv",
            "timeseries.units.json",
            "trajectory.xyz"
        ],
        "no summary.json before the end, and no hidden file"
    );
    // Resume to a little past the checkpoint and compare with one run.
    let c = Checkpoint::load(&out.join(checkpoint::FILE)).unwrap();
    let sim = world::restore(&c.scenario().unwrap(), &c.state).unwrap();
    let periods = sim.time() * 7.54 / (2.0 * std::f64::consts::PI);
    let to = format!("{:.2}", periods + 0.07);
    let long = out.display().to_string();
    let (code, err) = swirl(&["run", "--resume", &long, "--periods", &to, "-q"]);
    assert_eq!(code, 0, "{err}");
    let whole = dir.join("whole").display().to_string();
    let flags = ["--dump-every", "0.05", "--periods", &to, "--out", &whole];
    let (code, err) = run(&flags);
    assert_eq!(code, 0, "{err}");
    same_run(&dir.join("whole"), &out, signal);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sigterm_stops_a_run_with_its_checkpoint_and_resume_continues_it() {
    stopped_by("-TERM", 143);
}

#[test]
fn sigint_stops_a_run_with_its_checkpoint_and_resume_continues_it() {
    stopped_by("-INT", 130);
}
