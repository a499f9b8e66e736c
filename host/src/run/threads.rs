//! `world = "threads"`: one world on every core. The kernel's
//! [`SpreadWorld`] cuts each step into jobs (a stretch of beads or of
//! slots each, two per thread of the pool the world is stepped in, at most
//! 32 per phase); here rayon runs them on that pool's threads. The state is that of the single-threaded worlds to the bit for any
//! number of threads, so checkpoints move freely between `world` choices.
//!
//! Which pool: `swirl run --threads N` sizes rayon's global pool (default:
//! every core); inside `sweep` or `reproduce` a world's jobs share the
//! pool that runs the runs (`--jobs`), so the two never add threads.

use super::world::Simulation;
use rayon::prelude::*;
use swirl_kernel::snapshot::SnapshotError;
use swirl_kernel::{
    Job, ListMemory, ListParts, Scalar, Spread, SpreadWorld, StepError, Vec2, World,
};

/// Stack of each pool thread: a world of 65 535 beads is set up on the
/// thread that builds it (about 4 MB in `f64`, twice that in a debug build).
pub(crate) const STACK_BYTES: usize = 64 << 20;

/// The pool could not be started.
#[derive(Debug, thiserror::Error)]
pub enum ThreadsError {
    /// `--threads 0`.
    #[error("--threads must be at least 1")]
    Zero,
    /// The operating system refused the threads, or the pool was set up
    /// already.
    #[error("cannot start {threads} threads: {source}")]
    Start {
        /// Threads asked for.
        threads: usize,
        /// rayon's reason.
        source: rayon::ThreadPoolBuildError,
    },
}

/// Sizes rayon's global pool to `threads` (`None`: every core), with
/// stacks of `STACK_BYTES`. Call before anything runs on it.
pub fn init_global(threads: Option<usize>) -> Result<(), ThreadsError> {
    let mut builder = rayon::ThreadPoolBuilder::new().stack_size(STACK_BYTES);
    if let Some(t) = threads {
        if t == 0 {
            return Err(ThreadsError::Zero);
        }
        builder = builder.num_threads(t);
    }
    builder
        .build_global()
        .map_err(|source| ThreadsError::Start {
            threads: threads.unwrap_or(0),
            source,
        })
}

/// The jobs of a phase on the threads of the current rayon pool.
#[derive(Clone, Copy, Debug, Default)]
pub struct Pool;

impl Spread for Pool {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        jobs.par_iter_mut().for_each(|job| job.run());
    }

    /// The threads of the pool the caller runs in (the step cuts its work
    /// for them; the bits do not depend on it).
    fn threads(&self) -> usize {
        rayon::current_num_threads()
    }
}

/// A full pair list in vectors: 4 pairs per bead.
#[derive(Clone, Debug)]
pub struct VecMemory<S> {
    pairs: Vec<[u16; 2]>,
    forces: Vec<Vec2<S>>,
    entries: Vec<u32>,
    shared: Vec<bool>,
    shared_slots: Vec<u16>,
    entries_end: Vec<u32>,
    rim: Vec<u16>,
}

impl<S: Scalar> VecMemory<S> {
    /// Room for `capacity` beads and 4 pairs each.
    pub(crate) fn new(capacity: usize) -> Self {
        let pairs = 4 * capacity;
        Self {
            pairs: vec![[0; 2]; pairs],
            forces: vec![Vec2::ZERO; pairs],
            entries: vec![0; 2 * pairs],
            shared: vec![false; capacity],
            shared_slots: vec![0; capacity],
            entries_end: vec![0; capacity],
            rim: vec![0; capacity],
        }
    }
}

impl<S: Scalar> ListMemory<S> for VecMemory<S> {
    fn parts(&mut self) -> ListParts<'_, S> {
        ListParts {
            pairs: &mut self.pairs,
            forces: &mut self.forces,
            entries: &mut self.entries,
            shared: &mut self.shared,
            shared_slots: &mut self.shared_slots,
            entries_end: &mut self.entries_end,
            rim: &mut self.rim,
        }
    }
}

/// The world of `world = "threads"`.
pub type Threaded<S, const N: usize> = SpreadWorld<S, N, VecMemory<S>>;

/// An empty threaded world of capacity `N`, boxed (set it up through
/// `world_mut`).
#[inline(never)]
pub fn empty<S: Scalar + Send + Sync, const N: usize>() -> Box<Threaded<S, N>> {
    Box::new(SpreadWorld::new(World::empty(), VecMemory::new(N)))
}

/// A threaded world read back from a kernel state.
pub(crate) fn read<S: Scalar + Send + Sync + 'static, const N: usize>(
    state: &[u8],
) -> Result<Box<dyn Simulation>, SnapshotError> {
    let mut w = empty::<S, N>();
    w.world_mut().read_state_into(state)?;
    Ok(w)
}

/// Steps on the current rayon pool (moving onto one of its threads if
/// called from outside it, so that each phase is handed out cheaply).
impl<S: Scalar + Send + Sync, const N: usize> Simulation for Threaded<S, N> {
    fn run_steps(&mut self, steps: u64) -> Result<(), StepError> {
        rayon::scope(|_| self.run(steps, &Pool))
    }
    super::world::reads_through!(self => self.world());
}

#[cfg(test)]
mod tests {
    use crate::run::world::{build, restore};
    use crate::scenario::{ScalarKind, Scenario, WorldKind};

    fn busy(scalar: ScalarKind, world: WorldKind) -> Scenario {
        let mut s = Scenario::from_toml_str(
            "N = 150\nd = 0.3\nm = 0.39\nR = 4.5\nA = 1.5\nw = 7.54\nmu_b = 2\n",
        )
        .unwrap();
        (s.run.scalar, s.run.world) = (scalar, world);
        s
    }

    /// 700 steps on pools of 1, 2, 3, 4 and 7 threads give the pair-list
    /// world's state; a checkpoint of either resumes in the other.
    #[test]
    fn any_thread_count_steps_and_checkpoints_to_the_pairs_bits() {
        for scalar in [ScalarKind::F32, ScalarKind::F64, ScalarKind::Fixed] {
            let pairs = busy(scalar, WorldKind::Pairs);
            let threads = busy(scalar, WorldKind::Threads);
            let mut expected = build(&pairs, 3, scalar).unwrap();
            expected.run_steps(700).unwrap();
            for t in [1, 2, 3, 4, 7] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(t)
                    .build()
                    .unwrap();
                let mut w = build(&threads, 3, scalar).unwrap();
                pool.install(|| w.run_steps(700)).unwrap();
                assert_eq!(w.state_digest(), expected.state_digest(), "{scalar:?}, {t}");
                assert_eq!(w.write_state().unwrap(), expected.write_state().unwrap());
            }
            let mut a = restore(&threads, &expected.write_state().unwrap()).unwrap();
            let mut b = restore(&pairs, &expected.write_state().unwrap()).unwrap();
            a.run_steps(300).unwrap();
            b.run_steps(300).unwrap();
            assert_eq!(a.state_digest(), b.state_digest(), "{scalar:?}");
        }
    }
}
