//! swirl against LAMMPS: each case run as swirl f32, swirl f64 and LAMMPS,
//! interleaved, `runs` times, every child pinned to core 0; medians,
//! ratios, the physics check and LAMMPS's own timing breakdown.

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
#[derive(Clone, Copy)]
struct Agreement {
    f32: Deviation,
    lammps: Option<Deviation>,
}

/// All measurements of one case.
struct Measured {
    case: Case,
    f32: Vec<Sample>,
    f64: Vec<Sample>,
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
        for p in [Precision::F32, Precision::F64] {
            let dump = bench.dump_path(case, p, check.tag);
            bench.swirl(&SwirlRun {
                case,
                precision: p,
                cpus: "0",
                threads: 1,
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
                f32: Vec::new(),
                f64: Vec::new(),
                lammps: Vec::new(),
                early,
                late: early,
            },
        ));
    }
    for rep in 0..plan.runs {
        for (timed, m) in &mut measured {
            let case = m.case.clone();
            for p in [Precision::F32, Precision::F64] {
                let dump = bench.dump_path(&case, p, timed.tag);
                let s = bench.swirl(&SwirlRun {
                    case: &case,
                    precision: p,
                    cpus: "0",
                    threads: 1,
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
                match p {
                    Precision::F32 => m.f32.push(s),
                    Precision::F64 => m.f64.push(s),
                }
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
    let f32_state = read_state(&bench.dump_path(case, Precision::F32, start.tag))?;
    let lammps = match plan.lmp {
        Some(_) => {
            let path = job(bench, plan, case, start, 0, 0).dump_path();
            Some(deviation(&lammps::read_dump(&path)?, &f64_state, d)?)
        }
        None => None,
    };
    Ok(Agreement {
        f32: deviation(&f32_state, &f64_state, d)?,
        lammps,
    })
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

/// The three sides of a comparison.
#[derive(Clone, Copy)]
enum Side {
    F32,
    F64,
    Lammps,
}

impl Side {
    fn label(self) -> &'static str {
        match self {
            Side::F32 => "swirl f32",
            Side::F64 => "swirl f64",
            Side::Lammps => "LAMMPS",
        }
    }
}

impl Measured {
    /// Seconds of each timed run of `side` on `clock`.
    fn seconds(&self, side: Side, clock: Clock) -> Vec<f64> {
        let swirl = |v: &[Sample]| -> Vec<f64> {
            v.iter()
                .map(|s| match clock {
                    Clock::Cpu => s.cpu_seconds,
                    Clock::Wall => s.seconds,
                })
                .collect()
        };
        match side {
            Side::F32 => swirl(&self.f32),
            Side::F64 => swirl(&self.f64),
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

fn speed_table(plan: &Plan<'_>, measured: &[Measured], clock: Clock) -> String {
    let with_lammps = plan.lmp.is_some();
    let mut header = vec!["case", "N", "swirl f32 steps/s", "swirl f64 steps/s"];
    if with_lammps {
        header.push("LAMMPS steps/s");
    }
    header.extend(["f32 ns/bead-step", "f64 ns/bead-step"]);
    if with_lammps {
        header.extend(["LAMMPS ns/bead-step", "f32 / LAMMPS", "f64 / LAMMPS"]);
    }
    header.push("f32 / f64");
    let mut t = Table::new(header);
    for m in measured {
        let n = m.case.beads as f64;
        let sps = |side| {
            med(m
                .seconds(side, clock)
                .into_iter()
                .map(|s| plan.steps as f64 / s))
        };
        let (f32_sps, f64_sps, lmp_sps) = (sps(Side::F32), sps(Side::F64), sps(Side::Lammps));
        let mut row = vec![
            m.case.name.clone(),
            m.case.beads.to_string(),
            sig(f32_sps),
            sig(f64_sps),
        ];
        if with_lammps {
            row.push(sig(lmp_sps));
        }
        row.extend([sig(1e9 / (f32_sps * n)), sig(1e9 / (f64_sps * n))]);
        if with_lammps {
            row.extend([
                sig(1e9 / (lmp_sps * n)),
                format!("{:.1}×", f32_sps / lmp_sps),
                format!("{:.1}×", f64_sps / lmp_sps),
            ]);
        }
        row.push(format!("{:.2}×", f32_sps / f64_sps));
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
        let mut sides = vec![Side::F32, Side::F64];
        if plan.lmp.is_some() {
            sides.push(Side::Lammps);
        }
        for side in sides {
            t.row([
                m.case.name.clone(),
                side.label().to_string(),
                list(m.seconds(side, Clock::Cpu)),
                list(m.seconds(side, Clock::Wall)),
            ]);
        }
    }
    t.render()
}

fn render(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let with_lammps = plan.lmp.is_some();
    let mut out = format!(
        "### swirl vs LAMMPS, one core\n\n\
         Median of {} interleaved runs (swirl f32, swirl f64{}), {} timed steps after {} \
         untimed warm-up steps, every run in its own process{}. \
         Same beads (seed {}), `k`, damping, `dt` and drive on both sides. \
         Time on the CPU (swirl: the thread's `schedstat` run time; LAMMPS: its loop time \
         times its `% CPU use`), so that other processes sharing the core do not count:\n\n",
        plan.runs,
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

fn render_check(bench: &Bench, plan: &Plan<'_>, measured: &[Measured]) -> String {
    let mut t = Table::new([
        "case",
        "after steps",
        "f32 vs f64: max Δr (d)",
        "LAMMPS vs f64: max Δr (d)",
        "LAMMPS vs f64: rms Δr (d)",
        "KE f32 / f64 / LAMMPS (erg)",
        "r_cm f32 / f64 / LAMMPS (cm)",
        "contacts/bead",
    ]);
    let mut verdicts = Vec::new();
    for m in measured {
        let lmp = |a: &Agreement, f: fn(&Deviation) -> f64| {
            a.lammps
                .as_ref()
                .map_or("—".to_string(), |d| format!("{:.1e}", f(d)))
        };
        t.row([
            m.case.name.clone(),
            plan.check_steps.to_string(),
            format!("{:.1e}", m.early.f32.max),
            lmp(&m.early, |d| d.max),
            lmp(&m.early, |d| d.rms),
            String::new(),
            String::new(),
            String::new(),
        ]);
        let (Some(a), Some(b)) = (m.f32.first(), m.f64.first()) else {
            continue;
        };
        let o = m.lammps.first();
        let ke = o.map_or("—".into(), |o| format!("{:.5e}", o.kinetic_energy));
        let rcm = o.map_or("—".into(), |o| format!("{:.5}", o.r_cm));
        t.row([
            m.case.name.clone(),
            format!("{} (timed run)", bench.warmup + plan.steps),
            format!("{:.1e}", m.late.f32.max),
            lmp(&m.late, |d| d.max),
            lmp(&m.late, |d| d.rms),
            format!("{:.5e} / {:.5e} / {ke}", a.kinetic_energy, b.kinetic_energy),
            format!("{:.5} / {:.5} / {rcm}", a.r_cm, b.r_cm),
            format!("{:.2}", b.contacts_per_bead),
        ]);
        if let Some(d) = m.early.lammps {
            verdicts.push(if d.max <= SAME_TRAJECTORY {
                format!(
                    "- {}: **same trajectory** — LAMMPS and swirl f64 stay within {:.1e} d of \
                     each other for {} steps (limit {SAME_TRAJECTORY:.0e} d), while swirl's own \
                     f32 run parts from f64 by {:.1e} d: what is left is round-off.",
                    m.case.name, d.max, plan.check_steps, m.early.f32.max
                )
            } else {
                format!(
                    "- {}: **MISMATCH** — LAMMPS and swirl f64 part by {:.1e} d within {} steps \
                     (limit {SAME_TRAJECTORY:.0e} d): the two sides do not simulate the same \
                     system, and the timings above compare different things.",
                    m.case.name, d.max, plan.check_steps
                )
            });
        }
    }
    format!(
        "\nSame physics? Per-bead distance of the end states to swirl f64, in bead radii `d` \
         (plate frame): after a short untimed run from the placed beads given random velocities \
         (uniform in the disc of radius `A w`, so that bead-bead, bead-wall and drive forces \
         all act), and at the end of the first timed run. The dynamics is chaotic, so round-off grows until the trajectories are \
         unrelated; by then only collective quantities can agree.\n\n{}{}",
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
