//! The `swirl` subcommands' arguments and bodies, exit codes and one-line
//! errors. The subcommand list itself lives in `main.rs`.
//!
//! Exit codes: 0 success, 1 runtime failure (a step error, an output that
//! could not be written), 2 bad input (arguments, scenario, output path).

use crate::checkpoint::{self, Checkpoint};
use crate::output::{self, Staging, Summary};
use crate::presets::PRESETS;
use crate::progress::Progress;
use crate::run::{Plan, run as run_plan};
use crate::scenario::{Scenario, ScenarioError, apply_override, parse_table};
use crate::world::build;
use clap::Args;
use clap::error::ErrorKind;
use std::fmt::Write as _;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use toml::{Table, Value};

/// Exit code of bad input.
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code of a runtime failure.
pub const EXIT_FAILURE: u8 = 1;

/// A failed command: exit code and a one-line message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CliError {
    /// Process exit code.
    pub code: u8,
    /// One line, without the `swirl:` prefix.
    pub message: String,
}

impl CliError {
    /// Bad input (exit 2).
    pub fn bad_input(message: impl Into<String>) -> Self {
        Self {
            code: EXIT_BAD_INPUT,
            message: message.into(),
        }
    }

    /// Runtime failure (exit 1).
    pub fn failure(message: impl Into<String>) -> Self {
        Self {
            code: EXIT_FAILURE,
            message: message.into(),
        }
    }
}

impl From<ScenarioError> for CliError {
    fn from(e: ScenarioError) -> Self {
        Self::bad_input(e.to_string())
    }
}

/// Parses the command line; clap's errors become one line on stderr and
/// exit code 2 (`--help` and `--version` print as usual and exit 0).
pub fn parse_args<C: clap::Parser>() -> Result<C, ExitCode> {
    C::try_parse().map_err(|e| match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(if e.use_stderr() { EXIT_BAD_INPUT } else { 0 })
        }
        _ => {
            let text = e.render().to_string();
            let first: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.is_empty())
                .collect();
            let line = first.join(" ");
            let line = line.strip_prefix("error: ").unwrap_or(&line);
            eprintln!("swirl: {line} (see swirl --help)");
            ExitCode::from(EXIT_BAD_INPUT)
        }
    })
}

/// Prints the error (one line, `swirl: ...`) and turns the result into
/// the exit code.
pub fn exit(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("swirl: {}", e.message);
            ExitCode::from(e.code)
        }
    }
}

/// Writes to stdout; a closed pipe (`| head`) is not an error.
fn print(text: &str) -> Result<(), CliError> {
    match io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            Err(CliError::failure(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// `swirl presets [--show NAME]`.
#[derive(Args, Debug, Clone)]
pub struct PresetsArgs {
    /// Print this preset as a complete scenario TOML (a starting point for
    /// a file of your own: `swirl presets --show fig1 > my.toml`).
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
}

fn unknown_preset(name: &str) -> CliError {
    let names: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
    CliError::bad_input(format!(
        "unknown preset `{name}` (presets: {})",
        names.join(", ")
    ))
}

/// Lists the presets, or prints one as TOML.
pub fn presets(args: PresetsArgs) -> Result<(), CliError> {
    match args.show {
        Some(name) => {
            let s = Scenario::preset(&name).ok_or_else(|| unknown_preset(&name))?;
            print(&s.to_toml())
        }
        None => {
            let mut text = String::new();
            for p in PRESETS {
                let _ = writeln!(text, "{:<9} {}", p.name, p.summary);
            }
            text.push_str(
                "\nrun one: swirl run --preset NAME; see one: swirl presets --show NAME\n",
            );
            print(&text)
        }
    }
}

/// `swirl run (FILE | --preset NAME) [options]`.
#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    /// Scenario TOML file (see docs/scenario.md).
    #[arg(required_unless_present_any = ["preset", "resume"], conflicts_with = "preset")]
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
    /// Every K steps, save a checkpoint to <out>.checkpoint (atomically;
    /// continue it with --resume).
    #[arg(long, value_name = "K")]
    pub checkpoint_every: Option<u64>,
    /// Continue a checkpointed run, bit for bit; the scenario comes from
    /// the checkpoint.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["file", "preset", "set", "scalar", "periods", "seed", "sample_every", "average_from"])]
    pub resume: Option<PathBuf>,
}

/// Where the scenario came from.
#[derive(Clone, Debug)]
enum Origin {
    Preset(String),
    File(PathBuf),
}

impl Origin {
    /// Preset name or file stem: the default output directory's name.
    fn label(&self) -> String {
        match self {
            Origin::Preset(n) => n.clone(),
            Origin::File(p) => p.file_stem().map_or_else(
                || "scenario".to_owned(),
                |s| s.to_string_lossy().into_owned(),
            ),
        }
    }

    fn argument(&self) -> String {
        match self {
            Origin::Preset(n) => format!("--preset {n}"),
            Origin::File(p) => p.display().to_string(),
        }
    }
}

/// The scenario table of the arguments, overrides applied: `--set` in
/// order, then the dedicated flags.
fn scenario_table(args: &RunArgs) -> Result<(Table, Origin), CliError> {
    let (mut table, origin) = match (&args.preset, &args.file) {
        (Some(name), _) => {
            let s = Scenario::preset(name).ok_or_else(|| unknown_preset(name))?;
            (parse_table(&s.to_toml())?, Origin::Preset(name.clone()))
        }
        (None, Some(path)) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                CliError::bad_input(format!("cannot read scenario {}: {e}", path.display()))
            })?;
            let table = parse_table(&text)
                .map_err(|e| CliError::bad_input(format!("{}: {e}", path.display())))?;
            (table, Origin::File(path.clone()))
        }
        (None, None) => return Err(CliError::bad_input("give a scenario FILE or --preset NAME")),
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
fn resumed_origin(c: &Checkpoint) -> Origin {
    match (&c.preset, &c.file) {
        (Some(name), _) => Origin::Preset(name.clone()),
        (None, Some(file)) => Origin::File(PathBuf::from(file)),
        (None, None) => Origin::Preset(c.label.clone()),
    }
}

/// The command that runs the same scenario for `periods` periods.
fn longer_command(args: &RunArgs, origin: &Origin, periods: f64, out: &Path) -> String {
    let mut cmd = format!("swirl run {}", origin.argument());
    for s in &args.set {
        let _ = write!(cmd, " --set '{s}'");
    }
    if let Some(s) = &args.scalar {
        let _ = write!(cmd, " --scalar {s}");
    }
    if let Some(s) = args.seed {
        let _ = write!(cmd, " --seed {s}");
    }
    if let Some(s) = args.sample_every {
        let _ = write!(cmd, " --sample-every {s}");
    }
    let _ = write!(cmd, " --periods {periods} --out {}", out.display());
    cmd
}

/// `swirl run`: loads the scenario, runs it, writes the outputs.
pub fn run(args: RunArgs) -> Result<(), CliError> {
    let resumed = args
        .resume
        .as_deref()
        .map(Checkpoint::load)
        .transpose()
        .map_err(CliError::bad_input)?;
    let (scenario, origin) = match &resumed {
        Some(c) => (
            c.scenario().map_err(CliError::bad_input)?,
            resumed_origin(c),
        ),
        None => {
            let (table, origin) = scenario_table(&args)?;
            (Scenario::from_table(table)?, origin)
        }
    };
    if args.checkpoint_every == Some(0) {
        return Err(CliError::bad_input(
            "--checkpoint-every 0: must be at least 1 step",
        ));
    }
    if args.dump_every.is_some() && (args.checkpoint_every.is_some() || resumed.is_some()) {
        return Err(CliError::bad_input(
            "--dump-every cannot be combined with --checkpoint-every or --resume",
        ));
    }
    let label = origin.label();
    let target = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&label));
    output::check_target(&target, args.force).map_err(CliError::bad_input)?;
    let mut sim = match &resumed {
        Some(c) => checkpoint::restore(&scenario, &c.state).map_err(|e| {
            CliError::bad_input(format!(
                "checkpoint {}: {e}",
                args.resume.as_deref().unwrap_or(Path::new("")).display()
            ))
        })?,
        None => build(&scenario, scenario.run.seed, scenario.run.scalar)?,
    };
    let resolved = sim.resolved();
    let plan = Plan::new(&scenario, resolved.dt);

    let mut progress = Progress::new(plan.total_steps, !args.quiet);
    let start = Instant::now();
    let dump = match args.dump_every {
        Some(p) if !(p.is_finite() && p > 0.0) => {
            return Err(CliError::bad_input(format!(
                "--dump-every {p}: must be positive"
            )));
        }
        Some(p) => Some((p, dump_path(&target))),
        None => None,
    };
    let result = match &dump {
        Some((p, path)) => {
            crate::xyz::run_with_dump(sim.as_mut(), &plan, *p, scenario.period(), path, |done| {
                progress.update(done)
            })
            .inspect_err(|_| {
                let _ = std::fs::remove_file(path);
            })
        }
        None if args.checkpoint_every.is_some() || resumed.is_some() => {
            let path = checkpoint::path_for(&target);
            let start = resumed.as_ref().map(|c| checkpoint::Start {
                samples: c.samples.clone(),
                next_sample: c.next_sample,
            });
            let (preset, file) = match &origin {
                Origin::Preset(n) => (Some(n.clone()), None),
                Origin::File(p) => (None, Some(p.display().to_string())),
            };
            let toml = scenario.to_toml();
            checkpoint::run(
                sim.as_mut(),
                &plan,
                args.checkpoint_every,
                start,
                |done| progress.update(done),
                |sim, samples, next_sample| {
                    Checkpoint {
                        label: label.clone(),
                        preset: preset.clone(),
                        file: file.clone(),
                        scenario: toml.clone(),
                        next_sample,
                        samples: samples.to_vec(),
                        state: sim.write_state()?,
                    }
                    .save(&path)
                    .map_err(|e| format!("cannot write checkpoint {}: {e}", path.display()))
                },
            )
        }
        None => {
            run_plan(sim.as_mut(), &plan, |done| progress.update(done)).map_err(|e| e.to_string())
        }
    };
    let wall = start.elapsed().as_secs_f64();
    progress.finish();
    let samples = result.map_err(CliError::failure)?;

    let from = scenario.average_from();
    let means = output::means(&samples, from)
        .ok_or_else(|| CliError::failure(format!("no sample after average_from = {from}")))?;
    let (first, last) = (samples.first(), samples.last());
    let (d, m) = (scenario.bead_radius, scenario.bead_mass);
    let summary = Summary {
        scenario: scenario.name.clone().unwrap_or_else(|| label.clone()),
        preset: match &origin {
            Origin::Preset(n) => Some(n.clone()),
            Origin::File(_) => None,
        },
        file: match &origin {
            Origin::File(p) => Some(p.display().to_string()),
            Origin::Preset(_) => None,
        },
        n_beads: scenario.n_beads,
        n_intruders: scenario.intruders.len(),
        scalar: sim.scalar_name().to_owned(),
        capacity: sim.capacity(),
        seed: scenario.run.seed,
        k: resolved.stiffness,
        dt: resolved.dt,
        contact_time: resolved.contact_time,
        period_s: scenario.period(),
        periods: scenario.run.periods,
        steps: sim.steps(),
        sim_time_s: sim.time(),
        wall_time_s: wall,
        ns_per_bead_step: wall * 1e9 / (sim.steps() as f64 * sim.len() as f64),
        samples: samples.len(),
        average_from_s: from,
        r_cm: means.r_cm,
        theta_deg: means.theta_deg,
        theta_resultant: means.theta_resultant,
        w_s: means.w_s,
        e_cm: means.e_cm,
        v_r_mean: means.v_r_mean,
        kinetic_energy: means.kinetic_energy,
        p_intruder: scenario.intruders.iter().map(|b| b.p(d, m)).collect(),
        r_intruder_initial: first.map(|s| s.intruders.clone()).unwrap_or_default(),
        r_intruder_final: last.map(|s| s.intruders.clone()).unwrap_or_default(),
        state_digest: format!("{:016x}", sim.state_digest()),
    };

    let write_failed = |e: io::Error| {
        CliError::failure(format!(
            "cannot write outputs for {}: {e}",
            target.display()
        ))
    };
    let staging = Staging::create(&target).map_err(write_failed)?;
    if let Some((_, path)) = &dump {
        let moved = std::fs::rename(path, staging.path(crate::xyz::TRAJECTORY));
        moved.map_err(|e| {
            let _ = std::fs::remove_file(path);
            write_failed(e)
        })?;
    }
    let mut csv = Vec::new();
    output::write_timeseries(&mut csv, &samples, scenario.intruders.len()).map_err(write_failed)?;
    staging
        .write(output::TIMESERIES, &csv)
        .map_err(write_failed)?;
    let json = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::failure(format!("cannot encode the summary: {e}")))?;
    staging
        .write(output::SUMMARY, format!("{json}\n").as_bytes())
        .map_err(write_failed)?;
    staging
        .write(output::SCENARIO, scenario.to_toml().as_bytes())
        .map_err(write_failed)?;
    let dir = staging.commit(args.force).map_err(write_failed)?;

    if args.quiet {
        return Ok(());
    }
    let long_dir = dir.with_file_name(format!(
        "{}-long",
        dir.file_name()
            .map_or_else(|| label.clone(), |n| n.to_string_lossy().into_owned())
    ));
    let longer = longer_command(&args, &origin, 10.0 * scenario.run.periods, &long_dir);
    print(&report(&summary, &scenario, &dir, &longer))
}

/// Where a run's trajectory dump is written before it moves into the
/// output directory: a hidden file beside the target.
fn dump_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    target.with_file_name(format!(".{name}.trajectory-{}.xyz", std::process::id()))
}

/// The closing report of a run.
fn report(s: &Summary, scenario: &Scenario, dir: &Path, longer: &str) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{}: {} beads + {} intruder(s), {}, {} periods = {:.4} time units in {} steps, {:.1} s wall ({:.0} ns/bead-step)",
        s.scenario,
        s.n_beads,
        s.n_intruders,
        s.scalar,
        s.periods,
        s.sim_time_s,
        s.steps,
        s.wall_time_s,
        s.ns_per_bead_step
    );
    let _ = writeln!(
        t,
        "means over t > {:.4}: r_cm = {:.4}, theta = {:.2} deg (resultant {:.3}), w_s = {:.4}, E_CM = {:.4e}, <v_r> = {:.4e}",
        s.average_from_s, s.r_cm, s.theta_deg, s.theta_resultant, s.w_s, s.e_cm, s.v_r_mean
    );
    for (k, b) in scenario.intruders.iter().enumerate() {
        let (r0, r1) = (
            s.r_intruder_initial.get(k).copied().unwrap_or(f64::NAN),
            s.r_intruder_final.get(k).copied().unwrap_or(f64::NAN),
        );
        let _ = writeln!(
            t,
            "intruder {k} (p = {:.3}): distance from the CM {r0:.4} -> {r1:.4}",
            b.p(scenario.bead_radius, scenario.bead_mass)
        );
    }
    let _ = writeln!(
        t,
        "outputs: {} ({}, {}, {})",
        dir.display(),
        output::TIMESERIES,
        output::SUMMARY,
        output::SCENARIO
    );
    let _ = writeln!(t, "run longer: {longer}");
    t
}
