//! Scenario files: a flat TOML table whose keys follow the paper's symbols
//! (`N`, `d`, `m`, `R`, `A`, `f` or `w`, `eps`, ...), plus run settings and
//! an array of `[[intruder]]` tables.
//!
//! Loading goes text → [`toml::Table`] → (optional `--set` overrides on the
//! table, [`apply_override`]) → [`Scenario`]. Every problem is a
//! [`ScenarioError`] that names the key. The keys and their defaults are
//! listed once, in [`KEYS`] and [`INTRUDER_KEYS`]; `docs/scenario.md` and the
//! README document the same list (a test checks that).

use serde::Deserialize;
use std::f64::consts::PI;
use std::fmt;
use swirl_kernel::params::contact_time;
use swirl_kernel::{Error, IntruderAt, Params, Resolved, Stiffness, TimeStep};
use toml::{Table, Value};

/// The largest world the host builds: `N` plus intruders may not exceed it.
pub const MAX_BEADS: usize = 8192;

/// One documented scenario key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyDoc {
    /// The key as written in TOML.
    pub key: &'static str,
    /// Default, or `"required"`, or `"-"` (optional, no default).
    pub default: &'static str,
    /// What it means, with units.
    pub meaning: &'static str,
}

const fn key(key: &'static str, default: &'static str, meaning: &'static str) -> KeyDoc {
    KeyDoc {
        key,
        default,
        meaning,
    }
}

/// The top-level scenario keys, in the order `to_toml` writes them.
pub const KEYS: &[KeyDoc] = &[
    key("name", "-", "label written to summary.json"),
    key("description", "-", "one-line description"),
    key("N", "required", "number of background beads"),
    key("d", "required", "background bead radius (length)"),
    key("m", "required", "background bead mass"),
    key("R", "required", "plate radius (length)"),
    key(
        "A",
        "required",
        "drive amplitude: radius of the plate centre's circle (length)",
    ),
    key(
        "f",
        "required: f or w",
        "drive frequency w/(2 pi) (1/time, Hz in CGS)",
    ),
    key(
        "w",
        "required: f or w",
        "drive angular frequency (rad/time)",
    ),
    key(
        "eps",
        "0.96",
        "normal restitution coefficient, bead-bead and bead-wall, in (0, 1]",
    ),
    key(
        "mu_k",
        "10000",
        "viscous wall friction coefficient (1/time): f = mu_k m |v_t|",
    ),
    key(
        "mu_c",
        "0.5",
        "Coulomb wall friction coefficient: f <= mu_c |F_n|",
    ),
    key(
        "k",
        "-",
        "normal contact stiffness (force/length); excludes max_overlap",
    ),
    key(
        "max_overlap",
        "0.01",
        "stiffness as the max overlap, fraction of d, of a bead hitting the wall at A w: k = m (A w / (max_overlap d))^2",
    ),
    key("dt", "-", "time step (time); excludes steps_per_contact"),
    key(
        "steps_per_contact",
        "50",
        "time step as steps per bead-bead contact duration t_c: dt = t_c / steps_per_contact",
    ),
    key("periods", "10", "run length in drive periods 2 pi / w"),
    key(
        "sample_every",
        "0.05",
        "sampling interval of timeseries.csv, in drive periods",
    ),
    key(
        "average_from",
        "half the run",
        "start of the time means in summary.json (time)",
    ),
    key(
        "seed",
        "1",
        "seed of the initial bead placement (0 ..= 2^63 - 1)",
    ),
    key(
        "scalar",
        "\"f32\"",
        "kernel scalar type: \"f32\", \"f64\" or \"fixed\" (I16F48)",
    ),
    key("intruder", "[]", "array of [[intruder]] tables, keys below"),
];

/// The keys of one `[[intruder]]` table.
pub const INTRUDER_KEYS: &[KeyDoc] = &[
    key("D", "required", "intruder radius (length)"),
    key("M", "required", "intruder mass"),
    key(
        "r0",
        "required",
        "initial distance of its centre from the plate centre (length)",
    ),
    key(
        "angle_deg",
        "0",
        "initial direction from the plate centre, degrees counter-clockwise from the drive direction at t = 0",
    ),
];

/// Keys that exclude each other: setting one with `--set` drops the other.
const ALTERNATIVES: [(&str, &str); 3] = [
    ("f", "w"),
    ("k", "max_overlap"),
    ("dt", "steps_per_contact"),
];

/// A scenario problem: the key (if one is to blame) and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The key as it would be given to `--set` (`eps`, `intruder[0].M`).
    pub key: Option<String>,
    /// What is wrong, one line.
    pub message: String,
}

impl ScenarioError {
    /// An error blamed on `key`.
    pub fn at(key: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            key: Some(key.into()),
            message: message.into(),
        }
    }

    fn general(message: impl Into<String>) -> Self {
        Self {
            key: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.key {
            Some(k) => write!(f, "scenario key `{k}`: {}", self.message),
            None => write!(f, "scenario: {}", self.message),
        }
    }
}

impl std::error::Error for ScenarioError {}

/// Kernel scalar type of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ScalarKind {
    /// `f32`.
    F32,
    /// `f64`.
    F64,
    /// Fixed point, `swirl_kernel::Fixed` (I16F48).
    Fixed,
}

impl ScalarKind {
    /// `"f32"`, `"f64"` or `"fixed"`.
    pub fn name(self) -> &'static str {
        match self {
            ScalarKind::F32 => "f32",
            ScalarKind::F64 => "f64",
            ScalarKind::Fixed => "fixed",
        }
    }
}

/// The drive frequency as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Frequency {
    /// `f` (cycles per time unit).
    Hz(f64),
    /// `w` (rad per time unit).
    Angular(f64),
}

impl Frequency {
    /// Angular frequency `w` (rad per time unit).
    pub fn omega(self) -> f64 {
        match self {
            Frequency::Hz(f) => 2.0 * PI * f,
            Frequency::Angular(w) => w,
        }
    }

    fn key(self) -> &'static str {
        match self {
            Frequency::Hz(_) => "f",
            Frequency::Angular(_) => "w",
        }
    }
}

/// An intruder as the scenario gives it (scenario units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intruder {
    /// Radius `D`.
    pub radius: f64,
    /// Mass `M`.
    pub mass: f64,
    /// Initial distance of its centre from the plate centre.
    pub r0: f64,
    /// Initial direction, degrees counter-clockwise from `+x` (the drive
    /// direction at `t = 0`).
    pub angle_deg: f64,
}

impl Intruder {
    /// The migration parameter `p = (1 + D/d) / (1 + M/m)` of the paper:
    /// `p < 1` migrates towards the CM, `p > 1` away from it.
    pub fn p(&self, d: f64, m: f64) -> f64 {
        (1.0 + self.radius / d) / (1.0 + self.mass / m)
    }
}

/// How long to run and what to record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSettings {
    /// Run length in drive periods (`> 0`).
    pub periods: f64,
    /// Sampling interval in drive periods (`> 0`).
    pub sample_every: f64,
    /// Start of the time means (time units, `>= 0`, before the end);
    /// `None`: half the run.
    pub average_from: Option<f64>,
    /// Placement seed (at most `i64::MAX`, the TOML integer range).
    pub seed: u64,
    /// Kernel scalar type.
    pub scalar: ScalarKind,
}

/// A validated scenario: the physics, the beads and the run settings, as
/// given (so that [`Scenario::to_toml`] round-trips exactly).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Label (`name` key), if given.
    pub name: Option<String>,
    /// One-line description, if given.
    pub description: Option<String>,
    /// Background beads `N` (`>= 1`).
    pub n_beads: usize,
    /// Background bead radius `d`.
    pub bead_radius: f64,
    /// Background bead mass `m`.
    pub bead_mass: f64,
    /// Plate radius `R`.
    pub plate_radius: f64,
    /// Drive amplitude `A`.
    pub amplitude: f64,
    /// Drive frequency, `f` or `w`.
    pub frequency: Frequency,
    /// Restitution coefficient.
    pub eps: f64,
    /// Viscous wall friction `mu_k` (1/time).
    pub mu_k: f64,
    /// Coulomb wall friction `mu_c`.
    pub mu_c: f64,
    /// `k` or `max_overlap`.
    pub stiffness: Stiffness,
    /// `dt` or `steps_per_contact`.
    pub time_step: TimeStep,
    /// Intruders, placed first (bead indices `0..intruders.len()`).
    pub intruders: Vec<Intruder>,
    /// Run settings.
    pub run: RunSettings,
}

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
    k: Option<f64>,
    max_overlap: Option<f64>,
    dt: Option<f64>,
    steps_per_contact: Option<f64>,
    periods: Option<f64>,
    sample_every: Option<f64>,
    average_from: Option<f64>,
    seed: Option<u64>,
    scalar: Option<ScalarKind>,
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

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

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
                    format!("`{text}` is not a TOML value: {}", one_line(e.message())),
                ))
            }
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
            let i = index
                .parse()
                .map_err(|_| ScenarioError::at(path, format!("`{index}` is not an index")))?;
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
        .ok_or_else(|| ScenarioError::at(path, format!("the scenario has no `{first}`")))?;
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
            .ok_or_else(|| ScenarioError::at(path, format!("no key `{k}` there"))),
        _ => Err(ScenarioError::at(path, "no such key to set")),
    }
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

fn check_keys(table: &Table, known: &[KeyDoc], prefix: &str) -> Result<(), ScenarioError> {
    for k in table.keys() {
        if !known.iter().any(|d| d.key == k) {
            let names: Vec<&str> = known.iter().map(|d| d.key).collect();
            return Err(ScenarioError::at(
                format!("{prefix}{k}"),
                format!("unknown key (known keys: {})", names.join(", ")),
            ));
        }
    }
    for doc in known.iter().filter(|d| d.default == "required") {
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
        Err(ScenarioError::at(key, format!("{v} must be positive")))
    }
}

fn non_negative(key: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(key, v)? >= 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::at(key, format!("{v} must not be negative")))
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
        check_keys(&table, KEYS, "")?;
        if let Some(v) = table.get("intruder") {
            let Value::Array(items) = v else {
                return Err(ScenarioError::at(
                    "intruder",
                    "must be an array of tables ([[intruder]])",
                ));
            };
            for (i, item) in items.iter().enumerate() {
                let Value::Table(t) = item else {
                    return Err(ScenarioError::at(
                        format!("intruder[{i}]"),
                        "must be a table with keys D, M, r0, angle_deg",
                    ));
                };
                check_keys(t, INTRUDER_KEYS, &format!("intruder[{i}]."))?;
            }
        }
        let raw = Raw::deserialize(table).map_err(|e| match toml_error_key(&e) {
            Some(k) => ScenarioError::at(k, plain_types(e.message())),
            None => ScenarioError::general(plain_types(e.message())),
        })?;
        let mut intruders = Vec::with_capacity(raw.intruder.len());
        for (i, t) in raw.intruder.into_iter().enumerate() {
            let at = |k: &str| format!("intruder[{i}].{k}");
            let r = RawIntruder::deserialize(t).map_err(|e| {
                let k = toml_error_key(&e).unwrap_or_default();
                ScenarioError::at(at(&k), plain_types(e.message()))
            })?;
            intruders.push(Intruder {
                radius: positive(&at("D"), r.radius)?,
                mass: positive(&at("M"), r.mass)?,
                r0: non_negative(&at("r0"), r.r0)?,
                angle_deg: finite(&at("angle_deg"), r.angle_deg.unwrap_or(0.0))?,
            });
        }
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
            eps: finite("eps", raw.eps.unwrap_or(0.96))?,
            mu_k: non_negative("mu_k", raw.mu_k.unwrap_or(1.0e4))?,
            mu_c: non_negative("mu_c", raw.mu_c.unwrap_or(0.5))?,
            stiffness: one_of(
                ("k", raw.k),
                ("max_overlap", raw.max_overlap),
                Stiffness::Direct,
                Stiffness::MaxOverlap,
                Some(Stiffness::MaxOverlap(0.01)),
            )?,
            time_step: one_of(
                ("dt", raw.dt),
                ("steps_per_contact", raw.steps_per_contact),
                TimeStep::Direct,
                TimeStep::PerContact,
                Some(TimeStep::PerContact(50.0)),
            )?,
            intruders,
            run: RunSettings {
                periods: positive("periods", raw.periods.unwrap_or(10.0))?,
                sample_every: positive("sample_every", raw.sample_every.unwrap_or(0.05))?,
                average_from: raw
                    .average_from
                    .map(|t| non_negative("average_from", t))
                    .transpose()?,
                seed: raw.seed.unwrap_or(1),
                scalar: raw.scalar.unwrap_or(ScalarKind::F32),
            },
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
                        b.r0 + b.radius,
                        self.plate_radius
                    ),
                ));
            }
            let light = b.mass.min(self.bead_mass);
            let limit = contact_time(0.5 * light, r.stiffness, self.eps) / 10.0;
            if r.dt > limit {
                return Err(ScenarioError::at(
                    format!("intruder[{i}].M"),
                    format!(
                        "M = {} is so light that dt = {:e} exceeds a tenth of its contact time ({limit:e}); raise M or lower the time step",
                        b.mass, r.dt
                    ),
                ));
            }
        }
        let end = self.duration();
        if let Some(t) = self.run.average_from.filter(|&t| t >= end) {
            return Err(ScenarioError::at(
                "average_from",
                format!("{t} is not before the end of the run ({end})"),
            ));
        }
        Ok(())
    }

    /// A built-in scenario by name (see [`crate::presets`]).
    pub fn preset(name: &str) -> Option<Self> {
        crate::presets::preset(name)
    }

    /// The kernel parameters.
    pub fn params(&self) -> Params {
        Params {
            bead_radius: self.bead_radius,
            bead_mass: self.bead_mass,
            plate_radius: self.plate_radius,
            amplitude: self.amplitude,
            omega: self.frequency.omega(),
            eps: self.eps,
            mu_k: self.mu_k,
            mu_c: self.mu_c,
            stiffness: self.stiffness,
            time_step: self.time_step,
        }
    }

    /// The kernel's validation of [`Scenario::params`], its error mapped
    /// to the scenario key.
    pub fn resolved(&self) -> Result<Resolved, ScenarioError> {
        self.params().validate().map_err(|e| self.kernel_error(e))
    }

    /// The intruders as the kernel's placement wants them (angle in rad).
    pub fn intruder_placements(&self) -> Vec<IntruderAt> {
        self.intruders
            .iter()
            .map(|b| IntruderAt {
                radius: b.radius,
                mass: b.mass,
                distance: b.r0,
                angle: b.angle_deg.to_radians(),
            })
            .collect()
    }

    /// Background beads plus intruders.
    pub fn total_beads(&self) -> usize {
        self.n_beads + self.intruders.len()
    }

    /// Drive period `2 pi / w` (time units).
    pub fn period(&self) -> f64 {
        2.0 * PI / self.frequency.omega()
    }

    /// Run length `periods * 2 pi / w` (time units).
    pub fn duration(&self) -> f64 {
        self.run.periods * self.period()
    }

    /// Start of the time means: `average_from`, or half the run.
    pub fn average_from(&self) -> f64 {
        self.run.average_from.unwrap_or(0.5 * self.duration())
    }

    /// Maps a kernel set-up error (from validation or placement) to the
    /// scenario key responsible.
    pub fn kernel_error(&self, e: Error) -> ScenarioError {
        let intruder = |bead: usize, k: &str| {
            if bead < self.intruders.len() {
                format!("intruder[{bead}].{k}")
            } else {
                "N".to_owned()
            }
        };
        let step_key = match self.time_step {
            TimeStep::Direct(_) => "dt",
            TimeStep::PerContact(_) => "steps_per_contact",
        };
        let key = match e {
            Error::NonFinite { name, .. }
            | Error::NonPositive { name, .. }
            | Error::Negative { name, .. } => match name {
                "w" => self.frequency.key().to_owned(),
                "overlap" => "max_overlap".to_owned(),
                "intruder_radius" => "intruder.D".to_owned(),
                "intruder_mass" => "intruder.M".to_owned(),
                "x" | "y" | "vx" | "vy" => "intruder.r0".to_owned(),
                other => other.to_owned(),
            },
            Error::RestitutionOutOfRange { .. } => "eps".to_owned(),
            Error::TimeStepTooLargeForContact { .. } => step_key.to_owned(),
            Error::TimeStepTooLargeForFriction { .. } => "mu_k".to_owned(),
            Error::CapacityExceeded { .. } | Error::BeadsDoNotFit { .. } => "N".to_owned(),
            Error::TooManySpecies { .. } => "intruder".to_owned(),
            Error::PlateTooLargeForScalar { .. } => "R".to_owned(),
            Error::OutsidePlate { bead } => intruder(bead, "r0"),
            Error::Overlap { j, .. } => intruder(j, "r0"),
            _ => return ScenarioError::general(e.to_string()),
        };
        ScenarioError::at(key, e.to_string())
    }

    /// The scenario as a complete, commented TOML document that
    /// [`Scenario::from_toml_str`] reads back to an equal scenario.
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        let mut line = |k: &str, v: Value| {
            let doc = KEYS
                .iter()
                .chain(INTRUDER_KEYS)
                .find(|d| d.key == k)
                .map_or("", |d| d.meaning);
            out.push_str(&format!("{:<24} # {doc}\n", format!("{k} = {v}")));
        };
        let float = Value::Float;
        if let Some(n) = &self.name {
            line("name", Value::String(n.clone()));
        }
        if let Some(d) = &self.description {
            line("description", Value::String(d.clone()));
        }
        line("N", Value::Integer(self.n_beads as i64));
        line("d", float(self.bead_radius));
        line("m", float(self.bead_mass));
        line("R", float(self.plate_radius));
        line("A", float(self.amplitude));
        match self.frequency {
            Frequency::Hz(f) => line("f", float(f)),
            Frequency::Angular(w) => line("w", float(w)),
        }
        line("eps", float(self.eps));
        line("mu_k", float(self.mu_k));
        line("mu_c", float(self.mu_c));
        match self.stiffness {
            Stiffness::Direct(k) => line("k", float(k)),
            Stiffness::MaxOverlap(x) => line("max_overlap", float(x)),
        }
        match self.time_step {
            TimeStep::Direct(dt) => line("dt", float(dt)),
            TimeStep::PerContact(n) => line("steps_per_contact", float(n)),
        }
        line("periods", float(self.run.periods));
        line("sample_every", float(self.run.sample_every));
        if let Some(t) = self.run.average_from {
            line("average_from", float(t));
        }
        line("seed", Value::Integer(self.run.seed as i64));
        line("scalar", Value::String(self.run.scalar.name().to_owned()));
        for b in &self.intruders {
            out.push('\n');
            let p = b.p(self.bead_radius, self.bead_mass);
            out.push_str(&format!(
                "[[intruder]] # p = (1 + D/d) / (1 + M/m) = {p:.3}\n"
            ));
            let mut item = |k: &str, v: f64| {
                let doc = INTRUDER_KEYS
                    .iter()
                    .find(|d| d.key == k)
                    .map_or("", |d| d.meaning);
                out.push_str(&format!("{:<24} # {doc}\n", format!("{k} = {}", float(v))));
            };
            item("D", b.radius);
            item("M", b.mass);
            item("r0", b.r0);
            item("angle_deg", b.angle_deg);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn syntax_error_gives_the_line() {
        let e = err("N = 3\nd = = 0.3\n");
        assert!(e.to_string().contains("line 2"), "{e}");
        assert!(!e.to_string().contains('\n'));
    }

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
