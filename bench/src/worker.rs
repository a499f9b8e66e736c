//! The swirl side of a measurement, run in a child process that the parent
//! pins to a core: place the beads, run the warm-up, time the measured
//! steps, report one [`Sample`] line on stdout.
//!
//! With `threads > 1` it runs that many independent worlds (seeds
//! `seed, seed + 1, ...`) in parallel threads; the clock starts when all
//! warm-ups are done and stops when the last world finishes. With
//! `in_turn > 1` it steps that many worlds in turn on one thread instead
//! (distinct seeds, or with `copies` bit-identical copies of one world):
//! the same work per bead-step as one world, but a step's sequence of
//! branches that no longer repeats from one step to the next unless the
//! worlds are copies.

use crate::cases::Case;
pub use crate::precision::Precision;
use crate::sample::Sample;
use crate::stepper::{Outcome, Stepper, outcome, start, thread_cpu_seconds};
use rand_core::SeedableRng;
use rand_pcg::Pcg64Mcg;
use std::path::PathBuf;
use std::sync::Barrier;
use std::thread;
use std::time::Instant;
use swirl_kernel::{Fixed, Scalar, World};

/// What the worker is asked to do.
#[derive(Clone, Debug, clap::Args)]
pub struct WorkerArgs {
    /// Case name (see `Case::by_name`).
    #[arg(long)]
    pub case: String,
    /// Scalar type.
    #[arg(long, value_enum)]
    pub scalar: Precision,
    /// Placement seed (`Pcg64Mcg::seed_from_u64`).
    #[arg(long)]
    pub seed: u64,
    /// Untimed steps before the measurement.
    #[arg(long)]
    pub warmup: u64,
    /// Timed steps.
    #[arg(long)]
    pub steps: u64,
    /// Independent worlds run in parallel threads.
    #[arg(long, default_value_t = 1)]
    pub threads: usize,
    /// Worlds stepped in turn on the one thread, one step each (seeds
    /// `seed, seed + 1, ...`); only with one thread and no `initial`.
    #[arg(long, default_value_t = 1)]
    pub in_turn: usize,
    /// With `in_turn`: copies of the seed's world instead of distinct
    /// seeds.
    #[arg(long)]
    pub copies: bool,
    /// Start from this state (`x y vx vy` per bead, CGS, plate frame)
    /// instead of `World::place` with the seed (one world only).
    #[arg(long)]
    pub initial: Option<PathBuf>,
    /// Write the first world's final state (`x y vx vy` per bead, CGS,
    /// plate frame) to this file.
    #[arg(long)]
    pub dump: Option<PathBuf>,
}

/// Runs the worker and prints its sample line; errors are one line each.
pub fn main(args: &WorkerArgs) -> Result<(), String> {
    let case = Case::by_name(&args.case).ok_or_else(|| format!("case: unknown `{}`", args.case))?;
    if args.threads == 0 {
        return Err("threads: must be at least 1".into());
    }
    if args.in_turn == 0 {
        return Err("in-turn: must be at least 1".into());
    }
    if args.in_turn > 1 && (args.threads > 1 || args.initial.is_some()) {
        return Err("in-turn: only with one thread and without --initial".into());
    }
    let listed = args.scalar.pair_list();
    let sample = match args.scalar.plain() {
        Precision::F64 => by_capacity::<f64>(&case, args, listed)?,
        Precision::Fixed => by_capacity::<Fixed>(&case, args, listed)?,
        _ => by_capacity::<f32>(&case, args, listed)?,
    };
    println!("{}", sample.to_line());
    Ok(())
}

/// Calls `f::<S, N>(args...)` with the smallest compiled capacity `N`
/// that holds `beads` beads (the sizes of `SCALING_BEADS`).
macro_rules! with_capacity {
    ($beads:expr, $f:ident::<$s:ty>($($arg:expr),*)) => {
        match $beads {
            0..=185 => $f::<$s, 185>($($arg),*),
            186..=375 => $f::<$s, 375>($($arg),*),
            376..=1000 => $f::<$s, 1000>($($arg),*),
            1001..=2000 => $f::<$s, 2000>($($arg),*),
            2001..=5000 => $f::<$s, 5000>($($arg),*),
            n => Err(format!("case: {n} beads is above the largest capacity, 5000")),
        }
    };
}

/// Pairs a pair list holds per bead of capacity.
const PAIRS_PER_BEAD: usize = 4;

fn by_capacity<S: Scalar + Send>(
    case: &Case,
    args: &WorkerArgs,
    listed: bool,
) -> Result<Sample, String> {
    const K: usize = PAIRS_PER_BEAD;
    match case.beads {
        0..=185 => ensemble::<S, 185, { 185 * K }>(case, args, listed),
        186..=375 => ensemble::<S, 375, { 375 * K }>(case, args, listed),
        376..=1000 => ensemble::<S, 1000, { 1000 * K }>(case, args, listed),
        1001..=2000 => ensemble::<S, 2000, { 2000 * K }>(case, args, listed),
        2001..=5000 => ensemble::<S, 5000, { 5000 * K }>(case, args, listed),
        n => Err(format!(
            "case: {n} beads is above the largest capacity, 5000"
        )),
    }
}

/// The case's initial bead positions (cm, plate frame) as `World::place`
/// puts them with `seed`, in `f64`: what the LAMMPS data file gets.
pub fn placed_positions(case: &Case, seed: u64) -> Result<Vec<[f64; 2]>, String> {
    with_capacity!(case.beads, placed::<f64>(case, seed))
}

/// The placed positions of `case` in a world of `S` and capacity `N`.
pub(crate) fn placed<S: Scalar, const N: usize>(
    case: &Case,
    seed: u64,
) -> Result<Vec<[f64; 2]>, String> {
    let mut w = Box::new(World::<S, N>::empty());
    w.place_into(
        &case.params,
        case.beads,
        &[],
        &mut Pcg64Mcg::seed_from_u64(seed),
    )
    .map_err(|e| format!("placement: {e}"))?;
    Ok((0..w.len())
        .filter_map(|i| w.bead(i))
        .map(|b| b.position)
        .collect())
}

fn ensemble<S: Scalar + Send, const N: usize, const P: usize>(
    case: &Case,
    args: &WorkerArgs,
    listed: bool,
) -> Result<Sample, String> {
    if args.in_turn > 1 {
        return in_turn::<S, N, P>(case, args, listed);
    }
    let initial = match &args.initial {
        Some(path) if args.threads == 1 => Some(crate::check::read_state(path)?),
        Some(_) => return Err("initial: only with one thread".into()),
        None => None,
    };
    let initial = initial.as_deref();
    let barrier = Barrier::new(args.threads + 1);
    let (seconds, outcomes) = thread::scope(|scope| {
        let mut handles = Vec::with_capacity(args.threads);
        for t in 0..args.threads {
            let seed = args.seed.wrapping_add(t as u64);
            let barrier = &barrier;
            let handle = thread::Builder::new()
                .spawn_scoped(scope, move || {
                    let start = start::<S, N, P>(case, seed, initial, listed);
                    one_world::<S, N, P>(case, args, start, barrier)
                })
                .map_err(|e| format!("threads: cannot spawn: {e}"))?;
            handles.push(handle);
        }
        barrier.wait();
        let start = Instant::now();
        let outcomes: Vec<Result<Outcome, String>> = handles
            .into_iter()
            .map(|h| {
                h.join()
                    .unwrap_or_else(|_| Err("a world's thread panicked".into()))
            })
            .collect();
        Ok::<_, String>((start.elapsed().as_secs_f64(), outcomes))
    })?;
    let outcomes = outcomes.into_iter().collect::<Result<Vec<_>, String>>()?;
    let first = outcomes.first().ok_or("threads: no world ran")?;
    if let Some(path) = &args.dump {
        crate::check::write_state(path, &first.state).map_err(|e| format!("dump: {e}"))?;
    }
    Ok(Sample {
        seconds,
        cpu_seconds: outcomes.iter().map(|o| o.cpu_seconds).sum(),
        steps: args.steps,
        worlds: args.threads,
        beads: case.beads,
        kinetic_energy: first.kinetic_energy,
        r_cm: first.r_cm,
        contacts_per_bead: first.contacts_per_bead,
    })
}

/// Warms `start` up, meets the others at `barrier`, then runs the timed
/// steps. Always reaches the barrier, so one failing world cannot hang the
/// rest.
fn one_world<S: Scalar, const N: usize, const P: usize>(
    case: &Case,
    args: &WorkerArgs,
    start: Result<Stepper<S, N, P>, String>,
    barrier: &Barrier,
) -> Result<Outcome, String> {
    let ready = start.and_then(|mut w| {
        w.run(args.warmup).map_err(|e| format!("warm-up: {e}"))?;
        Ok(w)
    });
    barrier.wait();
    let mut world = ready?;
    let cpu_start = thread_cpu_seconds();
    world
        .run(args.steps)
        .map_err(|e| format!("timed run: {e}"))?;
    let cpu_seconds = thread_cpu_seconds() - cpu_start;
    Ok(outcome(case, world.world(), cpu_seconds))
}

/// `args.in_turn` worlds on the calling thread, each warmed up, then
/// stepped in turn, one step each, `args.steps` times.
fn in_turn<S: Scalar, const N: usize, const P: usize>(
    case: &Case,
    args: &WorkerArgs,
    listed: bool,
) -> Result<Sample, String> {
    let warm = |seed: u64| {
        let mut w = start::<S, N, P>(case, seed, None, listed)?;
        w.run(args.warmup).map_err(|e| format!("warm-up: {e}"))?;
        Ok::<_, String>(w)
    };
    let worlds: Result<Vec<_>, String> = if args.copies {
        let w = warm(args.seed)?;
        Ok(vec![w; args.in_turn])
    } else {
        (0..args.in_turn)
            .map(|k| warm(args.seed.wrapping_add(k as u64)))
            .collect()
    };
    let mut worlds = worlds?;
    let (wall_start, cpu_start) = (Instant::now(), thread_cpu_seconds());
    for _ in 0..args.steps {
        for w in &mut worlds {
            w.step().map_err(|e| format!("timed run: {e}"))?;
        }
    }
    let cpu_seconds = thread_cpu_seconds() - cpu_start;
    let seconds = wall_start.elapsed().as_secs_f64();
    let first = worlds.first().ok_or("in-turn: no world ran")?;
    let first = outcome(case, first.world(), cpu_seconds);
    if let Some(path) = &args.dump {
        crate::check::write_state(path, &first.state).map_err(|e| format!("dump: {e}"))?;
    }
    Ok(Sample {
        seconds,
        cpu_seconds,
        steps: args.steps,
        worlds: args.in_turn,
        beads: case.beads,
        kinetic_energy: first.kinetic_energy,
        r_cm: first.r_cm,
        contacts_per_bead: first.contacts_per_bead,
    })
}
