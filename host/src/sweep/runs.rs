//! The runs of a sweep: one per grid point and seed, each reduced as it
//! goes (no stored samples) to the time means of the observables and the
//! intruders' drift; run in parallel ([`crate::run::pool`]).
//!
//! Run `i` is grid point `i / seeds` with seed `base + i % seeds`, `base`
//! the scenario's `seed` at that point; so every seed is reused at every
//! point, and a run's result depends only on its point and seed, never on
//! which thread, shard or machine ran it.

use super::grid::Grid;
use crate::run::output::MeanSums;
use crate::run::{Hooks, Plan, Sample, Schedule, Simulation, build, drive, pool};
use crate::scenario::{Scenario, apply_override};
use crate::stats::LineSums;
use crate::stats::mean::TimeMean;
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;
use toml::Table;

/// The observables every run reports, before the per-intruder ones:
/// time means over the averaging window (`average_from` to the end).
pub const OBSERVABLES: [&str; 7] = [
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
    /// The base scenario as TOML (overrides applied, no `[sweep]`).
    pub scenario: String,
    /// The grid.
    pub grid: Grid,
    /// Seeds per grid point (`>= 1`).
    pub seeds: usize,
}

/// One run's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Run index (`point * seeds + replica`).
    pub index: usize,
    /// Placement seed.
    pub seed: u64,
    /// One value per observable ([`observables`]); empty if it failed.
    pub values: Vec<f64>,
    /// Step error, if the run failed.
    pub failed: Option<String>,
    /// Beads times steps (for the rate printed at the end).
    pub bead_steps: f64,
}

impl Definition {
    /// Runs in the sweep.
    pub fn runs(&self) -> usize {
        self.grid.len() * self.seeds
    }

    /// The scenario of run `i`: base, point overrides, seed.
    pub fn scenario(&self, i: usize) -> Result<Scenario, String> {
        let mut table: Table = self.scenario.parse().map_err(|e| format!("{e}"))?;
        let point = i / self.seeds;
        for s in self.grid.overrides(point) {
            apply_override(&mut table, &s).map_err(|e| e.to_string())?;
        }
        let at = |e: String| {
            let what = self.grid.overrides(point).join(" ");
            if what.is_empty() {
                e
            } else {
                format!("{what}: {e}")
            }
        };
        let base = Scenario::from_table(table.clone()).map_err(|e| at(e.to_string()))?;
        let seed = base.run.seed + (i % self.seeds) as u64;
        apply_override(&mut table, &format!("seed={seed}")).map_err(|e| e.to_string())?;
        Scenario::from_table(table).map_err(|e| at(e.to_string()))
    }

    /// Checks every point's scenario and that all have the same number of
    /// intruders; returns that number.
    pub fn check(&self) -> Result<usize, String> {
        let mut intruders = None;
        for p in 0..self.grid.len() {
            let s = self.scenario(p * self.seeds + self.seeds - 1)?;
            s.resolved()
                .map_err(|e| format!("{}: {e}", self.grid.overrides(p).join(" ")))?;
            match intruders {
                None => intruders = Some(s.intruders.len()),
                Some(k) if k != s.intruders.len() => {
                    return Err("the sweep changes the number of intruders between points".into());
                }
                Some(_) => {}
            }
        }
        Ok(intruders.unwrap_or(0))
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
    fn sample(&mut self, _sim: &dyn Simulation, s: Sample) -> Result<(), String> {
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
pub fn run_one(
    def: &Definition,
    i: usize,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<RunResult, String> {
    let s = def.scenario(i)?;
    let mut sim = build(&s, s.run.seed, s.run.scalar).map_err(|e| e.to_string())?;
    let plan = Plan::new(&s, sim.resolved().dt);
    let from = s.average_from();
    let mut r = Reduction {
        means: MeanSums::new(from),
        intruders: vec![(TimeMean::new(from), LineSums::default()); s.intruders.len()],
        from,
        tick,
        done: 0,
    };
    let outcome = drive(
        sim.as_mut(),
        &plan,
        Schedule::default(),
        &AtomicBool::new(false),
        &mut r,
    );
    let bead_steps = sim.steps() as f64 * sim.len() as f64;
    if let Err(e) = outcome {
        tick(plan.total_steps.saturating_sub(r.done));
        return Ok(RunResult {
            index: i,
            seed: s.run.seed,
            values: Vec::new(),
            failed: Some(e),
            bead_steps,
        });
    }
    let m = r
        .means
        .means()
        .ok_or("the averaging window holds no sample")?;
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
        failed: None,
        bead_steps,
    })
}

/// Runs `indices` of `def` on `threads` threads (0: all cores) under one
/// progress bar over their steps; results in the order of `indices`.
pub fn run_all(
    def: &Definition,
    indices: &[usize],
    threads: usize,
    progress: bool,
) -> Result<Vec<RunResult>, String> {
    let mut sizes = Vec::with_capacity(indices.len());
    for &i in indices {
        let s = def.scenario(i)?;
        let steps = Plan::new(&s, s.resolved().map_err(|e| e.to_string())?.dt).total_steps;
        sizes.push(pool::Size {
            steps,
            cost: steps.saturating_mul(s.total_beads() as u64),
        });
    }
    pool::run_all(&sizes, threads, progress, |j, tick| {
        run_one(def, indices[j], tick)
    })
}

impl crate::shard::Sharded for Definition {
    type Result = RunResult;
    const FORMAT: &'static str = "swirl-sweep-shard/1";
    const WHOLE: &'static str = "sweep";
    const ITEM: &'static str = "run";
    const PARTS: &'static str = "scenario, axes or seeds";
    fn total(&self) -> usize {
        self.runs()
    }
    fn index(result: &RunResult) -> usize {
        result.index
    }
}
