//! Reading a world's state back, every field checked.

use super::bytes::{Reader, copy, scalar_name};
use super::{MAGIC, NAME_LEN, SnapshotError, VERSION, fnv1a, state_size};
use crate::grid::swap_in;
use crate::params::positive;
use crate::{Params, Scalar, Stiffness, TimeStep, Vec2, World};

impl<S: Scalar, const N: usize> World<S, N> {
    /// A world from a state written by [`World::write_state`] of a world of
    /// the same scalar type and capacity.
    ///
    /// Errors, in the order checked: [`SnapshotError::Truncated`] (shorter
    /// than any state), [`SnapshotError::NotAState`],
    /// [`SnapshotError::UnsupportedVersion`], [`SnapshotError::Checksum`],
    /// [`SnapshotError::ScalarMismatch`], [`SnapshotError::CapacityMismatch`],
    /// [`SnapshotError::Params`], [`SnapshotError::Invalid`] (a non-finite
    /// or ill-formed scalar, an unknown tag, a species index out of range,
    /// more beads than `N`, trailing bytes).
    pub fn read_state(bytes: &[u8]) -> Result<Self, SnapshotError> {
        if bytes.len() < state_size(0, 1) {
            return Err(SnapshotError::Truncated);
        }
        let mut r = Reader { bytes, at: 0 };
        if r.take::<4>()? != MAGIC {
            return Err(SnapshotError::NotAState);
        }
        let found = r.u16()?;
        if found != VERSION {
            return Err(SnapshotError::UnsupportedVersion { found });
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        let mut stored = [0u8; 8];
        copy(&mut stored, sum);
        if fnv1a(body) != u64::from_le_bytes(stored) {
            return Err(SnapshotError::Checksum);
        }
        let r = &mut Reader {
            bytes: body,
            at: r.at,
        };
        if r.take::<NAME_LEN>()? != scalar_name::<S>() {
            return Err(SnapshotError::ScalarMismatch { expected: S::NAME });
        }
        let found = r.u32()?;
        if found as usize != N {
            return Err(SnapshotError::CapacityMismatch { found, expected: N });
        }
        let params = read_params(r)?;
        let mut world = Self::new(&params).map_err(SnapshotError::Params)?;
        world.steps = r.u64()?;
        world.drive.dir = Vec2::new(r.bits("drive direction")?, r.bits("drive direction")?);
        world.drive.since_renormalised = r.u32()?;
        if world.drive.since_renormalised >= crate::drive::RENORMALISE_EVERY {
            return Err(SnapshotError::Invalid {
                field: "drive counter",
            });
        }
        world.forces_current = match r.u8()? {
            0 => false,
            1 => true,
            _ => {
                return Err(SnapshotError::Invalid {
                    field: "force flag",
                });
            }
        };
        world.grid_valid = match r.u8()? {
            0 => false,
            1 => true,
            _ => return Err(SnapshotError::Invalid { field: "grid flag" }),
        };
        world.drift = r.scalar("drift")?;
        let kinds = r.u8()? as usize;
        if kinds == 0 {
            return Err(SnapshotError::Invalid { field: "species" });
        }
        for k in 0..kinds {
            let radius = positive("intruder_radius", r.f64()?).map_err(SnapshotError::Params)?;
            let mass = positive("intruder_mass", r.f64()?).map_err(SnapshotError::Params)?;
            let s = world
                .species_of(radius, mass)
                .map_err(SnapshotError::Params)?;
            if s as usize != k {
                return Err(SnapshotError::Invalid { field: "species" });
            }
        }
        let len = r.u32()? as usize;
        if len > N {
            return Err(SnapshotError::Invalid {
                field: "bead count",
            });
        }
        let slots = world
            .pos
            .iter_mut()
            .zip(world.vel.iter_mut())
            .zip(world.force.iter_mut())
            .zip(world.species.iter_mut())
            .zip(world.grid.buckets_mut().iter_mut())
            .take(len);
        for ((((p, v), f), s), b) in slots {
            *p = r.vec2("position")?;
            *v = r.vec2("velocity")?;
            *f = r.vec2("force")?;
            *s = r.u8()?;
            if *s as usize >= world.kinds.len() {
                return Err(SnapshotError::Invalid { field: "species" });
            }
            *b = r.u16()?;
        }
        if r.at != body.len() {
            return Err(SnapshotError::Invalid { field: "length" });
        }
        world.len = len;
        let listed = if world.grid_valid {
            let (pos, vel, force) = (&mut world.pos, &mut world.vel, &mut world.force);
            world.grid.resort(
                pos.get_mut(..len).unwrap_or(&mut []),
                world.species.get_mut(..len).unwrap_or(&mut []),
                |a, b| {
                    swap_in(vel, a, b);
                    swap_in(force, a, b);
                },
            )
        } else {
            world.grid.unbuilt(len)
        };
        if !listed {
            return Err(SnapshotError::Invalid { field: "cell list" });
        }
        Ok(world)
    }
}

/// The stored [`Params`].
fn read_params(r: &mut Reader<'_>) -> Result<Params, SnapshotError> {
    let mut v = [0.0; 8];
    for x in v.iter_mut() {
        *x = r.f64()?;
    }
    let [
        bead_radius,
        bead_mass,
        plate_radius,
        amplitude,
        omega,
        eps,
        mu_k,
        mu_c,
    ] = v;
    let stiffness = match (r.u8()?, r.f64()?) {
        (0, k) => Stiffness::Direct(k),
        (1, frac) => Stiffness::MaxOverlap(frac),
        _ => return Err(SnapshotError::Invalid { field: "stiffness" }),
    };
    let time_step = match (r.u8()?, r.f64()?) {
        (0, dt) => TimeStep::Direct(dt),
        (1, n) => TimeStep::PerContact(n),
        _ => return Err(SnapshotError::Invalid { field: "time step" }),
    };
    Ok(Params {
        bead_radius,
        bead_mass,
        plate_radius,
        amplitude,
        omega,
        eps,
        mu_k,
        mu_c,
        stiffness,
        time_step,
    })
}
