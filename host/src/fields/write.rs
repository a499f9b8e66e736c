//! The files of a run's fields, in `DIR/fields/`, each written atomically
//! ([`crate::run::atomic`]): `radial_plate.csv` and `radial_cm.csv` (the
//! profiles about the plate centre and about the CM), `map.csv` (the
//! plate grid), each with its `*.units.json` sidecar, `fields.json` (the
//! kernel, its width, the grid and the number of samples averaged) and,
//! with the `png` feature, `map_phi.png` and `map_T.png`.

use super::heatmap::Map;
use super::profile::Ring;
use super::{CELLS_PER_CUTOFF, Fields, RINGS_PER_CUTOFF};
use crate::run::atomic;
use crate::run::output::number;
use crate::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};
use serde_json::json;
use std::path::{Path, PathBuf};

/// The fields' directory in a run directory.
pub(crate) const DIR: &str = "fields";
/// The profile about the plate centre.
pub(crate) const RADIAL_PLATE: &str = "radial_plate.csv";
/// The profile about the background CM.
pub(crate) const RADIAL_CM: &str = "radial_cm.csv";
/// The map of the plate.
pub(crate) const MAP: &str = "map.csv";
/// The set-up and sample count.
pub(crate) const META: &str = "fields.json";

/// A field file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {}: {source}", path.display())]
pub struct WriteError {
    /// The file.
    pub(crate) path: PathBuf,
    /// Why.
    #[source]
    pub(crate) source: std::io::Error,
}

/// How the samples were taken, for `fields.json`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Steps between samples.
    pub(crate) every_steps: u64,
    /// The time step (time).
    pub(crate) dt: f64,
    /// The drive period (time).
    pub(crate) period: f64,
    /// Start of the averaging window (time).
    pub(crate) from: f64,
}

/// The unit of a density per area and of a temperature, per system.
fn per_area(s: UnitSystem) -> Dim {
    Dim::Named(if s == UnitSystem::Cgs {
        "1/cm^2"
    } else {
        "1/m^2"
    })
}
fn temperature(s: UnitSystem) -> Dim {
    Dim::Named(if s == UnitSystem::Cgs {
        "cm^2/s^2"
    } else {
        "m^2/s^2"
    })
}

const T_MEANING: &str = "granular temperature per degree of freedom, sum m W |v - V - B dx|^2 / (2 sum m W) (local-linear fit V + B dx), time-averaged with weight rho";

/// The columns of a radial profile about `about`.
pub(crate) fn ring_columns(s: UnitSystem, about: &str) -> Vec<Column> {
    vec![
        Column::new(
            "r",
            Dim::Length,
            format!("ring centre: distance from {about}"),
        ),
        Column::new(
            "phi",
            Dim::One,
            "area (packing) fraction, ring and time average",
        ),
        Column::new("n", per_area(s), "number density, ring and time average"),
        Column::new(
            "v_r",
            Dim::Velocity,
            format!("radial velocity away from {about}, plate frame, mass-weighted"),
        ),
        Column::new(
            "v_theta",
            Dim::Velocity,
            format!(
                "azimuthal velocity about {about} (counter-clockwise positive), plate frame, mass-weighted"
            ),
        ),
        Column::new("T", temperature(s), T_MEANING),
    ]
}

/// The columns of the map.
pub(crate) fn map_columns(s: UnitSystem) -> Vec<Column> {
    vec![
        Column::new(
            "x",
            Dim::Length,
            "field point, plate frame, from the plate centre",
        ),
        Column::new("y", Dim::Length, "field point"),
        Column::new("phi", Dim::One, "area (packing) fraction, time average"),
        Column::new("n", per_area(s), "number density, time average"),
        Column::new("v_x", Dim::Velocity, "velocity, plate frame, mass-weighted"),
        Column::new("v_y", Dim::Velocity, "velocity, plate frame, mass-weighted"),
        Column::new("T", temperature(s), T_MEANING),
    ]
}

/// CSV text: the header, then one line per row of `number`s.
fn table<const K: usize>(columns: &[Column], rows: impl Iterator<Item = [f64; K]>) -> String {
    let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
    let mut t = names.join(",");
    t.push('\n');
    for r in rows {
        t.push_str(&r.map(number).join(","));
        t.push('\n');
    }
    t
}

fn ring_row(r: &Ring) -> [f64; 6] {
    [r.r, r.phi, r.n, r.v_r, r.v_theta, r.temperature]
}

/// Writes `run_dir/fields/`; returns the files written (relative to
/// `run_dir`).
pub fn write(
    run_dir: &Path,
    f: &Fields,
    system: UnitSystem,
    sampling: Sampling,
) -> Result<Vec<String>, WriteError> {
    let dir = run_dir.join(DIR);
    let failed = |path: &Path| {
        let path = path.to_path_buf();
        move |source| WriteError { path, source }
    };
    std::fs::create_dir_all(&dir).map_err(failed(&dir))?;
    let mut written = Vec::new();
    let mut put = |name: &str, bytes: &[u8]| {
        let path = dir.join(name);
        atomic::write(&path, bytes).map_err(failed(&path))?;
        written.push(format!("{DIR}/{name}"));
        Ok::<(), WriteError>(())
    };
    for (name, about, rings) in [
        (RADIAL_PLATE, "the plate centre", f.radial_plate()),
        (
            RADIAL_CM,
            "the background beads' centre of mass",
            f.radial_cm(),
        ),
    ] {
        let cols = ring_columns(system, about);
        put(name, table(&cols, rings.iter().map(ring_row)).as_bytes())?;
        put(
            &sidecar_name(name),
            sidecar(name, system, &cols, |_| None).as_bytes(),
        )?;
    }
    let map = f.map();
    let cols = map_columns(system);
    put(MAP, table(&cols, map.iter().copied()).as_bytes())?;
    put(
        &sidecar_name(MAP),
        sidecar(MAP, system, &cols, |_| None).as_bytes(),
    )?;
    let k = f.kernel();
    let length = system.unit(Dim::Length);
    let meta = json!({
        "kernel": "lucy",
        "kernel_formula": "W(r) = 5/(pi c^2) (1 + 3 r/c) (1 - r/c)^3 for r < c",
        "cutoff_c": f.spec.width,
        "sigma": k.sigma(),
        "length_unit": length,
        "frame": "plate frame: origin at the plate centre, translating with the plate, not rotating",
        "samples": f.samples,
        "every_steps": sampling.every_steps,
        "every_periods": sampling.every_steps as f64 * sampling.dt / sampling.period,
        "average_from": sampling.from,
        "time_unit": system.unit(Dim::Time),
        "grid_cells_per_side": f.plate.cells,
        "grid_spacing": f.plate.spacing,
        "grid_reach": f.spec.reach(),
        "cells_per_cutoff": CELLS_PER_CUTOFF,
        "ring_width": f.spec.ring_width(),
        "rings_per_cutoff": RINGS_PER_CUTOFF,
        "beads": "all, intruders included",
    });
    put(META, format!("{meta:#}\n").as_bytes())?;
    let axis = format!("x, y ({length})");
    let pictures = [
        (
            "map_phi.png",
            "packing fraction phi",
            "phi (1)".to_owned(),
            2,
        ),
        (
            "map_T.png",
            "granular temperature T",
            format!("T ({})", system.unit(temperature(system))),
            6,
        ),
    ];
    for (name, title, label, column) in pictures {
        let values: Vec<f64> = map.iter().map(|c| c[column]).collect();
        let m = Map {
            title,
            label: &label,
            values: &values,
            cells: f.plate.cells,
            reach: f.spec.reach(),
            plate_radius: f.spec.plate_radius,
            axis: &axis,
        };
        let png = m.png().map_err(|e| WriteError {
            path: dir.join(name),
            source: std::io::Error::other(e),
        })?;
        if let Some(bytes) = png {
            put(name, &bytes)?;
        }
    }
    Ok(written)
}
