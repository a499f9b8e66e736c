//! Runs from checkpoints without their directory: `swirl run
//! --from-checkpoint FILE` (a world saved by Python, or any run's
//! `checkpoint.bin`) continues bit for bit in a new directory that
//! `--resume` can continue again, and refuses a damaged or forged file
//! with exit 2 before anything is created; and a run resumed from a
//! version 2 checkpoint (which holds no wall time) recovers its timing
//! from the finished run's `summary.json`, or says in `summary.json` and
//! on stderr which steps its timing covers.

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};
use swirl_host::run::checkpoint::{self, Checkpoint, MAGIC};
use swirl_kernel::snapshot::fnv1a;

fn swirl(dir: &Path, args: &[&str]) -> (i32, String) {
    common::swirl_in(Some(dir), args)
}

/// A small scene, checkpointed every 0.05 periods.
const SCENE: [&str; 8] = [
    "run",
    "--preset",
    "fig45",
    "--set",
    "N=40",
    "--checkpoint-every",
    "0.05",
    "-q",
];

fn made(base: &Path, name: &str, periods: &str) -> PathBuf {
    let args = [&SCENE[..], &["--periods", periods, "--out", name]].concat();
    let (code, err) = swirl(base, &args);
    assert_eq!(code, 0, "{err}");
    base.join(name)
}

fn summary(dir: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap()
}

fn rows(dir: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    text.lines().map(str::to_owned).collect()
}

#[test]
fn a_bare_checkpoint_continues_bit_for_bit_in_a_new_directory() {
    let base = common::scratch("bare", "from");
    let whole = made(&base, "whole", "0.2");
    let part = made(&base, "part", "0.07");
    let bare = base.join("bare.bin");
    std::fs::copy(part.join(checkpoint::FILE), &bare).unwrap();
    let from = |out: &str, periods: &str| {
        swirl(
            &base,
            &[
                "run",
                "--from-checkpoint",
                "bare.bin",
                "--periods",
                periods,
                "--out",
                out,
                "-q",
            ],
        )
    };
    let (code, err) = from("cont", "0.2");
    assert_eq!(code, 0, "{err}");
    let cont = base.join("cont");
    let s = summary(&cont);
    assert_eq!(s["state_digest"], summary(&whole)["state_digest"]);
    let first = s["first_sample"].as_u64().unwrap() as usize;
    assert!(first > 0, "{s}");
    assert_eq!(s["timed_from_step"], summary(&part)["steps"], "{s}");
    assert_eq!(rows(&cont)[0], rows(&whole)[0]);
    assert_eq!(rows(&cont)[1..], rows(&whole)[1 + first..]);
    assert!(cont.join("timeseries.units.json").is_file());
    // A directory started from a checkpoint resumes like any other.
    let (code, err) = from("short", "0.12");
    assert_eq!(code, 0, "{err}");
    let (code, err) = swirl(
        &base,
        &["run", "--resume", "short", "--periods", "0.2", "-q"],
    );
    assert_eq!(code, 0, "{err}");
    let short = base.join("short");
    assert_eq!(
        std::fs::read(short.join("timeseries.csv")).unwrap(),
        std::fs::read(cont.join("timeseries.csv")).unwrap()
    );
    assert_eq!(summary(&short)["state_digest"], s["state_digest"]);
    assert_eq!(summary(&short)["timed_from_step"], s["timed_from_step"]);
    // Damaged, forged, missing or conflicting: exit 2, one line, nothing made.
    let good = std::fs::read(&bare).unwrap();
    let mut flipped = good.clone();
    flipped[good.len() / 2] ^= 0x04;
    let mut forged = Checkpoint::decode(&good).unwrap();
    forged.next_sample = 0;
    let cases: Vec<(&str, Option<Vec<u8>>, &str)> = vec![
        ("flipped", Some(flipped), "checksum"),
        ("forged", Some(forged.encode()), "next sample"),
        ("cut", Some(good[..good.len() - 9].to_vec()), "truncated"),
        ("missing", None, "cannot read checkpoint"),
    ];
    for (name, bytes, why) in cases {
        let file = format!("{name}.bin");
        if let Some(b) = bytes {
            std::fs::write(base.join(&file), b).unwrap();
        }
        let out = format!("no-{name}");
        let (code, err) = swirl(
            &base,
            &["run", "--from-checkpoint", &file, "--out", &out, "-q"],
        );
        assert_eq!(code, 2, "{name}: {err}");
        assert!(err.contains(&file) && err.contains(why), "{name}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{name}: {err}");
        assert!(!base.join(&out).exists(), "{name}");
    }
    let (code, err) = swirl(
        &base,
        &[
            "run",
            "--from-checkpoint",
            "bare.bin",
            "--dump-every",
            "0.1",
            "--out",
            "no-dump",
        ],
    );
    assert_eq!(code, 2, "{err}");
    assert!(!base.join("no-dump").exists());
    let _ = std::fs::remove_dir_all(&base);
}

/// `c` in checkpoint layout version 2 (no run id, digests, wall time,
/// first sample or timing origin).
fn version_2(c: &Checkpoint) -> Vec<u8> {
    let mut body = Vec::new();
    let text = |body: &mut Vec<u8>, s: &str| {
        body.extend_from_slice(&(s.len() as u32).to_le_bytes());
        body.extend_from_slice(s.as_bytes());
    };
    text(&mut body, &c.label);
    text(&mut body, c.preset.as_deref().unwrap_or(""));
    text(&mut body, c.file.as_deref().unwrap_or(""));
    text(&mut body, &c.scenario);
    for x in [
        c.next_sample,
        c.timeseries_len,
        c.trajectory_len,
        c.dump_every,
        c.checkpoint_every,
    ] {
        body.extend_from_slice(&x.to_le_bytes());
    }
    body.extend_from_slice(&(c.state.len() as u32).to_le_bytes());
    body.extend_from_slice(&c.state);
    let mut out = MAGIC.to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&body);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// `dir` as a version 2 swirl left it: a version 2 checkpoint, and a
/// summary without the fields that came later (if it has one).
fn downgrade(dir: &Path) -> Checkpoint {
    let file = dir.join(checkpoint::FILE);
    let c = Checkpoint::load(&file).unwrap();
    std::fs::write(&file, version_2(&c)).unwrap();
    let path = dir.join("summary.json");
    if path.is_file() {
        let mut s = summary(dir);
        for key in ["run_id", "timed_from_step", "first_sample"] {
            s.as_object_mut().unwrap().remove(key);
        }
        std::fs::write(&path, serde_json::to_string_pretty(&s).unwrap()).unwrap();
    }
    c
}

#[test]
fn a_version_2_resume_recovers_its_timing_or_says_what_it_covers() {
    let base = common::scratch("bare", "v2");
    let whole = made(&base, "whole", "0.2");
    // Finished: the summary's wall time is the run's up to the checkpoint.
    let done = made(&base, "done", "0.1");
    let before = summary(&done)["wall_time_s"].as_f64().unwrap();
    downgrade(&done);
    let (code, err) = swirl(
        &base,
        &["run", "--resume", "done", "--periods", "0.2", "-q"],
    );
    assert_eq!(code, 0, "{err}");
    let s = summary(&done);
    assert_eq!(s["state_digest"], summary(&whole)["state_digest"]);
    assert_eq!(s["timed_from_step"], 0, "recovered: {s}");
    assert!(s["wall_time_s"].as_f64().unwrap() >= before, "{s}");
    // Stopped (no summary): the timing covers the resumed steps, and says so.
    let stopped = made(&base, "stopped", "0.1");
    std::fs::remove_file(stopped.join("summary.json")).unwrap();
    let c = downgrade(&stopped);
    let at = swirl_host::run::world::restore(&c.scenario().unwrap(), &c.state)
        .unwrap()
        .steps();
    let (code, err) = swirl(&base, &["run", "--resume", "stopped", "--periods", "0.2"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains(&format!("before step {at} was not timed")),
        "{err}"
    );
    let s = summary(&stopped);
    assert_eq!(s["state_digest"], summary(&whole)["state_digest"]);
    assert_eq!(s["timed_from_step"], at, "{s}");
    let steps = s["steps"].as_f64().unwrap();
    let beads = s["n_beads"].as_f64().unwrap() + s["n_intruders"].as_f64().unwrap();
    let rate = s["wall_time_s"].as_f64().unwrap() * 1e9 / ((steps - at as f64) * beads);
    let reported = s["ns_per_bead_step"].as_f64().unwrap();
    assert!(
        (rate - reported).abs() <= 1e-9 * reported,
        "{rate} {reported}"
    );
    // Resumed once more, it keeps saying so.
    let (code, err) = swirl(
        &base,
        &["run", "--resume", "stopped", "--periods", "0.25", "-q"],
    );
    assert_eq!(code, 0, "{err}");
    assert_eq!(summary(&stopped)["timed_from_step"], at);
    let _ = std::fs::remove_dir_all(&base);
}
