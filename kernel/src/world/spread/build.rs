//! The pair list and its index, built in jobs: each job filters the sweep
//! of its own stretch of slots into its own region of the list's memory
//! (the regions then moved together, in order, into the list the whole
//! sweep gives), and indexes the shared beads of its stretch into its own
//! part of the index.

use super::super::contacts::Contacts;
use super::jobs::{JOBS, Job, Spread};
use super::memory::{Cut, ListParts};
use crate::Scalar;
use core::ops::Range;

/// The listed pairs whose first slot lies in `slots`, into `out`.
struct BuildPairs<'a, 'c, S, const N: usize> {
    contacts: &'c Contacts<'a, S, N>,
    skin: S,
    slots: Range<usize>,
    out: &'c mut [[u16; 2]],
    /// Background and other pairs written; `None` if `out` is too short.
    built: Option<(usize, usize)>,
    /// [`span`] of its background pairs.
    span: usize,
}

impl<S: Scalar + Send + Sync, const N: usize> Job for BuildPairs<'_, '_, S, N> {
    fn run(&mut self) {
        self.built = self
            .contacts
            .build_pairs_in(self.skin, self.slots.clone(), self.out);
        let background = self.built.map_or(0, |(b, _)| b);
        self.span = span(self.out.get(..background).unwrap_or(&[]));
    }
}

/// The largest `j - i` of the background pairs `[i, j]` (the sweep lists
/// `j > i`): how far before its stretch a pair of a bead may start.
fn span(pairs: &[[u16; 2]]) -> usize {
    pairs
        .iter()
        .map(|&[i, j]| j.saturating_sub(i))
        .max()
        .map_or(0, |s| s as usize)
}

/// Builds the pair list of `contacts` with `skin` into `pairs` in the
/// jobs of `cut`, each into its share of the room: the list
/// [`Contacts::build_pairs`] writes, with its background and other pairs
/// and the largest `j - i` of its background pairs; `None` if the list
/// does not fit. A job whose share is too short sends the whole list to
/// this thread.
pub(super) fn pairs<S: Scalar + Send + Sync, const N: usize>(
    contacts: &Contacts<'_, S, N>,
    skin: S,
    pairs: &mut [[u16; 2]],
    cut: Cut,
    spread: &impl Spread,
) -> Option<(usize, usize, usize)> {
    let room = pairs.len();
    let region = |k: usize| k * room / cut.cuts.max(1);
    let mut built = [None; JOBS];
    let mut longest = 0;
    {
        let mut jobs = heapless::Vec::<_, JOBS>::new();
        let mut rest = &mut *pairs;
        for k in 0..cut.cuts {
            let (out, tail) = rest.split_at_mut((region(k + 1) - region(k)).min(rest.len()));
            rest = tail;
            let job = BuildPairs {
                contacts,
                skin,
                slots: cut.slots(k),
                out,
                built: None,
                span: 0,
            };
            let _ = jobs.push(job);
        }
        spread.run(&mut jobs);
        for (b, job) in built.iter_mut().zip(&jobs) {
            *b = job.built;
            longest = longest.max(job.span);
        }
    }
    let (mut background, mut other) = (0, 0);
    for (k, b) in built.iter().take(cut.cuts).enumerate() {
        let Some((b, o)) = *b else {
            let (b, o) = contacts.build_pairs(skin, pairs)?;
            return Some((b, o, span(pairs.get(..b).unwrap_or(&[]))));
        };
        // The region moves down (or stays): `to <= from`, and the checks
        // leave `copy_within` no path to panic.
        let (from, to) = (region(k), background + other);
        if to < from && from + b + o <= pairs.len() {
            pairs.copy_within(from..from + b + o, to);
        }
        // Only the stretches after the first with another species' pairs
        // have none of the background.
        background += b;
        other += o;
    }
    Some((background, other, longest))
}

/// The part of the index of one pair job's stretch: how many of its slots
/// are shared (listed from the stretch's first slot in `shared_slots` and
/// `entries_end`) and where its entries start.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Stretch {
    pub(super) shared: usize,
    pub(super) first_entry: usize,
}

/// What both index phases of a stretch read: the list and where the pairs
/// of the stretch's beads lie in it.
struct Reach<'c> {
    pairs: &'c [[u16; 2]],
    /// The slots of the stretch.
    slots: Range<usize>,
    /// The background pairs that may hold a bead of the stretch (from
    /// `span` before its first slot to its end).
    near: Range<usize>,
    /// The pairs with a bead of another species.
    others: Range<usize>,
}

impl Reach<'_> {
    /// Calls `visit(entry, bead, crossing)` for every bead of the stretch
    /// in every pair that may hold one, in list order: `entry` is `2 k` for
    /// the first bead of pair `k`, `2 k + 1` for the second; `bead` counts
    /// from the stretch's first slot; `crossing` if the pair lies in
    /// another job (its first slot before the stretch, or another
    /// species).
    #[inline]
    fn for_each(&self, mut visit: impl FnMut(u32, usize, bool)) {
        let s0 = self.slots.start;
        let mine = |b: u16| (b as usize).wrapping_sub(s0);
        let n = self.slots.len();
        for (range, other) in [(self.near.clone(), false), (self.others.clone(), true)] {
            let pairs = self.pairs.get(range.clone()).unwrap_or(&[]);
            for (k, &[i, j]) in (range.start as u32..).zip(pairs) {
                let crossing = other || (i as usize) < s0;
                if mine(i) < n {
                    visit(2 * k, mine(i), crossing);
                }
                if mine(j) < n {
                    visit(2 * k + 1, mine(j), crossing);
                }
            }
        }
    }
}

/// Index phase 1 of a stretch: marks its shared beads, lists them and
/// counts their entries (each bead's count in `ends`).
struct Count<'c> {
    reach: Reach<'c>,
    shared: &'c mut [bool],
    ends: &'c mut [u32],
    shared_slots: &'c mut [u16],
    count: usize,
    entries: usize,
}

impl Job for Count<'_> {
    fn run(&mut self) {
        let (shared, ends) = (&mut *self.shared, &mut *self.ends);
        shared.fill(false);
        ends.fill(0);
        self.reach.for_each(|_, b, crossing| {
            if let (Some(s), Some(e)) = (shared.get_mut(b), ends.get_mut(b)) {
                *s |= crossing;
                *e += 1;
            }
        });
        (self.count, self.entries) = (0, 0);
        let s0 = self.reach.slots.start;
        for (b, (&s, &e)) in shared.iter().zip(ends.iter()).enumerate() {
            if s && let Some(slot) = self.shared_slots.get_mut(self.count) {
                *slot = (s0 + b) as u16;
                self.count += 1;
                self.entries += e as usize;
            }
        }
    }
}

/// Index phase 2 of a stretch: each shared bead's entries in list order
/// into `entries` (from entry `first`), and where each ends at its place
/// in `ends`.
struct Fill<'c> {
    reach: Reach<'c>,
    shared: &'c [bool],
    ends: &'c mut [u32],
    shared_slots: &'c [u16],
    entries: &'c mut [u32],
    first: usize,
}

impl Job for Fill<'_> {
    fn run(&mut self) {
        let (shared, ends, entries) = (self.shared, &mut *self.ends, &mut *self.entries);
        // Each shared bead's count becomes its first entry.
        let mut at = self.first as u32;
        for (&s, e) in shared.iter().zip(ends.iter_mut()) {
            if s {
                (*e, at) = (at, at + *e);
            }
        }
        let first = self.first;
        self.reach.for_each(|entry, b, _| {
            if shared.get(b) == Some(&true)
                && let Some(e) = ends.get_mut(b)
            {
                if let Some(slot) = entries.get_mut((*e as usize).wrapping_sub(first)) {
                    *slot = entry;
                }
                *e += 1;
            }
        });
        // The end of the `k`-th shared bead at `ends[k]` (its bead is at
        // `k` or after: nothing is read after it is overwritten).
        let s0 = self.reach.slots.start;
        for (k, &slot) in self.shared_slots.iter().enumerate() {
            let end = ends.get((slot as usize).wrapping_sub(s0)).copied();
            if let (Some(end), Some(e)) = (end, ends.get_mut(k)) {
                *e = end;
            }
        }
    }
}

/// Marks the shared slots of the first `listed` pairs (`background`
/// background pairs first, none longer than `span`) cut by `cut`, and
/// indexes their pairs, each stretch of `cut` in its own job. Call only
/// when [`ListParts::holds`].
pub(super) fn index<S: Scalar>(
    parts: &mut ListParts<'_, S>,
    (background, listed, span): (usize, usize, usize),
    cut: Cut,
    spread: &impl Spread,
) -> [Stretch; JOBS] {
    let pairs = parts.pairs.get(..listed).unwrap_or(&[]);
    let ours = pairs.get(..background).unwrap_or(&[]);
    let reach = |k: usize| {
        let slots = cut.slots(k);
        let before = |s: usize| ours.partition_point(|&[i, _]| (i as usize) < s);
        Reach {
            pairs,
            near: before(slots.start.saturating_sub(span))..before(slots.end),
            slots,
            others: background.min(listed)..listed,
        }
    };
    let mut stretches = [Stretch::default(); JOBS];
    {
        let mut jobs = heapless::Vec::<_, JOBS>::new();
        let (mut shared, mut ends) = (&mut *parts.shared, &mut *parts.entries_end);
        let mut slots = &mut *parts.shared_slots;
        for k in 0..cut.cuts {
            let len = cut.slots(k).len();
            let (s, s_rest) = shared.split_at_mut(len.min(shared.len()));
            let (e, e_rest) = ends.split_at_mut(len.min(ends.len()));
            let (l, l_rest) = slots.split_at_mut(len.min(slots.len()));
            (shared, ends, slots) = (s_rest, e_rest, l_rest);
            let job = Count {
                reach: reach(k),
                shared: s,
                ends: e,
                shared_slots: l,
                count: 0,
                entries: 0,
            };
            let _ = jobs.push(job);
        }
        spread.run(&mut jobs);
        let mut first = 0;
        for (stretch, job) in stretches.iter_mut().zip(&jobs) {
            *stretch = Stretch {
                shared: job.count,
                first_entry: first,
            };
            first += job.entries;
        }
    }
    let mut jobs = heapless::Vec::<_, JOBS>::new();
    let (mut shared, mut ends) = (&*parts.shared, &mut *parts.entries_end);
    let (mut slots, mut entries) = (&*parts.shared_slots, &mut *parts.entries);
    for k in 0..cut.cuts {
        let len = cut.slots(k).len();
        let (s, s_rest) = shared.split_at(len.min(shared.len()));
        let (e, e_rest) = ends.split_at_mut(len.min(ends.len()));
        let (l, l_rest) = slots.split_at(len.min(slots.len()));
        let next = stretches.get(k + 1).map_or(0, |s| s.first_entry);
        let used = if k + 1 < cut.cuts { next } else { 2 * listed };
        let size = used.saturating_sub(stretches.get(k).map_or(0, |s| s.first_entry));
        let (f, f_rest) = entries.split_at_mut(size.min(entries.len()));
        (shared, ends, slots, entries) = (s_rest, e_rest, l_rest, f_rest);
        let here = stretches.get(k).copied().unwrap_or_default();
        let job = Fill {
            reach: reach(k),
            shared: s,
            ends: e,
            shared_slots: l.get(..here.shared).unwrap_or(&[]),
            entries: f,
            first: here.first_entry,
        };
        let _ = jobs.push(job);
    }
    spread.run(&mut jobs);
    stretches
}
