//! `swirl.Scenario`'s native half: a host scenario built the way `swirl
//! run` builds one (a preset's or a file's table, then `--set`-style
//! overrides, then validation), so keys, defaults, units and errors are
//! the CLI's.

use crate::error::fail;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use swirl_host::scenario::presets::{PRESETS, unknown};
use swirl_host::scenario::{KEYS, KeyDefault, Scenario, apply_override, parse_table};
use toml::{Table, Value};

/// Where a scenario came from: the checkpoint's label, preset and file.
#[derive(Clone, Debug, PartialEq)]
pub struct Origin {
    /// The run's label (preset name or file stem, else `python`).
    pub label: String,
    /// The preset, if any.
    pub preset: Option<String>,
    /// The scenario file, if any.
    pub file: Option<String>,
}

/// A validated scenario and its origin.
#[pyclass(module = "swirl._swirl", frozen)]
#[derive(Clone, Debug)]
pub struct NativeScenario {
    /// The scenario, overrides applied.
    pub inner: Scenario,
    /// Where it came from.
    pub origin: Origin,
}

/// A Python value as a TOML value: bool, int, float, str, list, tuple,
/// dict (an inline table, e.g. an intruder).
fn to_toml(v: &Bound<'_, PyAny>) -> PyResult<Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        let i: i64 = v
            .extract()
            .map_err(|_| fail(format!("{v} does not fit a 64-bit integer")))?;
        return Ok(Value::Integer(i));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::String(v.extract()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = Table::new();
        for (k, x) in d.iter() {
            let k: String = k
                .extract()
                .map_err(|_| fail("a table's keys must be strings"))?;
            t.insert(k, to_toml(&x)?);
        }
        return Ok(Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        return Ok(Value::Array(
            items.iter().map(to_toml).collect::<PyResult<_>>()?,
        ));
    }
    // NumPy scalars and other numbers: as a float if they convert.
    if let Ok(x) = v.extract::<f64>() {
        return Ok(Value::Float(x));
    }
    Err(fail(format!(
        "{} is not a scenario value (give a bool, int, float, str, list or dict)",
        v.get_type().name()?
    )))
}

/// The `KEY=VALUE` override of a Python value, in `--set` syntax.
pub fn assignment(key: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(format!("{key}={}", to_toml(value)?))
}

/// Applies `overrides` to `table` in order, then validates it.
fn validated(mut table: Table, overrides: &[(String, Bound<'_, PyAny>)]) -> PyResult<Scenario> {
    for (k, v) in overrides {
        apply_override(&mut table, &assignment(k, v)?).map_err(fail)?;
    }
    Scenario::from_table(table).map_err(fail)
}

#[pymethods]
impl NativeScenario {
    /// A scenario from a preset name, a TOML file or TOML text (at most
    /// one; none: an empty table, so `N`, `d`, `m`, `R`, `A` and `f`/`w`
    /// must be among the overrides), then the overrides in order.
    #[staticmethod]
    #[pyo3(signature = (preset, file, text, overrides))]
    fn build(
        preset: Option<String>,
        file: Option<String>,
        text: Option<String>,
        overrides: Vec<(String, Bound<'_, PyAny>)>,
    ) -> PyResult<Self> {
        let (table, origin) = match (preset, file, text) {
            (Some(name), None, None) => {
                let s = Scenario::preset(&name).ok_or_else(|| fail(unknown(&name)))?;
                let origin = Origin {
                    label: name.clone(),
                    preset: Some(name),
                    file: None,
                };
                (parse_table(&s.to_toml()).map_err(fail)?, origin)
            }
            (None, Some(path), None) => {
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| fail(format!("cannot read scenario {path}: {e}")))?;
                let table = parse_table(&text).map_err(|e| fail(format!("{path}: {e}")))?;
                let stem = std::path::Path::new(&path)
                    .file_stem()
                    .map_or_else(|| "scenario".into(), |s| s.to_string_lossy().into_owned());
                let origin = Origin {
                    label: stem,
                    preset: None,
                    file: Some(path),
                };
                (table, origin)
            }
            (None, None, text) => {
                let table = parse_table(text.as_deref().unwrap_or("")).map_err(fail)?;
                let origin = Origin {
                    label: "python".into(),
                    preset: None,
                    file: None,
                };
                (table, origin)
            }
            _ => return Err(fail("give at most one of preset, file and toml")),
        };
        if table.contains_key("sweep") {
            return Err(fail(
                "the scenario has a [sweep] table: pass its grid to swirl.sweep instead",
            ));
        }
        Ok(Self {
            inner: validated(table, &overrides)?,
            origin,
        })
    }

    /// This scenario with more overrides applied.
    fn with_overrides(&self, overrides: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<Self> {
        let table = parse_table(&self.inner.to_toml()).map_err(fail)?;
        Ok(Self {
            inner: validated(table, &overrides)?,
            origin: self.origin.clone(),
        })
    }

    /// The scenario as commented TOML (what `scenario.toml` holds).
    fn to_toml(&self) -> String {
        self.inner.to_toml()
    }

    /// The checkpoint label, preset and file: `(label, preset, file)`.
    fn origin(&self) -> (String, Option<String>, Option<String>) {
        let o = &self.origin;
        (o.label.clone(), o.preset.clone(), o.file.clone())
    }

    /// Scalar numbers of the scenario, in its units: `N`, beads with the
    /// intruders, `periods`, `sample_every`, `period` (time), `dt`
    /// (time), `k` (force/length), `seed`, `scalar`, `world`.
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.inner;
        let r = s.resolved().map_err(fail)?;
        let d = PyDict::new(py);
        d.set_item("N", s.n_beads)?;
        d.set_item("beads", s.total_beads())?;
        d.set_item("intruders", s.intruders.len())?;
        d.set_item("periods", s.run.periods)?;
        d.set_item("sample_every", s.run.sample_every)?;
        d.set_item("period", s.period())?;
        d.set_item("dt", r.dt)?;
        d.set_item("k", r.stiffness)?;
        d.set_item("contact_time", r.contact_time)?;
        d.set_item("seed", s.run.seed)?;
        d.set_item("scalar", s.run.scalar.name())?;
        d.set_item("world", world_of(s)?)?;
        d.set_item("name", s.name.clone())?;
        Ok(d)
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}

/// The scenario's `world` key: as its TOML writes it, which leaves the
/// default out, else the default from the host's key table.
fn world_of(s: &Scenario) -> PyResult<String> {
    let table = parse_table(&s.to_toml()).map_err(fail)?;
    if let Some(w) = table.get("world").and_then(Value::as_str) {
        return Ok(w.to_owned());
    }
    match KEYS.iter().find(|k| k.key == "world").map(|k| k.default) {
        Some(KeyDefault::Text(w)) => Ok(w.to_owned()),
        _ => Err(fail("the host's key table has no default world")),
    }
}

/// The built-in presets: `(name, one-line description)`.
#[pyfunction]
pub fn presets() -> Vec<(&'static str, String)> {
    PRESETS.iter().map(|p| (p.name, p.summary())).collect()
}

/// Every scenario key: `(key, default, meaning with units)`.
#[pyfunction]
pub fn keys() -> Vec<(&'static str, String, &'static str)> {
    KEYS.iter()
        .map(|k| (k.key, k.default.to_string(), k.meaning))
        .collect()
}
