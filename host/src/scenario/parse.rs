//! Scenario text → [`toml::Table`] → validated [`Scenario`]: unknown and
//! missing keys, value types, ranges, then the kernel's own checks, every
//! problem a [`ScenarioError`] naming the key.

use super::keys::{INTRUDER_KEYS, KEYS, KeyDefault, KeyDoc};
use super::{
    Frequency, Intruder, MAX_BEADS, MAX_INTRUDERS, RunSettings, ScalarKind, Scenario,
    ScenarioError, WorldKind,
};
use crate::text::short;
use crate::units::UnitSystem;
use serde::Deserialize;
use swirl_kernel::params::contact_time;
use swirl_kernel::scenes;
use swirl_kernel::{Stiffness, TimeStep};
use toml::{Table, Value};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Option<String>,
    description: Option<String>,
    #[serde(rename = "N")]
    n: u64,
    d: f64,
    m: f64,
    #[serde(rename = "R")]
    plate_radius: f64,
    #[serde(rename = "A")]
    amplitude: f64,
    f: Option<f64>,
    w: Option<f64>,
    eps: Option<f64>,
    mu_k: Option<f64>,
    mu_c: Option<f64>,
    mu_b: Option<f64>,
    k: Option<f64>,
    max_overlap: Option<f64>,
    dt: Option<f64>,
    steps_per_contact: Option<f64>,
    periods: Option<f64>,
    sample_every: Option<f64>,
    average_from: Option<f64>,
    seed: Option<u64>,
    scalar: Option<ScalarKind>,
    world: Option<WorldKind>,
    units: Option<UnitSystem>,
    #[serde(default)]
    intruder: Vec<Table>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawIntruder {
    #[serde(rename = "D")]
    radius: f64,
    #[serde(rename = "M")]
    mass: f64,
    r0: f64,
    angle_deg: Option<f64>,
}

/// Parses scenario text into a table; a syntax error gives its line and
/// column.
pub fn parse_table(text: &str) -> Result<Table, ScenarioError> {
    text.parse::<Table>().map_err(|e| {
        let place = e.span().map(|s| {
            let before = text.get(..s.start).unwrap_or(text);
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            format!("line {line}, column {column}: ")
        });
        ScenarioError::general(format!(
            "{}{}",
            place.unwrap_or_default(),
            one_line(e.message())
        ))
    })
}

pub(super) fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// Rewrites serde's type names into words.
fn plain_types(message: &str) -> String {
    one_line(message)
        .replace("expected f64", "expected a number")
        .replace("expected u64", "expected a non-negative integer")
        .replace("expected usize", "expected a non-negative integer")
}

/// The key path toml's error names (`in `a.b``), if any.
fn toml_error_key(e: &toml::de::Error) -> Option<String> {
    e.to_string()
        .lines()
        .filter_map(|l| l.strip_prefix("in `")?.strip_suffix('`').map(str::to_owned))
        .next_back()
}

/// The name in `names` nearest to `word` (optimal string alignment
/// distance of the lowercase forms, strsim), if it is near: at most 2
/// edits and fewer than `word` has letters.
pub fn closest<'a>(word: &str, names: &[&'a str]) -> Option<&'a str> {
    let w = word.to_lowercase();
    names
        .iter()
        .map(|n| (strsim::osa_distance(&w, &n.to_lowercase()), *n))
        .filter(|&(d, _)| d <= 2 && d < w.chars().count())
        .min_by_key(|&(d, _)| d)
        .map(|(_, n)| n)
}

fn check_keys(table: &Table, known: &[KeyDoc], prefix: &str) -> Result<(), ScenarioError> {
    for k in table.keys() {
        if !known.iter().any(|d| d.key == k) {
            let names: Vec<&str> = known.iter().map(|d| d.key).collect();
            let hint = match closest(k, &names) {
                Some(near) => format!("did you mean `{prefix}{near}`?"),
                None => format!("known keys: {}", names.join(", ")),
            };
            return Err(ScenarioError::at(
                format!("{prefix}{k}"),
                format!("unknown key ({hint})"),
            ));
        }
    }
    for doc in known.iter().filter(|d| d.default == KeyDefault::Required) {
        if !table.contains_key(doc.key) {
            return Err(ScenarioError::at(
                format!("{prefix}{}", doc.key),
                format!("missing ({})", doc.meaning),
            ));
        }
    }
    Ok(())
}

fn finite(key: &str, v: f64) -> Result<f64, ScenarioError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ScenarioError::at(
            key,
            format!("{v} is not a finite number"),
        ))
    }
}

fn positive(key: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(key, v)? > 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::at(
            key,
            format!("{} must be positive", short(v)),
        ))
    }
}

fn non_negative(key: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(key, v)? >= 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::at(
            key,
            format!("{} must not be negative", short(v)),
        ))
    }
}

fn one_of<T>(
    a: (&str, Option<f64>),
    b: (&str, Option<f64>),
    wrap_a: fn(f64) -> T,
    wrap_b: fn(f64) -> T,
    default: Option<T>,
) -> Result<T, ScenarioError> {
    match (a.1, b.1) {
        (Some(_), Some(_)) => Err(ScenarioError::at(
            b.0,
            format!("give either `{}` or `{}`, not both", a.0, b.0),
        )),
        (Some(x), None) => Ok(wrap_a(positive(a.0, x)?)),
        (None, Some(x)) => Ok(wrap_b(positive(b.0, x)?)),
        (None, None) => default
            .ok_or_else(|| ScenarioError::at(a.0, format!("missing: give `{}` or `{}`", a.0, b.0))),
    }
}

/// Unknown and missing keys, at the top level and in each
/// `[[intruder]]` table.
fn check_layout(table: &Table) -> Result<(), ScenarioError> {
    check_keys(table, KEYS, "")?;
    let Some(v) = table.get("intruder") else {
        return Ok(());
    };
    let Value::Array(items) = v else {
        return Err(ScenarioError::at(
            "intruder",
            "must be an array of tables ([[intruder]])",
        ));
    };
    if items.len() > MAX_INTRUDERS {
        return Err(ScenarioError::at(
            "intruder",
            format!(
                "{} [[intruder]] tables exceed the most a scenario may hold ({MAX_INTRUDERS})",
                items.len()
            ),
        ));
    }
    for (i, item) in items.iter().enumerate() {
        let Value::Table(t) = item else {
            return Err(ScenarioError::at(
                format!("intruder[{i}]"),
                "must be a table with keys D, M, r0, angle_deg",
            ));
        };
        check_keys(t, INTRUDER_KEYS, &format!("intruder[{i}]."))?;
    }
    Ok(())
}

/// Intruder `i` of the scenario, its values in range.
fn intruder(i: usize, t: Table) -> Result<Intruder, ScenarioError> {
    let at = |k: &str| format!("intruder[{i}].{k}");
    let r = RawIntruder::deserialize(t).map_err(|e| {
        let k = toml_error_key(&e).unwrap_or_default();
        ScenarioError::at(at(&k), plain_types(e.message()))
    })?;
    Ok(Intruder {
        radius: positive(&at("D"), r.radius)?,
        mass: positive(&at("M"), r.mass)?,
        r0: non_negative(&at("r0"), r.r0)?,
        angle_deg: finite(
            &at("angle_deg"),
            r.angle_deg.unwrap_or(Intruder::DEFAULT_ANGLE_DEG),
        )?,
    })
}

impl Scenario {
    /// Parses and validates scenario text.
    pub fn from_toml_str(text: &str) -> Result<Self, ScenarioError> {
        Self::from_table(parse_table(text)?)
    }

    /// Validates a scenario table (after any overrides). Checks, in order:
    /// unknown and missing keys, value types, value ranges, then the
    /// kernel's own validation ([`Params::validate`]) with its error mapped
    /// to the key.
    pub fn from_table(table: Table) -> Result<Self, ScenarioError> {
        check_layout(&table)?;
        let raw = Raw::deserialize(table).map_err(|e| match toml_error_key(&e) {
            Some(k) => ScenarioError::at(k, plain_types(e.message())),
            None => ScenarioError::general(plain_types(e.message())),
        })?;
        let intruders = raw
            .intruder
            .into_iter()
            .enumerate()
            .map(|(i, t)| intruder(i, t))
            .collect::<Result<Vec<_>, _>>()?;
        let n_beads = usize::try_from(raw.n).unwrap_or(usize::MAX);
        if n_beads == 0 {
            return Err(ScenarioError::at("N", "must be at least 1"));
        }
        let total = n_beads.saturating_add(intruders.len());
        if total > MAX_BEADS {
            return Err(ScenarioError::at(
                "N",
                format!("{total} beads with the intruders exceed the largest world ({MAX_BEADS})"),
            ));
        }
        let s = Scenario {
            name: raw.name,
            description: raw.description,
            n_beads,
            bead_radius: positive("d", raw.d)?,
            bead_mass: positive("m", raw.m)?,
            plate_radius: positive("R", raw.plate_radius)?,
            amplitude: positive("A", raw.amplitude)?,
            frequency: one_of(
                ("f", raw.f),
                ("w", raw.w),
                Frequency::Hz,
                Frequency::Angular,
                None,
            )?,
            eps: finite("eps", raw.eps.unwrap_or(scenes::EPS))?,
            mu_k: non_negative("mu_k", raw.mu_k.unwrap_or(scenes::MU_K))?,
            mu_c: non_negative("mu_c", raw.mu_c.unwrap_or(scenes::MU_C))?,
            mu_b: non_negative("mu_b", raw.mu_b.unwrap_or(scenes::MU_B))?,
            stiffness: one_of(
                ("k", raw.k),
                ("max_overlap", raw.max_overlap),
                Stiffness::Direct,
                Stiffness::MaxOverlap,
                Some(scenes::STIFFNESS),
            )?,
            time_step: one_of(
                ("dt", raw.dt),
                ("steps_per_contact", raw.steps_per_contact),
                TimeStep::Direct,
                TimeStep::PerContact,
                Some(scenes::TIME_STEP),
            )?,
            intruders,
            run: RunSettings {
                periods: positive(
                    "periods",
                    raw.periods.unwrap_or(RunSettings::DEFAULT.periods),
                )?,
                sample_every: positive(
                    "sample_every",
                    raw.sample_every
                        .unwrap_or(RunSettings::DEFAULT.sample_every),
                )?,
                average_from: raw
                    .average_from
                    .map(|t| non_negative("average_from", t))
                    .transpose()?,
                seed: raw.seed.unwrap_or(RunSettings::DEFAULT.seed),
                scalar: raw.scalar.unwrap_or(RunSettings::DEFAULT.scalar),
                world: raw.world.unwrap_or(RunSettings::DEFAULT.world),
            },
            units: raw.units.unwrap_or_default(),
        };
        s.check()?;
        Ok(s)
    }

    /// Cross-key checks: the kernel's validation, intruders inside the
    /// plate and resolvable, `average_from` before the end.
    fn check(&self) -> Result<(), ScenarioError> {
        let r = self.resolved()?;
        for (i, b) in self.intruders.iter().enumerate() {
            if b.r0 + b.radius > self.plate_radius {
                return Err(ScenarioError::at(
                    format!("intruder[{i}].r0"),
                    format!(
                        "r0 + D = {} exceeds the plate radius R = {}",
                        short(b.r0 + b.radius),
                        short(self.plate_radius)
                    ),
                ));
            }
            let light = b.mass.min(self.bead_mass);
            let limit = contact_time(0.5 * light, r.stiffness, self.eps) / 10.0;
            if r.dt > limit {
                return Err(ScenarioError::at(
                    format!("intruder[{i}].M"),
                    format!(
                        "M = {} is so light that dt = {} exceeds a tenth of its contact time ({}); raise M or lower the time step",
                        short(b.mass),
                        short(r.dt),
                        short(limit)
                    ),
                ));
            }
        }
        let end = self.duration();
        if let Some(t) = self.run.average_from.filter(|&t| t >= end) {
            return Err(ScenarioError::at(
                "average_from",
                format!(
                    "{} is not before the end of the run ({})",
                    short(t),
                    short(end)
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const BASE: &str = "N = 30\nd = 0.3\nm = 0.39\nR = 6.9\nA = 1.8\nf = 1.2\n";

    fn err(text: &str) -> ScenarioError {
        Scenario::from_toml_str(text).unwrap_err()
    }

    #[test]
    fn defaults_fill_in() {
        let s = Scenario::from_toml_str(BASE).unwrap();
        assert_eq!(s.eps, 0.96);
        assert_eq!(s.stiffness, Stiffness::MaxOverlap(0.01));
        assert_eq!(s.time_step, TimeStep::PerContact(50.0));
        assert_eq!(s.run.scalar, ScalarKind::F32);
        assert_eq!(s.params().omega, 2.0 * PI * 1.2);
    }

    #[test]
    fn errors_name_the_key() {
        let cases = [
            (format!("{BASE}foo = 1\n"), "foo"),
            (BASE.replace("N = 30\n", ""), "N"),
            (BASE.replace("0.39", "\"heavy\""), "m"),
            (BASE.replace("N = 30", "N = -3"), "N"),
            (BASE.replace("R = 6.9", "R = nan"), "R"),
            (format!("{BASE}eps = 1.5\n"), "eps"),
            (format!("{BASE}w = 7.54\n"), "w"),
            (BASE.replace("f = 1.2\n", ""), "f"),
            (
                format!("{BASE}[[intruder]]\nD = 0.6\nM = -1\nr0 = 0\n"),
                "intruder[0].M",
            ),
            (
                format!("{BASE}[[intruder]]\nD = 0.6\nM = 1\nr0 = 6.5\n"),
                "intruder[0].r0",
            ),
            (
                format!("{BASE}[[intruder]]\nD = 0.6\nM = 1\nr0 = 0\nx = 1\n"),
                "intruder[0].x",
            ),
            (
                format!("{BASE}[[intruder]]\nD = 0.6\nM = 1\nr0 = true\n"),
                "intruder[0].r0",
            ),
            (
                format!("{BASE}steps_per_contact = 5\n"),
                "steps_per_contact",
            ),
            (format!("{BASE}mu_k = 1e8\n"), "mu_k"),
            (format!("{BASE}mu_b = -1\n"), "mu_b"),
            (format!("{BASE}mu_b = 1e6\n"), "mu_b"),
            (format!("{BASE}scalar = \"f16\"\n"), "scalar"),
            (format!("{BASE}average_from = 1e6\n"), "average_from"),
        ];
        for (text, key) in cases {
            let e = err(&text);
            assert_eq!(e.key.as_deref(), Some(key), "{text}: {e}");
            assert!(!e.to_string().contains('\n'), "{e}");
        }
    }

    #[test]
    fn unknown_keys_suggest_the_nearest() {
        let e = err(&format!("{BASE}mu_C = 0.5\n"));
        assert!(e.message.contains("did you mean `mu_c`?"), "{e}");
        let e = err(&format!("{BASE}espilon = 0.5\n"));
        assert!(e.message.contains("known keys: name,"), "{e}");
        let e = err(&format!("{BASE}[[intruder]]\nD = 0.6\nM = 1\nro = 0\n"));
        assert!(e.message.contains("did you mean `intruder[0].r0`?"), "{e}");
        assert_eq!(closest("sead", &["seed", "scalar"]), Some("seed"));
        assert_eq!(closest("x", &["N", "d"]), None);
    }

    #[test]
    fn syntax_error_gives_the_line() {
        let e = err("N = 3\nd = = 0.3\n");
        assert!(e.to_string().contains("line 2"), "{e}");
        assert!(!e.to_string().contains('\n'));
    }
}
