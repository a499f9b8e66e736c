//! The sweep's tables: `runs.csv`, one row per run (every swept key, the
//! seed, each observable, the run's final state digest), and `points.csv`
//! / `points.json`, one entry per grid point with each observable's mean
//! over the point's runs and its 95 % interval inside the observable's
//! range ([`Range`]: circular for `theta_deg`, cut to [0, 1] for
//! `theta_resultant`, at 0 for distances and energies); each CSV has a
//! `*.units.json` sidecar with every column's unit, meaning and, in
//! `points.units.json`, interval. Numbers are written in their shortest
//! round-trip form, so the same results give the same bytes. The CSV rows
//! are lists of fields for [`csv_table`] (the csv crate's quoting), not
//! serde structs: their columns are the sweep's keys and observables.

use super::SweepError;
use super::runs::{Definition, RunResult};
use crate::run::output::{csv_table, number};
use crate::scenario::Setting;
use crate::stats::bounded::Range;
use crate::units::{Column, Dim, UnitSystem, sidecar};
use serde_json::{Map, Value, json};

/// Two-sided level of the intervals.
pub(crate) const LEVEL: f64 = 0.95;

/// The range of observable `name`, which picks its interval.
pub(crate) fn range(name: &str) -> Range {
    match name {
        "theta_deg" => Range::AngleDeg,
        "theta_resultant" => Range::Unit,
        "r_cm" | "e_cm" | "kinetic_energy" => Range::NonNegative,
        n if n.starts_with("r_intruder_") => Range::NonNegative,
        _ => Range::Real,
    }
}

/// The dimension and meaning of observable `name`.
pub(crate) fn observable(name: &str) -> (Dim, String) {
    let (dim, meaning) = match name {
        "r_cm" => (
            Dim::Length,
            "time mean of the centre of mass's distance from the plate centre",
        ),
        "theta_deg" => (
            Dim::Degrees,
            "circular time mean of the phase lag, in (-180, 180]",
        ),
        "theta_resultant" => (
            Dim::One,
            "length of the time mean of e^(i theta), in [0, 1] (1: a steady lag)",
        ),
        "w_s" => (Dim::AngularVelocity, "time mean of the cluster spin"),
        "e_cm" => (
            Dim::Energy,
            "time mean of the centre-of-mass kinetic energy",
        ),
        "v_r" => (Dim::Velocity, "time mean of the mean radial velocity"),
        "kinetic_energy" => (Dim::Energy, "time mean of the total kinetic energy"),
        n if n.starts_with("r_intruder_") => (
            Dim::Length,
            "time mean of the intruder's distance from the background centre of mass",
        ),
        n if n.starts_with("drift_") => (
            Dim::Velocity,
            "least-squares slope of the intruder's distance from the centre of mass",
        ),
        _ => (Dim::One, ""),
    };
    (dim, meaning.to_owned())
}

/// One grid point's aggregate.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Value index on each axis.
    pub(crate) indices: Vec<usize>,
    /// Runs that finished.
    pub(crate) runs: usize,
    /// Runs stopped by a step error.
    pub(crate) failed: usize,
    /// Per observable: mean over the finished runs (circular for
    /// `theta_deg`; NaN without any).
    pub(crate) mean: Vec<f64>,
    /// Per observable: the interval's ends, inside the observable's range
    /// (NaN for fewer than 2 runs).
    pub(crate) lo: Vec<f64>,
    /// Per observable: see `lo`.
    pub(crate) hi: Vec<f64>,
    /// Per observable: each finished run's value (for the plots).
    pub(crate) values: Vec<Vec<f64>>,
}

/// The aggregate of every grid point, in grid order.
pub fn points(def: &Definition, results: &[RunResult], names: &[String]) -> Vec<Point> {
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
            let (mut mean, mut lo, mut hi, mut values) =
                (Vec::new(), Vec::new(), Vec::new(), Vec::new());
            for (o, name) in names.iter().enumerate() {
                let xs: Vec<f64> = ok
                    .iter()
                    .filter_map(|r| r.values.get(o).copied())
                    .filter(|v| !v.is_nan())
                    .collect();
                let i = range(name).interval(&xs, LEVEL);
                mean.push(i.mean);
                lo.push(i.lo);
                hi.push(i.hi);
                values.push(xs);
            }
            Point {
                indices: def.grid.indices(p),
                runs: ok.len(),
                failed: mine.len() - ok.len(),
                mean,
                lo,
                hi,
                values,
            }
        })
        .collect()
}

/// A CSV cell: the number, or empty for NaN.
pub(crate) fn cell(v: f64) -> String {
    if v.is_nan() { String::new() } else { number(v) }
}

/// `runs.csv`: `run`, the swept keys, `seed`, the observables,
/// `state_digest` (the kernel's at the end of the run), `failed` (the step
/// error, empty if none).
pub fn runs_csv(
    def: &Definition,
    results: &[RunResult],
    names: &[String],
) -> Result<String, SweepError> {
    let mut header: Vec<String> = vec!["run".into()];
    header.extend(def.grid.axes.iter().map(|a| a.key.clone()));
    header.push("seed".into());
    header.extend(names.iter().cloned());
    header.extend(["state_digest".into(), "failed".into()]);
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
        row.push(r.state_digest.clone());
        row.push(r.failed.clone().unwrap_or_default());
        t.push(row);
    }
    Ok(csv_table(t)?)
}

/// `points.csv`: the swept keys, `runs`, `failed`, then per observable
/// `NAME_mean,NAME_lo,NAME_hi` (the 95 % interval of [`range`]; empty
/// with fewer than 2 runs).
pub fn points_csv(
    def: &Definition,
    points: &[Point],
    names: &[String],
) -> Result<String, SweepError> {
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
        for o in 0..p.mean.len() {
            row.extend([cell(p.mean[o]), cell(p.lo[o]), cell(p.hi[o])]);
        }
        t.push(row);
    }
    Ok(csv_table(t)?)
}

/// A JSON number, or null for NaN and infinities.
fn num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

/// A swept value as JSON, of its own type.
pub fn value(v: &Setting) -> Value {
    match v {
        Setting::Int(i) => json!(i),
        Setting::Float(f) => num(*f),
        Setting::Bool(b) => json!(b),
        Setting::Text(s) => json!(s),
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
        .map(|a| json!({"key": a.key, "values": a.values.iter().map(value).collect::<Vec<_>>()}))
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
                obs.insert(
                    n.clone(),
                    json!({"mean": num(p.mean[k]), "lo": num(p.lo[k]), "hi": num(p.hi[k])}),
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
    let intervals: Map<String, Value> = names
        .iter()
        .map(|n| (n.clone(), json!(range(n).describe(LEVEL))))
        .collect();
    let doc = json!({
        "axes": axes,
        "seeds": def.seeds,
        "level": LEVEL,
        "observables": names,
        "intervals": intervals,
        "points": entries,
        "failed_runs": failed,
    });
    format!("{doc:#}\n")
}

/// The sidecars: `runs.units.json` and `points.units.json`, every column
/// of `runs.csv` and `points.csv` with its unit and meaning (and, for the
/// point columns, the interval).
pub fn sidecars(def: &Definition, names: &[String], system: UnitSystem) -> (String, String) {
    let key = |k: &str| {
        Column::new(
            k,
            Dim::One,
            format!("swept scenario key `{k}` (its own unit)"),
        )
    };
    let mut runs: Vec<Column> = vec![Column::new(
        "run",
        Dim::One,
        "run index: point * seeds + replica",
    )];
    runs.extend(def.grid.axes.iter().map(|a| key(&a.key)));
    runs.push(Column::new("seed", Dim::One, "placement seed"));
    for n in names {
        let (dim, meaning) = observable(n);
        runs.push(Column::new(n.clone(), dim, meaning));
    }
    runs.push(Column::new(
        "state_digest",
        Dim::One,
        "FNV-1a digest of the kernel state at the end of the run",
    ));
    runs.push(Column::new(
        "failed",
        Dim::One,
        "the step error that stopped the run, empty if none",
    ));
    let mut points: Vec<Column> = def.grid.axes.iter().map(|a| key(&a.key)).collect();
    points.push(Column::new(
        "runs",
        Dim::One,
        "runs of the point that finished",
    ));
    points.push(Column::new(
        "failed",
        Dim::One,
        "runs of the point stopped by a step error",
    ));
    for n in names {
        let (dim, meaning) = observable(n);
        points.push(Column::new(
            format!("{n}_mean"),
            dim,
            format!("mean over the seeds of the {meaning}"),
        ));
        points.push(Column::new(
            format!("{n}_lo"),
            dim,
            format!("lower end of the interval of {n}_mean"),
        ));
        points.push(Column::new(
            format!("{n}_hi"),
            dim,
            format!("upper end of the interval of {n}_mean"),
        ));
    }
    let interval = |col: &str| {
        let n = col
            .strip_suffix("_lo")
            .or_else(|| col.strip_suffix("_hi"))?;
        names
            .iter()
            .any(|x| x == n)
            .then(|| json!(range(n).describe(LEVEL)))
    };
    (
        sidecar("runs.csv", system, &runs, |_| None),
        sidecar("points.csv", system, &points, interval),
    )
}
