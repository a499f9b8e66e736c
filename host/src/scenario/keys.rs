//! The scenario keys, their defaults and meanings: listed once here;
//! `docs/scenario.md` and the README document the same list (a test
//! checks that). The default values are those of
//! [`swirl_kernel::scenes`] and [`RunSettings::DEFAULT`].

use super::{Intruder, RunSettings};
use core::fmt;
use swirl_kernel::scenes;

/// What a key takes when a scenario leaves it out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KeyDefault {
    /// Nothing: the key must be given.
    Required,
    /// Nothing: one of the named keys must be given.
    OneOf(&'static str),
    /// Nothing: optional, unset when left out.
    Unset,
    /// This number.
    Number(f64),
    /// This string value.
    Text(&'static str),
    /// What the words say (`half the run`, `[]`).
    Described(&'static str),
}

impl fmt::Display for KeyDefault {
    /// As the docs write it: `required`, `required: f or w`, `-`, the
    /// number, the string in quotes, or the words.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KeyDefault::Required => f.write_str("required"),
            KeyDefault::OneOf(keys) => write!(f, "required: {keys}"),
            KeyDefault::Unset => f.write_str("-"),
            KeyDefault::Number(x) => write!(f, "{x}"),
            KeyDefault::Text(s) => write!(f, "\"{s}\""),
            KeyDefault::Described(s) => f.write_str(s),
        }
    }
}

/// One documented scenario key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KeyDoc {
    /// The key as written in TOML.
    pub key: &'static str,
    /// Its default.
    pub default: KeyDefault,
    /// What it means, with units.
    pub meaning: &'static str,
}

const fn key(key: &'static str, default: KeyDefault, meaning: &'static str) -> KeyDoc {
    KeyDoc {
        key,
        default,
        meaning,
    }
}

use KeyDefault::{Described, Number, OneOf, Required, Text, Unset};

/// The top-level scenario keys, in the order `to_toml` writes them.
pub const KEYS: &[KeyDoc] = &[
    key("name", Unset, "label written to summary.json"),
    key("description", Unset, "one-line description"),
    key("N", Required, "number of background beads"),
    key("d", Required, "background bead radius (length)"),
    key("m", Required, "background bead mass"),
    key("R", Required, "plate radius (length)"),
    key(
        "A",
        Required,
        "drive amplitude: radius of the plate centre's circle (length)",
    ),
    key(
        "f",
        OneOf("f or w"),
        "drive frequency w/(2 pi) (1/time, Hz in CGS)",
    ),
    key("w", OneOf("f or w"), "drive angular frequency (rad/time)"),
    key(
        "eps",
        Number(scenes::EPS),
        "normal restitution coefficient, bead-bead and bead-wall, in (0, 1]",
    ),
    key(
        "mu_k",
        Number(scenes::MU_K),
        "viscous wall friction coefficient (1/time): f = mu_k m |v_t|",
    ),
    key(
        "mu_c",
        Number(scenes::MU_C),
        "Coulomb wall friction coefficient: f <= mu_c |F_n|",
    ),
    key(
        "mu_b",
        Number(scenes::MU_B),
        "bottom friction coefficient (1/time): drag -mu_b m (v - v_plate) on every bead",
    ),
    key(
        "k",
        Unset,
        "normal contact stiffness (force/length); excludes max_overlap",
    ),
    key(
        "max_overlap",
        Number(scenes::MAX_OVERLAP),
        "stiffness as the max overlap, fraction of d, of a bead hitting the wall at A w: k = m (A w / (max_overlap d))^2",
    ),
    key("dt", Unset, "time step (time); excludes steps_per_contact"),
    key(
        "steps_per_contact",
        Number(scenes::STEPS_PER_CONTACT),
        "time step as steps per bead-bead contact duration t_c: dt = t_c / steps_per_contact",
    ),
    key(
        "periods",
        Number(RunSettings::DEFAULT.periods),
        "run length in drive periods 2 pi / w",
    ),
    key(
        "sample_every",
        Number(RunSettings::DEFAULT.sample_every),
        "sampling interval of timeseries.csv, in drive periods",
    ),
    key(
        "average_from",
        Described("half the run"),
        "start of the time means in summary.json (time)",
    ),
    key(
        "seed",
        Number(RunSettings::DEFAULT.seed as f64),
        "seed of the initial bead placement (0 ..= 2^63 - 1)",
    ),
    key(
        "scalar",
        Text(RunSettings::DEFAULT.scalar.name()),
        "kernel scalar type: \"f32\", \"f64\" or \"fixed\" (I16F48)",
    ),
    key(
        "world",
        Text(RunSettings::DEFAULT.world.name()),
        "kernel world that steps the run: \"pairs\" (with a neighbour list, faster), \"plain\" (cell list only) or \"threads\" (the pair list on every core, for large N; --threads); same bits and checkpoints whichever",
    ),
    key(
        "units",
        Text("cgs"),
        "unit system the values are in, for labels and units files only: \"cgs\" (cm, g, s) or \"si\" (m, kg, s)",
    ),
    key(
        "intruder",
        Described("[]"),
        "array of [[intruder]] tables, keys below",
    ),
];

/// The keys of one `[[intruder]]` table.
pub const INTRUDER_KEYS: &[KeyDoc] = &[
    key("D", Required, "intruder radius (length)"),
    key("M", Required, "intruder mass"),
    key(
        "r0",
        Required,
        "initial distance of its centre from the plate centre (length)",
    ),
    key(
        "angle_deg",
        Number(Intruder::DEFAULT_ANGLE_DEG),
        "initial direction from the plate centre, degrees counter-clockwise from the drive direction at t = 0",
    ),
];

/// Keys that exclude each other: setting one with `--set` drops the other.
pub(super) const ALTERNATIVES: [(&str, &str); 3] = [
    ("f", "w"),
    ("k", "max_overlap"),
    ("dt", "steps_per_contact"),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// `docs/scenario.md`'s key tables show each key's default as
    /// rendered here (backticks aside).
    #[test]
    fn the_docs_show_these_defaults() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/scenario.md");
        let text = std::fs::read_to_string(path).unwrap();
        for k in KEYS.iter().chain(INTRUDER_KEYS) {
            let row = format!("| `{}` | ", k.key);
            let line = text.lines().find(|l| l.starts_with(&row)).unwrap();
            let cell = line[row.len()..].split(" | ").next().unwrap();
            assert_eq!(cell.replace('`', ""), k.default.to_string(), "{}", k.key);
        }
    }
}
