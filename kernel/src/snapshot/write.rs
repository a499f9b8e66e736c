//! Writing a world's state.

use super::bytes::{Writer, scalar_name};
use super::{MAGIC, SnapshotError, VERSION, fnv1a, state_size};
use crate::{MAX_SPECIES, Scalar, Stiffness, TimeStep, World};

impl<S: Scalar, const N: usize> World<S, N> {
    /// The largest state any world of this type writes, in bytes: a buffer
    /// of this size always suffices for [`World::write_state`].
    pub const MAX_STATE_LEN: usize = state_size(N, MAX_SPECIES);

    /// Size in bytes of this world's state as [`World::write_state`] writes
    /// it.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World, snapshot::state_size};
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0)).unwrap();
    /// assert_eq!(w.state_len(), state_size(1, 1));
    /// assert!(w.state_len() <= World::<f32, 8>::MAX_STATE_LEN);
    /// ```
    pub fn state_len(&self) -> usize {
        state_size(self.len, self.kinds.len())
    }

    /// Writes the state (layout in the [module docs](crate::snapshot)) to the start of
    /// `out` and returns the number of bytes written.
    ///
    /// Errors (nothing written): [`SnapshotError::BufferTooSmall`];
    /// [`SnapshotError::Invalid`] when a bead's position, velocity or force
    /// is not finite (a blown-up state is no checkpoint, and
    /// [`World::read_state`] would refuse it). The drive direction is
    /// stored whatever it holds: an absurd drive (`w dt` overflowing) turns
    /// it into NaN, which only an empty world survives.
    ///
    /// ```
    /// use swirl_kernel::{Bead, Params, World};
    /// let mut w = World::<f32, 8>::new(&Params::default()).unwrap();
    /// w.add_bead(Bead::background(0.0, 0.0).moving(3.0, 0.0)).unwrap();
    /// w.run(10).unwrap();
    /// let mut buf = [0u8; World::<f32, 8>::MAX_STATE_LEN];
    /// let n = w.write_state(&mut buf).unwrap();
    /// let mut back = World::<f32, 8>::read_state(&buf[..n]).unwrap();
    /// w.run(10).unwrap();
    /// back.run(10).unwrap();
    /// assert_eq!(back.state_digest(), w.state_digest());
    /// assert_eq!(back.steps(), 20);
    /// ```
    pub fn write_state(&self, out: &mut [u8]) -> Result<usize, SnapshotError> {
        let needed = self.state_len();
        if out.len() < needed {
            return Err(SnapshotError::BufferTooSmall { needed });
        }
        self.check_finite()?;
        let mut w = Writer { out, at: 0 };
        w.bytes(&MAGIC);
        w.bytes(&VERSION.to_le_bytes());
        w.bytes(&scalar_name::<S>());
        w.u32(N as u32);
        let p = self.resolved.params;
        for v in [
            p.bead_radius,
            p.bead_mass,
            p.plate_radius,
            p.amplitude,
            p.omega,
            p.eps,
            p.mu_k,
            p.mu_c,
            p.mu_b,
        ] {
            w.f64(v);
        }
        let (tag, v) = match p.stiffness {
            Stiffness::Direct(k) => (0, k),
            Stiffness::MaxOverlap(frac) => (1, frac),
        };
        w.u8(tag);
        w.f64(v);
        let (tag, v) = match p.time_step {
            TimeStep::Direct(dt) => (0, dt),
            TimeStep::PerContact(n) => (1, n),
        };
        w.u8(tag);
        w.f64(v);
        w.u64(self.steps);
        w.scalar(self.drive.dir.x);
        w.scalar(self.drive.dir.y);
        w.u32(self.drive.since_renormalised);
        w.u8(u8::from(self.forces_current));
        w.u8(u8::from(self.grid_valid));
        w.scalar(self.drift);
        w.u8(self.kinds.len() as u8);
        for k in &self.kinds {
            w.f64(k.radius_phys);
            w.f64(k.mass_phys);
        }
        w.u32(self.len as u32);
        // Beads in index order, whatever slots they are stored in. An
        // unbuilt list (a bead added since the last build) is written as
        // zeros, so that equal states give equal bytes.
        for bead in 0..self.len {
            let k = self.grid.slot(bead);
            let (Some(p), Some(v), Some(f), Some(&s)) = (
                self.pos.get(k),
                self.vel.get(k),
                self.force.get(k),
                self.species.get(k),
            ) else {
                continue;
            };
            for c in [p.x, p.y, v.x, v.y, f.x, f.y] {
                w.scalar(c);
            }
            w.u8(s);
            let b = if self.grid_valid {
                self.grid.bucket_of(bead)
            } else {
                0
            };
            w.bytes(&b.to_le_bytes());
        }
        let body = w.at;
        let sum = fnv1a(w.out.get(..body).unwrap_or(&[]));
        w.u64(sum);
        Ok(w.at)
    }

    /// The first non-finite vector of the state, as an error.
    fn check_finite(&self) -> Result<(), SnapshotError> {
        let n = self.len;
        let fields = [
            ("position", self.pos.get(..n)),
            ("velocity", self.vel.get(..n)),
            ("force", self.force.get(..n)),
        ];
        for (field, values) in fields {
            if !values.unwrap_or(&[]).iter().all(|v| v.is_finite()) {
                return Err(SnapshotError::Invalid { field });
            }
        }
        if !self.drift.is_finite() {
            return Err(SnapshotError::Invalid { field: "drift" });
        }
        Ok(())
    }
}
