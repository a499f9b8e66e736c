//! The axes of a sweep and the grid they span.
//!
//! An axis is a scenario key (any `--set` path: `N`, `A`, `eps`,
//! `intruder[0].M`) with a list of values, written `KEY=START:STOP:STEP`
//! (inclusive, `STEP > 0`) or `KEY=V1,V2,...`, on the command line
//! (`--grid`) or in a scenario's `[sweep]` table (`grid = ["N=20:60:20"]`).
//! Values are read once, as `--set` reads them, into typed
//! [`Setting`]s, which the grid's points apply to the scenario table as
//! [`Override`]s; they are TOML text again only in files (the shard
//! files' definition, `sweep.toml`), in [`Setting::toml_text`] form. The
//! grid is the cartesian product of the axes, the first axis varying
//! slowest.

use super::SweepError;
use crate::scenario::{Override, ScenarioError, Setting};
use crate::text::clip;
use serde::{Deserialize, Serialize};

/// Values per axis, at most (a typo such as `N=1:1e9:1` is refused early).
pub(crate) const MAX_VALUES: usize = 100_000;

/// An axis spec that cannot be read (bad input).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AxisError {
    /// No `=`.
    #[error("--grid `{0}`: expected KEY=START:STOP:STEP or KEY=V1,V2,...")]
    Spec(String),
    /// Nothing before the `=`.
    #[error("--grid `{0}`: the key is empty")]
    EmptyKey(String),
    /// The values of `key` cannot be read.
    #[error("--grid {key}: {why}")]
    Values {
        /// The key, clipped.
        key: String,
        /// What is wrong with its values.
        why: ValuesError,
    },
}

/// Why an axis's values cannot be read; `shown` is the values' text,
/// clipped.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValuesError {
    /// A range of other than three parts.
    #[error("`{0}`: a range is START:STOP:STEP")]
    NotRange(String),
    /// `STEP <= 0` or `STOP < START`.
    #[error("`{0}`: needs STEP > 0 and STOP >= START")]
    Order(String),
    /// More than [`MAX_VALUES`] integers.
    #[error("`{shown}` has {n} values, more than {MAX_VALUES}")]
    TooManyIntegers {
        /// The range.
        shown: String,
        /// Its values.
        n: i64,
    },
    /// More than [`MAX_VALUES`] numbers.
    #[error("`{shown}` has {n} values, more than {MAX_VALUES}")]
    TooMany {
        /// The range.
        shown: String,
        /// Its values.
        n: f64,
    },
    /// A bound or step that is no finite number.
    #[error("`{value}` in `{shown}` is not a number")]
    NotNumber {
        /// The part, clipped.
        value: String,
        /// The range.
        shown: String,
    },
    /// `V1,,V3`.
    #[error("`{0}`: an empty value")]
    Empty(String),
    /// A value that is no setting (`[1`, `[]`).
    #[error("{0}")]
    Value(ScenarioError),
}

/// One swept key and its values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The scenario key, as `--set` takes it.
    pub key: String,
    /// The values, in order; in files, their TOML value text
    /// ([`Setting::toml_text`]: `40`, `1.5`, `f64`).
    #[serde(with = "settings_as_text")]
    pub values: Vec<Setting>,
}

/// [`Setting`]s in files as their TOML value text.
mod settings_as_text {
    use crate::scenario::Setting;
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(v: &[Setting], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(Setting::toml_text))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Setting>, D::Error> {
        let texts: Vec<String> = Vec::deserialize(d)?;
        texts
            .iter()
            .map(|t| Setting::parse("grid", t).map_err(D::Error::custom))
            .collect()
    }
}

impl Axis {
    /// Parses `KEY=START:STOP:STEP` or `KEY=V1,V2,...`.
    pub fn parse(spec: &str) -> Result<Self, SweepError> {
        Ok(Self::parse_spec(spec)?)
    }

    fn parse_spec(spec: &str) -> Result<Self, AxisError> {
        let (key, values) = spec
            .split_once('=')
            .ok_or_else(|| AxisError::Spec(clip(spec)))?;
        let key = key.trim();
        if key.is_empty() {
            return Err(AxisError::EmptyKey(clip(spec)));
        }
        let values = values.trim();
        let values = if values.contains(':') {
            range(values)
        } else {
            list(key, values)
        }
        .map_err(|why| AxisError::Values {
            key: clip(key),
            why,
        })?;
        Ok(Self {
            key: key.to_owned(),
            values,
        })
    }

    /// An axis of `key` over `texts`, each read as `--set` reads a value.
    pub fn of_texts(key: &str, texts: &[String]) -> Result<Self, SweepError> {
        let values = texts
            .iter()
            .map(|t| Setting::parse(key, t).map_err(ValuesError::Value))
            .collect::<Result<_, _>>()
            .map_err(|why| AxisError::Values {
                key: clip(key),
                why,
            })?;
        Ok(Self {
            key: key.to_owned(),
            values,
        })
    }

    /// The values as numbers, if every one is a number.
    pub(crate) fn numbers(&self) -> Option<Vec<f64>> {
        self.values
            .iter()
            .map(|v| match v {
                Setting::Int(n) => Some(*n as f64),
                Setting::Float(x) => Some(*x),
                _ => None,
            })
            .collect()
    }

    /// Value `i` as written in tables: words without quotes, numbers in
    /// their TOML form.
    pub(crate) fn label(&self, i: usize) -> String {
        match self.values.get(i) {
            Some(Setting::Text(s)) => s.clone(),
            Some(v) => v.toml_text(),
            None => String::new(),
        }
    }
}

/// `START:STOP:STEP`, inclusive: integers if all three are integers, else
/// numbers rounded to 12 significant digits (so `0.1:0.5:0.1` gives
/// `0.3`, not `0.30000000000000004`).
fn range(text: &str) -> Result<Vec<Setting>, ValuesError> {
    let shown = clip(text);
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [a, b, s] = parts[..] else {
        return Err(ValuesError::NotRange(shown));
    };
    if let (Ok(a), Ok(b), Ok(s)) = (a.parse::<i64>(), b.parse::<i64>(), s.parse::<i64>()) {
        if s <= 0 || b < a {
            return Err(ValuesError::Order(shown));
        }
        let n = (b - a) / s + 1;
        if n as u128 > MAX_VALUES as u128 {
            return Err(ValuesError::TooManyIntegers { shown, n });
        }
        return Ok((0..n).map(|i| Setting::Int(a + i * s)).collect());
    }
    let num = |x: &str| {
        x.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| ValuesError::NotNumber {
                value: clip(x),
                shown: shown.clone(),
            })
    };
    let (a, b, s) = (num(a)?, num(b)?, num(s)?);
    if s <= 0.0 || b < a {
        return Err(ValuesError::Order(shown));
    }
    // The last value may fall a rounding error short of STOP.
    let n = ((b - a) / s * (1.0 + 1e-12) + 1e-9).floor() + 1.0;
    if n > MAX_VALUES as f64 {
        return Err(ValuesError::TooMany { shown, n });
    }
    Ok((0..n as usize)
        .map(|i| {
            let v = a + i as f64 * s;
            Setting::Float(format!("{v:.11e}").parse().unwrap_or(v))
        })
        .collect())
}

/// `V1,V2,...` of `key`: each a TOML value, or a bare word taken as a
/// string (as `--set` does).
fn list(key: &str, text: &str) -> Result<Vec<Setting>, ValuesError> {
    let values: Vec<&str> = text.split(',').map(str::trim).collect();
    if values.iter().any(|v| v.is_empty()) {
        return Err(ValuesError::Empty(clip(text)));
    }
    values
        .iter()
        .map(|v| Setting::parse(key, v).map_err(ValuesError::Value))
        .collect()
}

/// The axes of a sweep and the number of seeds per grid point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Axes, first varying slowest.
    pub axes: Vec<Axis>,
}

impl Grid {
    /// A grid of `axes`; a key may appear once.
    pub fn new(axes: Vec<Axis>) -> Result<Self, SweepError> {
        for (i, a) in axes.iter().enumerate() {
            if axes[..i].iter().any(|b| b.key == a.key) {
                return Err(SweepError::AxisTwice(clip(&a.key)));
            }
        }
        let mut total: usize = 1;
        for a in &axes {
            total = total
                .checked_mul(a.values.len())
                .filter(|t| *t <= MAX_VALUES)
                .ok_or(SweepError::TooManyPoints { limit: MAX_VALUES })?;
        }
        Ok(Self { axes })
    }

    /// Points of the grid (1 without axes).
    pub fn len(&self) -> usize {
        self.axes.iter().map(|a| a.values.len()).product()
    }

    /// Whether the grid has no points (an axis without values).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The value index on each axis of point `p` (last axis fastest).
    pub(crate) fn indices(&self, p: usize) -> Vec<usize> {
        let mut rest = p;
        let mut out = vec![0; self.axes.len()];
        for (slot, a) in out.iter_mut().zip(&self.axes).rev() {
            let n = a.values.len().max(1);
            *slot = rest % n;
            rest /= n;
        }
        out
    }

    /// The overrides of point `p`, one per axis.
    pub(crate) fn overrides(&self, p: usize) -> Vec<Override> {
        self.indices(p)
            .into_iter()
            .zip(&self.axes)
            .map(|(i, a)| Override {
                key: a.key.clone(),
                value: a.values[i].clone(),
            })
            .collect()
    }

    /// Point `p` for messages: `KEY=VALUE` per axis, values in their
    /// TOML form.
    pub(crate) fn labels(&self, p: usize) -> Vec<String> {
        self.indices(p)
            .into_iter()
            .zip(&self.axes)
            .map(|(i, a)| format!("{}={}", a.key, a.values[i].toml_text()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_and_float_ranges() {
        let texts = |spec: &str| -> Vec<String> {
            let a = Axis::parse(spec).unwrap();
            (0..a.values.len()).map(|i| a.label(i)).collect()
        };
        assert_eq!(texts("N=40:100:20"), ["40", "60", "80", "100"]);
        assert_eq!(
            Axis::parse("N=40:60:20").unwrap().values,
            [Setting::Int(40), Setting::Int(60)]
        );
        assert_eq!(
            texts("eps=0.1:0.5:0.1"),
            ["0.1", "0.2", "0.3", "0.4", "0.5"]
        );
        assert_eq!(
            Axis::parse("eps=0.1:0.3:0.1").unwrap().values[2],
            Setting::Float(0.3)
        );
        assert_eq!(texts("A=1:2:0.5"), ["1.0", "1.5", "2.0"]);
        assert!(Axis::parse("N=40:10:5").is_err());
        assert!(Axis::parse("N=1:10:0").is_err());
        assert!(Axis::parse("N=1:1000000000:1").is_err());
    }

    #[test]
    fn lists_and_paths() {
        let a = Axis::parse("intruder[0].M=1,2.5, 4").unwrap();
        assert_eq!(a.key, "intruder[0].M");
        assert_eq!(
            a.values,
            [Setting::Int(1), Setting::Float(2.5), Setting::Int(4)]
        );
        assert_eq!(a.numbers(), Some(vec![1.0, 2.5, 4.0]));
        let s = Axis::parse("scalar=f32,\"f64\"").unwrap();
        assert_eq!(
            s.values,
            [Setting::Text("f32".into()), Setting::Text("f64".into())]
        );
        assert_eq!((s.label(1), s.numbers()), ("f64".into(), None));
        assert!(Axis::parse("A=1,,2").is_err());
        assert!(Axis::parse("A=[1").is_err());
        assert!(Axis::parse("A").is_err());
    }

    #[test]
    fn points_first_axis_slowest() {
        let g = Grid::new(vec![
            Axis::parse("N=1,2").unwrap(),
            Axis::parse("A=7,8,9").unwrap(),
        ])
        .unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g.indices(4), [1, 1]);
        assert_eq!(g.labels(2), ["N=1", "A=9"]);
        assert_eq!(
            g.overrides(2),
            [Override::int("N", 1), Override::int("A", 9)]
        );
        assert!(
            Grid::new(vec![
                Axis::parse("N=1").unwrap(),
                Axis::parse("N=2").unwrap()
            ])
            .is_err()
        );
        assert_eq!(Grid::new(Vec::new()).unwrap().len(), 1);
    }
}
