//! The coarse-grained fields of a sweep (`swirl sweep --fields-every P`,
//! `docs/sweep.md`): every run takes its fields as `swirl run` does
//! ([`crate::fields`]) and keeps its two radial profiles ([`RunFields`],
//! carried in the shard files), then per grid point the profiles are
//! aggregated over the seeds ring by ring ([`aggregate`]: the mean and the
//! Student-t interval, inside each quantity's range) and written
//! ([`files`]) and drawn ([`plots`]) into `DIR/fields/`. Each run also
//! keeps its map of `phi` and `T` ([`map::RunMap`]), averaged per point
//! over the seeds cell by cell into `DIR/fields/maps/` ([`map`]).

pub mod aggregate;
pub mod files;
pub mod map;
pub mod plots;

use crate::fields::Fields;
use crate::fields::profile::Ring;
use serde::{Deserialize, Serialize};

/// The quantities of a ring after its centre `r`, in file order.
pub(crate) const QUANTITIES: [&str; 5] = ["phi", "n", "v_r", "v_theta", "T"];

/// One ring as the files hold it: `r`, then [`QUANTITIES`] (NaN: no mass
/// within reach, for `v_r`, `v_theta`, `T`).
pub(crate) type Row = [f64; 6];

/// A run's fields: its samples, its time-averaged profiles about the
/// plate centre and about the background CM, one [`Row`] per ring, and
/// its map of the plate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct RunFields {
    /// Samples averaged.
    pub(crate) samples: u64,
    /// Rings about the plate centre.
    #[serde(with = "rows_nan_as_null")]
    pub(crate) plate: Vec<Row>,
    /// Rings about the background CM.
    #[serde(with = "rows_nan_as_null")]
    pub(crate) cm: Vec<Row>,
    /// The map of `phi` and `T` on the plate grid.
    pub(crate) map: map::RunMap,
}

/// A ring as a [`Row`].
pub(crate) fn row(r: &Ring) -> Row {
    [r.r, r.phi, r.n, r.v_r, r.v_theta, r.temperature]
}

impl RunFields {
    /// The profiles of the sums `f`.
    pub(crate) fn of(f: &Fields) -> Self {
        Self {
            samples: f.samples,
            plate: f.radial_plate().iter().map(row).collect(),
            cm: f.radial_cm().iter().map(row).collect(),
            map: map::RunMap::of(f),
        }
    }
}

/// The two profiles, by name: `radial_plate` (about the plate centre) and
/// `radial_cm` (about the background CM), with what they are about.
pub(crate) const CENTRES: [(&str, &str); 2] = [
    ("radial_plate", "the plate centre"),
    ("radial_cm", "the background beads' centre of mass"),
];

impl RunFields {
    /// Profile `c` of [`CENTRES`].
    pub(crate) fn profile(&self, c: usize) -> &[Row] {
        if c == 0 { &self.plate } else { &self.cm }
    }
}

/// Rows of `f64`s in JSON with NaN as `null`.
mod rows_nan_as_null {
    use super::Row;
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(rows: &[Row], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(rows.iter().map(|r| r.map(|x| (!x.is_nan()).then_some(x))))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Row>, D::Error> {
        let rows: Vec<[Option<f64>; 6]> = Vec::deserialize(d)?;
        Ok(rows
            .into_iter()
            .map(|r| r.map(|x| x.unwrap_or(f64::NAN)))
            .collect())
    }
}
