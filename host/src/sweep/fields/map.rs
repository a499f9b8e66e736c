//! A grid point's map of the plate over its seeds. Each run keeps the
//! time-averaged packing fraction `phi` and granular temperature `T` of
//! its map ([`RunMap`]: the `phi` and `T` columns `swirl run` writes to
//! `fields/map.csv`). Per point they are averaged cell by cell ([`mean`]:
//! `phi` over every run, `T` over the runs with mass within reach of the
//! cell) and written ([`write`]) to `fields/maps/point_P.csv`, `P` the
//! point's row of `points.csv` from 0, with its sidecar, and drawn as
//! `point_P_phi.png` and `point_P_T.png` (with the `png` feature). The
//! maps hold means only; the intervals over the seeds are in the radial
//! profiles.

use crate::fields::Fields;
use crate::fields::heatmap::Map;
use crate::fields::write::map_columns;
use crate::run::output::csv_table;
use crate::sweep::SweepError;
use crate::sweep::runs::{Definition, RunResult};
use crate::sweep::tables::cell;
use crate::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The maps' directory in a sweep's `fields/`.
pub const DIR: &str = "maps";

/// A run's map: its grid and, cell by cell (`x` fastest, as
/// [`Fields::map`]), the time averages of `phi` and `T`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct RunMap {
    /// Cells per side.
    pub(crate) cells: usize,
    /// Cell side (length).
    pub(crate) spacing: f64,
    /// Half the side of the square the cells cover, centred on the plate
    /// centre (length).
    pub(crate) reach: f64,
    /// The plate's radius (length).
    pub(crate) plate_radius: f64,
    /// Packing fraction per cell (NaN: no sample).
    #[serde(with = "nan_as_null")]
    pub(crate) phi: Vec<f64>,
    /// Granular temperature per cell (NaN: no mass within reach).
    #[serde(with = "nan_as_null")]
    pub(crate) temperature: Vec<f64>,
}

impl RunMap {
    /// The map of the sums `f`.
    pub(crate) fn of(f: &Fields) -> Self {
        let map = f.map();
        Self {
            cells: f.plate.cells,
            spacing: f.plate.spacing,
            reach: f.spec.reach(),
            plate_radius: f.spec.plate_radius,
            phi: map.iter().map(|c| c[2]).collect(),
            temperature: map.iter().map(|c| c[6]).collect(),
        }
    }

    /// Whether it holds `cells`² cells of each quantity.
    pub(crate) fn fits(&self, cells: usize) -> bool {
        self.cells == cells
            && self.phi.len() == cells * cells
            && self.temperature.len() == cells * cells
    }

    /// Cell `k`'s centre relative to the plate centre (length), as
    /// [`crate::fields::grid::Grid::offset`] computes it.
    fn at(&self, k: usize) -> [f64; 2] {
        let half = 0.5 * self.cells as f64 * self.spacing;
        let c = |i: usize| (i as f64 + 0.5) * self.spacing - half;
        [c(k % self.cells), c(k / self.cells)]
    }
}

/// A point's map over its seeds.
#[derive(Clone, Debug, PartialEq)]
pub struct PointMap {
    /// Grid point index (the row of `points.csv`).
    pub(crate) point: usize,
    /// The grid, as the runs' (`phi` and `temperature` hold the means).
    pub(crate) map: RunMap,
    /// Runs averaged for `phi`.
    pub(crate) runs: usize,
    /// Per cell, the runs with mass within reach, averaged for `T`.
    pub(crate) with_mass: Vec<usize>,
}

/// The mean of `values` without its NaNs, and how many it averaged (NaN
/// for none).
fn mean_of(values: impl Iterator<Item = f64>) -> (f64, usize) {
    let (sum, k) = values
        .filter(|x| !x.is_nan())
        .fold((0.0, 0), |(s, k), x| (s + x, k + 1));
    (if k == 0 { f64::NAN } else { sum / k as f64 }, k)
}

/// The cell-by-cell mean of `maps` (all of one grid); `None` without a
/// map, or if they are not of one grid (which the shard check refuses).
pub(crate) fn mean(point: usize, maps: &[&RunMap]) -> Option<PointMap> {
    let first = maps.first()?;
    if !maps.iter().all(|m| m.fits(first.cells)) {
        return None;
    }
    let cells = first.cells * first.cells;
    let phi = (0..cells)
        .map(|k| mean_of(maps.iter().map(|m| m.phi[k])).0)
        .collect();
    let (temperature, with_mass) = (0..cells)
        .map(|k| mean_of(maps.iter().map(|m| m.temperature[k])))
        .unzip();
    Some(PointMap {
        point,
        map: RunMap {
            phi,
            temperature,
            ..(*first).clone()
        },
        runs: maps.len(),
        with_mass,
    })
}

/// Every grid point's map, in grid order, from the finished runs that
/// carry fields (points without one left out).
pub fn points(def: &Definition, results: &[RunResult]) -> Vec<PointMap> {
    (0..def.grid.len())
        .filter_map(|p| {
            let maps: Vec<&RunMap> = results
                .iter()
                .filter(|r| r.index / def.seeds == p && r.failed.is_none())
                .filter_map(|r| r.fields.as_ref().map(|f| &f.map))
                .collect();
            mean(p, &maps)
        })
        .collect()
}

/// The columns of a point's map.
fn columns(def: &Definition, system: UnitSystem) -> Vec<Column> {
    let run = map_columns(system);
    let mut cols: Vec<Column> = def
        .grid
        .axes
        .iter()
        .map(|a| {
            Column::new(
                a.key.clone(),
                Dim::One,
                format!("swept scenario key `{}` (its own unit)", a.key),
            )
        })
        .collect();
    cols.extend([run[0].clone(), run[1].clone()]);
    cols.push(Column::new(
        "phi_mean",
        run[2].dim,
        format!("mean over the seeds of the {}", run[2].meaning),
    ));
    cols.push(Column::new(
        "T_mean",
        run[6].dim,
        format!(
            "mean over the runs with mass within reach of the {} (empty: none)",
            run[6].meaning
        ),
    ));
    cols.push(Column::new(
        "runs",
        Dim::One,
        "runs of the point averaged for phi",
    ));
    cols.push(Column::new(
        "with_mass",
        Dim::One,
        "runs of the point with mass within reach of the cell, averaged for T",
    ));
    cols
}

/// Writes `dir` (the sweep's `fields/maps/`): per point its table, its
/// sidecar and its pictures; returns the files written, relative to the
/// sweep's directory.
pub fn write(
    dir: &Path,
    def: &Definition,
    maps: &[PointMap],
    system: UnitSystem,
) -> Result<Vec<String>, SweepError> {
    std::fs::create_dir_all(dir).map_err(|e| SweepError::write(dir, e))?;
    let cols = columns(def, system);
    let mut written = Vec::new();
    let mut put = |name: &str, bytes: &[u8]| {
        std::fs::write(dir.join(name), bytes).map_err(|e| SweepError::write(dir, e))?;
        written.push(format!("{}/{DIR}/{name}", super::files::DIR));
        Ok::<(), SweepError>(())
    };
    let length = system.unit(Dim::Length);
    let axis = format!("x, y ({length})");
    for p in maps {
        let keys: Vec<String> = def
            .grid
            .axes
            .iter()
            .zip(def.grid.indices(p.point))
            .map(|(a, i)| a.label(i))
            .collect();
        let mut t = vec![cols.iter().map(|c| c.name.clone()).collect::<Vec<_>>()];
        for (k, &with_mass) in p.with_mass.iter().enumerate() {
            let [x, y] = p.map.at(k);
            let mut row = keys.clone();
            row.extend([
                cell(x),
                cell(y),
                cell(p.map.phi[k]),
                cell(p.map.temperature[k]),
                p.runs.to_string(),
                with_mass.to_string(),
            ]);
            t.push(row);
        }
        let file = format!("point_{}.csv", p.point);
        put(&file, csv_table(t)?.as_bytes())?;
        put(
            &sidecar_name(&file),
            sidecar(&file, system, &cols, |_| None).as_bytes(),
        )?;
        let label = keys
            .iter()
            .zip(&def.grid.axes)
            .map(|(v, a)| format!("{}={v}", a.key))
            .collect::<Vec<_>>()
            .join(" ");
        let t_label = format!("T ({})", system.unit(cols[cols.len() - 3].dim));
        for (q, title, bar, values) in [
            (
                "phi",
                "packing fraction phi",
                "phi (1)".to_owned(),
                &p.map.phi,
            ),
            ("T", "granular temperature T", t_label, &p.map.temperature),
        ] {
            let title = format!("{title}, mean of {} runs, {label}", p.runs);
            let m = Map {
                title: &title,
                label: &bar,
                values,
                cells: p.map.cells,
                reach: p.map.reach,
                plate_radius: p.map.plate_radius,
                axis: &axis,
            };
            let name = format!("point_{}_{q}.png", p.point);
            let png = m
                .png()
                .map_err(|e| SweepError::write(&dir.join(&name), std::io::Error::other(e)))?;
            if let Some(bytes) = png {
                put(&name, &bytes)?;
            }
        }
    }
    Ok(written)
}

/// `f64`s in JSON with NaN as `null`.
mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(values: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(values.iter().map(|&x| (!x.is_nan()).then_some(x)))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let values: Vec<Option<f64>> = Vec::deserialize(d)?;
        Ok(values.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(phi: Vec<f64>, temperature: Vec<f64>) -> RunMap {
        RunMap {
            cells: 2,
            spacing: 1.0,
            reach: 1.0,
            plate_radius: 0.8,
            phi,
            temperature,
        }
    }

    /// Means by hand, `T` over the runs with mass only, one run its own
    /// values, and the cells' centres.
    #[test]
    fn cell_means_by_hand() {
        let nan = f64::NAN;
        let a = run(vec![0.5, 0.0, 0.25, 1.0], vec![2.0, nan, nan, 1.0]);
        let b = run(vec![0.7, 0.0, 0.75, 0.5], vec![4.0, nan, 3.0, 2.0]);
        let m = mean(3, &[&a, &b]).unwrap();
        assert_eq!((m.point, m.runs), (3, 2));
        assert_eq!(m.map.phi, vec![0.6, 0.0, 0.5, 0.75]);
        assert_eq!(m.map.temperature[0], 3.0);
        assert!(m.map.temperature[1].is_nan());
        assert_eq!(m.map.temperature[2], 3.0);
        assert_eq!(m.map.temperature[3], 1.5);
        assert_eq!(m.with_mass, vec![2, 0, 1, 2]);
        let one = mean(0, &[&a]).unwrap();
        assert_eq!(one.map.phi, a.phi);
        assert_eq!(one.map.temperature[0], 2.0);
        // Two cells of side 1 per axis over [-1, 1]: centres at -+0.5,
        // `x` fastest.
        assert_eq!(a.at(0), [-0.5, -0.5]);
        assert_eq!(a.at(1), [0.5, -0.5]);
        assert_eq!(a.at(2), [-0.5, 0.5]);
    }

    /// No map, or maps of two grids, give no mean.
    #[test]
    fn no_mean_without_one_grid() {
        assert!(mean(0, &[]).is_none());
        let a = run(vec![0.5; 4], vec![1.0; 4]);
        let mut b = a.clone();
        b.phi.pop();
        assert!(mean(0, &[&a, &b]).is_none());
    }

    /// NaN travels through JSON as `null` and back.
    #[test]
    fn nan_survives_json() {
        let a = run(
            vec![0.5, 0.0, 0.25, 1.0],
            vec![2.0, f64::NAN, f64::NAN, 1.0],
        );
        let text = serde_json::to_string(&a).unwrap();
        assert!(text.contains("null"), "{text}");
        let back: RunMap = serde_json::from_str(&text).unwrap();
        assert_eq!(back.phi, a.phi);
        assert!(back.temperature[1].is_nan() && back.temperature[3] == 1.0);
    }
}
