//! Jobs of a reproduction: one seeded run of a preset with overrides each,
//! sampled into a table through the run driver's hooks; run in parallel
//! ([`swirl_host::run::pool`]).
//!
//! A job's seed is `base_seed + index` (its index in the figure's job
//! list), so any job re-runs alone: `swirl reproduce FIG --only-job I`, or
//! the `swirl run` command listed for it in `jobs.csv` (same scenario, same
//! seed, same trajectory; `swirl run` records fewer columns).

use crate::JobKey;
use crate::PaperError;
use serde::{Deserialize, Serialize};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use swirl_host::run::dump::{dump_steps, write_state};
use swirl_host::run::ledger::build_ledgered;
use swirl_host::run::{Hooks, Plan, RunError, Sample, Schedule, Simulation, build, drive, pool};
use swirl_host::scenario::{Override, Scenario};

/// The fixed columns of every job's table (then `dist_k` per intruder and
/// `x_i, y_i` per tracked bead). Radial velocities, over background
/// beads: `v_r` signed and `v_r_abs`, `v_r_rms` about the plate centre;
/// `v_cm_r` the CM's own radial velocity about the plate centre (signed);
/// `v_rel_abs` the mean over beads of `|(r - r_cm) . (v - v_cm)| / |r - r_cm|`,
/// the radial speed relative to the CM (zero for a rigid cluster).
pub const COLUMNS: [&str; 12] = [
    "t",
    "cm_x",
    "cm_y",
    "r_cm",
    "theta_deg",
    "w_s",
    "e_cm",
    "v_r",
    "v_r_abs",
    "v_r_rms",
    "v_cm_r",
    "v_rel_abs",
];

/// One run to do.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    /// Which section's run it is, and which point of it.
    pub key: JobKey,
    /// Index in the group's job list.
    pub index: usize,
    /// Preset the scenario starts from.
    pub preset: String,
    /// Overrides applied to it, in order.
    pub sets: Vec<Override>,
    /// Placement seed.
    pub seed: u64,
    /// Run length in drive periods.
    pub periods: f64,
    /// Sampling interval in drive periods.
    pub sample_every: f64,
    /// Bead indices whose plate-frame positions are recorded.
    pub tracked: Vec<usize>,
}

impl Job {
    /// The job group (`fig45`, `omega`, ...): `jobs.csv`, dump file names.
    pub fn group(&self) -> &'static str {
        self.key.group().name()
    }

    /// What the job is, for people (e.g. `A=1.5 N=100 run 0`).
    pub fn label(&self) -> String {
        self.key.to_string()
    }

    /// The scenario of the job (preset, overrides, run settings, seed).
    pub fn scenario(&self) -> Result<Scenario, PaperError> {
        let base = Scenario::preset(&self.preset)
            .ok_or_else(|| PaperError::UnknownPreset(self.preset.clone()))?;
        let mut table = base.to_table();
        let run = [
            Override::float("periods", self.periods),
            Override::float("sample_every", self.sample_every),
            Override::int("seed", self.seed as i64),
        ];
        let invalid = |source| PaperError::Scenario {
            label: self.label(),
            source,
        };
        for s in self.sets.iter().chain(&run) {
            s.apply(&mut table).map_err(invalid)?;
        }
        Scenario::from_table(table).map_err(invalid)
    }

    /// The `swirl run` command of the same scenario and seed.
    pub fn command(&self) -> String {
        let mut c = format!("swirl run --preset {}", self.preset);
        for s in &self.sets {
            c += &format!(" --set {s}");
        }
        c + &format!(
            " --periods {} --sample-every {} --seed {}",
            self.periods, self.sample_every, self.seed
        )
    }

    /// Steps of the run.
    pub fn steps(&self) -> Result<u64, PaperError> {
        let s = self.scenario()?;
        let dt = s
            .resolved()
            .map_err(|source| PaperError::Scenario {
                label: self.label(),
                source,
            })?
            .dt;
        Ok(Plan::new(&s, dt).total_steps)
    }
}

/// A job's recorded table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JobResult {
    /// The job.
    pub job: Job,
    /// Column names.
    pub columns: Vec<String>,
    /// One row per sample.
    pub rows: Vec<Vec<f64>>,
    /// Step error, if the run stopped early (rows up to then are kept).
    pub failed: Option<String>,
    /// Wall time of the run (s).
    pub wall_s: f64,
    /// Beads times steps run.
    pub bead_steps: f64,
    /// The kernel's state digest at the end of the run (16 hex digits).
    pub state_digest: String,
}

impl JobResult {
    /// A completed run made of given rows, for the analyses' tests.
    #[cfg(test)]
    pub fn synthetic(job: Job, columns: Vec<String>, rows: Vec<Vec<f64>>) -> Self {
        JobResult {
            job,
            columns,
            rows,
            failed: None,
            wall_s: 0.0,
            bead_steps: 0.0,
            state_digest: format!("{:016x}", 0),
        }
    }

    /// Column `name`, if present.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let c = self.columns.iter().position(|n| n == name)?;
        Some(self.rows.iter().filter_map(|r| r.get(c).copied()).collect())
    }

    /// Column `name`, or an empty vector.
    pub fn column_or_empty(&self, name: &str) -> Vec<f64> {
        self.column(name).unwrap_or_default()
    }
}

/// The unit and meaning of a job table's column `name` (`job.csv`):
/// one of [`COLUMNS`], of the energy section's ledger columns, or an
/// indexed column (`dist_k` per intruder, `x_i` and `y_i` per tracked
/// bead). `None` for any other name: a column without a known unit is
/// never written.
pub fn job_column(name: &str) -> Option<swirl_host::units::Column> {
    let (unit, meaning) = match name {
        "t" => ("s", "simulated time".to_owned()),
        "cm_x" | "cm_y" => (
            "cm",
            format!("{name} of the background centre of mass, plate frame"),
        ),
        "r_cm" => (
            "cm",
            "distance of the centre of mass from the plate centre".into(),
        ),
        "theta_deg" => (
            "deg",
            "phase lag of the centre of mass behind the drive".into(),
        ),
        "w_s" => ("1/s", "cluster spin about the centre of mass".into()),
        "e_cm" => ("erg", format!("{name}: kinetic energy")),
        "v_cm_r" => ("cm/s", "radial velocity of the centre of mass".into()),
        "v_r" | "v_r_abs" | "v_r_rms" | "v_rel_abs" => {
            ("cm/s", format!("{name}: bead-averaged velocity"))
        }
        "ke_plate" => ("erg", "kinetic energy in the plate frame (ledger)".into()),
        "u_elastic" => ("erg", "elastic energy of every contact (ledger)".into()),
        n if crate::energy::LEDGER_COLUMNS.contains(&n) => {
            ("erg", format!("{n}: work since the start (ledger)"))
        }
        n if indexed(n, "dist_") => (
            "cm",
            format!("{n}: intruder distance from the centre of mass"),
        ),
        n if indexed(n, "x_") || indexed(n, "y_") => {
            ("cm", format!("{n}: tracked bead position, plate frame"))
        }
        _ => return None,
    };
    Some(crate::report::col(name, unit, meaning))
}

/// Whether `name` is `prefix` and a bead or intruder index.
fn indexed(name: &str, prefix: &str) -> bool {
    name.strip_prefix(prefix)
        .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
}

/// A job's row of `sim` at sample `s`.
fn row(sim: &dyn Simulation, s: &Sample, tracked: &[usize]) -> Vec<f64> {
    let o = &s.obs;
    let (c, vc) = (o.cm, o.cm_velocity);
    let (mut n, mut abs, mut sq, mut rel) = (0.0, 0.0, 0.0, 0.0);
    for b in (0..sim.len()).filter_map(|i| sim.bead(i)) {
        if b.intruder {
            continue;
        }
        let [x, y] = b.position;
        let r = x.hypot(y);
        if r > 0.0 {
            let vr = (x * b.velocity[0] + y * b.velocity[1]) / r;
            abs += vr.abs();
            sq += vr * vr;
        }
        let (dx, dy) = (x - c[0], y - c[1]);
        let dr = dx.hypot(dy);
        if dr > 0.0 {
            rel += (dx * (b.velocity[0] - vc[0]) + dy * (b.velocity[1] - vc[1])).abs() / dr;
        }
        n += 1.0;
    }
    let n: f64 = if n > 0.0 { n } else { 1.0 };
    let v_cm_r = if o.r_cm > 0.0 {
        (c[0] * vc[0] + c[1] * vc[1]) / o.r_cm
    } else {
        0.0
    };
    let mut v = swirl_host::run::output::observable_row(o).to_vec();
    v.extend([abs / n, (sq / n).sqrt(), v_cm_r, rel / n]);
    v.extend_from_slice(&s.intruders);
    for &i in tracked {
        let p = sim.bead(i).map_or([0.0, 0.0], |b| b.position);
        v.extend(p);
    }
    if let Some(t) = sim.energy() {
        v.extend(t.work);
        v.extend([t.kinetic, t.elastic]);
    }
    v
}

/// The driver's hooks of a job: a row per sample, a frame per dump
/// interval, progress as step increments.
struct Table<'a> {
    tracked: &'a [usize],
    rows: Vec<Vec<f64>>,
    xyz: Option<(BufWriter<File>, &'a Path)>,
    tick: &'a (dyn Fn(u64) + Sync),
    done: u64,
}

impl Hooks for Table<'_> {
    fn sample(&mut self, sim: &dyn Simulation, sample: Sample) -> Result<(), RunError> {
        self.rows.push(row(sim, &sample, self.tracked));
        Ok(())
    }
    /// A dump that cannot be written is [`RunError::Write`]: the command's
    /// failure, not the job's.
    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), RunError> {
        let Some((out, path)) = &mut self.xyz else {
            return Ok(());
        };
        write_state(out, sim).map_err(|source| RunError::Write {
            path: path.to_path_buf(),
            source,
        })
    }
    fn progress(&mut self, done: u64) {
        (self.tick)(done - self.done);
        self.done = done;
    }
}

/// Runs one job; `dump` is `(every periods, file)` for an XYZ dump.
pub fn run_job(
    job: &Job,
    dump: Option<(f64, &Path)>,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<JobResult, PaperError> {
    let scenario = job.scenario()?;
    // The energy section's jobs step with the ledger (the same steps).
    let ledgered = job.key.group() == crate::Group::Energy;
    let mut world = if ledgered {
        build_ledgered(&scenario, job.seed, scenario.run.scalar)
    } else {
        build(&scenario, job.seed, scenario.run.scalar)
    }
    .map_err(PaperError::Build)?;
    let dt = world.resolved().dt;
    let plan = Plan::new(&scenario, dt);
    let mut columns: Vec<String> = COLUMNS.iter().map(|s| (*s).to_owned()).collect();
    columns.extend((0..scenario.intruders.len()).map(|k| format!("dist_{k}")));
    for i in &job.tracked {
        columns.push(format!("x_{i}"));
        columns.push(format!("y_{i}"));
    }
    if ledgered {
        columns.extend(crate::energy::LEDGER_COLUMNS.map(str::to_owned));
    }
    let xyz = dump
        .map(|(_, path)| {
            File::create(path)
                .map(|f| (BufWriter::new(f), path))
                .map_err(|source| PaperError::DumpCreate {
                    path: path.to_owned(),
                    source,
                })
        })
        .transpose()?;
    let schedule = Schedule {
        dump_every: dump.map(|(every, _)| dump_steps(every, scenario.period(), dt)),
        ..Schedule::default()
    };
    let mut table = Table {
        tracked: &job.tracked,
        rows: Vec::new(),
        xyz,
        tick,
        done: 0,
    };
    let start = Instant::now();
    let outcome = drive(
        world.as_mut(),
        &plan,
        schedule,
        &AtomicBool::new(false),
        &mut table,
    );
    let outcome = match outcome {
        Err(e @ RunError::Write { .. }) => return Err(PaperError::Write(e)),
        other => other,
    };
    if let Some((out, path)) = &mut table.xyz {
        out.flush().map_err(|source| PaperError::DumpFlush {
            path: path.to_path_buf(),
            source,
        })?;
    }
    let failed = outcome.err().map(|e| e.to_string());
    if failed.is_some() {
        tick(plan.total_steps.saturating_sub(table.done));
    }
    Ok(JobResult {
        job: job.clone(),
        columns,
        rows: table.rows,
        failed,
        wall_s: start.elapsed().as_secs_f64(),
        bead_steps: world.steps() as f64 * world.len() as f64,
        state_digest: format!("{:016x}", world.state_digest()),
    })
}

/// Runs `jobs` in parallel on `threads` threads (0: rayon's default) with
/// one progress bar over all their steps; results in the order of `jobs`.
/// `dump_dir` with `dump_every` writes `DIR/<group>-<index>.xyz` per job.
pub fn run_all(
    jobs: &[Job],
    threads: usize,
    progress: bool,
    dump: Option<(f64, &Path)>,
) -> Result<Vec<JobResult>, PaperError> {
    let mut sizes = Vec::with_capacity(jobs.len());
    for j in jobs {
        let steps = j.steps()?;
        let beads = j.scenario()?.total_beads() as u64;
        sizes.push(pool::Size {
            steps,
            cost: steps.saturating_mul(beads),
        });
    }
    pool::run_all(&sizes, threads, progress, |i, tick| {
        let j = &jobs[i];
        let path =
            dump.map(|(every, dir)| (every, dir.join(format!("{}-{:04}.xyz", j.group(), j.index))));
        // Every failure of a job is the command's runtime failure.
        run_job(j, path.as_ref().map(|(e, p)| (*e, p.as_path())), tick)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every column a job's table can hold has its unit; a name the table
    /// never holds has none, so it cannot be written with a guessed one.
    #[test]
    fn every_job_column_has_a_unit_and_no_other_does() {
        let indexed = ["dist_0", "dist_12", "x_0", "y_374"];
        let known = COLUMNS
            .iter()
            .chain(crate::energy::LEDGER_COLUMNS.iter())
            .chain(indexed.iter());
        for name in known {
            assert!(job_column(name).is_some(), "{name}");
        }
        for name in ["v_bogus", "dist_", "x_a", "w_", "kinetic_energy", "T"] {
            assert!(job_column(name).is_none(), "{name}");
        }
        assert_eq!(job_column("x_3").map(|c| c.name), Some("x_3".to_owned()));
    }
}
