//! `swirl run`'s arguments: the flags, where the scenario came from, and
//! the scenario table they make.

use crate::exit::CliError;
use crate::presets::unknown_preset;
use clap::Args;
use std::path::PathBuf;
use swirl_host::run::checkpoint::Checkpoint;
use swirl_host::run::dump::dump_steps;
use swirl_host::scenario::{Scenario, ScenarioError, apply_override, parse_table, read_file};
use toml::{Table, Value};

/// `swirl run (FILE | --preset NAME) [options]`.
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    /// Scenario TOML file (see docs/scenario.md).
    #[arg(conflicts_with = "preset")]
    pub file: Option<PathBuf>,
    /// Run a built-in scenario (list them: swirl presets).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Override a scenario key, TOML value syntax: --set eps=0.9 --set N=200
    /// --set 'intruder[0].M=2.0'. Repeatable; applied in order.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Kernel scalar type (the `scalar` key).
    #[arg(long, value_parser = ["f32", "f64", "fixed"])]
    pub scalar: Option<String>,
    /// Run length in drive periods (the `periods` key).
    #[arg(long, value_name = "P", allow_negative_numbers = true)]
    pub periods: Option<f64>,
    /// Placement seed (the `seed` key).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Sampling interval in drive periods (the `sample_every` key).
    #[arg(long, value_name = "PERIODS", allow_negative_numbers = true)]
    pub sample_every: Option<f64>,
    /// Start of the time means, in the scenario's time unit (the
    /// `average_from` key; default: half the run).
    #[arg(long, value_name = "T", allow_negative_numbers = true)]
    pub average_from: Option<f64>,
    /// Output directory [default: out/<preset or file stem>].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace a non-empty output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress bar and no closing report (errors still print).
    #[arg(long, short)]
    pub quiet: bool,
    /// Also write trajectory.xyz (extended XYZ: positions, radius,
    /// velocity; OVITO, ParaView) with a frame every P drive periods.
    #[arg(long, value_name = "P")]
    pub dump_every: Option<f64>,
    /// Also save the run's checkpoint (<out>/checkpoint.bin, atomically)
    /// every P drive periods, or every K steps written `Ksteps`; it is
    /// always saved at the end and on SIGINT/SIGTERM.
    #[arg(long, value_name = "P", value_parser = parse_interval)]
    pub checkpoint_every: Option<Interval>,
    /// Continue the run in DIR (or from its checkpoint file), bit for bit
    /// as if never stopped; with --periods, extend or continue it to that
    /// length.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["file", "preset", "set", "scalar", "seed", "sample_every", "average_from", "out", "dump_every", "ledger", "fields_every"])]
    pub resume: Option<PathBuf>,
    /// Start a new run directory from a bare checkpoint file (one saved by
    /// Python's `World.save`, or any run's checkpoint.bin): its scenario
    /// and state, bit for bit; timeseries.csv holds the samples from its
    /// state on. With --periods, run to that length.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["file", "preset", "set", "scalar", "seed", "sample_every", "average_from", "resume", "dump_every", "ledger"])]
    pub from_checkpoint: Option<PathBuf>,
    /// Also keep the energy ledger (docs/physics.md 4b) and write
    /// ledger.csv: per sample the work of the drive, the springs, the
    /// dashpots and the frictions, the kinetic and elastic energy, and the
    /// ledger's closing error with its bound (erg in CGS). The same steps
    /// to the bit, on the scenario's world (`threads` steps as `pairs`);
    /// fresh runs only.
    #[arg(long)]
    pub ledger: bool,
    /// Threads that step a `world = "threads"` run (the `world` key)
    /// [default: every core]. Any number gives the same bits.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Also write coarse-grained fields (docs/fields.md) to <out>/fields/:
    /// radial profiles about the plate centre and the CM, a map of the
    /// plate (CSV, PNG), time-averaged over the averaging window from a
    /// sample every P drive periods, or every K steps written `Ksteps`.
    /// Fresh runs only.
    #[arg(long, value_name = "P", value_parser = parse_interval)]
    pub fields_every: Option<Interval>,
    /// The fields' kernel width: the cutoff c of Lucy's kernel, in the
    /// scenario's length unit [default: 4 d, two bead diameters].
    #[arg(
        long,
        value_name = "C",
        requires = "fields_every",
        allow_negative_numbers = true
    )]
    pub fields_width: Option<f64>,
    /// Print the closing report as one JSON object (summary.json's fields,
    /// the directory, its files and the command that runs longer).
    #[arg(long)]
    pub json: bool,
}

/// A checkpoint or field-sample interval as given: drive periods, or steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interval {
    /// Every this many drive periods.
    Periods(f64),
    /// Every this many steps.
    Steps(u64),
}

impl Interval {
    /// In steps (at least 1) for drive period `period` and time step `dt`.
    pub fn steps(self, period: f64, dt: f64) -> u64 {
        match self {
            Interval::Periods(p) => dump_steps(p, period, dt),
            Interval::Steps(k) => k,
        }
    }
}

impl From<Interval> for swirl_host::fields::plan::Every {
    fn from(i: Interval) -> Self {
        match i {
            Interval::Periods(p) => Self::Periods(p),
            Interval::Steps(k) => Self::Steps(k),
        }
    }
}

/// An interval flag's value that is neither.
#[derive(Debug, thiserror::Error)]
pub(crate) enum IntervalError {
    /// `NNNsteps` with no positive whole number.
    #[error("`{0}`: give a positive whole number of steps, e.g. 5000steps")]
    Steps(String),
    /// No positive number of periods.
    #[error("`{0}`: give positive drive periods (0.5) or steps (5000steps)")]
    Periods(String),
}

/// `0.5` (periods) or `5000steps`: positive.
pub(crate) fn parse_interval(text: &str) -> Result<Interval, IntervalError> {
    let t = text.trim();
    if let Some(k) = t.strip_suffix("steps") {
        return match k.trim().parse::<u64>() {
            Ok(k) if k > 0 => Ok(Interval::Steps(k)),
            _ => Err(IntervalError::Steps(text.to_owned())),
        };
    }
    match t.parse::<f64>() {
        Ok(p) if p.is_finite() && p > 0.0 => Ok(Interval::Periods(p)),
        _ => Err(IntervalError::Periods(text.to_owned())),
    }
}

/// Where the scenario came from.
#[derive(Clone, Debug)]
pub(super) enum Origin {
    Preset(String),
    File(PathBuf),
}

impl Origin {
    /// Preset name or file stem: the default output directory's name.
    pub(super) fn label(&self) -> String {
        match self {
            Origin::Preset(n) => n.clone(),
            Origin::File(p) => p.file_stem().map_or_else(
                || "scenario".to_owned(),
                |s| s.to_string_lossy().into_owned(),
            ),
        }
    }

    /// The preset's name, or the file as given: `summary.json`'s `preset`
    /// and `file`.
    pub(super) fn preset_and_file(&self) -> (Option<String>, Option<String>) {
        match self {
            Origin::Preset(n) => (Some(n.clone()), None),
            Origin::File(p) => (None, Some(p.display().to_string())),
        }
    }
}

/// The scenario table of the arguments, overrides applied: `--set` in
/// order, then the dedicated flags.
pub(super) fn scenario_table(args: &RunArgs) -> Result<(Table, Origin), CliError> {
    let (mut table, origin) = match (&args.preset, &args.file) {
        (Some(name), _) => {
            let s = Scenario::preset(name).ok_or_else(|| unknown_preset(name))?;
            (parse_table(&s.to_toml())?, Origin::Preset(name.clone()))
        }
        (None, Some(path)) => {
            let text = read_file(path).map_err(|e| CliError::bad_input(e.to_string()))?;
            let table = parse_table(&text)
                .map_err(|e| CliError::bad_input(format!("{}: {e}", path.display())))?;
            if table.contains_key("sweep") {
                return Err(CliError::bad_input(format!(
                    "{p} has a [sweep] table: run the sweep with `swirl sweep {p}` (swirl run runs one scenario: remove [sweep] to run the base scenario alone)",
                    p = path.display()
                )));
            }
            (table, Origin::File(path.clone()))
        }
        (None, None) => {
            return Err(CliError::bad_input(
                "give a scenario FILE or --preset NAME (list them: swirl presets), or --resume DIR",
            ));
        }
    };
    for s in &args.set {
        apply_override(&mut table, s)?;
    }
    let mut put = |key: &str, v: Value| {
        table.insert(key.to_owned(), v);
    };
    if let Some(p) = args.periods {
        put("periods", Value::Float(p));
    }
    if let Some(p) = args.sample_every {
        put("sample_every", Value::Float(p));
    }
    if let Some(t) = args.average_from {
        put("average_from", Value::Float(t));
    }
    if let Some(s) = &args.scalar {
        put("scalar", Value::String(s.clone()));
    }
    if let Some(seed) = args.seed {
        let seed = i64::try_from(seed)
            .map_err(|_| ScenarioError::at("seed", format!("{seed} exceeds {}", i64::MAX)))?;
        put("seed", Value::Integer(seed));
    }
    Ok((table, origin))
}

/// Where a checkpointed run came from.
pub(super) fn resumed_origin(c: &Checkpoint) -> Origin {
    match (&c.preset, &c.file) {
        (Some(name), _) => Origin::Preset(name.clone()),
        (None, Some(file)) => Origin::File(PathBuf::from(file)),
        (None, None) => Origin::Preset(c.label.clone()),
    }
}

/// The scenario of a resumed run: the checkpoint's, run to `--periods` if
/// given.
pub(super) fn resumed_scenario(c: &Checkpoint, periods: Option<f64>) -> Result<Scenario, CliError> {
    let mut table = parse_table(&c.scenario)
        .map_err(|e| CliError::bad_input(format!("the checkpoint's scenario is invalid: {e}")))?;
    if let Some(p) = periods {
        table.insert("periods".to_owned(), Value::Float(p));
    }
    Ok(Scenario::from_table(table)?)
}
