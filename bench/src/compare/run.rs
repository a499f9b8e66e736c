//! The measuring: the trajectory check from a kicked state, then the
//! interleaved timed runs of every swirl scalar and LAMMPS deck.

use super::measured::{Agreement, Measured};
use super::{Plan, Report, SAME_TRAJECTORY};
use crate::cases::Case;
use crate::check::{deviation, kicked, read_state, write_state};
use crate::harness::{Bench, SwirlRun};
use crate::lammps::{self, Drive, Job};
use crate::table::sig;
use crate::worker::{Precision, placed_positions};
use std::path::{Path, PathBuf};

/// Where a group of runs on one case starts, and the files that say so.
struct Start {
    /// Tells the groups apart in file names (`check`, `timed`).
    tag: &'static str,
    /// The state for swirl's `--initial`, or `None` to place with the seed.
    initial: Option<PathBuf>,
    /// LAMMPS data file with the same state.
    data: PathBuf,
}

impl Start {
    /// Writes the files for starting from `state`; `kicked` states are
    /// also handed to swirl (a placed state at rest is re-placed there).
    fn write(
        bench: &Bench,
        case: &Case,
        tag: &'static str,
        state: &[[f64; 4]],
        kicked: bool,
        lmp: bool,
    ) -> Result<Self, String> {
        let data = bench.dir.join(format!("{}.{tag}.data", case.name));
        if lmp {
            lammps::write_data(&data, case, state)?;
        }
        let initial = if kicked {
            let path = bench.dir.join(format!("{}.{tag}.state", case.name));
            write_state(&path, state)?;
            Some(path)
        } else {
            None
        };
        Ok(Self { tag, initial, data })
    }
}

/// The LAMMPS decks of the plan (none without `lmp`).
fn decks<'a>(plan: &Plan<'a>) -> &'a [Drive] {
    if plan.lmp.is_some() { plan.drives } else { &[] }
}

/// Runs the plan: the trajectory check, then the interleaved timed runs.
pub fn run(bench: &Bench, plan: &Plan<'_>) -> Result<Report, String> {
    let lmp = plan.lmp.is_some();
    let mut measured = Vec::with_capacity(plan.cases.len());
    for case in plan.cases {
        let positions = placed_positions(case, bench.seed)?;
        let at_rest: Vec<[f64; 4]> = positions.iter().map(|p| [p[0], p[1], 0.0, 0.0]).collect();
        let speed = case.params.amplitude * case.params.omega;
        let state = kicked(&positions, speed, bench.seed);
        let check = Start::write(bench, case, "check", &state, true, lmp)?;
        let timed = Start::write(bench, case, "timed", &at_rest, false, lmp)?;
        eprintln!(
            "{}: trajectory check, {} steps",
            case.name, plan.check_steps
        );
        for &p in plan.scalars {
            let dump = bench.dump_path(case, p, check.tag);
            bench.swirl(&SwirlRun {
                case,
                precision: p,
                cpus: "0",
                threads: 1,
                in_turn: (1, false),
                warmup: 0,
                steps: plan.check_steps,
                initial: check.initial.as_deref(),
                dump: Some(dump.as_path()),
            })?;
        }
        for &drive in decks(plan) {
            job(bench, plan, case, &check, drive, 0, plan.check_steps).run()?;
        }
        let early = read_agreement(bench, plan, case, &check)?;
        measured.push((
            timed,
            Measured {
                case: case.clone(),
                swirl: plan.scalars.iter().map(|&p| (p, Vec::new())).collect(),
                lammps: decks(plan).iter().map(|&d| (d, Vec::new())).collect(),
                late: early.clone(),
                early,
            },
        ));
    }
    for rep in 0..plan.runs {
        for (timed, m) in &mut measured {
            timed_round(bench, plan, rep, timed, m)?;
        }
    }
    let measured: Vec<Measured> = measured.into_iter().map(|(_, m)| m).collect();
    let same_physics = measured
        .iter()
        .all(|m| m.early.lammps.iter().all(|(_, d)| d.max <= SAME_TRAJECTORY));
    Ok(Report {
        markdown: super::render::render(bench, plan, &measured),
        same_physics,
        measured,
    })
}

/// One timed run of every side of `m`'s case; the first round also
/// compares the end states.
fn timed_round(
    bench: &Bench,
    plan: &Plan<'_>,
    rep: usize,
    timed: &Start,
    m: &mut Measured,
) -> Result<(), String> {
    let case = m.case.clone();
    let per = |seconds: f64| 1e9 * seconds / (plan.steps as f64 * case.beads as f64);
    for (p, samples) in &mut m.swirl {
        let p = *p;
        let dump = bench.dump_path(&case, p, timed.tag);
        let s = bench.swirl(&SwirlRun {
            case: &case,
            precision: p,
            cpus: "0",
            threads: 1,
            in_turn: (1, false),
            warmup: bench.warmup,
            steps: plan.steps,
            initial: None,
            dump: (rep == 0).then_some(dump.as_path()),
        })?;
        eprintln!(
            "run {}/{} {} swirl {}: {} CPU ns/bead-step",
            rep + 1,
            plan.runs,
            case.name,
            p.name(),
            sig(per(s.cpu_seconds))
        );
        samples.push(s);
    }
    for (drive, outcomes) in &mut m.lammps {
        let o = job(bench, plan, &case, timed, *drive, bench.warmup, plan.steps).run()?;
        eprintln!(
            "run {}/{} {} LAMMPS {}: {} CPU ns/bead-step",
            rep + 1,
            plan.runs,
            case.name,
            drive.fix(),
            sig(per(o.cpu_seconds))
        );
        outcomes.push(o);
    }
    if rep == 0 {
        m.late = read_agreement(bench, plan, &case, timed)?;
    }
    Ok(())
}

/// Compares the end-state dumps the runs from `start` left behind.
fn read_agreement(
    bench: &Bench,
    plan: &Plan<'_>,
    case: &Case,
    start: &Start,
) -> Result<Agreement, String> {
    let d = case.params.bead_radius;
    let f64_state = read_state(&bench.dump_path(case, Precision::F64, start.tag))?;
    let mut swirl = Vec::with_capacity(plan.scalars.len());
    for &p in plan.scalars.iter().filter(|&&p| p != Precision::F64) {
        let state = read_state(&bench.dump_path(case, p, start.tag))?;
        swirl.push((p, deviation(&state, &f64_state, d)?));
    }
    let mut lammps = Vec::new();
    for &drive in decks(plan) {
        let path = job(bench, plan, case, start, drive, 0, 0).dump_path();
        lammps.push((drive, deviation(&lammps::read_dump(&path)?, &f64_state, d)?));
    }
    Ok(Agreement { swirl, lammps })
}

fn job<'a>(
    bench: &'a Bench,
    plan: &Plan<'a>,
    case: &'a Case,
    start: &'a Start,
    drive: Drive,
    warmup: u64,
    steps: u64,
) -> Job<'a> {
    Job {
        lmp: plan.lmp.unwrap_or(Path::new("lmp")),
        pinning: bench.pinning,
        dir: &bench.dir,
        case,
        warmup,
        steps,
        skin: plan.skin,
        drive,
        data: &start.data,
        tag: start.tag,
    }
}
