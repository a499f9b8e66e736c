//! The axes of a sweep and the grid they span.
//!
//! An axis is a scenario key (any `--set` path: `N`, `A`, `eps`,
//! `intruder[0].M`) with a list of values, written `KEY=START:STOP:STEP`
//! (inclusive, `STEP > 0`) or `KEY=V1,V2,...`, on the command line
//! (`--grid`) or in a scenario's `[sweep]` table (`grid = ["N=20:60:20"]`).
//! Values are kept as TOML value text, exactly as `--set` will set them.
//! The grid is the cartesian product of the axes, the first axis varying
//! slowest.

use super::SweepError;
use crate::run::output::number;
use crate::text::clip;
use serde::{Deserialize, Serialize};

/// Values per axis, at most (a typo such as `N=1:1e9:1` is refused early).
pub const MAX_VALUES: usize = 100_000;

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
}

/// One swept key and its values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Axis {
    /// The scenario key, as `--set` takes it.
    pub key: String,
    /// The values, as TOML value text (`40`, `1.5`, `"f64"`), in order.
    pub values: Vec<String>,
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
            list(values)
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

    /// The values as numbers, if every one is a number.
    pub fn numbers(&self) -> Option<Vec<f64>> {
        self.values.iter().map(|v| v.parse().ok()).collect()
    }

    /// Value `i` as written in tables: strings without their quotes.
    pub fn label(&self, i: usize) -> String {
        let v = self.values.get(i).map_or("", String::as_str);
        match v.strip_prefix('"').and_then(|v| v.strip_suffix('"')) {
            Some(inner) => inner.to_owned(),
            None => v.to_owned(),
        }
    }
}

/// `START:STOP:STEP`, inclusive: integers if all three are integers, else
/// numbers rounded to 12 significant digits (so `0.1:0.5:0.1` gives
/// `0.3`, not `0.30000000000000004`).
fn range(text: &str) -> Result<Vec<String>, ValuesError> {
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
        return Ok((0..n).map(|i| (a + i * s).to_string()).collect());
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
            let v: f64 = format!("{v:.11e}").parse().unwrap_or(v);
            let t = number(v);
            // Keep floats floats in TOML (`2.0`, not `2`, for a float axis).
            if t.contains(['.', 'e', 'n', 'i']) {
                t
            } else {
                format!("{t}.0")
            }
        })
        .collect())
}

/// `V1,V2,...`: each a TOML value, or a bare word taken as a string (as
/// `--set` does).
fn list(text: &str) -> Result<Vec<String>, ValuesError> {
    let values: Vec<String> = text.split(',').map(|v| v.trim().to_owned()).collect();
    if values.iter().any(String::is_empty) {
        return Err(ValuesError::Empty(clip(text)));
    }
    Ok(values)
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
    pub fn indices(&self, p: usize) -> Vec<usize> {
        let mut rest = p;
        let mut out = vec![0; self.axes.len()];
        for (slot, a) in out.iter_mut().zip(&self.axes).rev() {
            let n = a.values.len().max(1);
            *slot = rest % n;
            rest /= n;
        }
        out
    }

    /// The `KEY=VALUE` overrides of point `p`.
    pub fn overrides(&self, p: usize) -> Vec<String> {
        self.indices(p)
            .into_iter()
            .zip(&self.axes)
            .map(|(i, a)| format!("{}={}", a.key, a.values[i]))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_and_float_ranges() {
        assert_eq!(
            Axis::parse("N=40:100:20").unwrap().values,
            ["40", "60", "80", "100"]
        );
        assert_eq!(
            Axis::parse("eps=0.1:0.5:0.1").unwrap().values,
            ["0.1", "0.2", "0.3", "0.4", "0.5"]
        );
        assert_eq!(
            Axis::parse("A=1:2:0.5").unwrap().values,
            ["1.0", "1.5", "2.0"]
        );
        assert!(Axis::parse("N=40:10:5").is_err());
        assert!(Axis::parse("N=1:10:0").is_err());
        assert!(Axis::parse("N=1:1000000000:1").is_err());
    }

    #[test]
    fn lists_and_paths() {
        let a = Axis::parse("intruder[0].M=1,2.5, 4").unwrap();
        assert_eq!(a.key, "intruder[0].M");
        assert_eq!(a.values, ["1", "2.5", "4"]);
        assert_eq!(a.numbers(), Some(vec![1.0, 2.5, 4.0]));
        assert!(Axis::parse("A=1,,2").is_err());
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
        assert_eq!(g.overrides(2), ["N=1", "A=9"]);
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
