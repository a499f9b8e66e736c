//! The spread world against the world's own step, to the bit, for any
//! number of threads and any order of the jobs.

extern crate std;

use super::*;
use crate::golden::{self, CAPACITY, STEPS};
use crate::{Bead, Params};

/// The jobs on `.0` scoped threads, job `k` on thread `k % threads`.
struct Threads(usize);

impl Spread for Threads {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        let t = self.0.max(1);
        let mut groups: std::vec::Vec<std::vec::Vec<&mut J>> =
            (0..t).map(|_| std::vec::Vec::new()).collect();
        for (k, job) in jobs.iter_mut().enumerate() {
            groups[k % t].push(job);
        }
        std::thread::scope(|s| {
            for group in groups {
                s.spawn(move || group.into_iter().for_each(|job| job.run()));
            }
        });
    }

    fn threads(&self) -> usize {
        self.0
    }
}

/// The jobs on this thread in the order `t` threads taking every `t`-th
/// job would finish them: `0, t, 2t, ..., 1, t + 1, ...`, last first if
/// `backwards` (job orders a pool may produce, without spawning threads
/// at every phase).
struct Strided {
    t: usize,
    backwards: bool,
}

impl Spread for Strided {
    fn run<J: Job>(&self, jobs: &mut [J]) {
        let t = self.t.max(1);
        let mut order: std::vec::Vec<usize> =
            (0..t).flat_map(|r| (r..jobs.len()).step_by(t)).collect();
        if self.backwards {
            order.reverse();
        }
        for k in order {
            jobs[k].run();
        }
    }

    fn threads(&self) -> usize {
        self.t
    }
}

type Memory<S, const N: usize> = std::boxed::Box<ArrayMemory<S, N, { 4 * 376 }>>;

fn memory<S: Scalar, const N: usize>() -> Memory<S, N> {
    std::boxed::Box::new(ArrayMemory::new())
}

impl<S: Scalar, const N: usize, const P: usize> ListMemory<S>
    for std::boxed::Box<ArrayMemory<S, N, P>>
{
    fn parts(&mut self) -> ListParts<'_, S> {
        (**self).parts()
    }
}

/// The golden scene stepped with the job orders of 1, 2, 3, 4 and 7
/// threads, forwards and backwards, gives the committed digest of every
/// scalar (real threads: the dense test here, and the host's pools).
fn golden_digest<S: Scalar + Send + Sync>() {
    for t in [1, 2, 3, 4, 7] {
        for backwards in [false, true] {
            let mut w = SpreadWorld::new(golden::scene::<S>().unwrap(), memory::<S, CAPACITY>());
            w.run(STEPS, &Strided { t, backwards }).unwrap();
            assert_eq!(
                Some(w.state_digest()),
                golden::expected(S::NAME),
                "{} in the order of {t} threads",
                S::NAME
            );
            assert!(w.pairs() > CAPACITY / 8, "{} pairs", w.pairs());
        }
    }
}

#[test]
fn golden_digests_hold_in_any_job_order() {
    golden_digest::<f32>();
    golden_digest::<f64>();
    #[cfg(feature = "fixed")]
    golden_digest::<crate::Q16_48>();
}

/// The shared dense plate (`world::tests::dense_plate`) in scalar `S`.
fn dense<S: Scalar>() -> World<S, 376> {
    crate::world::tests::dense_plate(7)
}

#[test]
fn dense_plate_is_bit_exact_every_step_on_three_threads() {
    let mut plain = dense::<f32>();
    let mut spread = SpreadWorld::new(plain.clone(), memory::<f32, 376>());
    for step in 0..2000 {
        plain.step().unwrap();
        spread.step(&Threads(3)).unwrap();
        if step % 100 == 0 {
            assert_eq!(spread.state_digest(), plain.state_digest(), "step {step}");
        }
    }
    assert_eq!(spread.state_digest(), plain.state_digest());
    // The list is in use: 341 pairs at the end.
    assert!(spread.pairs() > 188, "{} pairs", spread.pairs());
}

/// Memory too small for the list: every step takes the cell list's
/// forces, still exact; a bigger memory then lists them.
#[test]
fn without_room_the_step_stays_exact() {
    let mut plain = dense::<f64>();
    let mut small = SpreadWorld::new(plain.clone(), ArrayMemory::<f64, 376, 8>::new());
    for _ in 0..200 {
        plain.step().unwrap();
        small.step(&Threads(2)).unwrap();
    }
    assert_eq!(small.pairs(), 0);
    assert_eq!(small.state_digest(), plain.state_digest());
    let mut roomy = SpreadWorld::new(small.into_world(), memory::<f64, 376>());
    roomy.run(200, &InOrder).unwrap();
    plain.run(200).unwrap();
    assert!(roomy.pairs() > 0);
    assert_eq!(roomy.state_digest(), plain.state_digest());
}

/// Two beads driven into each other on a spring 1e5 times too soft (a
/// centre sinks past the other's radius: an overlap), and a bead far too
/// fast (a runaway): the step reports the world's error, with its bead.
#[test]
fn errors_are_the_worlds() {
    let p = Params::default();
    let k = p.validate().unwrap().stiffness * 1e-5;
    let soft = Params {
        stiffness: crate::Stiffness::Direct(k),
        time_step: crate::TimeStep::Direct(1e-5),
        ..p
    };
    let (d, v) = (p.bead_radius, p.amplitude * p.omega);
    for (params, v0) in [(soft, v), (p, 1e6)] {
        let mut w = World::<f64, 8>::new(&params).unwrap();
        w.add_bead(Bead::background(-1.01 * d, 0.0).moving(v0, 0.0))
            .unwrap();
        w.add_bead(Bead::background(1.01 * d, 0.0).moving(-v0, 0.0))
            .unwrap();
        let mut plain = w.clone();
        let mut spread = SpreadWorld::new(w, ArrayMemory::<f64, 8, 32>::new());
        let expected = plain.run(20_000);
        assert!(expected.is_err(), "v = {v0}: no error");
        assert_eq!(spread.run(20_000, &InOrder), expected, "v = {v0}");
        assert_eq!(spread.state_digest(), plain.state_digest());
    }
}

#[test]
fn changing_the_world_drops_the_list() {
    let world = World::<f64, 8>::new(&Params::default()).unwrap();
    let mut w = SpreadWorld::new(world, ArrayMemory::<f64, 8, 8>::new());
    w.world_mut().add_bead(Bead::background(0.0, 0.0)).unwrap();
    w.step(&InOrder).unwrap();
    assert_eq!(w.pairs(), 0);
    w.world_mut().add_bead(Bead::background(0.61, 0.0)).unwrap();
    w.step(&InOrder).unwrap();
    assert_eq!(w.pairs(), 1);
}
