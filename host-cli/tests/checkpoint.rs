//! Checkpoint and resume (`swirl run --checkpoint-every K`, `--resume
//! FILE`): a run of 2T steps in one go and a run checkpointed at T, resumed
//! and run to 2T end in the same state (identical `state_digest`) and write
//! the same time series, for every scalar type; checkpoints are written
//! atomically and carry the step count and drive direction.

mod common;

use std::path::{Path, PathBuf};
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

/// A small, busy scene: 60 beads and an intruder, 0.3 periods.
const SCENE: [&str; 8] = [
    "--preset",
    "fig45",
    "--set",
    "N=60",
    "--set",
    "eps=0.9",
    "--periods",
    "0.3",
];

fn one_then_resumed(scalar: &str) {
    let dir = scratch(scalar);
    let path = |s: &str| dir.join(s).display().to_string();
    let run = |extra: &[&str]| {
        let mut a: Vec<&str> = vec!["run"];
        a.extend_from_slice(&SCENE);
        a.extend_from_slice(&["--scalar", scalar, "-q"]);
        a.extend_from_slice(extra);
        swirl(&a)
    };
    // 2T in one go.
    let whole = path("whole");
    assert_eq!(run(&["--out", &whole]).0, 0);
    let total: u64 = field(&dir.join("whole"), "steps").parse().unwrap();
    // Checkpointed every T = total / 2 steps (rounded up): the only
    // checkpoint is at T.
    let half = total.div_ceil(2);
    let parted = path("parted");
    let k = half.to_string();
    assert_eq!(run(&["--out", &parted, "--checkpoint-every", &k]).0, 0);
    let file = checkpoint::path_for(&dir.join("parted"));
    let c = Checkpoint::load(&file).unwrap();
    let sim = world::restore(&c.scenario().unwrap(), &c.state).unwrap();
    assert_eq!(sim.steps(), half, "the checkpoint holds step T");
    // No temporary file left beside it.
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains(".tmp-")), "{names:?}");
    // Resume from T and run to 2T.
    let resumed = path("resumed");
    let (code, err) = swirl(&[
        "run",
        "--resume",
        &file.display().to_string(),
        "--out",
        &resumed,
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    for d in ["parted", "resumed"] {
        assert_eq!(
            field(&dir.join(d), "state_digest"),
            field(&dir.join("whole"), "state_digest"),
            "{scalar}: {d} differs from the run in one go"
        );
        assert_eq!(field(&dir.join(d), "steps"), total.to_string());
    }
    let csv = |d: &str| std::fs::read(dir.join(d).join("timeseries.csv")).unwrap();
    assert_eq!(csv("resumed"), csv("whole"), "{scalar}: time series differ");
    assert_eq!(
        field(&dir.join("resumed"), "r_cm"),
        field(&dir.join("whole"), "r_cm")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn resume_is_bit_exact_in_f64() {
    one_then_resumed("f64");
}

#[test]
fn resume_is_bit_exact_in_f32() {
    one_then_resumed("f32");
}

#[test]
fn resume_is_bit_exact_in_fixed_point() {
    one_then_resumed("fixed");
}

#[test]
fn a_resumed_run_checkpoints_again_and_still_ends_the_same() {
    let dir = scratch("chain");
    let path = |s: &str| dir.join(s).display().to_string();
    let base = |out: &str, extra: &[&str]| {
        let mut a: Vec<&str> = vec!["run"];
        a.extend_from_slice(&SCENE);
        a.extend_from_slice(&["-q", "--out", out]);
        a.extend_from_slice(extra);
        swirl(&a).0
    };
    let (whole, first) = (path("whole"), path("first"));
    assert_eq!(base(&whole, &[]), 0);
    let total: u64 = field(&dir.join("whole"), "steps").parse().unwrap();
    let k = (total / 3).to_string();
    assert_eq!(base(&first, &["--checkpoint-every", &k]), 0);
    // Resume from 2T/3, checkpointing every T/5 on the way.
    let file = checkpoint::path_for(&dir.join("first"))
        .display()
        .to_string();
    let k2 = (total / 5).to_string();
    let second = path("second");
    let (code, err) = swirl(&[
        "run",
        "--resume",
        &file,
        "--out",
        &second,
        "-q",
        "--checkpoint-every",
        &k2,
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        field(&dir.join("second"), "state_digest"),
        field(&dir.join("whole"), "state_digest")
    );
    assert!(checkpoint::path_for(&dir.join("second")).is_file());
    let _ = std::fs::remove_dir_all(&dir);
}
