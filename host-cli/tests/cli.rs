//! The `swirl` binary end to end: presets, overrides, bad input, a short
//! real run and its outputs.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::atomic::{AtomicUsize, Ordering};
use swirl_host::scenario::presets::PRESETS;
use swirl_host::scenario::{KEYS, Scenario};

/// A fresh empty directory for one test.
fn scratch(name: &str) -> PathBuf {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "swirl-cli-{}-{}-{name}",
        std::process::id(),
        COUNT.fetch_add(1, Ordering::Relaxed)
    ));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn swirl(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn presets_lists_every_preset() {
    let dir = scratch("list");
    let o = swirl(&dir, &["presets"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    for p in PRESETS {
        assert!(
            text.lines()
                .any(|l| l.split_whitespace().next() == Some(p.name)),
            "{} missing from:\n{text}",
            p.name
        );
    }
}

#[test]
fn every_preset_round_trips_and_runs_from_its_file() {
    let dir = scratch("round-trip");
    for p in PRESETS {
        let o = swirl(&dir, &["presets", "--show", p.name]);
        assert!(o.status.success(), "{}: {}", p.name, stderr(&o));
        let text = stdout(&o);
        let parsed = Scenario::from_toml_str(&text).unwrap();
        assert_eq!(Some(parsed), Scenario::preset(p.name), "{}", p.name);
        let file = dir.join(format!("{}.toml", p.name));
        fs::write(&file, &text).unwrap();
        let o = swirl(
            &dir,
            &[
                "run",
                file.to_str().unwrap(),
                "--set",
                "N=20",
                "--periods",
                "0.02",
                "--quiet",
            ],
        );
        assert!(o.status.success(), "{}: {}", p.name, stderr(&o));
        let written =
            fs::read_to_string(dir.join("out").join(p.name).join("scenario.toml")).unwrap();
        let mut expected = Scenario::preset(p.name).unwrap();
        expected.n_beads = 20;
        expected.run.periods = 0.02;
        assert_eq!(Scenario::from_toml_str(&written).unwrap(), expected);
    }
    assert!(swirl(&dir, &["presets", "--show", "nope"]).status.code() == Some(2));
}

#[test]
fn set_overrides_keys_and_flags_win() {
    let dir = scratch("set");
    let o = swirl(
        &dir,
        &[
            "run",
            "--preset",
            "fig1",
            "--set",
            "N=25",
            "--set",
            "eps=0.9",
            "--set",
            "w=8.0",
            "--set",
            "intruder[0].M=5.0",
            "--set",
            "periods=99",
            "--periods",
            "0.05",
            "--scalar",
            "f64",
            "--seed",
            "7",
            "--out",
            "o",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "--quiet printed: {}", stdout(&o));
    let s =
        Scenario::from_toml_str(&fs::read_to_string(dir.join("o/scenario.toml")).unwrap()).unwrap();
    assert_eq!(s.n_beads, 25);
    assert_eq!(s.eps, 0.9);
    assert_eq!(s.frequency, swirl_host::scenario::Frequency::Angular(8.0));
    assert_eq!(s.intruders[0].mass, 5.0);
    assert_eq!(s.run.periods, 0.05);
    assert_eq!(s.run.seed, 7);
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("o/summary.json")).unwrap()).unwrap();
    assert_eq!(summary["n_beads"], 25);
    assert_eq!(summary["scalar"], "f64");
    assert_eq!(summary["seed"], 7);
}

#[test]
fn bad_input_names_the_key_exits_2_and_writes_nothing() {
    let dir = scratch("bad");
    let file = dir.join("bad.toml");
    fs::write(
        &file,
        "N = 30\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\nbogus = 3\n",
    )
    .unwrap();
    let f = file.to_str().unwrap();
    let both_file = dir.join("both.toml");
    fs::write(
        &both_file,
        "N = 30\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\nw = 7.54\n",
    )
    .unwrap();
    let both = both_file.to_str().unwrap();
    let cases: &[(&[&str], &str)] = &[
        (&["run", f], "`bogus`"),
        (&["run", "--preset", "fig1", "--set", "eps=1.5"], "`eps`"),
        (&["run", "--preset", "fig1", "--set", "N=-4"], "`N`"),
        (&["run", "--preset", "fig1", "--set", "N=lots"], "`N`"),
        (&["run", "--preset", "fig1", "--set", "N=100000"], "`N`"),
        (&["run", "--preset", "fig1", "--set", "R=nan"], "`R`"),
        (&["run", "--preset", "fig1", "--set", "A=-1.8"], "`A`"),
        (&["run", "--preset", "fig1", "--set", "mu_c=inf"], "`mu_c`"),
        (&["run", both], "`w`"),
        (
            &["run", "--preset", "fig1", "--set", "steps_per_contact=3"],
            "`steps_per_contact`",
        ),
        (
            &["run", "--preset", "fig1", "--set", "intruder[0].D=0"],
            "`intruder[0].D`",
        ),
        (
            &["run", "--preset", "fig1", "--set", "intruder[0].r0=6.5"],
            "`intruder[0].r0`",
        ),
        (
            &["run", "--preset", "fig1", "--set", "intruder[0].colour=1"],
            "`intruder[0].colour`",
        ),
        (
            &["run", "--preset", "fig1", "--set", "scalar=f16"],
            "`scalar`",
        ),
        (
            &["run", "--preset", "fig1", "--average-from", "1e6"],
            "`average_from`",
        ),
        (&["run", "--preset", "fig1", "--periods", "-1"], "`periods`"),
        (&["run", "--preset", "nope"], "nope"),
        (&["run", "--preset", "fig1", "--scalar", "f16"], "--scalar"),
        (&["run", "--preset", "fig1", "--frobnicate"], "--frobnicate"),
        (&["run", "missing.toml"], "missing.toml"),
    ];
    for (args, needle) in cases {
        let o = swirl(&dir, args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: not one line: {err}");
        assert!(
            err.contains(needle),
            "{args:?}: {err} does not name {needle}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert_eq!(
            entries(&dir),
            ["bad.toml", "both.toml"],
            "{args:?} left files behind"
        );
    }
}

#[test]
fn short_run_writes_both_files_with_the_right_columns() {
    let dir = scratch("run");
    let o = swirl(
        &dir,
        &[
            "run",
            "--preset",
            "fig1",
            "--set",
            "N=30",
            "--periods",
            "0.2",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    assert!(report.contains("out/fig1"), "{report}");
    assert!(report.contains("--periods"), "{report}");
    assert_eq!(entries(&dir), ["out"]);
    assert_eq!(
        entries(&dir.join("out")),
        ["fig1"],
        "staging directory left over"
    );
    let csv = fs::read_to_string(dir.join("out/fig1/timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header,
        [
            "time",
            "cm_x",
            "cm_y",
            "r_cm",
            "theta_deg",
            "w_s",
            "e_cm",
            "v_r",
            "kinetic_energy",
            "r_intruder_0"
        ]
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // 0.2 periods sampled every 0.05: t = 0 and four more.
    assert_eq!(rows.len(), 5);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    assert!(rows.windows(2).all(|w| w[1][0] > w[0][0]), "time increases");
    let period = 1.0 / 1.2;
    assert!((rows[4][0] - 0.2 * period).abs() < 1e-4, "{}", rows[4][0]);

    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("out/fig1/summary.json")).unwrap())
            .unwrap();
    for key in [
        "n_beads",
        "steps",
        "sim_time_s",
        "wall_time_s",
        "r_cm",
        "theta_deg",
        "w_s",
        "e_cm",
        "v_r_mean",
        "r_intruder_final",
        "scalar",
        "seed",
        "preset",
        "scenario",
        "k",
        "dt",
    ] {
        assert!(!summary[key].is_null(), "summary.json lacks {key}");
    }
    assert_eq!(summary["n_beads"], 30);
    assert_eq!(summary["scalar"], "f32");
    assert_eq!(summary["preset"], "fig1");
    let last = rows.last().unwrap();
    assert_eq!(summary["r_intruder_final"][0].as_f64(), Some(last[9]));
    // r_cm is the time mean over (average_from, end]: each row stands for
    // the interval since the previous row (a right Riemann sum).
    let from = summary["average_from_s"].as_f64().unwrap();
    assert!((from - 0.1 * period).abs() < 1e-12);
    let (mut sum, mut total) = (0.0, 0.0);
    for w in rows.windows(2) {
        let weight = (w[1][0] - w[0][0].max(from)).max(0.0);
        sum += weight * w[1][3];
        total += weight;
    }
    let r_cm = summary["r_cm"].as_f64().unwrap();
    assert!(
        (r_cm - sum / total).abs() < 1e-12,
        "{r_cm} vs {}",
        sum / total
    );
}

#[test]
fn existing_output_is_kept_unless_forced() {
    let dir = scratch("force");
    let scene = [
        "run",
        "--preset",
        "swirl375",
        "--set",
        "N=20",
        "--periods",
        "0.02",
        "--quiet",
    ];
    // An explicit --out (without it, a second run goes to out/swirl375-2).
    let args = [&scene[..], &["--out", "out/swirl375"]].concat();
    assert!(swirl(&dir, &args).status.success());
    let marker = dir.join("out/swirl375/mine.txt");
    fs::write(&marker, "keep").unwrap();
    let o = swirl(&dir, &args);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--force"), "{}", stderr(&o));
    assert!(marker.exists());
    let mut forced = args.to_vec();
    forced.push("--force");
    assert!(swirl(&dir, &forced).status.success());
    assert!(!marker.exists());
    assert!(dir.join("out/swirl375/summary.json").exists());
    assert_eq!(entries(&dir.join("out")), ["swirl375"]);
    // --force replaces only a previous run's output.
    let mine = dir.join("mine");
    fs::create_dir(&mine).unwrap();
    fs::write(mine.join("notes.txt"), "keep").unwrap();
    let elsewhere = [&scene[..], &["--out", "mine", "--force"]].concat();
    let o = swirl(&dir, &elsewhere);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(mine.join("notes.txt").exists());
}

#[test]
fn a_step_error_exits_1_with_no_output() {
    let dir = scratch("blowup");
    // A 100 % overlap stiffness at the coarsest allowed step lets beads
    // move more than d/10 per step.
    let o = swirl(
        &dir,
        &[
            "run",
            "--preset",
            "fig1",
            "--set",
            "max_overlap=1",
            "--set",
            "steps_per_contact=10",
            "--set",
            "mu_k=100",
        ],
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("smaller time step"), "{err}");
    assert!(entries(&dir).is_empty(), "{:?}", entries(&dir));
}

#[test]
fn every_key_is_documented() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    for doc in ["docs/scenario.md", "README.md"] {
        let text = fs::read_to_string(root.join(doc)).unwrap();
        for k in KEYS.iter().chain(swirl_host::scenario::INTRUDER_KEYS) {
            assert!(
                text.contains(&format!("`{}`", k.key)),
                "{doc} lacks `{}`",
                k.key
            );
        }
    }
}

#[test]
fn the_closing_report_lists_every_file_and_how_to_run_longer() {
    let dir = scratch("dump-report");
    let args = [
        "run",
        "--preset",
        "fig7",
        "--set",
        "N=20",
        "--periods",
        "0.1",
    ];
    let o = swirl(&dir, &[&args[..], &["--dump-every", "0.05"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    let outputs = report.lines().find(|l| l.starts_with("outputs:")).unwrap();
    for f in [
        "timeseries.csv",
        "timeseries.units.json",
        "summary.json",
        "scenario.toml",
        "checkpoint.bin",
        "trajectory.xyz",
    ] {
        assert!(outputs.contains(f), "{report}");
        assert!(dir.join("out/fig7").join(f).is_file(), "{f}");
    }
    let longer = report
        .lines()
        .find(|l| l.starts_with("run longer:"))
        .unwrap();
    // The program as it was started (cargo run under cargo; tests/run_dir.rs).
    assert!(
        longer.ends_with(" run --resume out/fig7 --periods 1"),
        "{longer}"
    );
    let o = swirl(&dir, &[&args[..], &["--out", "plain"]].concat());
    let report = stdout(&o);
    assert!(!report.contains("trajectory.xyz"), "{report}");
    // --json: one object with the summary's fields and the files.
    let o = swirl(&dir, &[&args[..], &["--out", "json", "--json"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let summary: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(dir.join("json/summary.json")).unwrap()).unwrap();
    for (k, x) in summary.as_object().unwrap() {
        assert_eq!(&v[k], x, "{k}");
    }
    assert_eq!(v["directory"], "json");
    let longer = v["run_longer"].as_str().unwrap();
    assert!(
        longer.ends_with(" run --resume json --periods 1"),
        "{longer}"
    );
    assert_eq!(
        v["files"].as_array().unwrap().len(),
        5,
        "timeseries.csv, timeseries.units.json, summary.json, scenario.toml, checkpoint.bin"
    );
}

#[test]
fn help_states_each_default_once() {
    let dir = scratch("help");
    let help = stdout(&swirl(&dir, &["reproduce", "--help"]));
    let jobs = help.lines().find(|l| l.contains("--jobs")).unwrap();
    assert!(!help.contains("[default: 0]"), "{help}");
    assert!(help.contains("[default: all cores]"), "{jobs}\n{help}");
}

#[test]
fn typos_get_the_nearest_name() {
    let dir = scratch("typos");
    let o = swirl(&dir, &["run", "--preset", "fig1", "--perods", "3"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("a similar argument exists: '--periods'"),
        "{err}"
    );
    let o = swirl(&dir, &["run", "--preset", "fig1", "--set", "mu_C=0.4"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("did you mean `mu_c`?"),
        "{}",
        stderr(&o)
    );
    let o = swirl(&dir, &["run", "--preset", "fig11"]);
    assert!(
        stderr(&o).contains("did you mean `fig1`?"),
        "{}",
        stderr(&o)
    );
    assert!(entries(&dir).is_empty());
}

#[test]
fn completions_and_man_pages_come_from_the_command_definitions() {
    let dir = scratch("meta");
    for shell in ["bash", "zsh", "fish"] {
        let o = swirl(&dir, &["completions", shell]);
        assert!(o.status.success(), "{shell}: {}", stderr(&o));
        let script = stdout(&o);
        assert!(script.contains("checkpoint-every"), "{shell}");
        assert!(script.contains("reproduce"), "{shell}");
    }
    let o = swirl(&dir, &["man"]);
    assert!(o.status.success());
    let page = stdout(&o);
    assert!(page.contains(".TH swirl 1"), "{page}");
    assert!(page.contains("completions"), "{page}");
    let page = stdout(&swirl(&dir, &["man", "run"]));
    assert!(page.contains(".TH swirl-run 1"), "{page}");
    assert!(page.contains("\\-\\-resume"), "{page}");
    let o = swirl(&dir, &["man", "nope"]);
    assert_eq!(o.status.code(), Some(2));
}
