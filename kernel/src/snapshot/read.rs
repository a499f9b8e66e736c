//! Reading a world's state back, every field checked.

use super::bytes::{Reader, copy, scalar_name};
use super::{MAGIC, NAME_LEN, SnapshotError, VERSION, VERSION_WITHOUT_MU_B, fnv1a, state_size};
use crate::grid::swap_in;
use crate::params::positive;
use crate::{Params, Scalar, Stiffness, TimeStep, Vec2, World};

impl<S: Scalar, const N: usize> World<S, N> {
    /// A world from a state written by [`World::write_state`] of a world of
    /// the same scalar type and capacity, by value (for the host; on a
    /// microcontroller prefer [`read_state_into`](Self::read_state_into)).
    ///
    /// Errors: as [`read_state_into`](Self::read_state_into).
    ///
    /// ```
    /// use swirl_kernel::{Params, World, snapshot::SnapshotError};
    /// let w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// let mut buf = [0u8; World::<f32, 8>::MAX_STATE_LEN];
    /// let n = w.write_state(&mut buf).unwrap();
    /// assert_eq!(World::<f32, 8>::read_state(&buf[..n]).unwrap().params(), w.params());
    /// buf[20] ^= 1; // one flipped bit
    /// assert_eq!(World::<f32, 8>::read_state(&buf[..n]).unwrap_err(), SnapshotError::Checksum);
    /// ```
    pub fn read_state(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let mut world = Self::empty();
        world.read_state_into(bytes)?;
        Ok(world)
    }

    /// Restores, in place, a state written by [`World::write_state`] of a
    /// world of the same scalar type and capacity: afterwards this world
    /// continues bit for bit as the one that wrote it. Nothing the size of
    /// the world is built on the stack. States of the older layout
    /// [`VERSION_WITHOUT_MU_B`](super::VERSION_WITHOUT_MU_B) are read too,
    /// with `mu_b = 0`.
    ///
    /// Errors, in the order checked: [`SnapshotError::Truncated`] (shorter
    /// than any state), [`SnapshotError::NotAState`],
    /// [`SnapshotError::UnsupportedVersion`], [`SnapshotError::Checksum`],
    /// [`SnapshotError::ScalarMismatch`], [`SnapshotError::CapacityMismatch`],
    /// [`SnapshotError::Params`], [`SnapshotError::Invalid`] (a non-finite
    /// or ill-formed scalar, an unknown tag, a species index out of range,
    /// more beads than `N`, trailing bytes). An error found before the
    /// stored parameters are accepted leaves the world unchanged; one found
    /// after them (in a stored species, a bead or the cell list) leaves an
    /// empty world of the stored parameters, as [`init`](Self::init) makes
    /// it.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0).moving(3.0, 0.0)).unwrap();
    /// w.run(10).unwrap();
    /// let mut buf = [0u8; World::<f32, 8>::MAX_STATE_LEN];
    /// let n = w.write_state(&mut buf).unwrap();
    ///
    /// let mut back = World::<f32, 8>::empty(); // e.g. a `static`
    /// back.read_state_into(&buf[..n]).unwrap();
    /// w.run(10).unwrap();
    /// back.run(10).unwrap();
    /// assert_eq!(back.state_digest(), w.state_digest());
    /// // A cut state is refused and the world kept as it was.
    /// assert!(back.read_state_into(&buf[..n - 1]).is_err());
    /// assert_eq!(back.steps(), 20);
    /// ```
    pub fn read_state_into(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        // The shortest state: version 2, which has no `mu_b`.
        if bytes.len() < state_size(0, 1) - 8 {
            return Err(SnapshotError::Truncated);
        }
        let mut r = Reader { bytes, at: 0 };
        if r.take::<4>()? != MAGIC {
            return Err(SnapshotError::NotAState);
        }
        let version = r.u16()?;
        if version != VERSION && version != VERSION_WITHOUT_MU_B {
            return Err(SnapshotError::UnsupportedVersion { found: version });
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
        let params = read_params(r, version)?;
        self.init(&params).map_err(SnapshotError::Params)?;
        let read = self.read_body(r);
        if read.is_err() {
            // Cannot fail: the same parameters were just accepted.
            let _ = self.init(&params);
        }
        read
    }

    /// The state after the parameters, into a world just set up for them.
    fn read_body(&mut self, r: &mut Reader<'_>) -> Result<(), SnapshotError> {
        self.steps = r.u64()?;
        self.drive.dir = Vec2::new(r.bits("drive direction")?, r.bits("drive direction")?);
        self.drive.since_renormalised = r.u32()?;
        if self.drive.since_renormalised >= crate::drive::RENORMALISE_EVERY {
            return Err(SnapshotError::Invalid {
                field: "drive counter",
            });
        }
        self.forces_current = match r.u8()? {
            0 => false,
            1 => true,
            _ => {
                return Err(SnapshotError::Invalid {
                    field: "force flag",
                });
            }
        };
        self.grid_valid = match r.u8()? {
            0 => false,
            1 => true,
            _ => return Err(SnapshotError::Invalid { field: "grid flag" }),
        };
        self.drift = r.scalar("drift")?;
        let kinds = r.u8()? as usize;
        if kinds == 0 {
            return Err(SnapshotError::Invalid { field: "species" });
        }
        for k in 0..kinds {
            let radius = positive("intruder_radius", r.f64()?).map_err(SnapshotError::Params)?;
            let mass = positive("intruder_mass", r.f64()?).map_err(SnapshotError::Params)?;
            let s = self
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
        let slots = self
            .pos
            .iter_mut()
            .zip(self.vel.iter_mut())
            .zip(self.force.iter_mut())
            .zip(self.species.iter_mut())
            .zip(self.grid.buckets_mut().iter_mut())
            .take(len);
        for ((((p, v), f), s), b) in slots {
            *p = r.vec2("position")?;
            *v = r.vec2("velocity")?;
            *f = r.vec2("force")?;
            *s = r.u8()?;
            if *s as usize >= self.kinds.len() {
                return Err(SnapshotError::Invalid { field: "species" });
            }
            *b = r.u16()?;
        }
        if r.at != r.bytes.len() {
            return Err(SnapshotError::Invalid { field: "length" });
        }
        self.len = len;
        let listed = if self.grid_valid {
            let (pos, vel, force) = (&mut self.pos, &mut self.vel, &mut self.force);
            self.grid.resort(
                pos.get_mut(..len).unwrap_or(&mut []),
                self.species.get_mut(..len).unwrap_or(&mut []),
                |a, b| {
                    swap_in(vel, a, b);
                    swap_in(force, a, b);
                },
            )
        } else {
            self.grid.unbuilt(len)
        };
        if !listed {
            return Err(SnapshotError::Invalid { field: "cell list" });
        }
        Ok(())
    }
}

/// The stored [`Params`] of a state of layout `version` (`mu_b = 0` in
/// version 2, which did not store it).
fn read_params(r: &mut Reader<'_>, version: u16) -> Result<Params, SnapshotError> {
    let mut v = [0.0; 9];
    let stored = if version == VERSION_WITHOUT_MU_B {
        8
    } else {
        9
    };
    for x in v.iter_mut().take(stored) {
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
        mu_b,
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
        mu_b,
        stiffness,
        time_step,
    })
}
