//! `swirl run`: from the arguments to a checked [`Job`], a world, the
//! stepping with the run directory written as it goes, and the closing
//! report.
//!
//! A fresh run creates its directory at once and writes `scenario.toml`,
//! then `timeseries.csv` and `trajectory.xyz` as it goes, its checkpoint
//! at every interval, at the end and on SIGINT/SIGTERM, and
//! `summary.json` when it finishes (its absence marks a run that has not).
//! A run that fails removes the directory it created; an interrupted one
//! keeps it, complete up to its checkpoint, for `--resume`.

use super::args::{Origin, RunArgs, resumed_origin, resumed_scenario, scenario_table};
use super::progress::Progress;
use super::report::{closing_report, json_report, longer_command, summary};
use super::signals::Signals;
use super::{CliError, print};
use crate::run::checkpoint::{self, Checkpoint};
use crate::run::dump::dump_steps;
use crate::run::output::{self, read_timeseries};
use crate::run::record::Recorder;
use crate::run::staging::check_target;
use crate::run::{Ended, Plan, Schedule, Simulation, build, drive, world};
use crate::scenario::Scenario;
use std::fs;
use std::path::PathBuf;
use std::time::Instant;

/// Refused: a run estimated to take longer than this (seconds, a year).
const REFUSE_WALL: f64 = 365.0 * 86_400.0;
/// Warned about: a run estimated to take longer (a day) or to write more
/// bytes (10 GB) than this.
const WARN_WALL: f64 = 86_400.0;
const WARN_BYTES: f64 = 1e10;
/// The rough cost of a bead-step used for the estimates (seconds); the
/// bench measures 10-40 ns on a desktop core.
const BEAD_STEP: f64 = 20e-9;

/// A run as the arguments ask for it, checked before the first step.
struct Job {
    scenario: Scenario,
    origin: Origin,
    /// The checkpoint resumed, and its file, if any.
    resumed: Option<Checkpoint>,
    resumed_from: PathBuf,
    /// The run directory.
    dir: PathBuf,
    /// `--dump-every` of a fresh run (periods).
    dump_every: Option<f64>,
}

impl Job {
    /// Loads the scenario (or the checkpoint) and checks the flags and the
    /// run directory.
    fn new(args: &RunArgs) -> Result<Self, CliError> {
        if let Some(path) = &args.resume {
            let file = checkpoint::path_for(path);
            let c = Checkpoint::load(&file).map_err(CliError::bad_input)?;
            let dir = match file.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            return Ok(Self {
                scenario: resumed_scenario(&c, args.periods)?,
                origin: resumed_origin(&c),
                resumed: Some(c),
                resumed_from: file,
                dir,
                dump_every: None,
            });
        }
        let (table, origin) = scenario_table(args)?;
        let scenario = Scenario::from_table(table)?;
        super::positive("--dump-every", args.dump_every)?;
        let dir = args
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("out").join(origin.label()));
        check_target(&dir, args.force).map_err(CliError::bad_input)?;
        Ok(Self {
            scenario,
            origin,
            resumed: None,
            resumed_from: PathBuf::new(),
            dir,
            dump_every: args.dump_every,
        })
    }

    /// The world: the checkpoint's state, or a new one from the seed.
    fn world(&self) -> Result<Box<dyn Simulation>, CliError> {
        let s = &self.scenario;
        match &self.resumed {
            Some(c) => world::restore(s, &c.state).map_err(|e| {
                CliError::bad_input(format!("checkpoint {}: {e}", self.resumed_from.display()))
            }),
            None => Ok(build(s, s.run.seed, s.run.scalar)?),
        }
    }

    /// Refuses a run that ends before the resumed state or would take more
    /// than a year; warns of one that takes more than a day or writes more
    /// than 10 GB.
    fn check_length(&self, plan: &Plan, sim: &dyn Simulation, quiet: bool) -> Result<(), CliError> {
        let s = &self.scenario;
        let dt = sim.resolved().dt;
        let at = sim.steps();
        if plan.total_steps < at {
            return Err(CliError::bad_input(format!(
                "--periods {}: the run is already at {} periods (step {at}); give at least that",
                s.run.periods,
                at as f64 * dt / s.period()
            )));
        }
        let steps = s.run.periods * s.period() / dt - at as f64;
        let beads = sim.len() as f64;
        let wall = steps * beads * BEAD_STEP;
        let columns = 9.0 + s.intruders.len() as f64;
        let rows = s.run.periods / s.run.sample_every;
        let frames = self.dump_steps(sim).map_or(0.0, |k| steps / k as f64);
        let bytes = rows * columns * 22.0 + frames * (beads * 90.0 + 150.0);
        let estimate = format!(
            "{steps:.3e} steps of {beads} beads, roughly {} at ~{:.0} ns per bead-step, and {bytes:.2e} bytes of output",
            duration(wall),
            BEAD_STEP * 1e9
        );
        if wall > REFUSE_WALL || steps > 2f64.powi(53) {
            return Err(CliError::bad_input(format!(
                "--periods {}: {estimate}; give fewer --periods",
                s.run.periods
            )));
        }
        if !quiet && (wall > WARN_WALL || bytes > WARN_BYTES) {
            eprintln!("swirl: warning: a long run: {estimate} (Ctrl-C stops it with a checkpoint)");
        }
        Ok(())
    }

    /// Steps between trajectory frames: the checkpoint's, or `--dump-every`.
    fn dump_steps(&self, sim: &dyn Simulation) -> Option<u64> {
        match &self.resumed {
            Some(c) => (c.dump_every > 0).then_some(c.dump_every),
            None => None,
        }
        .or_else(|| {
            self.dump_every
                .map(|p| dump_steps(p, self.scenario.period(), sim.resolved().dt))
        })
    }

    /// Creates the run directory (replacing a previous run's with
    /// `--force`), or marks a resumed one unfinished; writes
    /// `scenario.toml`. Returns the outermost directory created, which a
    /// failed fresh run removes.
    fn prepare(&self, force: bool) -> Result<Option<PathBuf>, CliError> {
        let failed = |e: std::io::Error| {
            CliError::failure(format!("cannot write to {}: {e}", self.dir.display()))
        };
        let created = if self.resumed.is_some() {
            match fs::remove_file(self.dir.join(output::SUMMARY)) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(failed(e)),
                _ => None,
            }
        } else {
            if force && self.dir.is_dir() {
                fs::remove_dir_all(&self.dir).map_err(failed)?;
            }
            let outermost = self
                .dir
                .ancestors()
                .take_while(|a| !a.as_os_str().is_empty() && !a.exists())
                .last()
                .map(PathBuf::from);
            fs::create_dir_all(&self.dir).map_err(failed)?;
            outermost
        };
        fs::write(
            self.dir.join(output::SCENARIO),
            self.scenario.to_toml().as_bytes(),
        )
        .map_err(failed)?;
        Ok(created)
    }

    /// The fixed fields of the run's checkpoints.
    fn template(&self, dump_every: Option<u64>, checkpoint_every: Option<u64>) -> Checkpoint {
        let (preset, file) = self.origin.preset_and_file();
        let (timeseries_len, trajectory_len) = self
            .resumed
            .as_ref()
            .map_or((0, 0), |c| (c.timeseries_len, c.trajectory_len));
        Checkpoint {
            label: self.origin.label(),
            preset,
            file,
            scenario: self.scenario.to_toml(),
            next_sample: 0,
            timeseries_len,
            trajectory_len,
            dump_every: dump_every.unwrap_or(0),
            checkpoint_every: checkpoint_every.unwrap_or(0),
            state: Vec::new(),
        }
    }
}

/// `3.2 s`, `4.1 h`, `2.5e3 years`.
fn duration(seconds: f64) -> String {
    match seconds {
        s if s < 120.0 => format!("{s:.1} s"),
        s if s < 7200.0 => format!("{:.1} min", s / 60.0),
        s if s < 172_800.0 => format!("{:.1} h", s / 3600.0),
        s if s < 3.2e7 => format!("{:.1} days", s / 86_400.0),
        s => format!("{:.2e} years", s / 3.156e7),
    }
}

/// `swirl run`: loads the scenario, runs it, writes the run directory.
pub fn run(args: RunArgs) -> Result<(), CliError> {
    let signals = Signals::install()?;
    let job = Job::new(&args)?;
    let mut sim = job.world()?;
    let dt = sim.resolved().dt;
    let plan = Plan::new(&job.scenario, dt);
    job.check_length(&plan, sim.as_ref(), args.quiet)?;
    let period = job.scenario.period();
    let checkpoint_every = match (&args.checkpoint_every, &job.resumed) {
        (Some(i), _) => Some(i.steps(period, dt)),
        (None, Some(c)) => (c.checkpoint_every > 0).then_some(c.checkpoint_every),
        (None, None) => None,
    };
    let schedule = Schedule {
        next_sample: job.resumed.as_ref().map_or(0, |c| c.next_sample),
        checkpoint_every,
        dump_every: job.dump_steps(sim.as_ref()),
    };
    let created = job.prepare(args.force)?;
    let fresh = job.resumed.is_none();
    let failed = |message: String| {
        if let Some(dir) = &created {
            let _ = fs::remove_dir_all(dir);
        }
        CliError::failure(message)
    };
    let mut progress = Progress::new(plan.total_steps, !args.quiet && !args.json);
    let start = Instant::now();
    let template = job.template(schedule.dump_every, schedule.checkpoint_every);
    let intruders = job.scenario.intruders.len();
    let mut recorder = Recorder::open(&job.dir, template, !fresh, intruders, |d| {
        progress.update(d)
    })
    .map_err(|e| failed(format!("cannot write to {}: {e}", job.dir.display())))?;
    let ended = drive(sim.as_mut(), &plan, schedule, signals.flag(), &mut recorder)
        .and_then(|ended| recorder.finish(sim.as_ref(), ended).map(|()| ended));
    drop(recorder);
    let wall = start.elapsed().as_secs_f64();
    progress.finish();
    match ended.map_err(failed)? {
        Ended::Interrupted { .. } => Err(interrupted(&job, sim.as_ref(), &signals)),
        Ended::Finished { .. } => finish(&args, &job, sim.as_ref(), wall),
    }
}

/// The error of a run stopped by a signal: where it stopped and how to go
/// on (exit code 128 + the signal's number).
fn interrupted(job: &Job, sim: &dyn Simulation, signals: &Signals) -> CliError {
    let periods = sim.time() / job.scenario.period();
    CliError {
        code: signals.exit_code(),
        message: format!(
            "stopped by {} at step {} ({periods:.4} periods); {} holds its checkpoint: continue with swirl run --resume {}",
            signals.name(),
            sim.steps(),
            job.dir.display(),
            job.dir.display()
        ),
    }
}

/// Writes `summary.json` of a finished run and prints the closing report.
fn finish(args: &RunArgs, job: &Job, sim: &dyn Simulation, wall: f64) -> Result<(), CliError> {
    let s = &job.scenario;
    let sums = read_timeseries(&job.dir.join(output::TIMESERIES), s.average_from())
        .map_err(CliError::failure)?;
    let summary = summary(s, &job.origin, sim, &sums, wall)?;
    let json = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::failure(format!("cannot encode the summary: {e}")))?;
    fs::write(job.dir.join(output::SUMMARY), format!("{json}\n"))
        .map_err(|e| CliError::failure(format!("cannot write to {}: {e}", job.dir.display())))?;
    let longer = longer_command(&job.dir, 10.0 * s.run.periods);
    let dumped = job.dir.join(crate::run::dump::TRAJECTORY).is_file();
    if args.json {
        print(&json_report(&summary, &job.dir, dumped, &longer)?)
    } else if args.quiet {
        Ok(())
    } else {
        print(&closing_report(&summary, s, &job.dir, dumped, &longer))
    }
}
