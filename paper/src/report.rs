//! Output helpers of the reproduction: CSV tables, number formatting, the
//! 95 % interval of an ensemble, and the combined `report.md`.

use crate::PaperError;
use crate::error::TableFailure;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::run::output::{csv_table, number};
use swirl_host::stats::{mean_sem, t_quantile};
use swirl_host::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};

/// Two-sided level of every interval in the reports.
pub const LEVEL: f64 = 0.95;

/// A table column: its CSV header, its unit (CGS, `1` for a pure number)
/// and its meaning.
pub fn col(name: impl Into<String>, unit: &'static str, meaning: impl Into<String>) -> Column {
    Column::new(name, Dim::Named(unit), meaning)
}

/// Writes `DIR/NAME` as CSV (`columns`' names, then `rows` as shortest
/// round-trip numbers) and its sidecar `NAME.units.json` (every column's
/// unit and meaning, the host's format). A row of another length than
/// `columns` is refused before anything is written.
pub fn write_csv(
    dir: &Path,
    name: &str,
    columns: &[Column],
    rows: &[Vec<f64>],
) -> Result<(), PaperError> {
    let path = dir.join(name);
    let fail = |source: TableFailure| PaperError::Table {
        path: path.clone(),
        source,
    };
    if let Some((i, r)) = rows
        .iter()
        .enumerate()
        .find(|(_, r)| r.len() != columns.len())
    {
        return Err(fail(TableFailure::Row {
            row: i,
            values: r.len(),
            columns: columns.len(),
        }));
    }
    let head: Vec<String> = columns.iter().map(|c| c.name.clone()).collect();
    let body = rows
        .iter()
        .map(|r| r.iter().map(|&v| number(v)).collect::<Vec<_>>());
    let t =
        csv_table(std::iter::once(head).chain(body)).map_err(|e| fail(TableFailure::Encode(e)))?;
    let units = sidecar(name, UnitSystem::Cgs, columns, |_| None);
    std::fs::write(&path, t).map_err(|e| fail(TableFailure::Write(e)))?;
    let side = dir.join(sidecar_name(name));
    std::fs::write(&side, units).map_err(|e| PaperError::Table {
        path: side.clone(),
        source: TableFailure::Write(e),
    })
}

/// Mean of `xs` with the half-width of its 95 % Student-t interval (0
/// for fewer than 2 values).
pub fn interval(xs: &[f64]) -> (f64, f64) {
    let (m, sem) = mean_sem(xs);
    if xs.len() < 2 {
        return (m, 0.0);
    }
    (
        m,
        t_quantile(0.5 + 0.5 * LEVEL, (xs.len() - 1) as f64) * sem,
    )
}

/// `t` quantile for a 95 % interval with `dof` degrees of freedom.
pub fn t95(dof: f64) -> f64 {
    t_quantile(0.5 + 0.5 * LEVEL, dof.max(1.0))
}

/// `v ± e` with 3 significant digits of `e`.
pub fn pm(v: f64, e: f64) -> String {
    if !e.is_finite() || e <= 0.0 {
        return significant(v, 4);
    }
    let digits = (2 - e.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$} ± {e:.digits$}")
}

/// `v` to `n` significant digits.
pub fn significant(v: f64, n: i32) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-3..6).contains(&mag) {
        return format!("{v:.*e}", (n - 1).max(0) as usize);
    }
    let digits = (n - 1 - mag).max(0) as usize;
    format!("{v:.digits$}")
}

/// `"1 run"`, `"3 runs"`: a count with its noun.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// A markdown table cell: `|` escaped so that it cannot end the cell.
pub fn cell(text: &str) -> String {
    text.replace('|', "\\|")
}

/// A markdown table from a header and rows of cells (every `|` inside a
/// cell escaped).
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let row = |cells: &mut dyn Iterator<Item = &str>| {
        format!("| {} |", cells.map(cell).collect::<Vec<_>>().join(" | "))
    };
    let mut t = row(&mut header.iter().copied());
    t += "\n|";
    for _ in header {
        t += "---|";
    }
    t.push('\n');
    for r in rows {
        let _ = writeln!(t, "{}", row(&mut r.iter().map(String::as_str)));
    }
    t
}

/// Time-window mean of `values` over samples with `t >= from` (plain
/// mean of equally spaced samples; `NaN` if none).
pub fn window_mean(ts: &[f64], values: &[f64], from: f64) -> f64 {
    let v: Vec<f64> = ts
        .iter()
        .zip(values)
        .filter(|(t, _)| **t >= from)
        .map(|(_, v)| *v)
        .collect();
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Circular mean (degrees) and resultant length of `angles_deg` over
/// samples with `t >= from`.
pub fn window_circular(ts: &[f64], angles_deg: &[f64], from: f64) -> (f64, f64) {
    let (mut c, mut s, mut n) = (0.0, 0.0, 0.0);
    for (t, a) in ts.iter().zip(angles_deg) {
        if *t >= from {
            c += a.to_radians().cos();
            s += a.to_radians().sin();
            n += 1.0;
        }
    }
    if n == 0.0 {
        return (f64::NAN, 0.0);
    }
    (s.atan2(c).to_degrees(), (c * c + s * s).sqrt() / n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_csv_gets_a_sidecar_and_rows_must_fit_the_columns() {
        let dir = tempfile::tempdir().unwrap();
        let cols = [col("t", "s", "time"), col("x", "cm", "position")];
        write_csv(dir.path(), "a.csv", &cols, &[vec![0.5, 2.0]]).unwrap();
        let csv = std::fs::read_to_string(dir.path().join("a.csv")).unwrap();
        assert!(csv.starts_with("t,x\n"), "{csv}");
        let side = std::fs::read_to_string(dir.path().join("a.units.json")).unwrap();
        let doc: serde_json::Value = serde_json::from_str(&side).unwrap();
        assert_eq!(doc["file"], "a.csv");
        assert_eq!(doc["unit_system"], "cgs");
        let c = doc["columns"].as_array().unwrap();
        assert_eq!(c.len(), 2);
        assert_eq!((&c[0]["name"], &c[0]["unit"]), (&"t".into(), &"s".into()));
        assert_eq!(
            (&c[1]["unit"], &c[1]["meaning"]),
            (&"cm".into(), &"position".into())
        );
        let short = write_csv(dir.path(), "b.csv", &cols, &[vec![1.0, 2.0], vec![1.0]]);
        assert!(
            matches!(
                short,
                Err(PaperError::Table {
                    source: TableFailure::Row {
                        row: 1,
                        values: 1,
                        columns: 2
                    },
                    ..
                })
            ),
            "{short:?}"
        );
        assert!(!dir.path().join("b.csv").exists());
        assert!(!dir.path().join("b.units.json").exists());
    }

    #[test]
    fn table_cells_escape_the_pipe() {
        let t = table(&["|a1| (cm)"], &[vec!["|x|".into()]]);
        assert_eq!(t, "| \\|a1\\| (cm) |\n|---|\n| \\|x\\| |\n");
    }

    #[test]
    fn counts_agree_with_their_noun() {
        assert_eq!(count(1, "run"), "1 run");
        assert_eq!(count(3, "run"), "3 runs");
    }
}
