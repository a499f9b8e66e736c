//! The sweep's tables: `runs.csv`, one row per run (every swept key, the
//! seed, each observable), and `points.csv` / `points.json`, one entry per
//! grid point with each observable's mean over the point's runs and its
//! 95 % Student-t interval. Numbers are written in their shortest
//! round-trip form, so the same results give the same bytes. The CSV rows
//! are lists of fields for [`csv_table`] (the csv crate's quoting), not
//! serde structs: their columns are the sweep's keys and observables.

use super::runs::{Definition, RunResult};
use crate::run::output::{csv_table, number};
use crate::stats::estimate;
use serde_json::{Map, Value, json};

/// Two-sided level of the intervals.
pub const LEVEL: f64 = 0.95;

/// One grid point's aggregate.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Value index on each axis.
    pub indices: Vec<usize>,
    /// Runs that finished.
    pub runs: usize,
    /// Runs stopped by a step error.
    pub failed: usize,
    /// Per observable: mean over the finished runs (NaN without any).
    pub mean: Vec<f64>,
    /// Per observable: the interval's half-width (NaN for fewer than 2
    /// runs).
    pub half_width: Vec<f64>,
}

/// The aggregate of every grid point, in grid order.
pub fn points(def: &Definition, results: &[RunResult], observables: usize) -> Vec<Point> {
    (0..def.grid.len())
        .map(|p| {
            let mine: Vec<&RunResult> = results
                .iter()
                .filter(|r| r.index / def.seeds == p)
                .collect();
            let ok: Vec<&RunResult> = mine
                .iter()
                .copied()
                .filter(|r| r.failed.is_none())
                .collect();
            let (mut mean, mut half_width) = (Vec::new(), Vec::new());
            for o in 0..observables {
                let xs: Vec<f64> = ok.iter().filter_map(|r| r.values.get(o).copied()).collect();
                let e = estimate(&xs, LEVEL);
                mean.push(if xs.is_empty() { f64::NAN } else { e.mean });
                half_width.push(if xs.len() < 2 { f64::NAN } else { e.half_width });
            }
            Point {
                indices: def.grid.indices(p),
                runs: ok.len(),
                failed: mine.len() - ok.len(),
                mean,
                half_width,
            }
        })
        .collect()
}

/// A CSV cell: the number, or empty for NaN.
fn cell(v: f64) -> String {
    if v.is_nan() { String::new() } else { number(v) }
}

/// `runs.csv`: `run`, the swept keys, `seed`, the observables, `failed`
/// (the step error, empty if none).
pub fn runs_csv(
    def: &Definition,
    results: &[RunResult],
    names: &[String],
) -> Result<String, String> {
    let mut header: Vec<String> = vec!["run".into()];
    header.extend(def.grid.axes.iter().map(|a| a.key.clone()));
    header.push("seed".into());
    header.extend(names.iter().cloned());
    header.push("failed".into());
    let mut t = vec![header];
    for r in results {
        let mut row = vec![r.index.to_string()];
        for (a, i) in def
            .grid
            .axes
            .iter()
            .zip(def.grid.indices(r.index / def.seeds))
        {
            row.push(a.label(i));
        }
        row.push(r.seed.to_string());
        row.extend((0..names.len()).map(|o| cell(r.values.get(o).copied().unwrap_or(f64::NAN))));
        row.push(r.failed.clone().unwrap_or_default());
        t.push(row);
    }
    csv_table(t)
}

/// `points.csv`: the swept keys, `runs`, `failed`, then per observable
/// `NAME_mean,NAME_lo,NAME_hi` (the 95 % interval; empty with fewer than
/// 2 runs).
pub fn points_csv(def: &Definition, points: &[Point], names: &[String]) -> Result<String, String> {
    let mut header: Vec<String> = def.grid.axes.iter().map(|a| a.key.clone()).collect();
    header.extend(["runs".into(), "failed".into()]);
    for n in names {
        header.extend([format!("{n}_mean"), format!("{n}_lo"), format!("{n}_hi")]);
    }
    let mut t = vec![header];
    for p in points {
        let mut row: Vec<String> = def
            .grid
            .axes
            .iter()
            .zip(&p.indices)
            .map(|(a, &i)| a.label(i))
            .collect();
        row.extend([p.runs.to_string(), p.failed.to_string()]);
        for (m, h) in p.mean.iter().zip(&p.half_width) {
            row.extend([cell(*m), cell(m - h), cell(m + h)]);
        }
        t.push(row);
    }
    csv_table(t)
}

/// A JSON number, or null for NaN and infinities.
fn num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// A swept value as JSON: the TOML value's own type where it has one.
fn value(text: &str) -> Value {
    match format!("v = {text}")
        .parse::<toml::Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
    {
        Some(toml::Value::Integer(i)) => json!(i),
        Some(toml::Value::Float(f)) => num(f),
        Some(toml::Value::Boolean(b)) => json!(b),
        Some(toml::Value::String(s)) => json!(s),
        _ => json!(text),
    }
}

/// `points.json`: the sweep's definition, the level, the observable names
/// and per point its swept values, run counts and per observable `mean`,
/// `lo`, `hi` (null where undefined), plus every failed run with its error.
pub fn points_json(
    def: &Definition,
    points: &[Point],
    names: &[String],
    results: &[RunResult],
) -> String {
    let axes: Vec<Value> = def
        .grid
        .axes
        .iter()
        .map(|a| json!({"key": a.key, "values": a.values.iter().map(|v| value(v)).collect::<Vec<_>>()}))
        .collect();
    let entries: Vec<Value> = points
        .iter()
        .map(|p| {
            let mut at = Map::new();
            for (a, &i) in def.grid.axes.iter().zip(&p.indices) {
                at.insert(a.key.clone(), value(&a.values[i]));
            }
            let mut obs = Map::new();
            for (k, n) in names.iter().enumerate() {
                let (m, h) = (p.mean[k], p.half_width[k]);
                obs.insert(
                    n.clone(),
                    json!({"mean": num(m), "lo": num(m - h), "hi": num(m + h)}),
                );
            }
            json!({"at": at, "runs": p.runs, "failed": p.failed, "observables": obs})
        })
        .collect();
    let failed: Vec<Value> = results
        .iter()
        .filter_map(|r| {
            let e = r.failed.as_ref()?;
            Some(json!({"run": r.index, "seed": r.seed, "error": e}))
        })
        .collect();
    let doc = json!({
        "axes": axes,
        "seeds": def.seeds,
        "level": LEVEL,
        "observables": names,
        "points": entries,
        "failed_runs": failed,
    });
    format!("{doc:#}\n")
}
