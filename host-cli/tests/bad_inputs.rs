//! The bad-input catalogue: every way a `swirl run` can be handed bad
//! input, each refused before any work with one line naming what is wrong,
//! exit code 2, and nothing left behind (no run directory, no checkpoint,
//! no temporary file). Plus the runaway guard: a time step too
//! large for the forces stops the run (exit 1) with a hint to make it
//! smaller.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use swirl_host::run::checkpoint::Checkpoint;

/// A small valid scenario; each case edits it.
const BASE: &str = "N = 40\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\neps = 0.96\nmu_k = 10000.0\nmu_c = 0.5\nmax_overlap = 0.01\nsteps_per_contact = 50.0\nperiods = 0.05\nsample_every = 0.01\nseed = 1\nscalar = \"f32\"\n";

const STEEL: &str = "\n[[intruder]]\nD = 0.67\nM = 10.04\nr0 = 2.0\n";

/// How a case builds its scenario.
enum Input {
    /// `BASE` with `key = value` replaced (`None`: the line removed).
    Set(&'static str, Option<&'static str>),
    /// `BASE` with text appended.
    Append(&'static str),
    /// Raw scenario text.
    Text(&'static str),
    /// No scenario file: the arguments say it all.
    Args,
}

struct Case {
    name: &'static str,
    input: Input,
    /// Extra arguments (`{ckpt}` is a valid checkpoint, `{trunc}`,
    /// `{corrupt}`, `{alien}` damaged ones).
    args: &'static [&'static str],
    /// What the one-line message must say.
    message: &'static str,
}

const CASES: &[Case] = &[
    Case {
        name: "soft k blamed for the friction step",
        input: Input::Args,
        args: &["--preset", "fig7", "--set", "k=10"],
        message: "scenario key `k`: mu_k * dt = 87.75 must be below 1",
    },
    Case {
        name: "tiny dt blamed for a long run",
        input: Input::Args,
        args: &["--preset", "fig7", "--set", "dt=1e-12", "--periods", "100"],
        message: "scenario key `dt`: dt = 1e-12 for 100 periods: 1e14 steps",
    },
    Case {
        name: "huge R in 4 digits",
        input: Input::Args,
        args: &["--preset", "fig7", "--set", "R=1e308"],
        message: "scenario key `R`: R = 1e308 is too large for the f32 scalar",
    },
    Case {
        name: "large dt in 4 digits",
        input: Input::Args,
        args: &["--preset", "fig7", "--set", "dt=1"],
        message: "scenario key `dt`: dt = 1 exceeds t_c/10 = 1.061e-4: the contact",
    },
    Case {
        name: "missing key",
        input: Input::Set("R", None),
        args: &[],
        message: "scenario key `R`: missing",
    },
    Case {
        name: "unknown key",
        input: Input::Append("bogus = 1\n"),
        args: &[],
        message: "scenario key `bogus`: unknown key",
    },
    Case {
        name: "wrong type",
        input: Input::Set("N", Some("\"many\"")),
        args: &[],
        message: "scenario key `N`: invalid type: string \"many\"",
    },
    Case {
        name: "NaN",
        input: Input::Set("eps", Some("nan")),
        args: &[],
        message: "scenario key `eps`: NaN is not a finite number",
    },
    Case {
        name: "infinity",
        input: Input::Set("A", Some("inf")),
        args: &[],
        message: "scenario key `A`: inf is not a finite number",
    },
    Case {
        name: "negative radius",
        input: Input::Set("d", Some("-0.3")),
        args: &[],
        message: "scenario key `d`: -0.3 must be positive",
    },
    Case {
        name: "negative friction",
        input: Input::Set("mu_c", Some("-0.5")),
        args: &[],
        message: "scenario key `mu_c`: -0.5 must not be negative",
    },
    Case {
        name: "eps = 0",
        input: Input::Set("eps", Some("0.0")),
        args: &[],
        message: "scenario key `eps`: eps = 0 is outside (0, 1]",
    },
    Case {
        name: "eps > 1",
        input: Input::Set("eps", Some("1.5")),
        args: &[],
        message: "scenario key `eps`: eps = 1.5 is outside (0, 1]",
    },
    Case {
        name: "N over capacity",
        input: Input::Set("N", Some("100000")),
        args: &[],
        message: "scenario key `N`: 100000 beads with the intruders exceed the largest world (65535)",
    },
    Case {
        name: "beads do not fit",
        input: Input::Set("N", Some("400")),
        args: &[],
        message: "scenario key `N`: 400 beads do not fit in the plate",
    },
    Case {
        name: "intruder outside the plate",
        input: Input::Append("\n[[intruder]]\nD = 0.67\nM = 10.04\nr0 = 4.4\n"),
        args: &[],
        message: "scenario key `intruder[0].r0`: r0 + D = 5.07 exceeds the plate radius R = 4.5",
    },
    Case {
        name: "overlapping initial state",
        input: Input::Append(
            "\n[[intruder]]\nD = 0.67\nM = 10.04\nr0 = 2.0\n[[intruder]]\nD = 0.67\nM = 10.04\nr0 = 2.5\n",
        ),
        args: &[],
        message: "scenario key `intruder[1].r0`: beads 0 and 1 overlap in the initial state",
    },
    Case {
        name: "intruder without a mass",
        input: Input::Append("\n[[intruder]]\nD = 0.67\nr0 = 2.0\n"),
        args: &[],
        message: "scenario key `intruder[0].M`: missing",
    },
    Case {
        name: "intruder of negative mass",
        input: Input::Append("\n[[intruder]]\nD = 0.67\nM = -1.0\nr0 = 2.0\n"),
        args: &[],
        message: "scenario key `intruder[0].M`: -1 must be positive",
    },
    Case {
        name: "time step too large for the contact",
        input: Input::Set("steps_per_contact", Some("5.0")),
        args: &[],
        message: "scenario key `steps_per_contact`: dt = 1.179e-4 exceeds t_c/10",
    },
    Case {
        name: "time step too large for the friction",
        input: Input::Set("mu_k", Some("1e9")),
        args: &[],
        message: "scenario key `mu_k`: mu_k * dt = 1.179e4 must be below 1",
    },
    Case {
        name: "zero stiffness",
        input: Input::Set("max_overlap", Some("0.0")),
        args: &[],
        message: "scenario key `max_overlap`: 0 must be positive",
    },
    Case {
        name: "k and max_overlap both",
        input: Input::Append("k = 1e7\n"),
        args: &[],
        message: "scenario key `max_overlap`: give either `k` or `max_overlap`, not both",
    },
    Case {
        name: "negative run length",
        input: Input::Set("periods", Some("-1.0")),
        args: &[],
        message: "scenario key `periods`: -1 must be positive",
    },
    Case {
        name: "zero sampling interval",
        input: Input::Set("sample_every", Some("0.0")),
        args: &[],
        message: "scenario key `sample_every`: 0 must be positive",
    },
    Case {
        name: "unknown scalar",
        input: Input::Set("scalar", Some("\"f16\"")),
        args: &[],
        message: "scenario key `scalar`: unknown variant `f16`",
    },
    Case {
        name: "negative seed",
        input: Input::Set("seed", Some("-4")),
        args: &[],
        message: "scenario key `seed`: invalid value: integer `-4`",
    },
    Case {
        name: "syntax error",
        input: Input::Text("N = = 100\n"),
        args: &[],
        message: "line 1, column 5: extra `=`",
    },
    Case {
        name: "--set without a value",
        input: Input::Set("N", Some("40")),
        args: &["--set", "N"],
        message: "scenario key `N`: --set expects KEY=VALUE",
    },
    Case {
        name: "--set of an unknown key",
        input: Input::Set("N", Some("40")),
        args: &["--set", "bogus=1"],
        message: "scenario key `bogus`: unknown key",
    },
    Case {
        name: "--periods NaN",
        input: Input::Set("N", Some("40")),
        args: &["--periods", "nan"],
        message: "scenario key `periods`: NaN is not a finite number",
    },
    Case {
        name: "unknown preset",
        input: Input::Args,
        args: &["--preset", "nope"],
        message: "unknown preset `nope`",
    },
    Case {
        name: "missing scenario file",
        input: Input::Args,
        args: &["absent.toml"],
        message: "cannot read scenario absent.toml",
    },
    Case {
        name: "unwritable output directory",
        input: Input::Append(STEEL),
        args: &["--out", "/proc/swirl-no/out"],
        message: "cannot create output directory /proc/swirl-no/out: /proc is not writable",
    },
    Case {
        name: "output path is a file",
        input: Input::Append(STEEL),
        args: &["--out", "scenario.toml"],
        message: "output path scenario.toml exists and is not a readable directory",
    },
    Case {
        name: "truncated checkpoint",
        input: Input::Args,
        args: &["--resume", "{trunc}"],
        message: "checkpoint trunc.checkpoint: truncated",
    },
    Case {
        name: "corrupted checkpoint",
        input: Input::Args,
        args: &["--resume", "{corrupt}"],
        message: "checkpoint corrupt.checkpoint: checksum mismatch (corrupted)",
    },
    Case {
        name: "not a checkpoint",
        input: Input::Append(STEEL),
        args: &["--resume", "scenario.toml"],
        message: "checkpoint scenario.toml: not a swirl checkpoint (bad magic)",
    },
    Case {
        name: "checkpoint of another scalar",
        input: Input::Args,
        args: &["--resume", "{alien}"],
        message: "checkpoint alien.checkpoint: kernel state: the state was not written by a f64 world",
    },
    Case {
        name: "missing checkpoint",
        input: Input::Args,
        args: &["--resume", "absent.checkpoint"],
        message: "cannot read checkpoint absent.checkpoint",
    },
    Case {
        name: "checkpoint every 0 steps",
        input: Input::Args,
        args: &["--preset", "fig45", "--checkpoint-every", "0steps"],
        message: "invalid value '0steps' for '--checkpoint-every <P>'",
    },
    Case {
        name: "checkpoint every negative periods",
        input: Input::Args,
        args: &["--preset", "fig45", "--checkpoint-every=-0.5"],
        message: "give positive drive periods (0.5) or steps (5000steps)",
    },
    Case {
        name: "resume with a new dump",
        input: Input::Args,
        args: &["--resume", "{ckpt}", "--dump-every", "0.1"],
        message: "the argument '--resume <DIR>' cannot be used with '--dump-every <P>'",
    },
    Case {
        name: "resume with a scenario",
        input: Input::Args,
        args: &["--resume", "{ckpt}", "--preset", "fig45"],
        message: "the argument '--resume <DIR>' cannot be used with '--preset <NAME>'",
    },
    Case {
        name: "resume to before its state",
        input: Input::Args,
        args: &["--resume", "{ckpt}", "--periods", "0.001"],
        message: "the run is already at",
    },
    Case {
        name: "absurd length",
        input: Input::Args,
        args: &["--preset", "fig1", "--periods", "1e12"],
        message: "years at ~20 ns per bead-step",
    },
    Case {
        name: "no scenario",
        input: Input::Args,
        args: &[],
        message: "give a scenario FILE or --preset NAME (list them: swirl presets)",
    },
];

fn swirl(dir: &Path, args: &[String]) -> (i32, String) {
    common::swirl_in(Some(dir), args)
}

fn scratch(name: &str) -> PathBuf {
    common::scratch("bad", name)
}

fn listing(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect()
}

/// A valid checkpoint and three damaged ones in `dir`.
fn checkpoints(dir: &Path) {
    let args: Vec<String> = [
        "run",
        "--preset",
        "fig45",
        "--set",
        "N=30",
        "--periods",
        "0.05",
        "--checkpoint-every",
        "300steps",
        "--out",
        "made",
        "-q",
    ]
    .map(String::from)
    .to_vec();
    let (code, err) = swirl(dir, &args);
    assert_eq!(code, 0, "{err}");
    let good = std::fs::read(dir.join("made/checkpoint.bin")).unwrap();
    std::fs::remove_dir_all(dir.join("made")).unwrap();
    std::fs::write(dir.join("good.checkpoint"), &good).unwrap();
    std::fs::write(dir.join("trunc.checkpoint"), &good[..good.len() / 2]).unwrap();
    let mut bad = good.clone();
    bad[good.len() / 3] ^= 0x20;
    std::fs::write(dir.join("corrupt.checkpoint"), &bad).unwrap();
    // Well-formed, checksum right, but its scenario says f64 and its kernel
    // state is f32.
    let mut c = Checkpoint::decode(&good).unwrap();
    c.scenario = c.scenario.replace("scalar = \"f32\"", "scalar = \"f64\"");
    assert!(c.scenario.contains("scalar = \"f64\""));
    std::fs::write(dir.join("alien.checkpoint"), c.encode()).unwrap();
}

fn scenario_text(input: &Input) -> Option<String> {
    match input {
        Input::Set(key, value) => {
            let prefix = format!("{key} = ");
            let mut lines: Vec<String> = BASE
                .lines()
                .filter(|l| !l.starts_with(&prefix))
                .map(String::from)
                .collect();
            if let Some(v) = value {
                lines.push(format!("{key} = {v}"));
            }
            Some(lines.join("\n") + "\n")
        }
        Input::Append(extra) => Some(format!("{BASE}{extra}")),
        Input::Text(t) => Some((*t).to_owned()),
        Input::Args => None,
    }
}

#[test]
fn every_bad_input_is_refused_with_its_message_and_nothing_written() {
    assert!(CASES.len() >= 25, "the catalogue has {} cases", CASES.len());
    let names: BTreeSet<_> = CASES.iter().map(|c| c.name).collect();
    assert_eq!(names.len(), CASES.len(), "case names are distinct");
    let dir = scratch("catalogue");
    checkpoints(&dir);
    let mut failures = Vec::new();
    for case in CASES {
        let mut args = vec!["run".to_owned()];
        if let Some(text) = scenario_text(&case.input) {
            std::fs::write(dir.join("scenario.toml"), text).unwrap();
            if !case.args.contains(&"--resume") {
                args.push("scenario.toml".into());
            }
        }
        for a in case.args {
            let path = |n: &str| format!("{n}.checkpoint");
            args.push(match *a {
                "{ckpt}" => path("good"),
                "{trunc}" => path("trunc"),
                "{corrupt}" => path("corrupt"),
                "{alien}" => path("alien"),
                other => other.to_owned(),
            });
        }
        if !args.iter().any(|a| a == "--out" || a == "--resume") {
            args.extend(["--out".into(), "out".into()]);
        }
        args.push("-q".into());
        let before = listing(&dir);
        let (code, err) = swirl(&dir, &args);
        let line = err.trim_end();
        let ok = code == 2
            && line.lines().count() == 1
            && line.starts_with("swirl: ")
            && line.contains(case.message);
        if !ok {
            failures.push(format!(
                "{}: exit {code}, stderr {line:?}, want {:?}",
                case.name, case.message
            ));
        }
        let after = listing(&dir);
        if after != before {
            failures.push(format!(
                "{}: left {:?}",
                case.name,
                after.difference(&before).collect::<Vec<_>>()
            ));
        }
        let _ = std::fs::remove_file(dir.join("scenario.toml"));
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The runaway guard (`StepError::Runaway`: a bead moved more than 0.1 d in
/// one step, i.e. its kinetic energy passed `m (0.1 d / dt)² / 2`): soft
/// contacts at the coarsest allowed step blow up, and the run stops with a
/// hint to use a smaller time step, exit 1, no outputs.
#[test]
fn a_runaway_stops_the_run_and_asks_for_a_smaller_time_step() {
    let dir = scratch("runaway");
    let args: Vec<String> = [
        "run",
        "--preset",
        "fig45",
        "--set",
        "N=60",
        "--set",
        "max_overlap=1.0",
        "--set",
        "steps_per_contact=10",
        "--set",
        "mu_k=1.0",
        "--periods",
        "2",
        "--checkpoint-every",
        "5steps",
        "--out",
        "out",
        "-q",
    ]
    .map(String::from)
    .to_vec();
    let (code, err) = swirl(&dir, &args);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("moved more than a tenth of its radius in one step"),
        "{err}"
    );
    assert!(err.contains("try a smaller time step"), "{err}");
    assert!(err.contains("steps_per_contact"), "{err}");
    // The run directory it created is gone, checkpoints and all (resuming
    // would blow up the same way).
    assert!(listing(&dir).is_empty(), "{:?}", listing(&dir));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Messages stay one bounded line whatever was typed, and huge scenario
/// files are refused before they are parsed: a 100 kB key in `--set` and
/// a 1 MB key in a file are cut, a 2 MB file is refused by its size,
/// 25 000 `[[intruder]]` tables under the
/// size cap by their count; a one-period run says "1 period".
#[test]
fn echoed_input_is_bounded_and_huge_files_are_refused_early() {
    let dir = scratch("bounded");
    let run = |extra: &[&str]| {
        let mut args: Vec<String> = ["run", "--out", "out", "-q"].map(String::from).to_vec();
        args.extend(extra.iter().map(|s| (*s).to_owned()));
        swirl(&dir, &args)
    };
    // One argument holds at most 128 KiB on Linux; a file, 1 MiB.
    let key = format!("{}=1", "x".repeat(100_000));
    let (code, err) = run(&["--preset", "fig7", "--set", &key]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.len() < 400 && err.contains("(100000 characters)"),
        "{err}"
    );
    let long = format!("{BASE}{} = 1\n", "y".repeat(1_000_000));
    std::fs::write(dir.join("key.toml"), long).unwrap();
    let (code, err) = run(&["key.toml"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.len() < 700 && err.contains("(1000000 characters)"),
        "{err}"
    );
    let table = "[[intruder]]\nD = 0.6\nM = 1\nr0 = 0\n";
    std::fs::write(
        dir.join("big.toml"),
        format!("{BASE}{}", table.repeat(60_000)),
    )
    .unwrap();
    let (code, err) = run(&["big.toml"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("big.toml is larger than 1024 KiB"), "{err}");
    std::fs::write(
        dir.join("many.toml"),
        format!("{BASE}{}", table.repeat(25_000)),
    )
    .unwrap();
    let (code, err) = run(&["many.toml"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("scenario key `intruder`: 25000 [[intruder]] tables exceed the most a scenario may hold (8192)"),
        "{err}"
    );
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_swirl"))
        .current_dir(&dir)
        .args([
            "run",
            "--preset",
            "fig7",
            "--set",
            "N=10",
            "--periods",
            "1",
            "--out",
            "one",
        ])
        .output()
        .unwrap();
    let report = String::from_utf8_lossy(&out.stdout);
    assert!(report.contains(", 1 period = 1 s in "), "{report}");
    assert!(
        report.contains(" cm, theta = ") && report.contains(" erg, "),
        "{report}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
