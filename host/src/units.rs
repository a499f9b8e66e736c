//! Units of the numbers the tools write: the scenario's unit system (the
//! `units` key; the kernel itself is unit-free, so this only names what
//! the values already are), each column's dimension, and the JSON sidecar
//! (`timeseries.units.json`, `runs.units.json`, `points.units.json`) that
//! gives every CSV column its unit and meaning.

use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// The sidecar of `timeseries.csv` (`sidecar_name` of it).
pub const TIMESERIES_UNITS: &str = "timeseries.units.json";

/// The unit system a scenario's values are in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// Centimetre, gram, second (the paper's, and every preset's).
    #[default]
    Cgs,
    /// Metre, kilogram, second.
    Si,
}

/// What a number measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// A time.
    Time,
    /// A length.
    Length,
    /// A mass.
    Mass,
    /// A velocity.
    Velocity,
    /// An angular velocity (rad per time).
    AngularVelocity,
    /// An energy.
    Energy,
    /// An angle in degrees.
    Degrees,
    /// A pure number.
    One,
    /// A unit written as is, whatever the system (derived units such as
    /// `1/s` or `cm/period` of the paper's tables, which are CGS).
    Named(&'static str),
}

impl UnitSystem {
    /// The key's value as written: `cgs`, `si`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Cgs => "cgs",
            Self::Si => "si",
        }
    }

    /// The unit of `d` in this system, as written on axes and in sidecars.
    ///
    /// ```
    /// use swirl_host::units::{Dim, UnitSystem};
    /// assert_eq!(UnitSystem::Cgs.unit(Dim::Velocity), "cm/s");
    /// assert_eq!(UnitSystem::Si.unit(Dim::Energy), "J");
    /// ```
    pub fn unit(self, d: Dim) -> &'static str {
        let cgs = self == Self::Cgs;
        match d {
            Dim::Time => "s",
            Dim::Length => ["m", "cm"][usize::from(cgs)],
            Dim::Mass => ["kg", "g"][usize::from(cgs)],
            Dim::Velocity => ["m/s", "cm/s"][usize::from(cgs)],
            Dim::AngularVelocity => "rad/s",
            Dim::Energy => ["J", "erg"][usize::from(cgs)],
            Dim::Degrees => "deg",
            Dim::One => "1",
            Dim::Named(u) => u,
        }
    }
}

/// One column of a table: its name, dimension and meaning.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// The CSV header.
    pub name: String,
    /// What it measures.
    pub(crate) dim: Dim,
    /// One line.
    pub(crate) meaning: String,
}

impl Column {
    /// A column.
    pub fn new(name: impl Into<String>, dim: Dim, meaning: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            dim,
            meaning: meaning.into(),
        }
    }
}

/// The sidecar of a CSV file: `{"file", "unit_system", "columns": [{"name",
/// "unit", "meaning"}...]}` plus any `extra` fields of each column (by
/// name), pretty-printed.
pub fn sidecar(
    file: &str,
    system: UnitSystem,
    columns: &[Column],
    extra: impl Fn(&str) -> Option<Value>,
) -> String {
    let cols: Vec<Value> = columns
        .iter()
        .map(|c| {
            let mut v = json!({"name": c.name, "unit": system.unit(c.dim), "meaning": c.meaning});
            if let (Some(e), Value::Object(m)) = (extra(&c.name), &mut v) {
                m.insert("interval".into(), e);
            }
            v
        })
        .collect();
    let doc = json!({"file": file, "unit_system": system.name(), "columns": cols});
    format!("{doc:#}\n")
}

/// The sidecar's name for a CSV file: `timeseries.csv` →
/// `timeseries.units.json`.
pub fn sidecar_name(csv: &str) -> String {
    format!("{}.units.json", csv.strip_suffix(".csv").unwrap_or(csv))
}

/// The `timeseries.csv` columns of a run with `intruders` intruders.
pub fn timeseries_columns(intruders: usize) -> Vec<Column> {
    let mut c = vec![
        Column::new("time", Dim::Time, "simulated time"),
        Column::new(
            "cm_x",
            Dim::Length,
            "x of the background beads' centre of mass, plate frame",
        ),
        Column::new("cm_y", Dim::Length, "y of that centre of mass"),
        Column::new(
            "r_cm",
            Dim::Length,
            "distance of the centre of mass from the plate centre",
        ),
        Column::new(
            "theta_deg",
            Dim::Degrees,
            "phase lag of the centre of mass behind the drive, in (-180, 180]",
        ),
        Column::new(
            "w_s",
            Dim::AngularVelocity,
            "cluster spin L / I about the centre of mass (counter-clockwise positive)",
        ),
        Column::new(
            "e_cm",
            Dim::Energy,
            "kinetic energy of the centre-of-mass motion, 1/2 M |v_cm|^2",
        ),
        Column::new(
            "v_r",
            Dim::Velocity,
            "mean radial velocity of the background beads",
        ),
        Column::new(
            "kinetic_energy",
            Dim::Energy,
            "total kinetic energy, intruders included",
        ),
    ];
    c.extend((0..intruders).map(|k| {
        Column::new(
            format!("r_intruder_{k}"),
            Dim::Length,
            format!("distance of intruder {k} from the background centre of mass"),
        )
    }));
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_timeseries_column_has_a_unit_and_a_meaning() {
        let names = crate::run::output::csv_columns(2);
        let cols = timeseries_columns(2);
        assert_eq!(
            cols.iter().map(|c| c.name.clone()).collect::<Vec<_>>(),
            names
        );
        let text = sidecar("timeseries.csv", UnitSystem::Cgs, &cols, |_| None);
        let doc: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(doc["unit_system"], "cgs");
        let units: Vec<&str> = doc["columns"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["unit"].as_str().unwrap())
            .collect();
        assert_eq!(
            units,
            [
                "s", "cm", "cm", "cm", "deg", "rad/s", "erg", "cm/s", "erg", "cm", "cm"
            ]
        );
        assert_eq!(sidecar_name("timeseries.csv"), TIMESERIES_UNITS);
        assert_eq!(UnitSystem::Si.unit(Dim::Length), "m");
    }
}
