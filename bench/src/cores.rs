//! One world on every core (`--cores`): the threaded world of `swirl run`
//! (`world = "threads"`) on one thread and on two, in turn with the
//! pair-list world on one, from the same start, at N = 5000 and 50 000;
//! `bench-cores.csv` with its units sidecar into `--data`.

use crate::cases::Case;
use crate::check::kicked;
use crate::scaling::steps_for;
use crate::table::{Table, median, sig};
use crate::worker::placed;
use std::time::Instant;
use swirl_host::run::threads::{Pool, empty};
use swirl_host::units::{Column, Dim, UnitSystem, sidecar, sidecar_name};
use swirl_kernel::{Bead, InOrder, Job, PairListWorld, Spread, World};

/// The sizes measured (`swirl375` grown at its coverage).
pub const CORES_BEADS: [usize; 2] = [5000, 50_000];

/// The capacity every size is stepped in: the host's largest world (the
/// kernel's `u16` bead index).
const CAP: usize = u16::MAX as usize;

/// What is measured, in the order of each round: the pair-list world on one
/// thread, then the threaded world on one and on two.
const SIDES: [(&str, usize); 3] = [("pairs", 1), ("threads", 1), ("threads", 2)];

/// The columns of `bench-cores.csv`: name, unit, meaning.
const COLUMNS: [(&str, &str, &str); 10] = [
    ("beads", "1", "background beads N"),
    (
        "plate_radius_cm",
        "cm",
        "plate radius R (swirl375's coverage)",
    ),
    (
        "world",
        "1",
        "the world stepped: pairs (one thread) or threads",
    ),
    ("threads", "1", "threads of the pool that steps it"),
    ("timed_steps", "1", "steps timed per run"),
    (
        "runs",
        "1",
        "timed runs, in turn with the other rows of this N",
    ),
    (
        "wall_ns_per_bead_step",
        "ns",
        "median wall-clock time per bead and step",
    ),
    (
        "cpu_ns_per_bead_step",
        "ns",
        "median CPU time of the process per bead and step",
    ),
    (
        "wall_speedup",
        "1",
        "threads world on 1 thread over this row, median wall times",
    ),
    (
        "load_average",
        "1",
        "the machine's 1-minute load average before the runs",
    ),
];

/// The process's CPU time (user and system) in seconds, from
/// `/proc/self/stat` (clock ticks of 10 ms; NaN where unreadable).
fn process_cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    let fields: Vec<&str> = stat
        .rsplit(')')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .collect();
    let tick = |k: usize| fields.get(k).and_then(|f| f.parse::<f64>().ok());
    match (tick(11), tick(12)) {
        (Some(user), Some(system)) => (user + system) / 100.0,
        _ => f64::NAN,
    }
}

/// The 1-minute load average (NaN where unreadable).
fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .unwrap_or(f64::NAN)
}

/// The kicked start of `case` (placed beads, random velocities up to `A w`,
/// as `--scaling` starts), as a world.
fn start(case: &Case, seed: u64) -> Result<Box<World<f32, CAP>>, String> {
    let speed = case.params.amplitude * case.params.omega;
    // Placed as `--scaling` places (f64, the same seed), in a world that
    // holds every size.
    let positions = placed::<f64, CAP>(case, seed)?;
    let rows = kicked(&positions, speed, seed);
    let mut w = Box::new(World::<f32, CAP>::empty());
    w.init(&case.params).map_err(|e| format!("cores: {e}"))?;
    for [x, y, vx, vy] in rows {
        w.add_bead(Bead::background(x, y).moving(vx, vy))
            .map_err(|e| format!("cores: {e}"))?;
    }
    Ok(w)
}

/// One timed run of `world` on `threads` threads from `from`: the first
/// step untimed (it builds the lists), then `steps`; wall and CPU seconds
/// and the end state's digest.
fn time(
    from: &World<f32, CAP>,
    world: &str,
    threads: usize,
    steps: u64,
) -> Result<[f64; 3], String> {
    let failed = |e: &dyn std::fmt::Display| format!("cores: {world} on {threads}: {e}");
    // Room for a world of 65 535 beads copied on the pool's threads.
    let pool = rayon::ThreadPoolBuilder::new()
        .stack_size(64 << 20)
        .num_threads(threads)
        .build()
        .map_err(|e| failed(&e))?;
    pool.install(|| {
        let (wall, cpu, digest);
        if world == "pairs" {
            let mut w = Box::new(PairListWorld::<f32, CAP, { 4 * CAP }>::empty());
            *w.world_mut() = from.clone();
            let _ = w.step();
            let (t, c) = (Instant::now(), process_cpu_seconds());
            for _ in 0..steps {
                match w.step() {
                    Ok(()) | Err(swirl_kernel::StepError::PairListFull { .. }) => {}
                    Err(e) => return Err(failed(&e)),
                }
            }
            (wall, cpu, digest) = (
                t.elapsed().as_secs_f64(),
                process_cpu_seconds() - c,
                w.state_digest(),
            );
        } else {
            let mut w = empty::<f32, CAP>();
            *w.world_mut() = from.clone();
            w.step(&Pool).map_err(|e| failed(&e))?;
            let (t, c) = (Instant::now(), process_cpu_seconds());
            w.run(steps, &Pool).map_err(|e| failed(&e))?;
            (wall, cpu, digest) = (
                t.elapsed().as_secs_f64(),
                process_cpu_seconds() - c,
                w.state_digest(),
            );
        }
        Ok([wall, cpu, digest as f64])
    })
}

/// What `cores-steps` steps.
#[derive(Clone, Debug, clap::Args)]
pub struct StepsArgs {
    /// `pairs` (the pair-list world) or `threads` (the threaded world, its
    /// jobs in order on the calling thread).
    #[arg(long)]
    pub world: String,
    /// Background beads (`swirl375` grown at its coverage).
    #[arg(long)]
    pub beads: usize,
    /// Counted steps after the first.
    #[arg(long)]
    pub steps: u64,
    /// Placement and kick seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The threaded world's jobs cut as for this many threads (still run
    /// in order on the calling thread; the bits do not depend on it).
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
}

/// Every job in order on the calling thread, cut as for `.0` threads.
struct CutFor(usize);

impl Spread for CutFor {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        InOrder.run(jobs);
    }

    fn threads(&self) -> usize {
        self.0
    }
}

/// `cores-steps`: prints the end state's digest.
pub fn steps(args: &StepsArgs) -> Result<(), String> {
    if !(1..=CAP).contains(&args.beads) {
        return Err(format!("beads: 1 to {CAP}, got {}", args.beads));
    }
    let from = start(&Case::scaled(args.beads), args.seed)?;
    let digest = match args.world.as_str() {
        "pairs" => {
            let mut w = Box::new(PairListWorld::<f32, CAP, { 4 * CAP }>::empty());
            *w.world_mut() = *from;
            let _ = w.step();
            counted(args.steps, || match w.step() {
                Ok(()) | Err(swirl_kernel::StepError::PairListFull { .. }) => Ok(()),
                Err(e) => Err(e),
            })?;
            w.state_digest()
        }
        "threads" => {
            let mut w = empty::<f32, CAP>();
            *w.world_mut() = *from;
            let spread = CutFor(args.threads);
            w.step(&spread).map_err(|e| e.to_string())?;
            counted(args.steps, || w.step(&spread))?;
            w.state_digest()
        }
        other => return Err(format!("world: pairs or threads, got `{other}`")),
    };
    println!("{digest:016x}");
    Ok(())
}

/// `steps` calls of `step`, out of line so that callgrind counts only
/// these.
#[inline(never)]
fn counted(
    steps: u64,
    mut step: impl FnMut() -> Result<(), swirl_kernel::StepError>,
) -> Result<(), String> {
    for _ in 0..steps {
        step().map_err(|e| format!("cores-steps: {e}"))?;
    }
    Ok(())
}

/// The threaded world against the pair-list world at every size of
/// [`CORES_BEADS`], `runs` rounds in turn; with `data`, also
/// `DIR/bench-cores.csv` and its sidecar.
pub fn measure(
    runs: usize,
    bead_steps: u64,
    seed: u64,
    data: Option<&std::path::Path>,
) -> Result<String, String> {
    let mut csv = format!("{}\n", COLUMNS.map(|c| c.0).join(","));
    let mut t = Table::new([
        "N",
        "world",
        "threads",
        "wall ns/bead-step",
        "CPU ns/bead-step",
        "wall speed-up",
        "load",
    ]);
    for n in CORES_BEADS {
        let case = Case::scaled(n);
        let from = start(&case, seed)?;
        let steps = steps_for(n, bead_steps);
        let load = load_average();
        let mut samples = [
            [Vec::new(), Vec::new()],
            [Vec::new(), Vec::new()],
            [Vec::new(), Vec::new()],
        ];
        let mut digest = None;
        for rep in 0..runs {
            for ((world, threads), out) in SIDES.iter().zip(samples.iter_mut()) {
                let [wall, cpu, d] = time(&from, world, *threads, steps)?;
                if digest.is_some_and(|e| e != d) {
                    return Err(format!(
                        "cores: N = {n}: {world} on {threads} left another state"
                    ));
                }
                digest = Some(d);
                let per = 1e9 / (n as f64 * steps as f64);
                eprintln!(
                    "cores {}/{runs} N={n} {world} x{threads}: {} wall, {} CPU ns/bead-step",
                    rep + 1,
                    sig(wall * per),
                    sig(cpu * per)
                );
                out[0].push(wall * per);
                out[1].push(cpu * per);
            }
        }
        let med = |v: &[f64]| median(v).unwrap_or(f64::NAN);
        let one = med(&samples[1][0]);
        for ((world, threads), s) in SIDES.iter().zip(&samples) {
            let (wall, cpu) = (med(&s[0]), med(&s[1]));
            csv.push_str(&format!(
                "{n},{:.4},{world},{threads},{steps},{runs},{wall:.4},{cpu:.4},{:.4},{load:.2}\n",
                case.params.plate_radius,
                one / wall
            ));
            t.row([
                n.to_string(),
                world.to_string(),
                threads.to_string(),
                sig(wall),
                sig(cpu),
                format!("{:.2}", one / wall),
                format!("{load:.1}"),
            ]);
        }
    }
    if let Some(dir) = data {
        write_with_units(dir, "bench-cores.csv", &csv, &COLUMNS)?;
    }
    Ok(format!(
        "### One world on every core (swirl, f32)\n\n`swirl375` grown at its coverage, kicked start as \
         above, the same start for every row, {runs} rounds in turn, about {bead_steps} timed \
         bead-steps per run, every row's end state the same to the bit. Speed-up: the threaded \
         world on one thread over the row (wall time).\n\n{}",
        t.render()
    ))
}

/// Writes `csv` as `DIR/name` and its units sidecar for `columns` (name,
/// unit, meaning), each through a sibling temporary file renamed over it.
pub(crate) fn write_with_units(
    dir: &std::path::Path,
    name: &str,
    csv: &str,
    columns: &[(&str, &'static str, &str)],
) -> Result<(), String> {
    let cols: Vec<Column> = columns
        .iter()
        .map(|&(c, unit, meaning)| Column::new(c, Dim::Named(unit), meaning))
        .collect();
    crate::write_atomically(&dir.join(name), csv)?;
    let units = sidecar(name, UnitSystem::Cgs, &cols, |_| None);
    crate::write_atomically(&dir.join(sidecar_name(name)), &units)
}
