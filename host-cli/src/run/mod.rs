//! `swirl run`: from the arguments to a checked [`Job`], a world, the
//! stepping with the run directory written as it goes, and the closing
//! report.
//!
//! Every run holds its directory's lock (`swirl_host::run::lock`) from before
//! its first change to its exit. A fresh run creates its directory
//! exclusively (without `--out`, the first free `out/NAME`, `out/NAME-2`,
//! ...), writes `scenario.toml`, the header of `timeseries.csv` and a first
//! checkpoint at step 0, then `timeseries.csv` and `trajectory.xyz` as it
//! goes, its checkpoint at every interval, at the end and on
//! SIGINT/SIGTERM, and `summary.json` when it finishes (its absence marks
//! a run that has not). `--resume` first checks the whole directory
//! (`swirl_host::run::resume::verify`) and refuses a damaged one (exit 2)
//! before changing a byte. A step error removes the directory a fresh run
//! created; an I/O error (a full disk) keeps it with its checkpoint.

mod dir;
mod fields;
mod finish;

use crate::args::{Origin, RunArgs, resumed_origin, resumed_scenario, scenario_table};
use crate::exit::CliError;
use crate::progress::Progress;
use crate::report::{Record, invocation};
use crate::signals::Signals;
use dir::{default_dir, duration, io_failure, new_run_id};
use finish::finish;
use std::fs;
use std::io;
use std::path::PathBuf;
use swirl_host::run::checkpoint::{self, Checkpoint, LoadError};
use swirl_host::run::dump::dump_steps;
use swirl_host::run::ledger::{WithLedger, build_ledgered};
use swirl_host::run::record::Recorder;
use swirl_host::run::resume::{self, DamageError};
use swirl_host::run::staging::check_target;
use swirl_host::run::{Ended, Plan, RunError, Schedule, Simulation, build, drive, world};
use swirl_host::scenario::Scenario;
use swirl_host::text::{count, short};
use swirl_kernel::TimeStep;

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
    /// The bare checkpoint a fresh run starts from (`--from-checkpoint`;
    /// its file in `resumed_from`).
    started_from: Option<Checkpoint>,
    /// The run directory.
    dir: PathBuf,
    /// `--dump-every` of a fresh run (periods).
    dump_every: Option<f64>,
    /// `--ledger`: step with the energy ledger and write `ledger.csv`.
    ledger: bool,
    /// The default directory taken by an earlier run, if this run goes to
    /// a numbered one instead.
    taken: Option<PathBuf>,
}

impl Job {
    /// Loads the scenario (or the checkpoint) and checks the flags and the
    /// run directory.
    fn new(args: &RunArgs) -> Result<Self, CliError> {
        if let Some(path) = &args.resume {
            let file = checkpoint::path_for(path);
            let c = match Checkpoint::load(&file) {
                Err(LoadError::Read { source, .. })
                    if source.kind() == io::ErrorKind::NotFound
                        && resume::never_checkpointed(path) =>
                {
                    let dir = path.to_path_buf();
                    return Err(CliError::bad_input(
                        DamageError::NeverCheckpointed { dir }.to_string(),
                    ));
                }
                loaded => loaded.map_err(|e| CliError::bad_input(e.to_string()))?,
            };
            let dir = match file.parent() {
                Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                _ => PathBuf::from("."),
            };
            return Ok(Self {
                scenario: resumed_scenario(&c, args.periods)?,
                origin: resumed_origin(&c),
                resumed: Some(c),
                resumed_from: file,
                started_from: None,
                dir,
                dump_every: None,
                ledger: false,
                taken: None,
            });
        }
        let (scenario, origin, started_from) = match &args.from_checkpoint {
            Some(file) => {
                let c = Checkpoint::load(file).map_err(|e| CliError::bad_input(e.to_string()))?;
                (
                    resumed_scenario(&c, args.periods)?,
                    resumed_origin(&c),
                    Some(c),
                )
            }
            None => {
                let (table, origin) = scenario_table(args)?;
                (Scenario::from_table(table)?, origin, None)
            }
        };
        crate::exit::positive("--dump-every", args.dump_every)?;
        let (dir, taken) = match &args.out {
            Some(out) => (out.clone(), None),
            None => default_dir(&origin.label(), args.force),
        };
        check_target(&dir, args.force).map_err(CliError::bad_input)?;
        Ok(Self {
            scenario,
            origin,
            resumed: None,
            resumed_from: args.from_checkpoint.clone().unwrap_or_default(),
            started_from,
            dir,
            dump_every: args.dump_every,
            ledger: args.ledger,
            taken,
        })
    }

    /// The world: the checkpoint's state (its counts checked against the
    /// state's step), or a new one from the seed.
    fn world(&self) -> Result<Box<dyn Simulation>, CliError> {
        let s = &self.scenario;
        match self.resumed.as_ref().or(self.started_from.as_ref()) {
            Some(c) => {
                let file = &self.resumed_from;
                let sim = world::restore(s, &c.state).map_err(|e| {
                    CliError::bad_input(format!("checkpoint {}: {e}", file.display()))
                })?;
                resume::check_checkpoint(file, c, s, sim.steps(), sim.resolved().dt)
                    .map_err(|e| CliError::bad_input(e.to_string()))?;
                Ok(sim)
            }
            None if self.ledger => Ok(build_ledgered(s, s.run.seed, s.run.scalar)?),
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
                "--periods {}: the run is already at {} (step {at}); give at least that",
                short(s.run.periods),
                count(at as f64 * dt / s.period(), "period")
            )));
        }
        if s.run.periods * s.period() < dt {
            return Err(CliError::bad_input(format!(
                "periods = {}: shorter than one time step (dt = {}, {})",
                short(s.run.periods),
                short(dt),
                count(dt / s.period(), "period")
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
            "{} steps of {beads} beads, roughly {} at ~{:.0} ns per bead-step, and {bytes:.2e} bytes of output",
            short(steps),
            duration(wall),
            BEAD_STEP * 1e9
        );
        if wall > REFUSE_WALL || steps > 2f64.powi(53) {
            let periods = count(s.run.periods, "period");
            return Err(CliError::bad_input(match s.time_step {
                TimeStep::Direct(dt) => format!(
                    "scenario key `dt`: dt = {} for {periods}: {estimate}; raise dt or give fewer --periods",
                    short(dt)
                ),
                TimeStep::PerContact(_) => format!(
                    "--periods {}: {estimate}; give fewer --periods",
                    short(s.run.periods)
                ),
            }));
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

    /// The fixed fields of the run's checkpoints; `at`: the state's step,
    /// `earlier`: the timing of a version 2 run's summary ([`Claim`]).
    fn template(&self, schedule: &Schedule, at: u64, earlier: Option<dir::Timing>) -> Checkpoint {
        let (preset, file) = self.origin.preset_and_file();
        let (timeseries_len, trajectory_len) = self
            .resumed
            .as_ref()
            .map_or((0, 0), |c| (c.timeseries_len, c.trajectory_len));
        let run_id = match &self.resumed {
            Some(c) if !c.run_id.is_empty() => c.run_id.clone(),
            _ => new_run_id(&self.dir),
        };
        let (wall_time_s, timed_from_step) = match (&self.resumed, &self.started_from) {
            (Some(c), _) => match (c.timed_from_step, earlier) {
                (Some(from), _) => (c.wall_time_s, from),
                (None, Some(t)) if t.steps == at => (t.wall_time_s, t.timed_from_step),
                (None, _) => (0.0, at),
            },
            (None, Some(_)) => (0.0, at),
            (None, None) => (0.0, 0),
        };
        let first_sample = match (&self.resumed, &self.started_from) {
            (Some(c), _) => c.first_sample,
            (None, Some(c)) => c.next_sample,
            (None, None) => 0,
        };
        Checkpoint {
            label: self.origin.label(),
            preset,
            file,
            scenario: self.scenario.to_toml(),
            run_id,
            next_sample: 0,
            timeseries_len,
            trajectory_len,
            dump_every: schedule.dump_every.unwrap_or(0),
            checkpoint_every: schedule.checkpoint_every.unwrap_or(0),
            timeseries_digest: None,
            trajectory_digest: None,
            wall_time_s,
            first_sample,
            timed_from_step: Some(timed_from_step),
            state: Vec::new(),
        }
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
    let fields = fields::plan(&args, &job.scenario, dt, &plan)?;
    let period = job.scenario.period();
    let from = job.resumed.as_ref().or(job.started_from.as_ref());
    let checkpoint_every = match (&args.checkpoint_every, from) {
        (Some(i), _) => Some(i.steps(period, dt)),
        (None, Some(c)) => (c.checkpoint_every > 0).then_some(c.checkpoint_every),
        (None, None) => None,
    };
    let schedule = Schedule {
        next_sample: from.map_or(0, |c| c.next_sample),
        checkpoint_every,
        dump_every: job.dump_steps(sim.as_ref()),
    };
    let claim = job.claim(sim.as_ref(), args.force)?;
    let fresh = job.resumed.is_none();
    let checkpointed = || job.dir.join(checkpoint::FILE).is_file();
    let mut progress = Progress::new(plan.total_steps, !args.quiet && !args.json);
    let template = job.template(&schedule, sim.steps(), claim.earlier);
    let record = Record {
        wall_s: 0.0,
        timed_from_step: template.timed_from_step.unwrap_or(0),
        first_sample: template.first_sample,
        run_id: template.run_id.clone(),
    };
    if record.timed_from_step > 0 && !args.quiet {
        eprintln!(
            "swirl: note: the stepping before step {} was not timed (a bare or version 2 checkpoint): wall_time_s and ns_per_bead_step will cover the steps from there (summary.json's timed_from_step)",
            record.timed_from_step
        );
    }
    let intruders = job.scenario.intruders.len();
    let mut recorder = Recorder::open(&job.dir, template, claim.verified, intruders, |d| {
        progress.update(d)
    })
    .map_err(|e| io_failure(&job.dir, e.to_string(), checkpointed()))?;
    let started = if fresh {
        recorder.start(sim.as_ref())
    } else {
        Ok(())
    };
    let step = |sim: &mut dyn Simulation| {
        if !job.ledger {
            return drive(sim, &plan, schedule, signals.flag(), &mut recorder);
        }
        let mut hooks = WithLedger::open(&mut recorder, &job.dir, job.scenario.units)?;
        let ended = drive(sim, &plan, schedule, signals.flag(), &mut hooks)?;
        hooks.flush().map(|()| ended)
    };
    let ended = started.map_err(RunError::from);
    let ended = ended.and_then(|()| fields::stepped(sim.as_mut(), fields.as_ref(), step));
    let ended = ended.and_then(|(e, t)| Ok(recorder.finish(sim.as_ref(), e).map(|()| (e, t))?));
    let record = Record {
        wall_s: recorder.saved_wall_time_s(),
        ..record
    };
    drop(recorder);
    progress.finish();
    let ended = ended.map_err(|e| {
        // The run directory could not be written: what is kept, and how to go on.
        if let RunError::Record(e) = &e {
            return io_failure(&job.dir, e.to_string(), checkpointed());
        }
        if let Some(dir) = &claim.created {
            let _ = fs::remove_dir_all(dir);
        }
        CliError::failure(e)
    })?;
    match ended {
        (Ended::Interrupted { .. }, _) => Err(interrupted(&job, sim.as_ref(), &signals)),
        (Ended::Finished { .. }, taken) => {
            let written = fields::write(fields.as_ref(), taken, &job.dir, &job.scenario)
                .map_err(|e| io_failure(&job.dir, e.to_string(), checkpointed()))?;
            finish(&args, &job, sim.as_ref(), record, &written)
        }
    }
}

/// The error of a run stopped by a signal: where it stopped and how to go
/// on (exit code 128 + the signal's number).
fn interrupted(job: &Job, sim: &dyn Simulation, signals: &Signals) -> CliError {
    let periods = sim.time() / job.scenario.period();
    CliError {
        code: signals.exit_code(),
        message: format!(
            "stopped by {} at step {} ({periods:.4} periods); {} holds its checkpoint: continue with {} run --resume {}",
            signals.name(),
            sim.steps(),
            job.dir.display(),
            invocation(),
            job.dir.display()
        ),
    }
}
