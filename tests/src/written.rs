//! The data files the ignored generators of `tests/tests/` write into
//! `docs/data/` (`restitution.rs`, `jacobi.rs`): a CSV table and its
//! `.units.json` sidecar (every column a unit, `1` for pure numbers),
//! each written atomically ([`swirl_host::run::atomic::write`]: a
//! temporary file beside the target renamed over it).

use crate::tree;
use swirl_host::run::atomic;
use swirl_host::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};

/// Writes `docs/data/NAME.csv` (header from `columns`, then `rows`, cells
/// as given) and `docs/data/NAME.units.json`.
///
/// `columns` are `(name, unit, meaning)`; a unit is written as is (`1`,
/// `erg`), the values being CGS.
pub fn write_table(
    name: &str,
    columns: &[(&'static str, &'static str, &str)],
    rows: &[Vec<String>],
) {
    let dir = tree::root().join("docs/data");
    let csv = format!("{name}.csv");
    let mut text = columns.iter().map(|c| c.0).collect::<Vec<_>>().join(",");
    text.push('\n');
    for row in rows {
        assert_eq!(row.len(), columns.len(), "{csv}: a row of {row:?}");
        text.push_str(&row.join(","));
        text.push('\n');
    }
    let cols: Vec<Column> = columns
        .iter()
        .map(|&(n, unit, meaning)| Column::new(n, Dim::Named(unit), meaning))
        .collect();
    let units = sidecar(&csv, UnitSystem::Cgs, &cols, |_| None);
    for (file, body) in [(csv.clone(), text), (sidecar_name(&csv), units)] {
        let path = dir.join(&file);
        atomic::write(&path, body.as_bytes()).unwrap_or_else(|e| panic!("{file}: {e}"));
        println!("wrote {}", path.display());
    }
}
