//! `swirl run --ledger` (issue 30 item 1): `ledger.csv` with a row per
//! sample and its units sidecar `ledger.units.json`; on the Fig. 1 preset in
//! f64 the ledger closes to 1e-9 of the injected work.

mod common;

use std::path::Path;

/// `ledger.csv` as its header and rows of numbers.
fn read_ledger(dir: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(dir.join("ledger.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The claim of issue 30: `swirl run --preset fig1 --ledger` writes the
/// ledger's columns, and in f64 its closing error is at most 1e-9 of the
/// injected work, at every sample (measured: about 1e-15 after half a
/// period; the kernel's own bound, checked too, is a worst case).
#[test]
fn fig1_in_f64_closes_to_1e_9_of_the_injected_work() {
    let base = common::scratch("ledger", "fig1");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_swirl"))
        .args([
            "run",
            "--preset",
            "fig1",
            "--scalar",
            "f64",
            "--ledger",
            "--periods",
            "0.5",
            "--out",
            "run",
            "--json",
        ])
        .current_dir(&base)
        .output()
        .unwrap();
    let (stdout, err) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(o.status.success(), "{err}");
    let dir = base.join("run");
    // The closing report lists the ledger's two files.
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let files: Vec<&str> = report["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(
        files.ends_with(&["ledger.csv", "ledger.units.json"]),
        "{files:?}"
    );
    let (header, rows) = read_ledger(&dir);
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (drive, closing, bound) = (at("w_drive"), at("closing_error"), at("closing_bound"));
    let timeseries = std::fs::read_to_string(dir.join("timeseries.csv")).unwrap();
    assert_eq!(
        rows.len(),
        timeseries.lines().count() - 1,
        "a row per sample"
    );
    let last = rows.last().unwrap();
    assert!(last[drive] > 1e3, "injected work {} erg", last[drive]);
    for r in &rows {
        assert!(r[closing].abs() <= r[bound], "{r:?}");
        assert!(r[closing].abs() <= 1e-9 * r[drive].abs(), "{r:?}");
    }
    eprintln!(
        "fig1 f64, 0.5 periods: closing error {:.3e} erg of {:.6e} erg injected ({:.2e}), bound {:.2e} erg",
        last[closing],
        last[drive],
        last[closing] / last[drive],
        last[bound]
    );
    let units: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("ledger.units.json")).unwrap())
            .unwrap();
    let cols = units["columns"].as_array().unwrap();
    let named: Vec<&str> = cols.iter().map(|c| c["name"].as_str().unwrap()).collect();
    assert_eq!(named, header);
    assert_eq!(cols[drive]["unit"], "erg");
    assert_eq!(units["unit_system"], "cgs");
    let _ = std::fs::remove_dir_all(&base);
}
