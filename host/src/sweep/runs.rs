//! The runs of a sweep: one per grid point and seed, each reduced as it
//! goes (no stored samples) to the time means of the observables and the
//! intruders' drift; run in parallel ([`crate::run::pool`]).
//!
//! Run `i` is grid point `i / seeds` with seed `base + i % seeds`, `base`
//! the scenario's `seed` at that point; so every seed is reused at every
//! point, and a run's result depends only on its point and seed, never on
//! which thread, shard or machine ran it.

use super::fields::RunFields;
use super::grid::Grid;
use super::{ResultError, RunFailure, SweepError};
use crate::fields::plan::{Plan as FieldsPlan, Request};
use crate::fields::sampled::Sampled;
use crate::run::output::MeanSums;
use crate::run::{Hooks, Plan, RunError, Sample, Schedule, Simulation, build, drive, pool};
use crate::scenario::{Override, Scenario};
use crate::shard;
use crate::stats::LineSums;
use crate::stats::mean::TimeMean;
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;

/// The observables every run reports, before the per-intruder ones:
/// time means over the averaging window (`average_from` to the end).
pub(crate) const OBSERVABLES: [&str; 7] = [
    "r_cm",
    "theta_deg",
    "theta_resultant",
    "w_s",
    "e_cm",
    "v_r",
    "kinetic_energy",
];

/// The observable names of a sweep with `intruders` intruders: then, per
/// intruder `k`, `r_intruder_k` (time mean of its distance from the
/// background CM) and `drift_k` (least-squares slope of that distance over
/// the averaging window, length/time).
pub fn observables(intruders: usize) -> Vec<String> {
    OBSERVABLES
        .iter()
        .map(|s| (*s).to_owned())
        .chain((0..intruders).flat_map(|k| [format!("r_intruder_{k}"), format!("drift_{k}")]))
        .collect()
}

/// What a sweep is: the base scenario, the grid and the seeds per point.
/// Two shards belong together when their definitions are equal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Definition {
    /// The base scenario (overrides applied, no `[sweep]`); in files, its
    /// TOML text ([`Scenario::to_toml`]).
    #[serde(with = "scenario_as_toml")]
    pub scenario: Scenario,
    /// The grid.
    pub grid: Grid,
    /// Seeds per grid point (`>= 1`).
    pub seeds: usize,
    /// The fields every run takes (`--fields-every`), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fields: Option<Request>,
}

/// One run's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Run index (`point * seeds + replica`).
    pub(crate) index: usize,
    /// Placement seed.
    pub(crate) seed: u64,
    /// One value per observable ([`observables`]; NaN, `null` in JSON,
    /// where undefined); empty if it failed.
    #[serde(with = "nan_as_null")]
    pub(crate) values: Vec<f64>,
    /// The kernel's state digest at the end of the run (16 hex digits,
    /// as in `swirl run`'s `summary.json`).
    pub(crate) state_digest: String,
    /// Step error, if the run failed.
    pub failed: Option<String>,
    /// Beads times steps (for the rate printed at the end).
    pub bead_steps: f64,
    /// The run's radial profiles, if the sweep takes fields and the run
    /// finished.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) fields: Option<RunFields>,
}

/// A scenario in files as its TOML text.
mod scenario_as_toml {
    use crate::scenario::Scenario;
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(v: &Scenario, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&v.to_toml())
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Scenario, D::Error> {
        let text = String::deserialize(d)?;
        Scenario::from_toml_str(&text).map_err(D::Error::custom)
    }
}

/// `f64`s in JSON with NaN as `null` (JSON has no NaN).
mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub(crate) fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|x| (!x.is_nan()).then_some(*x)))
    }

    pub(crate) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let v: Vec<Option<f64>> = Vec::deserialize(d)?;
        Ok(v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
    }
}

impl Definition {
    /// Runs in the sweep.
    pub fn runs(&self) -> usize {
        self.grid.len() * self.seeds
    }

    /// Runs in the sweep, or why the definition (read from a file) is not
    /// one [`SweepArgs`](crate::sweep) could make: at least one seed, a
    /// valid grid, at most [`shard::MAX_ITEMS`] runs.
    pub fn total(&self) -> Result<usize, SweepError> {
        if self.seeds == 0 {
            return Err(SweepError::NoSeeds);
        }
        Grid::new(self.grid.axes.clone())?;
        self.grid
            .len()
            .checked_mul(self.seeds)
            .filter(|&n| n <= shard::MAX_ITEMS)
            .ok_or(SweepError::TooManyRuns {
                limit: shard::MAX_ITEMS,
            })
    }

    /// Whether `r` can be run [`RunResult::index`] of this sweep: its seed
    /// is that run's, it has a value per observable (none if it failed),
    /// and its state digest is one.
    pub(crate) fn check_result(&self, r: &RunResult) -> Result<(), SweepError> {
        let s = self.scenario(r.index)?;
        let bad = |why: ResultError| Err(SweepError::Result(why));
        if r.seed != s.run.seed {
            return bad(ResultError::Seed {
                got: r.seed,
                want: s.run.seed,
            });
        }
        let want = observables(s.intruders.len()).len();
        let got = r.values.len();
        match &r.failed {
            None if got != want => return bad(ResultError::Values { got, want }),
            Some(_) if got > 0 => return bad(ResultError::FailedWithValues(got)),
            _ => {}
        }
        if !shard::is_state_digest(&r.state_digest) {
            return bad(ResultError::Digest(crate::text::clip(&r.state_digest)));
        }
        if !(r.bead_steps.is_finite() && r.bead_steps >= 0.0) {
            return bad(ResultError::BeadSteps(r.bead_steps));
        }
        let rings = self
            .fields_plan(r.index, &s)?
            .map(|f| (f.empty.spec.rings(), f.empty.plate.cells));
        match (&r.fields, rings, &r.failed) {
            (None, None, _) | (None, Some(_), Some(_)) => Ok(()),
            (Some(_), None, _) => bad(ResultError::UnaskedFields),
            (Some(_), Some(_), Some(_)) => bad(ResultError::FailedWithFields),
            (None, Some(_), None) => bad(ResultError::NoFields),
            (Some(f), Some((want, _)), None) if f.plate.len() != want || f.cm.len() != want => {
                bad(ResultError::Rings {
                    plate: f.plate.len(),
                    cm: f.cm.len(),
                    want,
                })
            }
            (Some(f), Some((_, cells)), None) if !f.map.fits(cells) => bad(ResultError::Map {
                cells: f.map.cells,
                phi: f.map.phi.len(),
                temperature: f.map.temperature.len(),
                want: cells,
            }),
            (Some(_), Some(_), None) => Ok(()),
        }
    }

    /// The scenario of run `i`: base, point overrides, seed.
    pub fn scenario(&self, i: usize) -> Result<Scenario, SweepError> {
        if self.seeds == 0 {
            return Err(SweepError::NoSeeds);
        }
        let point = i / self.seeds;
        let at = self.grid.labels(point);
        let mut table = self.scenario.to_table();
        for o in self.grid.overrides(point) {
            o.apply(&mut table).map_err(|e| SweepError::at(&at, e))?;
        }
        let base = Scenario::from_table(table.clone()).map_err(|e| SweepError::at(&at, e))?;
        let seed = base
            .run
            .seed
            .checked_add((i % self.seeds) as u64)
            .and_then(|s| i64::try_from(s).ok())
            .ok_or(RunFailure::SeedOverflow(i))?;
        Override::int("seed", seed)
            .apply(&mut table)
            .map_err(|e| SweepError::at(&at, e))?;
        Scenario::from_table(table).map_err(|e| SweepError::at(&at, e))
    }

    /// The fields plan of run `i`, of scenario `s`, if the sweep takes
    /// fields.
    pub(crate) fn fields_plan(
        &self,
        i: usize,
        s: &Scenario,
    ) -> Result<Option<FieldsPlan>, SweepError> {
        let Some(request) = &self.fields else {
            return Ok(None);
        };
        let at = self.grid.labels(i / self.seeds);
        let dt = s.resolved().map_err(|e| SweepError::at(&at, e))?.dt;
        let steps = Plan::new(s, dt).total_steps;
        request
            .plan(s, dt, steps)
            .map(Some)
            .map_err(|source| SweepError::fields_at(&at, source))
    }

    /// Checks every point's scenario (and its fields plan) and that all
    /// have the same number of intruders; returns that number.
    pub fn check(&self) -> Result<usize, SweepError> {
        let mut intruders = None;
        for p in 0..self.grid.len() {
            let s = self.scenario(p * self.seeds + self.seeds - 1)?;
            s.resolved()
                .map_err(|e| SweepError::at(&self.grid.labels(p), e))?;
            self.fields_plan(p * self.seeds, &s)?;
            match intruders {
                None => intruders = Some(s.intruders.len()),
                Some(k) if k != s.intruders.len() => return Err(SweepError::IntruderCount),
                Some(_) => {}
            }
        }
        Ok(intruders.unwrap_or(0))
    }
}

impl shard::Sharded for Definition {
    type Result = RunResult;
    const FORMAT: &'static str = "swirl-sweep-shard/2";
    const WHOLE: &'static str = "sweep";
    const ITEM: &'static str = "run";
    const PARTS: &'static str = "scenario, axes or seeds";
    type Invalid = SweepError;
    fn total(&self) -> Result<usize, SweepError> {
        Definition::total(self)
    }
    fn index(result: &RunResult) -> usize {
        result.index
    }
    fn check(&self, result: &RunResult) -> Result<(), SweepError> {
        self.check_result(result)
    }
}

/// The driver's hooks of a sweep run: its time means and, per intruder,
/// the time mean and least-squares slope of its distance from the CM,
/// accumulated sample by sample (memory does not grow with the run).
struct Reduction<'a> {
    means: MeanSums,
    /// Per intruder: time mean over `(from, end]`, slope over `[from, end]`.
    intruders: Vec<(TimeMean, LineSums)>,
    from: f64,
    tick: &'a (dyn Fn(u64) + Sync),
    done: u64,
}

impl Hooks for Reduction<'_> {
    fn sample(&mut self, _sim: &dyn Simulation, s: Sample) -> Result<(), RunError> {
        self.means.add(&s);
        let t = s.obs.time;
        for (k, (mean, line)) in self.intruders.iter_mut().enumerate() {
            let d = s.intruders.get(k).copied().unwrap_or(f64::NAN);
            mean.add(t, d);
            if t >= self.from {
                line.add(t, d);
            }
        }
        Ok(())
    }
    fn progress(&mut self, done: u64) {
        (self.tick)(done - self.done);
        self.done = done;
    }
}

/// Runs run `i` of `def`; `tick(n)` after each `n` steps.
pub(crate) fn run_one(
    def: &Definition,
    i: usize,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<RunResult, SweepError> {
    let s = def.scenario(i)?;
    let mut sim = build(&s, s.run.seed, s.run.scalar).map_err(RunFailure::Build)?;
    let plan = Plan::new(&s, sim.resolved().dt);
    let from = s.average_from();
    let mut r = Reduction {
        means: MeanSums::new(from),
        intruders: vec![(TimeMean::new(from), LineSums::default()); s.intruders.len()],
        from,
        tick,
        done: 0,
    };
    let stop = AtomicBool::new(false);
    let (outcome, fields) = match def.fields_plan(i, &s)? {
        None => (
            drive(sim.as_mut(), &plan, Schedule::default(), &stop, &mut r),
            None,
        ),
        Some(f) => {
            let mut sampled = Sampled::new(sim.as_mut(), f.empty, f.every, f.from);
            let outcome = drive(&mut sampled, &plan, Schedule::default(), &stop, &mut r);
            (outcome, Some(RunFields::of(&sampled.fields)))
        }
    };
    let bead_steps = sim.steps() as f64 * sim.len() as f64;
    let state_digest = format!("{:016x}", sim.state_digest());
    if let Err(e) = outcome {
        tick(plan.total_steps.saturating_sub(r.done));
        return Ok(RunResult {
            index: i,
            seed: s.run.seed,
            values: Vec::new(),
            state_digest,
            failed: Some(e.to_string()),
            bead_steps,
            fields: None,
        });
    }
    let m = r.means.means().ok_or(RunFailure::NoSample(i))?;
    let mut values = vec![
        m.r_cm,
        m.theta_deg,
        m.theta_resultant,
        m.w_s,
        m.e_cm,
        m.v_r_mean,
        m.kinetic_energy,
    ];
    for (mean, line) in &r.intruders {
        let slope = if line.len() >= 2 {
            line.slope()
        } else {
            f64::NAN
        };
        values.extend([mean.mean().unwrap_or(f64::NAN), slope]);
    }
    Ok(RunResult {
        index: i,
        seed: s.run.seed,
        values,
        state_digest,
        failed: None,
        bead_steps,
        fields,
    })
}

/// Runs `indices` of `def` on `threads` threads (0: all cores) under one
/// progress bar over their steps; results in the order of `indices`.
pub fn run_all(
    def: &Definition,
    indices: &[usize],
    threads: usize,
    progress: bool,
) -> Result<Vec<RunResult>, SweepError> {
    let mut sizes = Vec::with_capacity(indices.len());
    for &i in indices {
        let s = def.scenario(i)?;
        let dt = s.resolved().map_err(|e| SweepError::at(&[], e))?.dt;
        let steps = Plan::new(&s, dt).total_steps;
        sizes.push(pool::Size {
            steps,
            cost: steps.saturating_mul(s.total_beads() as u64),
        });
    }
    pool::run_all(&sizes, threads, progress, |j, tick| {
        // Every failure of a run is the command's runtime failure.
        run_one(def, indices[j], tick).map_err(|e| match e {
            SweepError::Run(_) => e,
            e => SweepError::Run(RunFailure::Of(Box::new(e))),
        })
    })
}
