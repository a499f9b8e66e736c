//! Units on every number (issue 26 item 6), over what the commands really
//! write: the output directories of `run` (with `--ledger`, a trajectory
//! and `--fields-every`), `sweep` (with `--fields-every`), its shards and `merge`, `reproduce --quick` (one
//! cheap section with its top level, and `--only-job`), and `validate
//! --quick --json` are walked, and
//!
//! - every `.csv` has its `NAME.units.json` sidecar naming the file, whose
//!   columns are exactly the CSV's header, each with a unit and a meaning;
//! - every `.json` holds numbers as JSON numbers: no string that reads as
//!   a number (digests and ids, hexadecimal text, and units such as `"1"`
//!   are the exceptions).

mod common;

use serde_json::Value;
use std::path::{Path, PathBuf};

fn swirl(dir: &Path, args: &[&str]) {
    let (code, err) = common::swirl_in(Some(dir), args);
    assert_eq!(code, 0, "swirl {args:?}: {err}");
}

/// Every file under `dir`.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(files(&p));
        } else {
            out.push(p);
        }
    }
    out.sort();
    out
}

/// The CSV's header (column names hold no commas or quotes).
fn header(csv: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(csv).unwrap();
    let first = text.lines().next().unwrap_or_default();
    assert!(!first.contains('"'), "{}: {first}", csv.display());
    first.split(',').map(str::to_owned).collect()
}

/// Keys whose string values are text that may look like a number:
/// identifiers in hexadecimal, and a unit (`"1"`, a pure number's).
fn is_identifier(key: &str) -> bool {
    key.contains("digest") || key == "run_id" || key == "unit"
}

/// Paths (`a.b[2]`) of the strings in `v` that read as numbers.
fn numeric_strings(v: &Value, at: &str, key: &str, out: &mut Vec<String>) {
    // A shard carries its sweep's definition as typed (grid values are
    // TOML value texts, `30` or `"plain"`), so that merge rebuilds it exactly.
    if at == ".body.definition" {
        return;
    }
    match v {
        Value::String(s) if !is_identifier(key) && s.trim().parse::<f64>().is_ok() => {
            out.push(format!("{at} = {s:?}"));
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                numeric_strings(x, &format!("{at}[{i}]"), key, out);
            }
        }
        Value::Object(m) => {
            for (k, x) in m {
                numeric_strings(x, &format!("{at}.{k}"), k, out);
            }
        }
        _ => {}
    }
}

/// Checks every CSV and JSON file under `dir`; returns how many CSVs.
fn check_tree(dir: &Path) -> usize {
    let all = files(dir);
    let mut csvs = 0;
    for f in &all {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        if name.ends_with(".csv") {
            csvs += 1;
            let side = f.with_file_name(swirl_host::units::sidecar_name(&name));
            let text = std::fs::read_to_string(&side)
                .unwrap_or_else(|e| panic!("{}: no units sidecar ({e})", f.display()));
            let doc: Value = serde_json::from_str(&text).unwrap();
            assert_eq!(doc["file"], name.as_str(), "{}", side.display());
            assert!(doc["unit_system"].is_string(), "{}", side.display());
            let cols = doc["columns"].as_array().unwrap();
            let names: Vec<&str> = cols.iter().map(|c| c["name"].as_str().unwrap()).collect();
            assert_eq!(names, header(f), "{}: columns", side.display());
            for c in cols {
                for field in ["unit", "meaning"] {
                    let s = c[field].as_str().unwrap_or_default();
                    assert!(!s.is_empty(), "{}: {c} has no {field}", side.display());
                }
            }
        }
        if name.ends_with(".json") {
            let text = std::fs::read_to_string(f).unwrap();
            let v: Value = serde_json::from_str(&text)
                .unwrap_or_else(|e| panic!("{}: not JSON ({e})", f.display()));
            let mut bad = Vec::new();
            numeric_strings(&v, "", "", &mut bad);
            assert!(
                bad.is_empty(),
                "{}: numbers as strings: {bad:?}",
                f.display()
            );
        }
    }
    csvs
}

#[test]
fn every_csv_of_every_command_has_its_units_and_json_numbers_are_numbers() {
    let base = common::scratch("units", "walk");
    let small = ["--preset", "fig45", "--set", "N=40"];
    swirl(
        &base,
        &[
            &["run"][..],
            &small,
            &["--periods", "0.05", "--dump-every", "0.02", "--ledger"],
            &["--fields-every", "0.01", "--out", "run", "-q"],
        ]
        .concat(),
    );
    assert_eq!(
        check_tree(&base.join("run")),
        5,
        "timeseries.csv, ledger.csv, fields/: radial_plate.csv, radial_cm.csv, map.csv"
    );
    // The same in SI: the sidecars say so.
    swirl(
        &base,
        &[
            &["run"][..],
            &small,
            &["--set", "units=\"si\"", "--periods", "0.05", "--ledger"],
            &["--out", "si", "-q"],
        ]
        .concat(),
    );
    assert_eq!(check_tree(&base.join("si")), 2);
    let ledger: Value =
        serde_json::from_str(&std::fs::read_to_string(base.join("si/ledger.units.json")).unwrap())
            .unwrap();
    assert_eq!(ledger["unit_system"], "si");
    assert_eq!(ledger["columns"][2]["unit"], "J", "{ledger}");

    let sweep = [
        &["sweep"][..],
        &small,
        &[
            "--grid",
            "N=30,40",
            "--seeds",
            "2",
            "--periods",
            "0.05",
            "--fields-every",
            "0.01",
            "-q",
        ],
    ]
    .concat();
    swirl(&base, &[&sweep[..], &["--out", "sweep"]].concat());
    assert_eq!(
        check_tree(&base.join("sweep")),
        8,
        "runs.csv, points.csv, fields/: radial_plate.csv, radial_cm.csv, runs_radial_plate.csv, runs_radial_cm.csv, maps/point_0.csv, maps/point_1.csv"
    );
    for k in ["1/2", "2/2"] {
        swirl(
            &base,
            &[&sweep[..], &["--shard", k, "--out", "shards"]].concat(),
        );
    }
    check_tree(&base.join("shards"));
    swirl(&base, &["merge", "shards", "--out", "merged"]);
    assert_eq!(check_tree(&base.join("merged")), 8);

    let repro = ["--quick", "--runs", "2", "--periods", "0.5", "-q"];
    swirl(
        &base,
        &[&["reproduce", "fig7", "--out", "repro"][..], &repro].concat(),
    );
    let n = check_tree(&base.join("repro"));
    assert!(base.join("repro/jobs.units.json").is_file());
    assert!(n >= 3, "jobs.csv and fig7's tables: {n}");
    swirl(
        &base,
        &[
            &["reproduce", "fig7", "--only-job", "0", "--out", "job"][..],
            &repro,
        ]
        .concat(),
    );
    assert_eq!(check_tree(&base.join("job")), 1, "job.csv");

    // Two seeds are too few for the statistics to pass (exit 1): the report
    // is written either way, and it is what is checked here.
    std::fs::create_dir_all(base.join("validate")).unwrap();
    let args = [
        &["validate"][..],
        &small,
        &["--quick", "--seeds", "2", "--configurations", "20"],
        &["--json", "validate/report.json", "-q"],
    ]
    .concat();
    let (code, err) = common::swirl_in(Some(&base), &args);
    assert!(code == 0 || code == 1, "{err}");
    assert!(base.join("validate/report.json").is_file());
    assert_eq!(check_tree(&base.join("validate")), 0);
    let _ = std::fs::remove_dir_all(&base);
}
