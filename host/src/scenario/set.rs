//! `--set KEY=VALUE` overrides applied to a scenario table before it is
//! validated.

use super::ScenarioError;
use super::keys::ALTERNATIVES;
use super::parse::one_line;
use crate::text::clip;
use serde::{Deserialize, Serialize};
use toml::{Table, Value};

/// Applies one `KEY=VALUE` override to a scenario table.
///
/// `VALUE` is TOML value syntax (`0.9`, `200`, `"f64"`, `[]`); a bare word
/// that is not valid TOML is taken as a string (`scalar=f64`). `KEY` is a
/// top-level key or a path into an intruder, `intruder[0].M` (or
/// `intruder.0.M`). Setting one of `f`/`w`, `k`/`max_overlap`,
/// `dt`/`steps_per_contact` removes the other. Whether the key exists and
/// the value fits is checked later, by [`Scenario::from_table`].
pub fn apply_override(table: &mut Table, assignment: &str) -> Result<(), ScenarioError> {
    let Some((path, value)) = assignment.split_once('=') else {
        return Err(ScenarioError::at(
            assignment.trim(),
            "--set expects KEY=VALUE",
        ));
    };
    let path = path.trim();
    let value = parse_value(path, value.trim())?;
    set_path(table, path, value)
}

fn parse_value(path: &str, text: &str) -> Result<Value, ScenarioError> {
    match format!("v = {text}").parse::<Table>() {
        Ok(mut t) => t
            .remove("v")
            .ok_or_else(|| ScenarioError::at(path, "empty value")),
        Err(e) => {
            let bare = !text.is_empty()
                && text
                    .chars()
                    .all(|c| c.is_alphanumeric() || "_-+.".contains(c));
            if bare {
                Ok(Value::String(text.to_owned()))
            } else {
                Err(ScenarioError::at(
                    path,
                    format!(
                        "`{}` is not a TOML value: {}",
                        clip(text),
                        clip(&one_line(e.message()))
                    ),
                ))
            }
        }
    }
}

/// One typed override, as `--set KEY=VALUE` but without text: a key path
/// (`mu_b`, `intruder[0].M`) and a value. Its `Display` is the `--set`
/// argument of the same override.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Override {
    /// Key path, as for `--set`.
    pub(crate) key: String,
    /// The value.
    pub(crate) value: Setting,
}

/// The value of an [`Override`]: a number, or for the keys that take one
/// a flag or a word (`scalar = "f64"`, `units = "si"`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Setting {
    /// A count or seed (`N`).
    Int(i64),
    /// A quantity in the key's unit.
    Float(f64),
    /// A flag.
    Bool(bool),
    /// A word or a name.
    Text(String),
}

impl Setting {
    /// A value from its TOML value text (`40`, `1.5`, `true`, `"f64"`), or
    /// a bare word taken as a string (`f64`), as `--set` reads it; `key`
    /// names it in the error. Arrays and tables are no single setting.
    pub fn parse(key: &str, text: &str) -> Result<Self, ScenarioError> {
        match parse_value(key, text.trim())? {
            Value::Integer(n) => Ok(Self::Int(n)),
            Value::Float(x) => Ok(Self::Float(x)),
            Value::Boolean(b) => Ok(Self::Bool(b)),
            Value::String(s) => Ok(Self::Text(s)),
            _ => Err(ScenarioError::at(
                key,
                format!(
                    "`{}`: give a number, true/false or a word",
                    clip(text.trim())
                ),
            )),
        }
    }

    /// The TOML value text that [`Setting::parse`] reads back to this
    /// value: integers as they are, floats in their shortest round-trip
    /// form with a `.0` where they would read as an integer (`2.0`,
    /// `0.3`, `1e-5`), a word bare where it reads back as that word
    /// (`f64`), else quoted.
    pub fn toml_text(&self) -> String {
        match self {
            Self::Int(n) => n.to_string(),
            Self::Float(x) => {
                // The files' shortest round-trip form (`run::output::number`).
                let a = x.abs();
                let t = if x.is_nan() {
                    "nan".to_owned()
                } else if a != 0.0 && !(1e-4..1e15).contains(&a) {
                    format!("{x:e}")
                } else {
                    x.to_string()
                };
                if t.contains(['.', 'e', 'n', 'i']) {
                    t
                } else {
                    format!("{t}.0")
                }
            }
            Self::Bool(b) => b.to_string(),
            Self::Text(s) => match parse_value("", s) {
                Ok(Value::String(back)) if back == *s => s.clone(),
                _ => Value::String(s.clone()).to_string(),
            },
        }
    }

    /// As a TOML value.
    pub fn to_toml(&self) -> Value {
        match self {
            Self::Int(n) => Value::Integer(*n),
            Self::Float(x) => Value::Float(*x),
            Self::Bool(b) => Value::Boolean(*b),
            Self::Text(s) => Value::String(s.clone()),
        }
    }
}

impl Override {
    /// `key = value` for an integer key.
    pub fn int(key: &str, value: i64) -> Self {
        Self {
            key: key.to_owned(),
            value: Setting::Int(value),
        }
    }

    /// `key = value` for a quantity.
    pub fn float(key: &str, value: f64) -> Self {
        Self {
            key: key.to_owned(),
            value: Setting::Float(value),
        }
    }

    /// Applies the override to a scenario table, as [`apply_override`]
    /// does with its text.
    pub fn apply(&self, table: &mut Table) -> Result<(), ScenarioError> {
        set_path(table, &self.key, self.value.to_toml())
    }
}

impl std::fmt::Display for Override {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.value {
            Setting::Int(n) => write!(f, "{}={n}", self.key),
            Setting::Float(x) => write!(f, "{}={x}", self.key),
            v => write!(f, "{}={}", self.key, v.toml_text()),
        }
    }
}

enum Segment<'a> {
    Key(&'a str),
    Index(usize),
}

fn segments(path: &str) -> Result<Vec<Segment<'_>>, ScenarioError> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, rest) = match part.find('[') {
            Some(i) => part.split_at(i),
            None => (part, ""),
        };
        if let Ok(i) = name.parse::<usize>() {
            out.push(Segment::Index(i));
        } else if name.is_empty() {
            return Err(ScenarioError::at(path, "empty key in --set"));
        } else {
            out.push(Segment::Key(name));
        }
        let mut rest = rest;
        while let Some(r) = rest.strip_prefix('[') {
            let (index, tail) = r
                .split_once(']')
                .ok_or_else(|| ScenarioError::at(path, "unclosed `[` in --set key"))?;
            let i = index.parse().map_err(|_| {
                ScenarioError::at(path, format!("`{}` is not an index", clip(index)))
            })?;
            out.push(Segment::Index(i));
            rest = tail;
        }
        if !rest.is_empty() {
            return Err(ScenarioError::at(path, "malformed --set key"));
        }
    }
    Ok(out)
}

fn set_path(table: &mut Table, path: &str, value: Value) -> Result<(), ScenarioError> {
    let segs = segments(path)?;
    let Some((Segment::Key(first), rest)) = segs.split_first() else {
        return Err(ScenarioError::at(path, "a --set key starts with a name"));
    };
    if rest.is_empty() {
        for (a, b) in ALTERNATIVES {
            if *first == a {
                table.remove(b);
            } else if *first == b {
                table.remove(a);
            }
        }
        table.insert((*first).to_owned(), value);
        return Ok(());
    }
    let mut slot = table
        .get_mut(*first)
        .ok_or_else(|| ScenarioError::at(path, format!("the scenario has no `{}`", clip(first))))?;
    let (last, middle) = rest
        .split_last()
        .ok_or_else(|| ScenarioError::at(path, "malformed --set key"))?;
    for seg in middle {
        slot = step_into(slot, seg, path)?;
    }
    match (last, slot) {
        (Segment::Key(k), Value::Table(t)) => {
            t.insert((*k).to_owned(), value);
            Ok(())
        }
        (Segment::Index(_), slot @ Value::Array(_)) => {
            *step_into(slot, last, path)? = value;
            Ok(())
        }
        _ => Err(ScenarioError::at(path, "no such key to set")),
    }
}

fn step_into<'a>(
    slot: &'a mut Value,
    seg: &Segment<'_>,
    path: &str,
) -> Result<&'a mut Value, ScenarioError> {
    match (seg, slot) {
        (Segment::Index(i), Value::Array(a)) => {
            let len = a.len();
            a.get_mut(*i).ok_or_else(|| {
                ScenarioError::at(path, format!("index {i} is out of range (there are {len})"))
            })
        }
        (Segment::Key(k), Value::Table(t)) => t
            .get_mut(*k)
            .ok_or_else(|| ScenarioError::at(path, format!("no key `{}` there", clip(k)))),
        _ => Err(ScenarioError::at(path, "no such key to set")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{Frequency, ScalarKind, Scenario, parse_table};

    const BASE: &str = "N = 30\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\n";

    #[test]
    fn overrides_reach_nested_keys_and_drop_alternatives() {
        let mut t = parse_table(&format!("{BASE}[[intruder]]\nD = 0.6\nM = 1\nr0 = 0\n")).unwrap();
        apply_override(&mut t, "w=7.54").unwrap();
        apply_override(&mut t, "intruder[0].M=2.5").unwrap();
        apply_override(&mut t, "intruder.0.angle_deg=90").unwrap();
        apply_override(&mut t, "scalar=f64").unwrap();
        let s = Scenario::from_table(t).unwrap();
        assert_eq!(s.frequency, Frequency::Angular(7.54));
        assert_eq!(s.intruders[0].mass, 2.5);
        assert_eq!(s.intruders[0].angle_deg, 90.0);
        assert_eq!(s.run.scalar, ScalarKind::F64);
        let mut t = parse_table(BASE).unwrap();
        let e = apply_override(&mut t, "intruder[2].M=1").unwrap_err();
        assert_eq!(e.key.as_deref(), Some("intruder[2].M"));
        let e = apply_override(&mut t, "eps").unwrap_err();
        assert_eq!(e.key.as_deref(), Some("eps"));
    }

    #[test]
    fn settings_read_back_from_their_text() {
        for (text, want) in [
            ("40", Setting::Int(40)),
            ("1.0", Setting::Float(1.0)),
            ("0.3", Setting::Float(0.3)),
            ("1e-5", Setting::Float(1e-5)),
            ("true", Setting::Bool(true)),
            ("f64", Setting::Text("f64".into())),
            ("\"two words\"", Setting::Text("two words".into())),
            ("\"40\"", Setting::Text("40".into())),
        ] {
            let v = Setting::parse("k", text).unwrap();
            assert_eq!(v, want, "{text}");
            assert_eq!(Setting::parse("k", &v.toml_text()).unwrap(), v, "{text}");
        }
        assert_eq!(Setting::Float(2.0).toml_text(), "2.0");
        assert_eq!(Setting::Text("f64".into()).toml_text(), "f64");
        assert_eq!(Setting::Text("40".into()).toml_text(), "\"40\"");
        assert!(Setting::parse("k", "[1, 2]").is_err());
    }
}
