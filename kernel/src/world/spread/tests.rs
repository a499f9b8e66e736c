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

/// The list's skin for a fresh build.
fn skin<S: Scalar>(contacts: &super::super::contacts::Contacts<'_, S, 376>) -> S {
    stale_skin(contacts.drift(), None, true).unwrap()
}

/// The list built in the jobs of 1, 2, 3, 4 and 7 threads (in their
/// orders, backwards) is the whole sweep's, and its index is the one its
/// definition gives, at several states of the dense plate (an intruder:
/// pairs of another species).
#[test]
fn the_list_and_index_built_in_jobs_are_the_sweeps() {
    let mut w = dense::<f32>();
    for _ in 0..4 {
        w.run(150).unwrap();
        let n = w.len();
        let (contacts, _, _) = w.contacts_rebuilt();
        // The step's skin, and one wide enough that the intruder has pairs.
        for skin in [skin(&contacts), 0.5] {
            let mut serial = [[0u16; 2]; 4 * 376];
            let (b, o) = contacts.build_pairs(skin, &mut serial).unwrap();
            let serial = &serial[..b + o];
            assert!((o > 0 || skin < 0.5) && b > n / 2, "{b} + {o} pairs");
            let span = serial[..b].iter().map(|&[i, j]| (j - i) as usize).max();
            for t in [1, 2, 3, 4, 7] {
                let spread = Strided { t, backwards: true };
                let cut = Cut {
                    cuts: jobs_for(t),
                    n,
                };
                let mut m = memory::<f32, 376>();
                let mut parts = m.parts();
                let built = build::pairs(&contacts, skin, parts.pairs, cut, &spread);
                assert_eq!(built, Some((b, o, span.unwrap())), "{t} threads");
                assert_eq!(&parts.pairs[..b + o], serial, "{t} threads");
                let index = build::index(&mut parts, (b, b + o, span.unwrap()), cut, &spread);
                check(&parts, index, serial, b, cut);
            }
        }
    }
}

/// Checks the index of `pairs` (`background` background pairs first) cut
/// by `cut` against its definition: a slot is shared when a pair of it
/// lies in another job's stretch (its first slot before the stretch) or
/// has a bead of another species; each stretch lists its shared slots in
/// order, each with its pairs' entries in list order, the stretches' entries
/// one after the other.
fn check(
    parts: &ListParts<'_, f32>,
    index: [build::Stretch; JOBS],
    pairs: &[[u16; 2]],
    background: usize,
    cut: Cut,
) {
    let mut first_entry = 0;
    for (k, here) in index.iter().enumerate().take(cut.cuts) {
        let own = cut.slots(k);
        assert_eq!(here.first_entry, first_entry, "stretch {k}");
        let mut shared = std::vec::Vec::new();
        for s in own.clone() {
            let mut entries = std::vec::Vec::new();
            let mut crossing = false;
            for (p, &[i, j]) in pairs.iter().enumerate() {
                for (b, e) in [(i, 2 * p), (j, 2 * p + 1)] {
                    if b as usize == s {
                        entries.push(e as u32);
                        crossing |= p >= background || (i as usize) < own.start;
                    }
                }
            }
            assert_eq!(parts.shared[s], crossing, "slot {s}");
            if crossing {
                shared.push((s, entries));
            }
        }
        assert_eq!(here.shared, shared.len(), "stretch {k}");
        for (x, (s, entries)) in shared.iter().enumerate() {
            assert_eq!(parts.shared_slots[own.start + x] as usize, *s);
            let end = parts.entries_end[own.start + x] as usize;
            assert_eq!(&parts.entries[first_entry..end], &entries[..], "slot {s}");
            first_entry = end;
        }
    }
    // Every shared bead of the list has its entries: two for each pair
    // with a bead of another species at least.
    assert!(first_entry >= 2 * (pairs.len() - background));
}

/// A list that fits only as a whole (one job's share of the room too
/// short) is built on this thread, the same; one pair too many for the
/// room builds none.
#[test]
fn a_list_too_long_for_a_share_or_the_room() {
    let mut w = dense::<f32>();
    w.run(300).unwrap();
    let n = w.len();
    let (contacts, _, _) = w.contacts_rebuilt();
    let skin = skin(&contacts);
    let mut serial = [[0u16; 2]; 4 * 376];
    let (b, o) = contacts.build_pairs(skin, &mut serial).unwrap();
    let listed = b + o;
    let t = 7;
    let cut = Cut {
        cuts: jobs_for(t),
        n,
    };
    // The room the list takes exactly: the shares (room / cuts) of the
    // stretches of the list, which is denser in some than in others (the
    // intruder's pairs all in the last), are too short for at least one.
    let per_stretch = (0..cut.cuts).map(|k| {
        let slots = cut.slots(k);
        serial[..listed]
            .iter()
            .filter(|p| slots.contains(&(p[0] as usize)))
            .count()
    });
    assert!(per_stretch.max().unwrap() > listed / cut.cuts + 1);
    let mut room = std::vec![[0u16; 2]; listed];
    let spread = Strided {
        t,
        backwards: false,
    };
    let built = build::pairs(&contacts, skin, &mut room, cut, &spread);
    let span = serial[..b].iter().map(|&[i, j]| (j - i) as usize).max();
    assert_eq!(built, Some((b, o, span.unwrap())));
    assert_eq!(room[..], serial[..listed]);
    let mut short = std::vec![[0u16; 2]; listed - 1];
    for t in [1, 2, 3] {
        let spread = Strided {
            t,
            backwards: false,
        };
        let cut = Cut {
            cuts: jobs_for(t),
            n,
        };
        assert_eq!(
            build::pairs(&contacts, skin, &mut short, cut, &spread),
            None
        );
    }
}
