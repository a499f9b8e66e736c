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
/// (`mu_b`, `intruder[0].M`) and a number. Its `Display` is the `--set`
/// argument of the same override.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Override {
    /// Key path, as for `--set`.
    pub(crate) key: String,
    /// The value.
    pub(crate) value: Number,
}

/// The value of an [`Override`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Number {
    /// A count or seed (`N`).
    Int(i64),
    /// A quantity in the key's unit.
    Float(f64),
}

impl Override {
    /// `key = value` for an integer key.
    pub fn int(key: &str, value: i64) -> Self {
        Self {
            key: key.to_owned(),
            value: Number::Int(value),
        }
    }

    /// `key = value` for a quantity.
    pub fn float(key: &str, value: f64) -> Self {
        Self {
            key: key.to_owned(),
            value: Number::Float(value),
        }
    }

    /// Applies the override to a scenario table, as [`apply_override`]
    /// does with its text.
    pub fn apply(&self, table: &mut Table) -> Result<(), ScenarioError> {
        let value = match self.value {
            Number::Int(n) => Value::Integer(n),
            Number::Float(x) => Value::Float(x),
        };
        set_path(table, &self.key, value)
    }
}

impl std::fmt::Display for Override {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.value {
            Number::Int(n) => write!(f, "{}={n}", self.key),
            Number::Float(x) => write!(f, "{}={x}", self.key),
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
}
