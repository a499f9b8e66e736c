//! Moving states between the kernel and the reference: kernel beads read
//! back in physical units become reference bodies, reference bodies become
//! kernel beads.

use crate::reference::{Body, Reference};
use crate::run::world::placement_rng;
use crate::scenario::Scenario;
use swirl_kernel::{Bead, Error, Params, Scalar, World};

/// A test-only change applied to every kernel world right after it is
/// built (e.g. a fault injection); the CLI passes [`no_tamper`].
pub(crate) type Tamper<'a, S, const N: usize> = &'a (dyn Fn(&mut World<S, N>) + Sync);

/// Leaves the world alone.
pub(crate) fn no_tamper<S: Scalar, const N: usize>(_: &mut World<S, N>) {}

/// The kernel's state as reference bodies (physical units, read back
/// through [`World::bead`]).
pub(crate) fn bodies<S: Scalar, const N: usize>(world: &World<S, N>) -> Vec<Body> {
    (0..world.len())
        .filter_map(|i| world.bead(i))
        .map(|b| Body {
            pos: b.position,
            vel: b.velocity,
            radius: b.radius,
            mass: b.mass,
            intruder: b.intruder,
        })
        .collect()
}

/// The reference continuing from the kernel's current state and clock.
pub(crate) fn reference_of<S: Scalar, const N: usize>(world: &World<S, N>) -> Reference {
    Reference::new(world.params(), bodies(world)).at_step(world.steps())
}

/// The kernel bead of a reference body.
pub(crate) fn bead_of(params: &Params, b: &Body) -> Bead {
    let bead = if !b.intruder && b.radius == params.bead_radius && b.mass == params.bead_mass {
        Bead::background(b.pos[0], b.pos[1])
    } else {
        Bead::intruder(b.pos[0], b.pos[1], b.radius, b.mass)
    };
    bead.moving(b.vel[0], b.vel[1])
}

/// A kernel world holding `bodies` (which must not overlap); the tests'
/// check of [`super::forces`]' configurations.
#[cfg(test)]
pub(crate) fn world_of<S: Scalar, const N: usize>(
    params: &Params,
    bodies: &[Body],
) -> Result<World<S, N>, Error> {
    let mut w = World::new(params)?;
    for b in bodies {
        w.add_bead(bead_of(params, b))?;
    }
    Ok(w)
}

/// The scenario's initial placement for `seed`, in scalar `S`.
pub(crate) fn placed<S: Scalar, const N: usize>(
    scenario: &Scenario,
    seed: u64,
) -> Result<World<S, N>, Error> {
    World::place(
        &scenario.params(),
        scenario.n_beads,
        &scenario.intruder_placements(),
        &mut placement_rng(seed),
    )
}

/// RMS over beads of the position difference, in units of `d`.
pub(crate) fn rms_difference<S: Scalar, const N: usize>(world: &World<S, N>, r: &Reference) -> f64 {
    let d = world.params().bead_radius;
    let n = world.len().max(1) as f64;
    let sum: f64 = (0..world.len())
        .filter_map(|i| Some((world.bead(i)?.position, r.beads.get(i)?.pos)))
        .map(|(a, b)| (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2))
        .sum();
    (sum / n).sqrt() / d
}
