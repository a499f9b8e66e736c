//! `swirl run`: from the arguments to a checked [`Job`], a world, the
//! stepping (plain, checkpointed or dumping) and the outputs.

use super::progress::Progress;
use super::report::{closing_report, longer_command, summary};
use super::{CliError, presets::unknown_preset, print};
use crate::run::checkpoint::{self, Checkpoint};
use crate::run::driver::Collect;
use crate::run::output::{self, Summary};
use crate::run::staging::{Staging, check_target};
use crate::run::{Hooks, Plan, Sample, Simulation, build, drive, dump, world};
use crate::scenario::{Scenario, ScenarioError, apply_override, parse_table};
use clap::Args;
use std::io;
use std::path::{Path, PathBuf};
use std::time::Instant;
use toml::{Table, Value};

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

    pub(super) fn argument(&self) -> String {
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

/// A run as the arguments ask for it, checked before the first step.
struct Job {
    scenario: Scenario,
    origin: Origin,
    /// The checkpoint resumed, if any.
    resumed: Option<Checkpoint>,
    /// The output directory.
    target: PathBuf,
}

impl Job {
    /// Loads the scenario (or the checkpoint) and checks the flags and the
    /// output directory.
    fn new(args: &RunArgs) -> Result<Self, CliError> {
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
                let (table, origin) = scenario_table(args)?;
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
        let target = args
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("out").join(origin.label()));
        check_target(&target, args.force).map_err(CliError::bad_input)?;
        Ok(Self {
            scenario,
            origin,
            resumed,
            target,
        })
    }

    /// The world: the checkpoint's state, or a new one from the seed.
    fn world(&self, args: &RunArgs) -> Result<Box<dyn Simulation>, CliError> {
        let s = &self.scenario;
        match &self.resumed {
            Some(c) => world::restore(s, &c.state).map_err(|e| {
                CliError::bad_input(format!(
                    "checkpoint {}: {e}",
                    args.resume.as_deref().unwrap_or(Path::new("")).display()
                ))
            }),
            None => Ok(build(s, s.run.seed, s.run.scalar)?),
        }
    }

    /// The trajectory dump asked for: interval in periods and the hidden
    /// file it is written to before it moves into the output directory.
    fn dump(&self, args: &RunArgs) -> Result<Option<(f64, PathBuf)>, CliError> {
        match args.dump_every {
            Some(p) if !(p.is_finite() && p > 0.0) => Err(CliError::bad_input(format!(
                "--dump-every {p}: must be positive"
            ))),
            Some(p) => Ok(Some((p, dump_path(&self.target)))),
            None => Ok(None),
        }
    }

    /// Steps `sim` through `plan`: with a dump, with checkpoints (or from
    /// one), or plainly; every sample of the run.
    fn step(
        &self,
        args: &RunArgs,
        sim: &mut dyn Simulation,
        plan: &Plan,
        dump: Option<&(f64, PathBuf)>,
        progress: &mut Progress,
    ) -> Result<Vec<Sample>, String> {
        let update = |done| progress.update(done);
        if let Some((every, path)) = dump {
            let period = self.scenario.period();
            return dump::run_with_dump(sim, plan, *every, period, path, update).inspect_err(
                |_| {
                    let _ = std::fs::remove_file(path);
                },
            );
        }
        let (samples, next_sample) = match &self.resumed {
            Some(c) => (c.samples.clone(), c.next_sample),
            None => (Vec::new(), 0),
        };
        let mut hooks = Checkpointing {
            collect: Collect::new(samples, update),
            path: checkpoint::path_for(&self.target),
            job: self,
        };
        drive(sim, plan, next_sample, args.checkpoint_every, &mut hooks)?;
        Ok(hooks.collect.samples)
    }

    /// Writes the outputs into a staging directory, then renames it onto
    /// the target.
    fn write(
        &self,
        args: &RunArgs,
        summary: &Summary,
        samples: &[Sample],
        dump: Option<&(f64, PathBuf)>,
    ) -> Result<PathBuf, CliError> {
        let write_failed = |e: io::Error| {
            CliError::failure(format!(
                "cannot write outputs for {}: {e}",
                self.target.display()
            ))
        };
        let staging = Staging::create(&self.target).map_err(write_failed)?;
        if let Some((_, path)) = dump {
            let moved = std::fs::rename(path, staging.path(dump::TRAJECTORY));
            moved.map_err(|e| {
                let _ = std::fs::remove_file(path);
                write_failed(e)
            })?;
        }
        let intruders = self.scenario.intruders.len();
        let mut csv = Vec::new();
        output::write_timeseries(&mut csv, samples, intruders).map_err(write_failed)?;
        staging
            .write(output::TIMESERIES, &csv)
            .map_err(write_failed)?;
        let json = serde_json::to_string_pretty(summary)
            .map_err(|e| CliError::failure(format!("cannot encode the summary: {e}")))?;
        staging
            .write(output::SUMMARY, format!("{json}\n").as_bytes())
            .map_err(write_failed)?;
        staging
            .write(output::SCENARIO, self.scenario.to_toml().as_bytes())
            .map_err(write_failed)?;
        staging.commit(args.force).map_err(write_failed)
    }
}

/// The run's hooks: keep the samples, and at each checkpoint step save
/// the run to `<out>.checkpoint`.
struct Checkpointing<'a, F: FnMut(u64)> {
    collect: Collect<F>,
    path: PathBuf,
    job: &'a Job,
}

impl<F: FnMut(u64)> Hooks for Checkpointing<'_, F> {
    fn sample(&mut self, sample: Sample) -> Result<(), String> {
        self.collect.sample(sample)
    }

    fn checkpoint(&mut self, sim: &dyn Simulation, next_sample: u64) -> Result<(), String> {
        let (preset, file) = self.job.origin.preset_and_file();
        Checkpoint {
            label: self.job.origin.label(),
            preset,
            file,
            scenario: self.job.scenario.to_toml(),
            next_sample,
            samples: self.collect.samples.clone(),
            state: sim.write_state()?,
        }
        .save(&self.path)
        .map_err(|e| format!("cannot write checkpoint {}: {e}", self.path.display()))
    }

    fn progress(&mut self, done: u64) {
        self.collect.progress(done);
    }
}

/// Where a run's trajectory dump is written before it moves into the
/// output directory: a hidden file beside the target.
fn dump_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    target.with_file_name(format!(".{name}.trajectory-{}.xyz", std::process::id()))
}

/// `swirl run`: loads the scenario, runs it, writes the outputs.
pub fn run(args: RunArgs) -> Result<(), CliError> {
    let job = Job::new(&args)?;
    let mut sim = job.world(&args)?;
    let plan = Plan::new(&job.scenario, sim.resolved().dt);
    let mut progress = Progress::new(plan.total_steps, !args.quiet);
    let start = Instant::now();
    let dump = job.dump(&args)?;
    let result = job.step(&args, sim.as_mut(), &plan, dump.as_ref(), &mut progress);
    let wall = start.elapsed().as_secs_f64();
    progress.finish();
    let samples = result.map_err(CliError::failure)?;
    let summary = summary(&job.scenario, &job.origin, sim.as_ref(), &samples, wall)?;
    let dir = job.write(&args, &summary, &samples, dump.as_ref())?;
    if args.quiet {
        return Ok(());
    }
    let long_dir = dir.with_file_name(format!(
        "{}-long",
        dir.file_name()
            .map_or_else(|| job.origin.label(), |n| n.to_string_lossy().into_owned())
    ));
    let longer = longer_command(
        &args,
        &job.origin,
        10.0 * job.scenario.run.periods,
        &long_dir,
    );
    print(&closing_report(
        &summary,
        &job.scenario,
        &dir,
        dump.is_some(),
        &longer,
    ))
}
