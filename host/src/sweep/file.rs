//! A sweep in a scenario file: its `[sweep]` table (`grid = ["KEY=VALUES",
//! ...]`, `seeds = K`, `fields_every = P` or `"5000steps"`,
//! `fields_width = C`) read ([`read`]), and the whole sweep written back
//! as one file ([`write`]: `swirl sweep DIR/sweep.toml` runs it again).

use super::SweepError;
use super::grid::Axis;
use super::runs::Definition;
use crate::fields::plan::{Every, Request};
use crate::text::clip;
use toml::Value;

/// A `[sweep]` entry that cannot be read (bad input).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TableError {
    /// A `grid` entry that is not a string.
    #[error("grid: each entry is a string \"KEY=VALUES\"")]
    GridEntry,
    /// `grid` that is not an array.
    #[error("grid: expected an array of \"KEY=VALUES\" strings")]
    Grid,
    /// `seeds` that is not a positive integer.
    #[error("seeds: expected an integer >= 1")]
    Seeds,
    /// `seeds` beyond the machine's counts.
    #[error("seeds: too large")]
    SeedsTooLarge,
    /// `fields_every` that is neither.
    #[error("fields_every: expected positive drive periods (0.1) or \"5000steps\"")]
    FieldsEvery,
    /// `fields_width` that is no number.
    #[error("fields_width: expected a length")]
    FieldsWidth,
    /// `fields_width` without `fields_every`.
    #[error("fields_width needs fields_every")]
    WidthAlone,
    /// Another key (clipped).
    #[error("{0}: unknown key (known keys: grid, seeds, fields_every, fields_width)")]
    Unknown(String),
}

/// What a `[sweep]` table gives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FileSweep {
    /// The axes, in order.
    pub axes: Vec<Axis>,
    /// Seeds per point, if given.
    pub seeds: Option<usize>,
    /// The fields, if asked for.
    pub fields: Option<Request>,
}

/// Reads a `[sweep]` table.
pub fn read(t: &toml::Table) -> Result<FileSweep, SweepError> {
    let mut out = FileSweep::default();
    let mut width = None;
    for (k, v) in t {
        match (k.as_str(), v) {
            ("grid", Value::Array(items)) => {
                for item in items {
                    let Value::String(spec) = item else {
                        return Err(TableError::GridEntry.into());
                    };
                    out.axes.push(Axis::parse(spec).map_err(|e| match e {
                        SweepError::Axis(e) => SweepError::TableAxis(e),
                        other => other,
                    })?);
                }
            }
            ("grid", _) => return Err(TableError::Grid.into()),
            ("seeds", Value::Integer(n)) if *n >= 1 => {
                out.seeds = Some(usize::try_from(*n).map_err(|_| TableError::SeedsTooLarge)?);
            }
            ("seeds", _) => return Err(TableError::Seeds.into()),
            ("fields_every", v) => {
                let every = match v {
                    Value::String(s) => Every::parse(s),
                    Value::Float(x) => Every::parse(&x.to_string()),
                    Value::Integer(n) => Every::parse(&n.to_string()),
                    _ => None,
                };
                out.fields = Some(Request {
                    every: every.ok_or(TableError::FieldsEvery)?,
                    width: None,
                });
            }
            ("fields_width", Value::Float(x)) => width = Some(*x),
            ("fields_width", Value::Integer(n)) => width = Some(*n as f64),
            ("fields_width", _) => return Err(TableError::FieldsWidth.into()),
            _ => return Err(TableError::Unknown(clip(k)).into()),
        }
    }
    match (&mut out.fields, width) {
        (Some(f), w) => f.width = w,
        (None, Some(_)) => return Err(TableError::WidthAlone.into()),
        (None, None) => {}
    }
    Ok(out)
}

/// The sweep as one scenario file with its `[sweep]` table.
pub fn write(def: &Definition) -> String {
    let specs: Vec<String> = def
        .grid
        .axes
        .iter()
        .map(|a| {
            let values: Vec<String> = a.values.iter().map(|v| v.toml_text()).collect();
            let spec = format!("{}={}", a.key, values.join(","));
            Value::String(spec).to_string()
        })
        .collect();
    let mut text = format!(
        "{}\n[sweep]\ngrid = [{}]\nseeds = {}\n",
        def.scenario.to_toml().trim_end(),
        specs.join(", "),
        def.seeds
    );
    if let Some(f) = &def.fields {
        let every = match f.every {
            Every::Periods(p) => Value::Float(p),
            Every::Steps(_) => Value::String(f.every.to_string()),
        };
        text += &format!("fields_every = {every}\n");
        if let Some(c) = f.width {
            text += &format!("fields_width = {}\n", Value::Float(c));
        }
    }
    text
}
