//! The files of a sweep's fields, in `DIR/fields/`: per centre
//! ([`super::CENTRES`]) `NAME.csv`, a row per grid point and ring (the
//! swept keys, `r`, `runs`, `with_mass`, then per quantity `Q_mean`,
//! `Q_lo`, `Q_hi`), and `runs_NAME.csv`, every run's own profile (`run`,
//! the swept keys, `seed`, `samples`, `r`, the quantities); each with its
//! `*.units.json` sidecar (the interval of every `_lo`/`_hi` column);
//! `fields.json`, the request, the level and the intervals.

use super::aggregate::{PointProfiles, describe};
use super::{CENTRES, QUANTITIES};
use crate::fields::plan::Request;
use crate::fields::write::ring_columns;
use crate::run::output::csv_table;
use crate::sweep::SweepError;
use crate::sweep::runs::{Definition, RunResult};
use crate::sweep::tables::{LEVEL, cell};
use crate::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};
use serde_json::{Map, Value, json};
use std::path::Path;

/// The fields' directory in a sweep's directory.
pub const DIR: &str = "fields";

/// The swept keys' columns.
fn key_columns(def: &Definition) -> Vec<Column> {
    def.grid
        .axes
        .iter()
        .map(|a| {
            Column::new(
                a.key.clone(),
                Dim::One,
                format!("swept scenario key `{}` (its own unit)", a.key),
            )
        })
        .collect()
}

/// The swept keys' values at grid point `indices`, as in `points.csv`.
fn key_cells(def: &Definition, indices: &[usize]) -> Vec<String> {
    def.grid
        .axes
        .iter()
        .zip(indices)
        .map(|(a, &i)| a.label(i))
        .collect()
}

/// `NAME.csv` of centre `c` and its columns.
fn aggregate_csv(
    def: &Definition,
    points: &[PointProfiles],
    c: usize,
    system: UnitSystem,
) -> Result<(String, Vec<Column>), SweepError> {
    let ring = ring_columns(system, CENTRES[c].1);
    let mut cols = key_columns(def);
    cols.push(ring[0].clone());
    cols.push(Column::new(
        "runs",
        Dim::One,
        "runs of the point averaged for phi and n",
    ));
    cols.push(Column::new(
        "with_mass",
        Dim::One,
        "runs of the point with mass within reach of the ring, averaged for v_r, v_theta and T",
    ));
    for (j, q) in QUANTITIES.iter().enumerate() {
        let dim = ring[j + 1].dim;
        cols.push(Column::new(
            format!("{q}_mean"),
            dim,
            format!("mean over the seeds of the {}", ring[j + 1].meaning),
        ));
        cols.push(Column::new(
            format!("{q}_lo"),
            dim,
            format!("lower end of the interval of {q}_mean (empty: fewer than 2 runs)"),
        ));
        cols.push(Column::new(
            format!("{q}_hi"),
            dim,
            format!("upper end of the interval of {q}_mean (empty: fewer than 2 runs)"),
        ));
    }
    let mut t = vec![cols.iter().map(|c| c.name.clone()).collect::<Vec<_>>()];
    for p in points {
        for ring in &p.profiles[c] {
            let mut row = key_cells(def, &p.indices);
            row.extend([
                cell(ring.r),
                ring.runs.to_string(),
                ring.with_mass.to_string(),
            ]);
            for q in &ring.q {
                row.extend([cell(q.mean), cell(q.lo), cell(q.hi)]);
            }
            t.push(row);
        }
    }
    let text = csv_table(t)?;
    Ok((text, cols))
}

/// `runs_NAME.csv` of centre `c` and its columns.
fn runs_csv(
    def: &Definition,
    results: &[RunResult],
    c: usize,
    system: UnitSystem,
) -> Result<(String, Vec<Column>), SweepError> {
    let mut cols = vec![Column::new(
        "run",
        Dim::One,
        "run index: point * seeds + replica",
    )];
    cols.extend(key_columns(def));
    cols.push(Column::new("seed", Dim::One, "placement seed"));
    cols.push(Column::new(
        "samples",
        Dim::One,
        "field samples averaged in the run",
    ));
    cols.extend(ring_columns(system, CENTRES[c].1));
    let mut t = vec![cols.iter().map(|c| c.name.clone()).collect::<Vec<_>>()];
    for r in results {
        let Some(f) = &r.fields else { continue };
        for ring in f.profile(c) {
            let mut row = vec![r.index.to_string()];
            row.extend(key_cells(def, &def.grid.indices(r.index / def.seeds)));
            row.extend([r.seed.to_string(), f.samples.to_string()]);
            row.extend(ring.iter().map(|&x| cell(x)));
            t.push(row);
        }
    }
    let text = csv_table(t)?;
    Ok((text, cols))
}

/// The interval of a `Q_lo` / `Q_hi` column.
fn interval(col: &str) -> Option<Value> {
    let q = col
        .strip_suffix("_lo")
        .or_else(|| col.strip_suffix("_hi"))?;
    QUANTITIES.contains(&q).then(|| json!(describe(q)))
}

/// `fields.json`: what was asked, the kernel, the level, the intervals.
fn meta(request: &Request, points: &[PointProfiles], system: UnitSystem) -> String {
    let intervals: Map<String, Value> = QUANTITIES
        .iter()
        .map(|q| ((*q).to_owned(), json!(describe(q))))
        .collect();
    let doc = json!({
        "kernel": "lucy",
        "every": request.every,
        "cutoff_c": request.width,
        "cutoff_default": "4 d (two bead diameters) where cutoff_c is null",
        "length_unit": system.unit(Dim::Length),
        "level": LEVEL,
        "intervals": intervals,
        "points": points.len(),
        "maps": "maps/point_P.csv, P the grid point's row of points.csv from 0: per cell of the plate grid x, y and the means over the seeds of phi (every run) and T (the runs with mass within reach of the cell), no interval; maps/point_P_phi.png and point_P_T.png draw them",
        "profiles": CENTRES.iter().map(|(n, about)| json!({"file": format!("{n}.csv"), "runs_file": format!("runs_{n}.csv"), "about": about})).collect::<Vec<_>>(),
        "method": "per run as swirl run --fields-every writes fields/radial_*.csv (docs/fields.md); per grid point and ring the mean over the seeds and its Student-t interval",
    });
    format!("{doc:#}\n")
}

/// Writes `dir` (the sweep's `fields/`): the tables, their sidecars and
/// `fields.json`; returns the files written, relative to the sweep's
/// directory.
pub fn write(
    dir: &Path,
    def: &Definition,
    request: &Request,
    points: &[PointProfiles],
    results: &[RunResult],
    system: UnitSystem,
) -> Result<Vec<String>, SweepError> {
    std::fs::create_dir_all(dir).map_err(|e| SweepError::write(dir, e))?;
    let mut written = Vec::new();
    let mut put = |name: &str, text: &str| {
        std::fs::write(dir.join(name), text).map_err(|e| SweepError::write(dir, e))?;
        written.push(format!("{DIR}/{name}"));
        Ok::<(), SweepError>(())
    };
    for (c, (name, _)) in CENTRES.iter().enumerate() {
        let file = format!("{name}.csv");
        let (text, cols) = aggregate_csv(def, points, c, system)?;
        put(&file, &text)?;
        put(
            &sidecar_name(&file),
            &sidecar(&file, system, &cols, interval),
        )?;
        let file = format!("runs_{name}.csv");
        let (text, cols) = runs_csv(def, results, c, system)?;
        put(&file, &text)?;
        put(
            &sidecar_name(&file),
            &sidecar(&file, system, &cols, |_| None),
        )?;
    }
    put("fields.json", &meta(request, points, system))?;
    Ok(written)
}
