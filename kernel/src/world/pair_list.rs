//! An opt-in neighbour (Verlet) list: a world that keeps, besides its cell
//! list, the candidate pairs closer than their contact distance plus a
//! skin, and tests only those each step until a bead may have moved half
//! the skin.
//!
//! The list is filtered out of the cell list's own sweep, in the sweep's
//! order, and rebuilt whenever the cell list is: each step finds the same
//! contacts in the same order as [`World::step`], so the trajectory, the
//! state digest and every checkpoint are the same to the bit.

use super::World;
use super::contacts::PairSlots;
use super::step::add_contact;
use crate::{Scalar, StepError};
use core::ops::Deref;

/// How far (scaled units, along each axis) any bead may move after the
/// pair list is built before it is rebuilt: at most this, and at most the
/// cell list's own bound. Tuned on swirl375 (f32, CPU ns per bead-step,
/// medians of 5 interleaved runs): 8.87 at 0.2 d, 7.70 at 0.03, 7.37 at
/// 0.015, 7.54 at 0.008; a smaller skin lists fewer pairs but rebuilds
/// more often.
const LIST_DRIFT: f64 = 0.015;

/// Allowance (scaled units) in the listed distance for the rounding of the
/// squared distances: far above `f32`'s (about `1e-6 d` at these
/// distances).
const SKIN_ROUNDING: f64 = 1e-3;

/// The skin (scaled units) to rebuild a pair list with, or `None` while
/// the list built at the drift bound `built_at` (`None`: no list) still
/// holds every contact: the cell list was not `rebuilt` and no bead can
/// have moved the list's drift limit along either axis since. `drift` is
/// [`Contacts::drift`](super::contacts::Contacts::drift).
pub(super) fn stale_skin<S: Scalar>(
    (drift, max_drift): (S, S),
    built_at: Option<S>,
    rebuilt: bool,
) -> Option<S> {
    let limit = S::from_f64(0.95 * LIST_DRIFT).min(max_drift);
    if !rebuilt && built_at.is_some_and(|at| drift <= at + limit) {
        return None;
    }
    // Beads move at most `limit` along each axis until the rebuild, so a
    // pair's distance shrinks by at most `2 sqrt(2) limit`.
    let reach = core::f64::consts::SQRT_2 * 2.0 * limit.to_f64() / 0.95;
    Some(S::from_f64(reach + SKIN_ROUNDING))
}

/// A [`World`] with a pair list of room for `P` pairs of beads.
///
/// It steps exactly as the world inside it (same forces, same bits) and
/// is faster where beads have few neighbours within the skin compared
/// with the cell list's candidates. Each pair of the list takes 4 bytes,
/// and so does each wall candidate (a bead of the cell list's rim closer
/// than the skin to touching the wall, whose wall contact the step then
/// tests instead of every rim bead's): `P = 4 N` adds 16 bytes per bead
/// (swirl375, 71 % covered, lists about 1.65 pairs per bead within the
/// skin of 0.043 d; `docs/performance.md`). Read the world through [`Deref`] or [`world`](Self::world); change it only through
/// [`world_mut`](Self::world_mut), which drops the list.
///
/// ```
/// use swirl_kernel::{Bead, Params, PairListWorld, World};
/// let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
/// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
/// w.add_bead(Bead::background(0.65, 0.0).moving(-10.0, 0.0)).unwrap(); // 2.17 d apart
/// let mut plain = w.clone();
/// let mut listed = PairListWorld::<f64, 8, 32>::new(w);
/// for _ in 0..400 {
///     plain.step().unwrap();
///     listed.step().unwrap();
/// }
/// assert_eq!(listed.state_digest(), plain.state_digest());
/// assert_eq!(listed.pairs(), 1);
/// ```
#[derive(Clone, Debug)]
pub struct PairListWorld<S, const N: usize, const P: usize> {
    world: World<S, N>,
    list: PairList<S, P>,
}

/// The pair list of a [`PairListWorld`]: the listed slots of one cell
/// layout and the drift bound it was built at.
#[derive(Clone, Debug)]
pub(super) struct PairList<S, const P: usize> {
    /// Slots of the listed pairs: `background` background pairs, then
    /// `other` pairs with a bead of another species, then `wall` wall
    /// candidates (`[slot, 0]`).
    pairs: [[u16; 2]; P],
    background: usize,
    other: usize,
    wall: usize,
    /// The world's drift bound when the list was built; `None` when the
    /// list is stale (never built, the world changed, or it overflowed).
    built_at: Option<S>,
}

impl<S: Scalar, const P: usize> PairList<S, P> {
    const fn empty() -> Self {
        Self {
            pairs: [[0; 2]; P],
            background: 0,
            other: 0,
            wall: 0,
            built_at: None,
        }
    }

    /// The listed pairs, `None` while the list is stale.
    pub(super) fn slots(&self) -> Option<PairSlots<'_>> {
        self.built_at?;
        let (b, o) = (self.background, self.background + self.other);
        Some(PairSlots {
            background: self.pairs.get(..b).unwrap_or(&[]),
            other: self.pairs.get(b..o).unwrap_or(&[]),
            wall: self.pairs.get(o..o + self.wall).unwrap_or(&[]),
        })
    }

    /// Adds the forces of `w` at its state into its `force`, which is
    /// zero, as [`World::step`]'s evaluation does to the bit: through the
    /// list, rebuilt first if stale, or through the cell list alone (and
    /// `full` set) if more than `P` pairs lie within the skin. Returns the
    /// bead of a contact that crossed, as that evaluation does.
    pub(super) fn add_forces<const N: usize>(
        &mut self,
        w: &mut World<S, N>,
        full: &mut bool,
    ) -> Option<usize> {
        let (contacts, force, rebuilt) = w.contacts_rebuilt();
        if let Some(skin) = stale_skin(contacts.drift(), self.built_at, rebuilt) {
            let built = contacts
                .build_pairs(skin, &mut self.pairs)
                .and_then(|(b, o)| {
                    let rest = self.pairs.get_mut(b + o..)?;
                    Some((b, o, contacts.build_wall_candidates(skin, rest)?))
                });
            match built {
                Some((b, o, wall)) => {
                    (self.background, self.other, self.wall) = (b, o, wall);
                    self.built_at = Some(contacts.drift().0);
                }
                None => {
                    (self.background, self.other, self.wall) = (0, 0, 0);
                    self.built_at = None;
                }
            }
        }
        let through = match self.slots() {
            Some(slots) => contacts.for_each_listed(&slots, |i, partner, f| {
                add_contact(force, i, partner, f);
            }),
            None => {
                *full = true;
                contacts.for_each(|i, partner, f| add_contact(force, i, partner, f))
            }
        };
        w.add_bottom_friction();
        w.forces_current = true;
        through
    }
}

impl<S: Scalar, const N: usize, const P: usize> PairListWorld<S, N, P> {
    /// An unconfigured world with an empty list, every bit zero (see
    /// [`World::empty`]); set it up through [`world_mut`](Self::world_mut).
    pub const fn empty() -> Self {
        Self {
            world: World::empty(),
            list: PairList::empty(),
        }
    }

    /// `world` with a pair list (built at the first step).
    pub fn new(world: World<S, N>) -> Self {
        Self {
            world,
            list: PairList::empty(),
        }
    }

    /// The world.
    pub fn world(&self) -> &World<S, N> {
        &self.world
    }

    /// The world, to change: drops the pair list (the next step rebuilds
    /// it).
    pub fn world_mut(&mut self) -> &mut World<S, N> {
        self.list.built_at = None;
        &mut self.world
    }

    /// The world without its list.
    pub fn into_world(self) -> World<S, N> {
        self.world
    }

    /// Pairs in the list (0 until the first step).
    pub fn pairs(&self) -> usize {
        self.list.background + self.list.other
    }

    /// Room in the list, `P`.
    pub const fn pair_capacity(&self) -> usize {
        P
    }

    /// Advances the world by one step, as [`World::step`] does, with the
    /// same errors, and one more: [`StepError::PairListFull`] when more
    /// than `P` pairs lie within the skin. The step is then still complete
    /// and exact (its forces come from the cell list alone), and the next
    /// step tries the list again.
    pub fn step(&mut self) -> Result<(), StepError> {
        let Self { world, list } = self;
        let mut full = false;
        let stepped = world.step_with(|w| list.add_forces(w, &mut full));
        match stepped {
            Ok(()) if full => Err(StepError::PairListFull { capacity: P }),
            other => other,
        }
    }

    /// The world and its list, to step them together (`ledger/`).
    pub(super) fn parts(&mut self) -> (&mut World<S, N>, &mut PairList<S, P>) {
        (&mut self.world, &mut self.list)
    }

    /// Runs `steps` steps, stopping at the first error.
    pub fn run(&mut self, steps: u64) -> Result<(), StepError> {
        for _ in 0..steps {
            self.step()?;
        }
        Ok(())
    }
}

impl<S, const N: usize, const P: usize> Deref for PairListWorld<S, N, P> {
    type Target = World<S, N>;

    fn deref(&self) -> &World<S, N> {
        &self.world
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::golden::{self, CAPACITY, STEPS};
    use crate::{Bead, Params};

    /// The golden scene (a steel intruder among 64 beads, 57 % covered)
    /// stepped with the list gives the committed digest of every scalar.
    fn golden_digest<S: Scalar>() {
        let mut w = PairListWorld::<S, CAPACITY, { 4 * CAPACITY }>::new(golden::scene().unwrap());
        w.run(STEPS).unwrap();
        assert_eq!(
            Some(w.state_digest()),
            golden::expected(S::NAME),
            "{}",
            S::NAME
        );
        // The list is in use: 19 pairs at the end with the 0.043 d skin.
        assert!(w.pairs() > CAPACITY / 8, "{} pairs", w.pairs());
    }

    #[test]
    fn golden_digests_hold() {
        golden_digest::<f32>();
        golden_digest::<f64>();
        #[cfg(feature = "fixed")]
        golden_digest::<crate::Q16_48>();
    }

    /// The default scene, 375 beads at 71 % cover, step by step against
    /// the plain world, with an intruder that crosses cells and bottom
    /// friction on.
    #[test]
    fn dense_plate_is_bit_exact_every_step() {
        let mut plain = crate::world::tests::dense_plate::<f32>(7);
        let mut listed = PairListWorld::<f32, 376, 1600>::new(plain.clone());
        for step in 0..3000 {
            plain.step().unwrap();
            listed.step().unwrap();
            if step % 100 == 0 {
                assert_eq!(listed.state_digest(), plain.state_digest(), "step {step}");
            }
        }
        assert_eq!(listed.state_digest(), plain.state_digest());
    }

    #[test]
    fn a_full_list_is_an_error_and_the_step_stays_exact() {
        let mut w = World::<f64, 8>::new(&Params::default()).unwrap();
        for k in 0..4 {
            // 2.03 d apart: within the skin (0.043 d) of touching.
            w.add_bead(Bead::background(2.03 * k as f64 * 0.3, 0.0).moving(1.0, 0.0))
                .unwrap();
        }
        let mut plain = w.clone();
        let mut listed = PairListWorld::<f64, 8, 2>::new(w);
        assert_eq!(listed.step(), Err(StepError::PairListFull { capacity: 2 }));
        plain.step().unwrap();
        assert_eq!(listed.state_digest(), plain.state_digest());
        assert_eq!(listed.pairs(), 0);
        // Room for the three neighbour pairs: no error.
        let mut roomy = PairListWorld::<f64, 8, 3>::new(listed.into_world());
        assert_eq!(roomy.step(), Ok(()));
        plain.step().unwrap();
        assert_eq!(
            (roomy.pairs(), roomy.state_digest()),
            (3, plain.state_digest())
        );
    }

    /// A bead thrown at the wall from the centre, listed against plain,
    /// every step: it is a wall candidate whenever it touches the wall, and
    /// the two stay the same to the bit.
    #[test]
    fn the_wall_candidates_find_every_wall_contact() {
        let p = Params::default();
        let mut w = World::<f64, 8>::new(&p).unwrap();
        // 2 d short of touching, 0.01 d per step towards the wall.
        w.add_bead(Bead::background(6.0, 0.0).moving(50.0, 5.0))
            .unwrap();
        let mut plain = w.clone();
        let mut listed = PairListWorld::<f64, 8, 8>::new(w);
        // Scaled units (d): the wall is touched past this distance.
        let reach = p.plate_radius / p.bead_radius - 1.0;
        let mut touched = 0;
        let mut farthest = 0.0f64;
        for step in 0..3000 {
            plain.step().unwrap();
            listed.step().unwrap();
            assert_eq!(listed.state_digest(), plain.state_digest(), "step {step}");
            farthest = farthest.max(plain.position(0).unwrap().norm2().sqrt());
            if plain.position(0).unwrap().norm2() > reach * reach {
                touched += 1;
                assert!(listed.list.wall > 0, "step {step}: at the wall, not listed");
            }
        }
        assert!(
            touched > 10,
            "{touched} steps at the wall, {farthest} d out"
        );
    }

    #[test]
    fn changing_the_world_drops_the_list() {
        let mut w = PairListWorld::<f64, 8, 8>::new(World::new(&Params::default()).unwrap());
        w.world_mut().add_bead(Bead::background(0.0, 0.0)).unwrap();
        w.step().unwrap();
        assert_eq!(w.pairs(), 0);
        w.world_mut().add_bead(Bead::background(0.61, 0.0)).unwrap();
        w.step().unwrap();
        assert_eq!(w.pairs(), 1);
    }
}
