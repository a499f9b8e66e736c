//! `swirl-bench`: swirl against LAMMPS on the same swirl-plate system,
//! interleaved and pinned to one core, plus swirl's cost against `N`, its
//! ensemble scaling to two cores and its memory per bead.
//!
//! ```text
//! cargo run --release -p swirl-bench -- --cases fig7,swirl375 --runs 5
//! cargo run --release -p swirl-bench -- --cases none --scaling --ensemble --memory
//! cargo run --release -p swirl-bench -- --cases none --cores --data docs/data
//! ```
//!
//! Markdown goes to stdout (and to `--markdown FILE`), progress to stderr.
//! Bad input: a one-line message naming the option, exit code 2.

mod cases;
mod check;
mod compare;
mod cores;
mod harness;
mod lammps;
mod memory;
mod pin;
mod precision;
mod sample;
mod scaling;
mod second;
mod stepper;
mod table;
mod worker;

use cases::Case;
use clap::{Parser, Subcommand};
use harness::Bench;
use pin::Pinning;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use worker::Precision;

/// Side-by-side benchmark of swirl and LAMMPS on the same swirl-plate system.
#[derive(Debug, Parser)]
#[command(name = "swirl-bench", version)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
    /// Cases to run in swirl and LAMMPS, comma separated (`fig7`,
    /// `swirl375`), or `none`.
    #[arg(long, default_value = "fig7,swirl375")]
    cases: String,
    /// swirl scalars to run against LAMMPS, comma separated (`f32`, `f64`,
    /// `fixed`); must include `f64`, the trajectory check's reference.
    /// Always run in the order f32, f64, fixed. `--scaling` and
    /// `--ensemble` measure f32 and f64 regardless.
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = Precision::ALL)]
    scalars: Vec<Precision>,
    /// Interleaved repetitions of every measurement; the median is reported.
    #[arg(long, default_value_t = 5)]
    runs: usize,
    /// Timed steps per run.
    #[arg(long, default_value_t = 20_000)]
    steps: u64,
    /// Untimed steps before every timed window (same on both sides; 20000
    /// is a quarter drive period of swirl375).
    #[arg(long, default_value_t = 20_000)]
    warmup: u64,
    /// Seed of the bead placement (`World::place`, `Pcg64Mcg`).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Which LAMMPS drive decks to run: `fastest` (the default: both
    /// `addforce` and `gravity`, each checked and timed, the ratios taken
    /// against the cheaper that passes the check), `addforce` or `gravity`.
    #[arg(long, value_enum, default_value_t = Decks::Fastest)]
    lammps_drive: Decks,
    /// Steps of the trajectory check (untimed; from the placed beads with
    /// random velocities up to the plate speed A w).
    #[arg(long, default_value_t = 2_000)]
    check_steps: u64,
    /// LAMMPS neighbour skin (cm).
    #[arg(long, default_value_t = 0.03)]
    skin: f64,
    /// Also measure swirl's cost per bead-step for N = 185 ... 5000, and
    /// the same work as one world, as copies, and as distinct worlds stepped
    /// in turn (what the branch predictor learns).
    #[arg(long)]
    scaling: bool,
    /// Timed bead-steps per run of `--scaling` (steps = this / N).
    #[arg(long, default_value_t = 7_500_000)]
    bead_steps: u64,
    /// Also measure ensemble throughput on one core against two.
    #[arg(long)]
    ensemble: bool,
    /// Also measure one world on every core: the threaded world (`world =
    /// "threads"`) on one thread and on two against the pair-list world, at
    /// N = 5000 and 50 000 (with `--data`: `bench-cores.csv`).
    #[arg(long)]
    cores: bool,
    /// Also report `size_of::<World<S, N>>()` and the bytes per bead (with
    /// `--data`: `bench-memory.csv`).
    #[arg(long)]
    memory: bool,
    /// Also write the markdown to this file (written only when all is done).
    #[arg(long)]
    markdown: Option<PathBuf>,
    /// Also write the comparison's numbers as `bench-speed.csv` and
    /// `bench-ratios.csv` (and with `--scaling` `bench-scaling.csv`, with
    /// `--cores` `bench-cores.csv`, with `--memory` `bench-memory.csv`) into
    /// this directory (the docs quote `docs/data/`), when all is done.
    #[arg(long)]
    data: Option<PathBuf>,
    /// Keep the scratch directory (LAMMPS input, data file, end-state dumps).
    #[arg(long)]
    keep_scratch: bool,
}

/// The LAMMPS drive decks of `--lammps-drive`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum Decks {
    /// Both decks; the headline uses the cheaper one that passes the check.
    Fastest,
    /// `fix addforce` only.
    Addforce,
    /// `fix gravity` only.
    Gravity,
}

impl Decks {
    fn drives(self) -> &'static [lammps::Drive] {
        match self {
            Decks::Fastest => &lammps::Drive::ALL,
            Decks::Addforce => &[lammps::Drive::Addforce],
            Decks::Gravity => &[lammps::Drive::Gravity],
        }
    }
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Internal: one pinned swirl measurement (the parent starts this).
    #[command(hide = true)]
    Worker(worker::WorkerArgs),
    /// Any scenario in swirl and in LAMMPS over K seeds: the ensemble
    /// comparison of r_cm, theta, w_s, E_CM and the intruder's drift.
    SecondOpinion(second::Args),
    /// One world of `--cores` on the calling thread, for callgrind: the
    /// kicked start of N beads, one untimed step, then the counted steps
    /// in `cores::counted` (`--toggle-collect='*counted*'`).
    #[command(hide = true)]
    CoresSteps(cores::StepsArgs),
}

/// A failure: its one-line message and exit code.
struct Failure(String, u8);

fn usage(msg: String) -> Failure {
    Failure(msg, 2)
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Some(Command::Worker(args)) => worker::main(args).map_err(usage),
        Some(Command::SecondOpinion(args)) => second::main(args).map_err(|e| Failure(e, 1)),
        Some(Command::CoresSteps(args)) => cores::steps(args).map_err(usage),
        None => bench(&cli),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(msg, code)) => {
            eprintln!("swirl-bench: {msg}");
            ExitCode::from(code)
        }
    }
}

fn parse_cases(list: &str) -> Result<Vec<Case>, Failure> {
    if list == "none" {
        return Ok(Vec::new());
    }
    list.split(',')
        .map(|name| match name.trim() {
            n @ ("fig7" | "swirl375") => {
                Case::by_name(n).ok_or_else(|| usage(format!("cases: `{n}`")))
            }
            n => Err(usage(format!(
                "cases: unknown `{n}` (expected fig7, swirl375 or none)"
            ))),
        })
        .collect()
}

/// The `--scalars` in run order without repeats; `f64` must be among them
/// when there are cases to compare.
fn parse_scalars(given: &[Precision], cases: &[Case]) -> Result<Vec<Precision>, Failure> {
    let mut scalars = given.to_vec();
    scalars.sort();
    scalars.dedup();
    if !cases.is_empty() && !scalars.contains(&Precision::F64) {
        return Err(usage(
            "scalars: must include f64 (the reference of the trajectory check)".into(),
        ));
    }
    Ok(scalars)
}

/// The cases and scalars to compare, once every option is checked.
fn check_options(cli: &Cli) -> Result<(Vec<Case>, Vec<Precision>), Failure> {
    if cli.runs == 0 {
        return Err(usage("runs: must be at least 1".into()));
    }
    if cli.steps == 0 || cli.check_steps == 0 {
        let key = if cli.steps == 0 {
            "steps"
        } else {
            "check-steps"
        };
        return Err(usage(format!("{key}: must be at least 1")));
    }
    if !(cli.skin.is_finite() && cli.skin > 0.0) {
        return Err(usage(format!(
            "skin: must be a positive length, got {}",
            cli.skin
        )));
    }
    if cli.bead_steps == 0 {
        return Err(usage("bead-steps: must be at least 1".into()));
    }
    let cases = parse_cases(&cli.cases)?;
    let scalars = parse_scalars(&cli.scalars, &cases)?;
    Ok((cases, scalars))
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find_map(|l| l.strip_prefix("model name"))
                .map(|v| v.trim_start_matches([' ', '\t', ':']).to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, usize::from);
    let load = std::fs::read_to_string("/proc/loadavg")
        .map(|l| l.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_default();
    format!("{cpu}, {cores} cores visible, load average {load}")
}

fn bench(cli: &Cli) -> Result<(), Failure> {
    let (cases, scalars) = check_options(cli)?;
    let exe = std::env::current_exe()
        .map_err(|e| Failure(format!("cannot find own executable: {e}"), 1))?;
    let dir = std::env::temp_dir().join(format!("swirl-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir)
        .map_err(|e| Failure(format!("scratch dir {}: {e}", dir.display()), 1))?;
    let pinning = Pinning::detect();
    if pinning == Pinning::None {
        eprintln!("swirl-bench: warning: `taskset` not usable, runs are not pinned");
    }
    let b = Bench {
        exe,
        pinning,
        dir: dir.clone(),
        seed: cli.seed,
        warmup: cli.warmup,
    };
    let machine_at_start = machine();
    let result = sections(cli, &b, &cases, &scalars);
    if cli.keep_scratch {
        eprintln!("swirl-bench: scratch files kept in {}", dir.display());
    } else {
        let _ = std::fs::remove_dir_all(&dir);
    }
    let Sections {
        body,
        same_physics,
        compared,
    } = result.map_err(|e| Failure(e, 1))?;
    let text = format!(
        "## swirl-bench\n\nMachine: {machine_at_start} (at start); swirl-kernel {}.\n\n{body}",
        env!("CARGO_PKG_VERSION")
    );
    print!("{text}");
    if let Some(path) = &cli.markdown {
        write_atomically(path, &text).map_err(|e| Failure(format!("markdown: {e}"), 1))?;
    }
    if let (Some(dir), Some((lmp, measured))) = (&cli.data, &compared) {
        let plan = plan(cli, &cases, &scalars, lmp.as_deref());
        compare::write_data(dir, &plan, measured).map_err(|e| Failure(format!("data: {e}"), 1))?;
    }
    if same_physics {
        Ok(())
    } else {
        Err(Failure(
            "physics check failed: LAMMPS and swirl do not follow the same trajectory (see table)"
                .into(),
            1,
        ))
    }
}

/// What [`sections`] made.
struct Sections {
    /// Markdown.
    body: String,
    /// Whether every LAMMPS deck passed the trajectory check.
    same_physics: bool,
    /// `lmp` and the comparison's measurements, if cases ran.
    compared: Option<(Option<PathBuf>, Vec<compare::Measured>)>,
}

/// The comparison the options ask for.
fn plan<'a>(
    cli: &Cli,
    cases: &'a [Case],
    scalars: &'a [Precision],
    lmp: Option<&'a Path>,
) -> compare::Plan<'a> {
    compare::Plan {
        cases,
        scalars,
        runs: cli.runs,
        steps: cli.steps,
        check_steps: cli.check_steps,
        lmp,
        skin: cli.skin,
        drives: cli.lammps_drive.drives(),
    }
}

/// The markdown sections asked for, and whether the physics check passed.
fn sections(
    cli: &Cli,
    b: &Bench,
    cases: &[Case],
    scalars: &[Precision],
) -> Result<Sections, String> {
    let mut out = Vec::new();
    let mut same_physics = true;
    let mut compared = None;
    if !cases.is_empty() {
        let lmp = lammps::find_lmp();
        if lmp.is_none() {
            eprintln!(
                "swirl-bench: `lmp` not found on PATH; install LAMMPS with `apt-get install lammps` \
                 to get the LAMMPS column"
            );
        }
        let report = compare::run(b, &plan(cli, cases, scalars, lmp.as_deref()))?;
        same_physics = report.same_physics;
        out.push(report.markdown);
        compared = Some((lmp, report.measured));
    }
    if cli.scaling {
        out.push(scaling::sizes(
            b,
            cli.runs,
            cli.bead_steps,
            cli.data.as_deref(),
        )?);
        out.push(scaling::predictor(b, cli.runs, cli.bead_steps)?);
    }
    if cli.ensemble {
        out.push(scaling::ensemble(b, cli.runs, cli.steps)?);
    }
    if cli.cores {
        let data = cli.data.as_deref();
        out.push(cores::measure(cli.runs, cli.bead_steps, cli.seed, data)?);
    }
    if cli.memory {
        let table = memory::table(cli.data.as_deref())?;
        out.push(format!(
            "### Memory of a world\n\n`size_of::<World<S, N>>()` and of `PairListWorld<S, N, 4 N>` (all state is inline: no heap)\n\n{table}"
        ));
    }
    Ok(Sections {
        body: out.join("\n"),
        same_physics,
        compared,
    })
}

/// Writes `text` to a sibling temporary file, then renames it over `path`.
pub(crate) fn write_atomically(path: &Path, text: &str) -> Result<(), String> {
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalars_sorted_deduplicated_and_need_f64() {
        let cases = [Case::fig7()];
        let given = [Precision::Fixed, Precision::F64, Precision::Fixed];
        assert_eq!(
            parse_scalars(&given, &cases).ok(),
            Some(vec![Precision::F64, Precision::Fixed])
        );
        assert!(parse_scalars(&[Precision::F32, Precision::Fixed], &cases).is_err());
        assert!(parse_scalars(&[Precision::F32], &[]).is_ok());
    }

    #[test]
    fn scalars_default_to_all_and_parse_a_list() {
        let cli = Cli::try_parse_from(["swirl-bench"]).map_err(|e| e.to_string());
        assert_eq!(cli.map(|c| c.scalars), Ok(Precision::ALL.to_vec()));
        let cli = Cli::try_parse_from(["swirl-bench", "--scalars", "f32,f64"]);
        assert_eq!(
            cli.map(|c| c.scalars).ok(),
            Some(vec![Precision::F32, Precision::F64])
        );
        assert!(Cli::try_parse_from(["swirl-bench", "--scalars", "f16"]).is_err());
    }
}
