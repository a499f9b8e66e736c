//! swirl against LAMMPS: each case run as swirl f32, swirl f64, swirl fixed
//! (those of [`Plan::scalars`]) and LAMMPS, interleaved, `runs` times, every
//! child pinned to core 0; medians, ratios, the physics check and LAMMPS's
//! own timing breakdown.

use crate::cases::Case;
use crate::check::{Deviation, deviation, kicked, read_state, write_state};
use crate::harness::{Bench, SwirlRun};
use crate::lammps::{self, Job};
use crate::sample::Sample;
use crate::table::{Table, median, sig};
use crate::worker::{Precision, placed_positions};
use std::path::{Path, PathBuf};

/// What to compare.
pub struct Plan<'a> {
    /// The systems.
    pub cases: &'a [Case],
    /// The swirl scalars, in run order, without repeats; must hold
    /// `Precision::F64`, the reference of the trajectory check.
    pub scalars: &'a [Precision],
    /// Repetitions of each measurement (the median is reported).
    pub runs: usize,
    /// Timed steps per run.
    pub steps: u64,
    /// Steps of the trajectory check, from the placed beads with random
    /// velocities.
    pub check_steps: u64,
    /// `lmp`, if installed.
    pub lmp: Option<&'a Path>,
    /// LAMMPS neighbour skin (cm).
    pub skin: f64,
    /// How LAMMPS applies the drive.
    pub drive: lammps::Drive,
}

/// Largest per-bead distance (in `d`) between LAMMPS and swirl f64 after
/// the check steps that still counts as round-off. Measured (swirl375,
/// 2000 steps): 2e-10 d; swirl f32 against f64 1e-1 d; LAMMPS with the
/// bead-wall `gamma_n` 1 % off 2e-4 d, with `mu_C` 2 % off 1e-3 d, with
/// the bead-bead `gamma_n` of the wall 2e-1 d.
pub const SAME_TRAJECTORY: f64 = 1e-6;

/// End-state distances to swirl f64 (`d`).
#[derive(Clone)]
struct Agreement {
    /// Every other swirl scalar of the plan against f64 (round-off, not
    /// checked), in plan order.
    swirl: Vec<(Precision, Deviation)>,
    lammps: Option<Deviation>,
}

impl Agreement {
    /// The deviation of `precision` from f64, if it ran.
    fn of(&self, precision: Precision) -> Option<Deviation> {
        self.swirl
            .iter()
            .find(|(p, _)| *p == precision)
            .map(|(_, d)| *d)
    }
}

/// All measurements of one case.
struct Measured {
    case: Case,
    /// The timed runs of each scalar of the plan, in plan order.
    swirl: Vec<(Precision, Vec<Sample>)>,
    lammps: Vec<lammps::Outcome>,
    /// After the check steps from the kicked state.
    early: Agreement,
    /// At the end of the first timed window.
    late: Agreement,
}

/// The result: markdown sections, and whether every case passed the
/// trajectory check.
pub struct Report {
    /// Markdown.
    pub markdown: String,
    /// `false` if LAMMPS and swirl f64 parted by more than
    /// [`SAME_TRAJECTORY`] in some case.
    pub same_physics: bool,
}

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

/// Runs the plan: the trajectory check, then the interleaved timed runs.
pub fn run(bench: &Bench, plan: &Plan<'_>) -> Result<Report, String> {
    let lmp = plan.lmp.is_some();
    let mut measured = Vec::with_capacity(plan.cases.len());
    for case in plan.cases {
        let positions = placed_positions(case, bench.seed)?;
        let at_rest: Vec<[f64; 4]> = positions.iter().map(|p| [p[0], p[1], 0.0, 0.0]).collect();
        let speed = case.params.amplitude * case.params.omega;
        let check = Start::write(
            bench,
            case,
            "check",
            &kicked(&positions, speed, bench.seed),
            true,
            lmp,
        )?;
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
        if lmp {
            job(bench, plan, case, &check, 0, plan.check_steps).run()?;
        }
        let early = read_agreement(bench, plan, case, &check)?;
        measured.push((
            timed,
            Measured {
                case: case.clone(),
                swirl: plan.scalars.iter().map(|&p| (p, Vec::new())).collect(),
                lammps: Vec::new(),
                late: early.clone(),
                early,
            },
        ));
    }
    for rep in 0..plan.runs {
        for (timed, m) in &mut measured {
            let case = m.case.clone();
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
                    sig(s.cpu_ns_per_bead_step())
                );
                samples.push(s);
            }
            if lmp {
                let o = job(bench, plan, &case, timed, bench.warmup, plan.steps).run()?;
                eprintln!(
                    "run {}/{} {} LAMMPS: {} CPU ns/bead-step",
                    rep + 1,
                    plan.runs,
                    case.name,
                    sig(1e9 * o.cpu_seconds / (plan.steps as f64 * case.beads as f64))
                );
                m.lammps.push(o);
            }
            if rep == 0 {
                m.late = read_agreement(bench, plan, &case, timed)?;
            }
        }
    }
    let measured: Vec<Measured> = measured.into_iter().map(|(_, m)| m).collect();
    let same_physics = measured
        .iter()
        .all(|m| m.early.lammps.is_none_or(|d| d.max <= SAME_TRAJECTORY));
    Ok(Report {
        markdown: render(bench, plan, &measured),
        same_physics,
    })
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
    let lammps = match plan.lmp {
        Some(_) => {
            let path = job(bench, plan, case, start, 0, 0).dump_path();
            Some(deviation(&lammps::read_dump(&path)?, &f64_state, d)?)
        }
        None => None,
    };
    Ok(Agreement { swirl, lammps })
}

fn job<'a>(
    bench: &'a Bench,
    plan: &Plan<'a>,
    case: &'a Case,
    start: &'a Start,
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
        drive: plan.drive,
        data: &start.data,
        tag: start.tag,
    }
}

fn med(values: impl Iterator<Item = f64>) -> f64 {
    median(&values.collect::<Vec<_>>()).unwrap_or(f64::NAN)
}

/// Which clock a table uses.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Clock {
    /// Time on a CPU (does not count time other processes held the core).
    Cpu,
    /// Wall time.
    Wall,
}

/// The sides of a comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Side {
    Swirl(Precision),
    Lammps,
}

impl Side {
    /// `"swirl f32"`, ..., `"LAMMPS"`.
    fn label(self) -> String {
        match self {
            Side::Swirl(p) => format!("swirl {}", p.label()),
            Side::Lammps => "LAMMPS".into(),
        }
    }
}

/// A ratio column of the speed table: steps per second of `faster` over
/// those of `slower`, i.e. the cost per bead-step of `slower` over that of
/// `faster`.
struct Ratio {
    header: String,
    faster: Side,
    slower: Side,
    /// Decimals shown.
    digits: usize,
}

/// The ratio columns that the plan's sides allow: f32 and f64 against
/// LAMMPS (speed, > 1 = swirl faster), f32 against f64 (speed), and fixed
/// against f32 as a cost (> 1 = fixed slower; the goal is at most 2, docs/performance.md).
fn ratios(plan: &Plan<'_>) -> Vec<Ratio> {
    let has = |p| plan.scalars.contains(&p);
    let mut out = Vec::new();
    if plan.lmp.is_some() {
        for p in [
            Precision::F32,
            Precision::F64,
            Precision::F32Pairs,
            Precision::F64Pairs,
        ]
        .into_iter()
        .filter(|&p| has(p))
        {
            out.push(Ratio {
                header: format!("{} / LAMMPS", p.label()),
                faster: Side::Swirl(p),
                slower: Side::Lammps,
                digits: 1,
            });
        }
    }
    if has(Precision::F32) && has(Precision::F64) {
        out.push(Ratio {
            header: "f32 / f64".into(),
            faster: Side::Swirl(Precision::F32),
            slower: Side::Swirl(Precision::F64),
            digits: 2,
        });
    }
    for (f32, fixed) in [
        (Precision::F32, Precision::Fixed),
        (Precision::F32Pairs, Precision::FixedPairs),
    ] {
        if has(f32) && has(fixed) {
            out.push(Ratio {
                header: format!("{} cost / {} cost", fixed.label(), f32.label()),
                faster: Side::Swirl(f32),
                slower: Side::Swirl(fixed),
                digits: 2,
            });
        }
    }
    out
}

impl Measured {
    /// The timed runs of `precision` (empty if it did not run).
    fn samples(&self, precision: Precision) -> &[Sample] {
        self.swirl
            .iter()
            .find(|(p, _)| *p == precision)
            .map_or(&[], |(_, v)| v.as_slice())
    }

    /// Seconds of each timed run of `side` on `clock`.
    fn seconds(&self, side: Side, clock: Clock) -> Vec<f64> {
        match side {
            Side::Swirl(p) => self
                .samples(p)
                .iter()
                .map(|s| match clock {
                    Clock::Cpu => s.cpu_seconds,
                    Clock::Wall => s.seconds,
                })
                .collect(),
            Side::Lammps => self
                .lammps
                .iter()
                .map(|o| match clock {
                    Clock::Cpu => o.cpu_seconds,
                    Clock::Wall => o.seconds,
                })
                .collect(),
        }
    }
}

/// The sides of the plan: its swirl scalars, then LAMMPS if installed.
fn sides(plan: &Plan<'_>) -> Vec<Side> {
    let mut sides: Vec<Side> = plan.scalars.iter().map(|&p| Side::Swirl(p)).collect();
    if plan.lmp.is_some() {
        sides.push(Side::Lammps);
    }
    sides
}

/// Label of a side in a column header: `"f32"`, ..., `"LAMMPS"`.
fn short(side: Side) -> &'static str {
    match side {
        Side::Swirl(p) => p.label(),
        Side::Lammps => "LAMMPS",
    }
}

fn speed_table(plan: &Plan<'_>, measured: &[Measured], clock: Clock) -> String {
    let sides = sides(plan);
    let ratios = ratios(plan);
    let mut header = vec!["case".to_string(), "N".to_string()];
    header.extend(sides.iter().map(|&s| format!("{} steps/s", s.label())));
    header.extend(sides.iter().map(|&s| format!("{} ns/bead-step", short(s))));
    header.extend(ratios.iter().map(|r| r.header.clone()));
    let mut t = Table::new(header);
    for m in measured {
        let n = m.case.beads as f64;
        let sps = |side| {
            med(m
                .seconds(side, clock)
                .into_iter()
                .map(|s| plan.steps as f64 / s))
        };
        let mut row = vec![m.case.name.clone(), m.case.beads.to_string()];
        row.extend(sides.iter().map(|&s| sig(sps(s))));
        row.extend(sides.iter().map(|&s| sig(1e9 / (sps(s) * n))));
        row.extend(
            ratios
                .iter()
                .map(|r| format!("{:.*}×", r.digits, sps(r.faster) / sps(r.slower),)),
        );
        t.row(row);
    }
    t.render()
}

fn runs_table(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut t = Table::new([
        "case",
        "side",
        "CPU ns/bead-step, each run",
        "wall ns/bead-step, each run",
    ]);
    for m in measured {
        let per = |s: f64| 1e9 * s / (plan.steps as f64 * m.case.beads as f64);
        let list = |v: Vec<f64>| {
            v.into_iter()
                .map(|s| sig(per(s)))
                .collect::<Vec<_>>()
                .join(", ")
        };
        for side in sides(plan) {
            t.row([
                m.case.name.clone(),
                side.label(),
                list(m.seconds(side, Clock::Cpu)),
                list(m.seconds(side, Clock::Wall)),
            ]);
        }
    }
    t.render()
}

/// What the swirl scalars and ratio columns are, for the text above the
/// tables.
fn legend(plan: &Plan<'_>) -> String {
    let mut out = String::new();
    if plan.scalars.contains(&Precision::Fixed) {
        out.push_str(&format!(
            " `fixed` is the kernel's default fixed-point scalar `Fixed` (`{}`: 48 fraction \
             bits, saturating arithmetic).",
            Precision::Fixed.name()
        ));
    }
    if plan.scalars.iter().any(|p| p.pair_list()) {
        out.push_str(
            " `-pairs`: the same scalar in a `PairListWorld` (a neighbour list with a skin, \
             room for 4 pairs per bead), which steps to the same bits as the plain world.",
        );
    }
    if !ratios(plan).is_empty() {
        out.push_str(
            " Ratios `a / b` are steps per second of `a` over those of `b` (> 1: `a` is \
             faster); `fixed cost / f32 cost` is fixed's ns per bead-step over f32's \
             (2.00× = fixed takes twice as long).",
        );
    }
    out
}

fn render(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let with_lammps = plan.lmp.is_some();
    let swirl: Vec<String> = plan
        .scalars
        .iter()
        .map(|&p| Side::Swirl(p).label())
        .collect();
    let mut out = format!(
        "### swirl vs LAMMPS, one core\n\n\
         Median of {} interleaved runs ({}{}), {} timed steps after {} \
         untimed warm-up steps, every run in its own process{}. \
         Same beads (seed {}), `k`, damping, `dt` and drive on both sides. \
         Time on the CPU (swirl: the thread's `schedstat` run time; LAMMPS: its loop time \
         times its `% CPU use`), so that other processes sharing the core do not count.{}\n\n",
        plan.runs,
        swirl.join(", "),
        if with_lammps {
            format!(", LAMMPS with its drive as `fix {}`", plan.drive.fix())
        } else {
            String::new()
        },
        plan.steps,
        bench.warmup,
        match bench.pinning {
            crate::pin::Pinning::Taskset => " pinned to core 0 (`taskset -c 0`)",
            crate::pin::Pinning::None => ", **not pinned** (`taskset` not available)",
        },
        bench.seed,
        legend(plan),
    );
    out.push_str(&speed_table(plan, measured, Clock::Cpu));
    if !with_lammps {
        out.push_str(
            "\nLAMMPS column left out: `lmp` is not on PATH. \
             Install it with `apt-get install lammps` (Debian/Ubuntu) and re-run.\n",
        );
    }
    out.push_str("\nThe same runs on the wall clock:\n\n");
    out.push_str(&speed_table(plan, measured, Clock::Wall));
    out.push_str("\nAll runs:\n\n");
    out.push_str(&runs_table(plan, measured));
    out.push_str(&render_check(bench, plan, measured));
    if with_lammps {
        out.push_str(&render_breakdown(plan, measured));
    }
    out
}

/// The swirl scalars compared with f64 in the check table (all but f64).
fn others(plan: &Plan<'_>) -> Vec<Precision> {
    plan.scalars
        .iter()
        .copied()
        .filter(|&p| p != Precision::F64)
        .collect()
}

/// `"f32 / f64 / fixed / LAMMPS"`: the sides of the end-state columns.
fn end_state_sides(plan: &Plan<'_>) -> String {
    let mut names: Vec<&str> = plan.scalars.iter().map(|p| p.label()).collect();
    names.push("LAMMPS");
    names.join(" / ")
}

/// The check table's header.
fn check_header(plan: &Plan<'_>) -> Vec<String> {
    let mut header = vec!["case".to_string(), "after steps".to_string()];
    header.extend(
        others(plan)
            .iter()
            .map(|p| format!("{} vs f64: max Δr (d)", p.label())),
    );
    header.extend([
        "LAMMPS vs f64: max Δr (d)".to_string(),
        "LAMMPS vs f64: rms Δr (d)".to_string(),
        format!("KE {} (erg)", end_state_sides(plan)),
        format!("r_cm {} (cm)", end_state_sides(plan)),
        "contacts/bead".to_string(),
    ]);
    header
}

/// The deviation cells of one agreement: each other scalar's max, then
/// LAMMPS's max and rms.
fn agreement_cells(plan: &Plan<'_>, a: &Agreement) -> Vec<String> {
    let e = |d: Option<f64>| d.map_or("—".to_string(), |d| format!("{d:.1e}"));
    let mut cells: Vec<String> = others(plan)
        .iter()
        .map(|&p| e(a.of(p).map(|d| d.max)))
        .collect();
    cells.push(e(a.lammps.map(|d| d.max)));
    cells.push(e(a.lammps.map(|d| d.rms)));
    cells
}

/// The row at the end of the first timed run; `None` if a side has no run.
fn late_row(bench: &Bench, plan: &Plan<'_>, m: &Measured) -> Option<Vec<String>> {
    let firsts: Vec<&Sample> = plan
        .scalars
        .iter()
        .map(|&p| m.samples(p).first())
        .collect::<Option<_>>()?;
    let reference = m.samples(Precision::F64).first()?;
    let o = m.lammps.first();
    let mut ke: Vec<String> = firsts
        .iter()
        .map(|s| format!("{:.5e}", s.kinetic_energy))
        .collect();
    ke.push(o.map_or("—".into(), |o| format!("{:.5e}", o.kinetic_energy)));
    let mut rcm: Vec<String> = firsts.iter().map(|s| format!("{:.5}", s.r_cm)).collect();
    rcm.push(o.map_or("—".into(), |o| format!("{:.5}", o.r_cm)));
    let mut row = vec![
        m.case.name.clone(),
        format!("{} (timed run)", bench.warmup + plan.steps),
    ];
    row.extend(agreement_cells(plan, &m.late));
    row.extend([
        ke.join(" / "),
        rcm.join(" / "),
        format!("{:.2}", reference.contacts_per_bead),
    ]);
    Some(row)
}

/// The verdict on LAMMPS against swirl f64 after the check steps, if
/// LAMMPS ran.
fn verdict(plan: &Plan<'_>, m: &Measured) -> Option<String> {
    let d = m.early.lammps?;
    Some(if d.max <= SAME_TRAJECTORY {
        let own = m.early.swirl.first().map_or(String::new(), |(p, own)| {
            format!(
                ", while swirl's own {} run parts from f64 by {:.1e} d",
                p.label(),
                own.max
            )
        });
        format!(
            "- {}: **same trajectory** — LAMMPS and swirl f64 stay within {:.1e} d of \
             each other for {} steps (limit {SAME_TRAJECTORY:.0e} d){own}: what is left is \
             round-off.",
            m.case.name, d.max, plan.check_steps
        )
    } else {
        format!(
            "- {}: **MISMATCH** — LAMMPS and swirl f64 part by {:.1e} d within {} steps \
             (limit {SAME_TRAJECTORY:.0e} d): the two sides do not simulate the same \
             system, and the timings above compare different things.",
            m.case.name, d.max, plan.check_steps
        )
    })
}

fn render_check(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut t = Table::new(check_header(plan));
    for m in measured {
        let mut early = vec![m.case.name.clone(), plan.check_steps.to_string()];
        early.extend(agreement_cells(plan, &m.early));
        t.row(early);
        if let Some(row) = late_row(bench, plan, m) {
            t.row(row);
        }
    }
    let verdicts: Vec<String> = measured.iter().filter_map(|m| verdict(plan, m)).collect();
    format!(
        "\nSame physics? Per-bead distance of the end states to swirl f64, in bead radii `d` \
         (plate frame): after a short untimed run from the placed beads given random velocities \
         (uniform in the disc of radius `A w`, so that bead-bead, bead-wall and drive forces \
         all act), and at the end of the first timed run. Only LAMMPS is held to a limit; the \
         other swirl scalars part from f64 by their round-off. The dynamics is chaotic, so \
         round-off grows until the trajectories are unrelated; by then only collective \
         quantities can agree.\n\n{}{}",
        t.render(),
        if verdicts.is_empty() {
            String::new()
        } else {
            format!("\n{}\n", verdicts.join("\n"))
        }
    )
}

fn render_breakdown(plan: &Plan<'_>, measured: &[Measured]) -> String {
    let names = ["Pair", "Neigh", "Comm", "Output", "Modify", "Other"];
    let mut header = vec!["case".to_string()];
    header.extend(names.iter().map(|n| format!("{n} %")));
    header.push("neighbour builds".into());
    let mut t = Table::new(header);
    for m in measured {
        let mut row = vec![m.case.name.clone()];
        for name in names {
            row.push(format!(
                "{:.1}",
                med(m.lammps.iter().filter_map(|o| o
                    .sections
                    .iter()
                    .find(|s| s.name == name)
                    .map(|s| s.percent)))
            ));
        }
        row.push(
            m.lammps
                .first()
                .map_or(String::new(), |o| o.neighbor_builds.to_string()),
        );
        t.row(row);
    }
    format!(
        "\nWhere LAMMPS spends its loop time (its own breakdown, median %; skin {} cm; \
         `Modify` = the fixes: nve, wall/gran, {}, enforce2d):\n\n{}",
        plan.skin,
        plan.drive.fix(),
        t.render()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A timed run of `cpu_seconds` on the CPU (wall time twice that).
    fn sample(cpu_seconds: f64) -> Sample {
        Sample {
            seconds: 2.0 * cpu_seconds,
            cpu_seconds,
            steps: 1000,
            worlds: 1,
            beads: 100,
            kinetic_energy: 1.0,
            r_cm: 0.5,
            contacts_per_bead: 2.0,
        }
    }

    fn outcome(cpu_seconds: f64) -> lammps::Outcome {
        lammps::Outcome {
            seconds: 2.0 * cpu_seconds,
            cpu_seconds,
            kinetic_energy: 1.0,
            r_cm: 0.5,
            sections: Vec::new(),
            neighbor_builds: 0,
        }
    }

    fn plan<'a>(scalars: &'a [Precision], lmp: Option<&'a Path>) -> Plan<'a> {
        Plan {
            cases: &[],
            scalars,
            runs: 3,
            steps: 1000,
            check_steps: 10,
            lmp,
            skin: 0.03,
            drive: lammps::Drive::Addforce,
        }
    }

    /// f32 takes 1 s per 1000 steps of 100 beads (10000 ns/bead-step), f64
    /// 2 s, fixed 3 s (the median of 2.5, 3, 10), LAMMPS 4 s.
    fn measured() -> Measured {
        let none = Agreement {
            swirl: Vec::new(),
            lammps: None,
        };
        Measured {
            case: Case {
                beads: 100,
                ..Case::fig7()
            },
            swirl: vec![
                (Precision::F32, vec![sample(1.0)]),
                (Precision::F64, vec![sample(2.0)]),
                (
                    Precision::Fixed,
                    vec![sample(10.0), sample(2.5), sample(3.0)],
                ),
            ],
            lammps: vec![outcome(4.0)],
            early: none.clone(),
            late: none,
        }
    }

    /// The cells of the table's only data row.
    fn cells(table: &str) -> (Vec<String>, Vec<String>) {
        let split = |line: &str| -> Vec<String> {
            line.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        };
        let lines: Vec<&str> = table.lines().collect();
        (split(lines[0]), split(lines[2]))
    }

    #[test]
    fn speed_table_has_fixed_columns_and_its_cost_ratio() {
        let lmp = Path::new("lmp");
        let (header, row) = cells(&speed_table(
            &plan(&Precision::ALL, Some(lmp)),
            &[measured()],
            Clock::Cpu,
        ));
        let expected_header = [
            "case",
            "N",
            "swirl f32 steps/s",
            "swirl f64 steps/s",
            "swirl fixed steps/s",
            "LAMMPS steps/s",
            "f32 ns/bead-step",
            "f64 ns/bead-step",
            "fixed ns/bead-step",
            "LAMMPS ns/bead-step",
            "f32 / LAMMPS",
            "f64 / LAMMPS",
            "f32 / f64",
            "fixed cost / f32 cost",
        ];
        assert_eq!(header, expected_header);
        let expected_row = [
            "fig7", "100", "1000", "500.0", "333.3", "250.0", "10000", "20000", "30000", "40000",
            "4.0×", "2.0×", "2.00×", "3.00×",
        ];
        assert_eq!(row, expected_row);
        let (_, wall) = cells(&speed_table(
            &plan(&Precision::ALL, Some(lmp)),
            &[measured()],
            Clock::Wall,
        ));
        assert_eq!(wall.get(2).map(String::as_str), Some("500.0"));
    }

    #[test]
    fn speed_table_without_fixed_or_lammps_keeps_the_old_columns() {
        let scalars = [Precision::F32, Precision::F64];
        let (header, row) = cells(&speed_table(
            &plan(&scalars, None),
            &[measured()],
            Clock::Cpu,
        ));
        assert_eq!(
            header,
            [
                "case",
                "N",
                "swirl f32 steps/s",
                "swirl f64 steps/s",
                "f32 ns/bead-step",
                "f64 ns/bead-step",
                "f32 / f64"
            ]
        );
        assert_eq!(row.last().map(String::as_str), Some("2.00×"));
    }

    #[test]
    fn check_table_lists_every_scalar_against_f64() {
        let header = check_header(&plan(&Precision::ALL, None));
        assert_eq!(
            header.get(2).map(String::as_str),
            Some("f32 vs f64: max Δr (d)")
        );
        assert_eq!(
            header.get(3).map(String::as_str),
            Some("fixed vs f64: max Δr (d)")
        );
        assert!(header.contains(&"KE f32 / f64 / fixed / LAMMPS (erg)".to_string()));
        let mut m = measured();
        let dev = |max| Deviation {
            max,
            rms: max / 2.0,
        };
        m.late.swirl = vec![(Precision::F32, dev(0.25)), (Precision::Fixed, dev(1e-9))];
        let bench = Bench {
            exe: PathBuf::new(),
            pinning: crate::pin::Pinning::None,
            dir: PathBuf::new(),
            seed: 1,
            warmup: 500,
        };
        let row = late_row(&bench, &plan(&Precision::ALL, None), &m);
        let row = row.unwrap_or_default();
        assert_eq!(row.get(1).map(String::as_str), Some("1500 (timed run)"));
        assert_eq!(row.get(2).map(String::as_str), Some("2.5e-1"));
        assert_eq!(row.get(3).map(String::as_str), Some("1.0e-9"));
        assert_eq!(row.get(4).map(String::as_str), Some("—"));
        assert_eq!(
            row.get(6).map(String::as_str),
            Some("1.00000e0 / 1.00000e0 / 1.00000e0 / 1.00000e0")
        );
    }
}
