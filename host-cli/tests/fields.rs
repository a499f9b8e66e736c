//! `swirl run --fields-every`: the files it writes in `fields/` (profiles,
//! map, their units, the sample count and kernel width), a default run
//! unchanged by the option's existence, and bad values refused with one
//! line, exit 2 and nothing written.

mod common;

use common::{scratch, swirl_in};
use std::fs;

/// A small scenario: 40 beads, 0.05 periods sampled every 0.01.
const BASE: &str = "N = 40\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\nperiods = 0.05\nsample_every = 0.01\nseed = 1\nscalar = \"f32\"\n";

#[test]
fn writes_profiles_map_and_units() {
    let dir = scratch("fields", "files");
    fs::write(dir.join("s.toml"), BASE).unwrap();
    let (code, err) = swirl_in(
        Some(&dir),
        &[
            "run",
            "s.toml",
            "--out",
            "out",
            "--quiet",
            "--fields-every",
            "0.005",
        ],
    );
    assert_eq!(code, 0, "{err}");
    let f = dir.join("out/fields");
    for name in ["radial_plate", "radial_cm"] {
        let csv = fs::read_to_string(f.join(format!("{name}.csv"))).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next(), Some("r,phi,n,v_r,v_theta,T"));
        // Rings of c/4 = 0.3 cm out to R + c = 5.7 cm.
        assert_eq!(lines.count(), 19, "{csv}");
        let units: serde_json::Value = serde_json::from_str(
            &fs::read_to_string(f.join(format!("{name}.units.json"))).unwrap(),
        )
        .unwrap();
        let got: Vec<&str> = units["columns"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["unit"].as_str().unwrap())
            .collect();
        assert_eq!(got, ["cm", "1", "1/cm^2", "cm/s", "cm/s", "cm^2/s^2"]);
    }
    let map = fs::read_to_string(f.join("map.csv")).unwrap();
    assert!(map.starts_with("x,y,phi,n,v_x,v_y,T\n"));
    assert!(f.join("map.units.json").is_file());
    let meta: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(f.join("fields.json")).unwrap()).unwrap();
    // 0.005 periods are 354 steps; the window is the second half, steps
    // 1768 to 3535: samples at steps 1770, 2124, 2478, 2832 and 3186.
    assert_eq!(meta["every_steps"], 354, "{meta}");
    assert_eq!(meta["samples"], 5, "{meta}");
    assert_eq!(meta["cutoff_c"], 1.2);
    assert_eq!(meta["kernel"], "lucy");
    // The packing fraction of 40 beads of 0.3 cm on a 4.5 cm plate is
    // 40 (0.3/4.5)^2 = 0.178 on average: every ring lies in [0, 1].
    let phi: Vec<f64> = fs::read_to_string(f.join("radial_plate.csv"))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert!(phi.iter().all(|p| (0.0..=1.0).contains(p)), "{phi:?}");
    assert!(phi.iter().any(|&p| p > 0.05), "{phi:?}");
    assert!(dir.join("out/summary.json").is_file());
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_run_without_the_option_has_no_fields() {
    let dir = scratch("fields", "none");
    fs::write(dir.join("s.toml"), BASE).unwrap();
    let (code, err) = swirl_in(Some(&dir), &["run", "s.toml", "--out", "out", "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert!(!dir.join("out/fields").exists());
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn bad_values_are_refused_with_one_line() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--fields-every", "0"],
            "invalid value '0' for '--fields-every <P>'",
        ),
        (
            &["--fields-every=-1"],
            "give positive drive periods (0.5) or steps (5000steps)",
        ),
        (
            &["--fields-every", "often"],
            "invalid value 'often' for '--fields-every <P>'",
        ),
        (
            &["--fields-every", "0steps"],
            "give a positive whole number of steps",
        ),
        (
            &["--fields-every", "0.01", "--fields-width", "0"],
            "--fields-width 0: must be a positive length",
        ),
        (
            &["--fields-every", "0.01", "--fields-width=-1"],
            "--fields-width -1: must be a positive length",
        ),
        (
            &["--fields-every", "0.01", "--fields-width", "0.001"],
            "--fields-width 0.001: 72016 field points per side",
        ),
        (
            &["--fields-every", "1"],
            "takes none in the averaging window",
        ),
        (&["--fields-width", "1"], "--fields-every"),
    ];
    for (extra, message) in cases {
        let dir = scratch("fields", "bad");
        fs::write(dir.join("s.toml"), BASE).unwrap();
        let mut args = vec!["run", "s.toml", "--out", "out", "--quiet"];
        args.extend_from_slice(extra);
        let (code, err) = swirl_in(Some(&dir), &args);
        assert_eq!(code, 2, "{extra:?}: {err}");
        assert!(err.contains(message), "{extra:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{extra:?}: {err}");
        assert!(!dir.join("out").exists(), "{extra:?} left a directory");
        let _ = fs::remove_dir_all(&dir);
    }
}

/// The closing report, text and `--json`, lists the `fields/` files
/// beside the run's own.
#[test]
fn the_closing_report_lists_the_fields() {
    let dir = scratch("fields", "report");
    fs::write(dir.join("s.toml"), BASE).unwrap();
    let run = |extra: &[&str]| {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_swirl"))
            .args(["run", "s.toml", "--fields-every", "0.005"])
            .args(extra)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let fields = [
        "fields/radial_plate.csv",
        "fields/radial_plate.units.json",
        "fields/radial_cm.csv",
        "fields/radial_cm.units.json",
        "fields/map.csv",
        "fields/map.units.json",
        "fields/fields.json",
    ];
    let v: serde_json::Value = serde_json::from_str(&run(&["--out", "json", "--json"])).unwrap();
    let files: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert_eq!(
        files[..5],
        [
            "timeseries.csv",
            "timeseries.units.json",
            "summary.json",
            "scenario.toml",
            "checkpoint.bin"
        ]
    );
    for f in fields {
        assert!(files.contains(&f), "{f}: {files:?}");
    }
    for f in &files {
        assert!(dir.join("json").join(f).is_file(), "{f}");
    }
    let text = run(&["--out", "text"]);
    let outputs = text.lines().find(|l| l.starts_with("outputs:")).unwrap();
    for f in fields {
        assert!(outputs.contains(f), "{outputs}");
    }
    let _ = fs::remove_dir_all(&dir);
}
