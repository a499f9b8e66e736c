//! The scenario keys, their defaults and meanings: listed once here;
//! `docs/scenario.md` and the README document the same list (a test
//! checks that).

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
        "mu_b",
        "0",
        "bottom friction coefficient (1/time): drag -mu_b m (v - v_plate) on every bead",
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
pub(super) const ALTERNATIVES: [(&str, &str); 3] = [
    ("f", "w"),
    ("k", "max_overlap"),
    ("dt", "steps_per_contact"),
];
