//! Run directories that cannot be damaged (issue 26, items 1-3 and the
//! run's parts of 7): `--resume` checks the whole directory first and
//! refuses a damaged or foreign one with exit 2, naming the file and
//! changing no byte; one writer per directory; a run stopped before its
//! first checkpoint can be replaced; a second run without `--out` goes to
//! a numbered directory; the closing hint is the command as it was typed.
//! The slow fault loops (kill -9, disk full, byte flips through the CLI,
//! races) are in `run_dir_faults.rs`, run by `.ci/run`.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use swirl_host::run::checkpoint::{self, Checkpoint};
use swirl_host::run::lock::DirLock;

fn swirl(dir: &Path, args: &[&str]) -> (i32, String) {
    common::swirl_in(Some(dir), args)
}

/// Every file under `dir` with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(snapshot(&p));
        } else {
            out.insert(p.clone(), std::fs::read(&p).unwrap());
        }
    }
    out
}

/// A small busy scene with frames and checkpoints.
const SCENE: [&str; 10] = [
    "run",
    "--preset",
    "fig45",
    "--set",
    "N=40",
    "--dump-every",
    "0.03",
    "--checkpoint-every",
    "0.05",
    "-q",
];

/// A finished run of `periods` in `base/name`.
fn made(base: &Path, name: &str, periods: &str, extra: &[&str]) -> PathBuf {
    let args = [&SCENE[..], &["--periods", periods, "--out", name], extra].concat();
    let (code, err) = swirl(base, &args);
    assert_eq!(code, 0, "{err}");
    base.join(name)
}

/// `--resume dir --periods 0.2` is refused with exit 2 and a message
/// naming `file`, and leaves `dir` byte for byte as it was.
fn refused(base: &Path, dir: &Path, file: &str, why: &str) {
    let before = snapshot(dir);
    let shown = dir.file_name().unwrap().to_str().unwrap();
    let file = format!("{shown}/{file}");
    let (code, err) = swirl(base, &["run", "--resume", shown, "--periods", "0.2", "-q"]);
    assert_eq!(code, 2, "{why}: {err}");
    assert!(err.contains(&file), "{why}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{why}: {err}");
    assert!(snapshot(dir) == before, "{why}: the directory changed");
}

#[test]
fn a_damaged_or_foreign_directory_is_refused_unchanged() {
    let base = common::scratch("rundir", "damaged");
    let good = made(&base, "good", "0.1", &[]);
    let other = made(&base, "other", "0.1", &["--set", "N=30"]);
    let twin = made(&base, "twin", "0.1", &[]);
    let case = |name: &str, damage: &dyn Fn(&Path)| {
        let dir = base.join(format!("case-{name}"));
        std::fs::create_dir(&dir).unwrap();
        for (path, bytes) in snapshot(&good) {
            std::fs::write(dir.join(path.file_name().unwrap()), bytes).unwrap();
        }
        damage(&dir);
        dir
    };
    let copy = |from: &Path, file: &'static str| {
        let from = from.join(file);
        move |d: &Path| {
            std::fs::copy(&from, d.join(file)).unwrap();
        }
    };
    let cut = |file: &'static str, keep: usize| {
        move |d: &Path| {
            let b = std::fs::read(d.join(file)).unwrap();
            std::fs::write(d.join(file), &b[..keep.min(b.len())]).unwrap();
        }
    };
    let remove = |file: &'static str| move |d: &Path| std::fs::remove_file(d.join(file)).unwrap();
    let digit = |d: &Path| {
        // One digit of the second row, inside the part the checkpoint keeps.
        let p = d.join("timeseries.csv");
        let mut b = std::fs::read(&p).unwrap();
        let row = b.iter().position(|&c| c == b'\n').unwrap() + 1;
        let at = row + b[row..].iter().position(u8::is_ascii_digit).unwrap();
        b[at] = if b[at] == b'7' { b'8' } else { b'7' };
        std::fs::write(&p, b).unwrap();
    };
    let forged = |d: &Path| {
        let p = d.join(checkpoint::FILE);
        let mut c = Checkpoint::load(&p).unwrap();
        c.next_sample = 0;
        std::fs::write(&p, c.encode()).unwrap();
    };
    let edited_scenario = |d: &Path| {
        let p = d.join("scenario.toml");
        let t = std::fs::read_to_string(&p).unwrap();
        std::fs::write(&p, t.replace("eps = ", "eps = 0.5\n#")).unwrap();
    };
    let empty_summary = |d: &Path| std::fs::write(d.join("summary.json"), "").unwrap();
    type Damage = Box<dyn Fn(&Path)>;
    let cases: Vec<(&str, &str, Damage)> = vec![
        (
            "foreign",
            "scenario.toml",
            Box::new(copy(&other, checkpoint::FILE)),
        ),
        (
            "twin",
            "summary.json",
            Box::new(copy(&twin, checkpoint::FILE)),
        ),
        (
            "no-csv",
            "timeseries.csv",
            Box::new(remove("timeseries.csv")),
        ),
        (
            "short-csv",
            "timeseries.csv",
            Box::new(cut("timeseries.csv", 300)),
        ),
        (
            "no-xyz",
            "trajectory.xyz",
            Box::new(remove("trajectory.xyz")),
        ),
        (
            "short-xyz",
            "trajectory.xyz",
            Box::new(cut("trajectory.xyz", 999)),
        ),
        ("digit", "timeseries.csv", Box::new(digit)),
        ("next-sample-0", "checkpoint.bin", Box::new(forged)),
        ("scenario", "scenario.toml", Box::new(edited_scenario)),
        (
            "no-scenario",
            "scenario.toml",
            Box::new(remove("scenario.toml")),
        ),
        ("empty-summary", "summary.json", Box::new(empty_summary)),
    ];
    for (name, file, damage) in &cases {
        let dir = case(name, damage.as_ref());
        refused(&base, &dir, file, name);
    }
    // The undamaged copy resumes.
    let dir = case("copy", &|_| {});
    let (code, err) = swirl(
        &base,
        &["run", "--resume", "case-copy", "--periods", "0.2", "-q"],
    );
    assert_eq!(code, 0, "{err}");
    assert!(dir.join("summary.json").is_file());
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_held_directory_is_refused_with_the_holder() {
    let base = common::scratch("rundir", "held");
    let dir = made(&base, "run", "0.05", &[]);
    let before = snapshot(&dir);
    let lock = DirLock::acquire(&dir).unwrap();
    let pid = format!("process {}", std::process::id());
    let (code, err) = swirl(&base, &["run", "--resume", "run", "--periods", "0.1", "-q"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains(&pid), "{err}");
    let forced = [
        &SCENE[..],
        &["--periods", "0.05", "--out", "run", "--force"],
    ]
    .concat();
    let (code, err) = swirl(&base, &forced);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains(&pid), "{err}");
    assert!(snapshot(&dir) == before);
    drop(lock);
    let (code, err) = swirl(&base, &forced);
    assert_eq!(code, 0, "{err}");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_run_stopped_before_its_first_checkpoint_is_replaced_with_force() {
    let base = common::scratch("rundir", "early");
    let dir = made(&base, "run", "0.05", &[]);
    // What a kill -9 right after the directory was made leaves.
    for f in ["checkpoint.bin", "summary.json", "trajectory.xyz"] {
        std::fs::remove_file(dir.join(f)).unwrap();
    }
    std::fs::write(dir.join(".checkpoint.bin.tmp-4194304"), b"half").unwrap();
    let (code, err) = swirl(&base, &["run", "--resume", "run", "-q"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("never reached its first checkpoint") && err.contains("--force"),
        "{err}"
    );
    let forced = [
        &SCENE[..],
        &["--periods", "0.05", "--out", "run", "--force"],
    ]
    .concat();
    let (code, err) = swirl(&base, &forced);
    assert_eq!(code, 0, "{err}");
    let mut names: Vec<String> = snapshot(&dir)
        .keys()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "checkpoint.bin",
            "scenario.toml",
            "summary.json",
            "timeseries.csv",
            "timeseries.units.json",
            "trajectory.xyz"
        ]
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_resume_sweeps_stale_temporaries_and_times_the_whole_run() {
    let base = common::scratch("rundir", "timing");
    let dir = made(&base, "run", "0.1", &[]);
    let wall = |d: &Path| -> f64 {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap();
        v["wall_time_s"].as_f64().unwrap()
    };
    let first = wall(&dir);
    let c = Checkpoint::load(&dir.join(checkpoint::FILE)).unwrap();
    assert!(
        c.wall_time_s > 0.0 && c.wall_time_s <= first,
        "{} {first}",
        c.wall_time_s
    );
    std::fs::write(dir.join(".summary.json.tmp-4194304"), b"{").unwrap();
    let (code, err) = swirl(&base, &["run", "--resume", "run", "--periods", "0.2", "-q"]);
    assert_eq!(code, 0, "{err}");
    assert!(!dir.join(".summary.json.tmp-4194304").exists());
    assert!(
        wall(&dir) >= c.wall_time_s,
        "the whole run's time, not the resumed part's"
    );
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn a_second_run_without_out_goes_to_a_numbered_directory() {
    let base = common::scratch("rundir", "twice");
    let args = [
        "run",
        "--preset",
        "fig45",
        "--set",
        "N=20",
        "--periods",
        "0.02",
        "-q",
    ];
    for expected in ["fig45", "fig45-2", "fig45-3"] {
        let (code, err) = swirl(&base, &args);
        assert_eq!(code, 0, "{err}");
        assert!(
            base.join("out")
                .join(expected)
                .join("summary.json")
                .is_file(),
            "{expected}"
        );
        if expected != "fig45" {
            assert!(
                err.contains("note: out/fig45 holds an earlier run"),
                "{err}"
            );
        }
    }
    // An explicit --out is never renumbered.
    let (code, err) = swirl(&base, &[&args[..], &["--out", "out/fig45"]].concat());
    assert_eq!(code, 2, "{err}");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn lengths_below_one_step_and_huge_scenario_files_are_refused() {
    let base = common::scratch("rundir", "limits");
    let (code, err) = swirl(
        &base,
        &["run", "--preset", "fig45", "--periods", "1e-300", "-q"],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("shorter than one time step"), "{err}");
    let big = base.join("big.toml");
    let mut text = String::from("N = 10\n");
    while text.len() <= 1 << 20 {
        text.push_str("[[intruder]]\nD = 0.5\n");
    }
    std::fs::write(&big, text).unwrap();
    let (code, err) = swirl(&base, &["run", "big.toml", "-q"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("larger than 1024 KiB"), "{err}");
    assert!(snapshot(&base).len() == 1, "nothing written");
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn the_run_longer_hint_is_the_command_as_typed() {
    let base = common::scratch("rundir", "hint");
    let exe = env!("CARGO_BIN_EXE_swirl");
    let args = [
        "run",
        "--preset",
        "fig45",
        "--set",
        "N=20",
        "--periods",
        "0.02",
    ];
    let hint = |cargo: Option<&str>, out: &str| {
        let mut cmd = Command::new(exe);
        cmd.current_dir(&base).args(args).args(["--out", out]);
        match cargo {
            Some(p) => cmd.env("CARGO_PKG_NAME", p),
            None => cmd.env_remove("CARGO_PKG_NAME"),
        };
        let o = cmd.output().unwrap();
        let text = String::from_utf8_lossy(&o.stdout).into_owned();
        text.lines()
            .find_map(|l| l.strip_prefix("run longer: "))
            .unwrap_or_default()
            .to_owned()
    };
    assert_eq!(
        hint(None, "a"),
        format!("{exe} run --resume a --periods 0.2")
    );
    let profile = if exe.contains("/release/") {
        " --release"
    } else {
        ""
    };
    assert_eq!(
        hint(Some("swirl-x"), "b c"),
        format!("cargo run{profile} -p swirl-x -- run --resume 'b c' --periods 0.2")
    );
    let _ = std::fs::remove_dir_all(&base);
}

/// A finished run whose end falls on a frame, extended with `--periods`:
/// the frame at its end is written once (it was written twice), and the
/// summary's wall time never exceeds the extended run's.
#[test]
fn a_run_ending_on_a_frame_extends_bit_for_bit() {
    let base = common::scratch("rundir", "frame-end");
    let run = |name: &str, periods: &str| {
        let args = [
            "run",
            "--preset",
            "fig45",
            "--set",
            "N=40",
            "--dump-every",
            "0.05",
            "--periods",
            periods,
            "--out",
            name,
            "-q",
        ];
        let (code, err) = swirl(&base, &args);
        assert_eq!(code, 0, "{err}");
        base.join(name)
    };
    let whole = run("whole", "0.2");
    let part = run("part", "0.1");
    let wall = |d: &Path| {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap();
        v["wall_time_s"].as_f64().unwrap()
    };
    let before = wall(&part);
    let (code, err) = swirl(
        &base,
        &["run", "--resume", "part", "--periods", "0.2", "-q"],
    );
    assert_eq!(code, 0, "{err}");
    for f in ["trajectory.xyz", "timeseries.csv"] {
        let read = |d: &Path| std::fs::read(d.join(f)).unwrap();
        assert!(read(&whole) == read(&part), "{f} differs");
    }
    assert!(wall(&part) >= before, "{} < {before}", wall(&part));
    let _ = std::fs::remove_dir_all(&base);
}
