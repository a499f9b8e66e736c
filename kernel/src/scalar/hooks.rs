//! The step's per-type fast paths: a supertrait of [`Scalar`](super::Scalar)
//! in a private module, so that no type outside the crate can implement
//! `Scalar` (sealed) and none of these appears in the API.
//!
//! Every hook has a reference form, written out in the float
//! implementations (`float.rs`); fixed point overrides most of them with
//! exact integer paths of the same bits (`fixed/scalar.rs`).

use crate::{MAX_SPECIES, Vec2};

/// The fast paths the step calls through its scalar type.
pub trait Hooks: Sized {
    /// `floor(self)` as a cell index clamped into `0..len` (`len >= 1`);
    /// NaN maps to `0`. Never panics.
    fn floor_index(self, len: usize) -> usize;
    /// `self / 2`, rounded as `self * 0.5` rounds (exact in floats; ties to
    /// even in fixed point, which shifts the bits instead of multiplying).
    /// Used by the half kicks.
    fn half(self) -> Self;
    /// `|self| <= bound` for `bound >= 0`; `false` for NaN. Fixed point
    /// uses two comparisons against `±bound` (no absolute value).
    fn within(self, bound: Self) -> bool;
    /// Length `sqrt(x² + y²)` of the vector `(x, y)`. Floats square
    /// directly (no extra rounding); fixed point scales by the larger
    /// component first, because the square of a small fixed-point number
    /// keeps few significant bits.
    fn hypot(x: Self, y: Self) -> Self;
    /// Overlap `sqrt(x² + y²) - (plate - radius)` of a bead of `radius` at
    /// `(x, y)` with the wall of radius `plate`, given `dist`, the rounded
    /// `sqrt(x² + y²)`. Fixed point subtracts, `dist - (plate - radius)`
    /// (exact up to `dist`'s own truncation); the floats use a compensated
    /// form whose error is a few units of roundoff of the overlap itself
    /// rather than of `plate` (`overlap.rs`).
    fn wall_overlap(x: Self, y: Self, dist: Self, radius: Self, plate: Self) -> Self;
    /// Overlap `(reach + reach_err) - |p_i - p_j|` of two beads, given the
    /// rounded `delta = p_i - p_j` and `dist = |delta|`; `reach_err` is the
    /// rounding error of the contact distance `reach = r_i + r_j` (see
    /// [`Reach`](crate::contact::Reach)). The same bits with the beads
    /// swapped. `reach - dist` but in `f32`, which uses a compensated form
    /// (`overlap.rs`).
    fn pair_overlap(
        p_i: Vec2<Self>,
        p_j: Vec2<Self>,
        delta: Vec2<Self>,
        dist: Self,
        reach: Self,
        reach_err: Self,
    ) -> Self;
    /// A velocity after a half kick, `v + (f inv_mass + g) / 2` per
    /// component (scaled units: `f` the contact force, `inv_mass` the
    /// bead's inverse mass, `g` the drive's acceleration), every operation
    /// rounded as the operators round. Fixed point takes a path of the same
    /// bits that skips the saturation tests when every input is small and
    /// the mass is the unit (`x * 1 = x` in floats too, so they just
    /// multiply).
    fn kicked(v: Vec2<Self>, f: Vec2<Self>, inv_mass: Self, g: Vec2<Self>) -> Vec2<Self>;
    /// The first half kick and drift of every bead `k` at once, where the
    /// type has a faster way than bead by bead: `vel[k] = kicked(vel[k],
    /// force[k], inv_mass[species[k] % MAX_SPECIES], g)`, then `pos[k] +=
    /// vel[k]`, returning the largest `|v_x|` or `|v_y|` after the kicks
    /// (zero for no beads), the same bits as that loop; `None` (floats)
    /// when it has none, with nothing changed. `unit` tells that every bead
    /// is of species 0 with inverse mass one. Fixed point checks first that
    /// every input is small enough that no operation can saturate, then
    /// kicks in plain integer arithmetic.
    fn kick_and_drift_all(
        pos: &mut [Vec2<Self>],
        vel: &mut [Vec2<Self>],
        force: &[Vec2<Self>],
        species: &[u8],
        inv_mass: &[Self; MAX_SPECIES],
        g: Vec2<Self>,
        unit: bool,
    ) -> Option<Self>;
    /// The second half kick of every bead at once, as
    /// [`kick_and_drift_all`](Hooks::kick_and_drift_all) without the
    /// drift: `Some(true)` if every velocity component ends within `limit`
    /// in magnitude; `None` (floats) with nothing changed.
    fn kick_all_within(
        vel: &mut [Vec2<Self>],
        force: &[Vec2<Self>],
        species: &[u8],
        inv_mass: &[Self; MAX_SPECIES],
        g: Vec2<Self>,
        limit: Self,
        unit: bool,
    ) -> Option<bool>;
    /// Preselection of a pair for [`bead_bead`](crate::contact::bead_bead):
    /// `false` only where its own test `(p_i - p_j).norm2() < reach * reach`
    /// (rounded as this type rounds) is false too, so a rejected pair never
    /// touches. Floats run that very test; fixed point uses exact integer
    /// arithmetic, which skips the saturation checks of every operation.
    fn may_touch(p_i: Vec2<Self>, p_j: Vec2<Self>, reach: Self) -> bool;
    /// Preselection of a bead of `radius` at `p` for
    /// [`bead_wall`](crate::contact::bead_wall) with a plate of radius
    /// `plate`: `false` only where its own test (`|p|² > (plate - radius)²`
    /// and `plate >= radius`, rounded as this type rounds) is false too.
    /// Floats run that very test; fixed point is exact as for
    /// [`may_touch`](Hooks::may_touch).
    fn may_touch_wall(p: Vec2<Self>, radius: Self, plate: Self) -> bool;
}
