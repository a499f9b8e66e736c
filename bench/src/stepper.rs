//! The world a worker steps (plain or with a pair list, on the heap), how
//! it starts, and what is read off it after the timed steps.

use crate::cases::Case;
use rand_core::SeedableRng;
use rand_pcg::Pcg64Mcg;
use std::fs;
use swirl_kernel::{Bead, PairListWorld, Scalar, StepError, World};

/// The end state of one world.
pub struct Outcome {
    /// On-CPU time of the timed steps (s; NaN if unknown).
    pub cpu_seconds: f64,
    pub kinetic_energy: f64,
    pub r_cm: f64,
    pub contacts_per_bead: f64,
    pub state: Vec<[f64; 4]>,
}

/// A world on the heap (a `World<f64, 5000>` is about 0.3 MB), with or
/// without a pair list of room for `P` pairs.
#[derive(Clone)]
pub enum Stepper<S, const N: usize, const P: usize> {
    Plain(Box<World<S, N>>),
    Listed(Box<PairListWorld<S, N, P>>),
}

impl<S: Scalar, const N: usize, const P: usize> Stepper<S, N, P> {
    fn empty(listed: bool) -> Self {
        if listed {
            Stepper::Listed(Box::new(PairListWorld::empty()))
        } else {
            Stepper::Plain(Box::new(World::empty()))
        }
    }

    pub fn world(&self) -> &World<S, N> {
        match self {
            Stepper::Plain(w) => w,
            Stepper::Listed(w) => w.world(),
        }
    }

    pub fn world_mut(&mut self) -> &mut World<S, N> {
        match self {
            Stepper::Plain(w) => w,
            Stepper::Listed(w) => w.world_mut(),
        }
    }

    pub fn step(&mut self) -> Result<(), StepError> {
        match self {
            Stepper::Plain(w) => w.step(),
            Stepper::Listed(w) => w.step(),
        }
    }

    pub fn run(&mut self, steps: u64) -> Result<(), StepError> {
        match self {
            Stepper::Plain(w) => w.run(steps),
            Stepper::Listed(w) => w.run(steps),
        }
    }
}

/// The starting world: `initial` if given, else placed with `seed`. Set up
/// in place on the heap.
pub fn start<S: Scalar, const N: usize, const P: usize>(
    case: &Case,
    seed: u64,
    initial: Option<&[[f64; 4]]>,
    listed: bool,
) -> Result<Stepper<S, N, P>, String> {
    let mut stepper = Stepper::empty(listed);
    let w = stepper.world_mut();
    let Some(rows) = initial else {
        w.place_into(
            &case.params,
            case.beads,
            &[],
            &mut Pcg64Mcg::seed_from_u64(seed),
        )
        .map_err(|e| format!("placement: {e}"))?;
        return Ok(stepper);
    };
    w.init(&case.params).map_err(|e| format!("initial: {e}"))?;
    for r in rows {
        w.add_bead(Bead::background(r[0], r[1]).moving(r[2], r[3]))
            .map_err(|e| format!("initial: {e}"))?;
    }
    Ok(stepper)
}

/// What is reported of `world` after its timed steps.
pub fn outcome<S: Scalar, const N: usize>(
    case: &Case,
    world: &World<S, N>,
    cpu_seconds: f64,
) -> Outcome {
    let obs = world.observe();
    let state: Vec<[f64; 4]> = (0..world.len())
        .filter_map(|i| world.bead(i))
        .map(|b| [b.position[0], b.position[1], b.velocity[0], b.velocity[1]])
        .collect();
    Outcome {
        cpu_seconds,
        kinetic_energy: obs.kinetic_energy,
        r_cm: obs.r_cm,
        contacts_per_bead: contacts_per_bead(&state, 2.0 * case.params.bead_radius),
        state,
    }
}

/// Time the calling thread has spent on a CPU (s), from the first field
/// of `/proc/thread-self/schedstat` (ns); NaN where that file is missing.
/// Unlike the wall clock it does not count time other processes held the
/// core.
pub fn thread_cpu_seconds() -> f64 {
    fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|t| t.split_whitespace().next()?.parse::<u64>().ok())
        .map_or(f64::NAN, |ns| ns as f64 * 1e-9)
}

/// Bead-bead contacts (centre distance below `reach`) per bead; O(N²),
/// outside the timed window.
fn contacts_per_bead(state: &[[f64; 4]], reach: f64) -> f64 {
    let mut contacts = 0usize;
    for (i, a) in state.iter().enumerate() {
        for b in state.iter().skip(i + 1) {
            let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
            if dx * dx + dy * dy < reach * reach {
                contacts += 1;
            }
        }
    }
    contacts as f64 / state.len().max(1) as f64
}
