//! The world's state as plain bytes, for checkpoints: written into and read
//! from a caller's buffer, without allocation, so firmware can snapshot to
//! flash as the host does to a file.
//!
//! The state is everything the future of a world depends on: the
//! parameters, the species table in order, every bead's position, velocity,
//! species and last contact force (the step reuses the forces of the
//! previous evaluation, whose dashpot saw the half-step velocity), the drive
//! direction and its renormalisation counter, the step count, whether the
//! forces are current, and the cell list as last built (each bead's bucket,
//! and the drift bound since: the list is rebuilt only when the beads may
//! have left their cells' reach, and the order in which forces add up
//! follows it). A world read back continues bit for bit as the
//! original would have (same scalar type `S`, same capacity `N`: the cell
//! grid and so the order in which forces add up depend on `N`). Test-only
//! faults (feature `fault-injection`) are not part of the state.
//!
//! Layout, version [`VERSION`], all integers little-endian, every scalar
//! stored as its [`Scalar::to_bits_u64`] pattern in 8 bytes:
//!
//! | bytes | content |
//! |---|---|
//! | 4 | magic [`MAGIC`] |
//! | 2 | version `u16` |
//! | 16 | [`Scalar::NAME`], zero-padded |
//! | 4 | capacity `N`, `u32` |
//! | 64 | `d, m, R, A, w, eps, mu_k, mu_c` as `f64` bits |
//! | 9 + 9 | stiffness and time step: tag `u8` (0 = direct, 1 = per overlap / per contact) and `f64` |
//! | 8 | steps taken, `u64` |
//! | 16 + 4 | drive direction `(x, y)`, steps since renormalisation `u32` |
//! | 1 | forces current, `0` or `1` |
//! | 1 + 8 | cell list built, `0` or `1`; drift bound since (scalar) |
//! | 1 + 16 k | `k` species, each radius and mass (`f64`, physical units) |
//! | 4 + 51 n | `n` beads, each `x, y, v_x, v_y, f_x, f_y` (scaled), species `u8` and cell-list bucket `u16` |
//! | 8 | FNV-1a 64 of all bytes before it |

use crate::grid::swap_in;
use crate::params::positive;
use crate::{Error, MAX_SPECIES, Params, Scalar, Stiffness, TimeStep, Vec2, World};
use core::fmt;

/// First four bytes of every state.
pub const MAGIC: [u8; 4] = *b"SWKS";
/// Layout version written by [`World::write_state`].
pub const VERSION: u16 = 2;

const NAME_LEN: usize = 16;
const FIXED_LEN: usize = 4 + 2 + NAME_LEN + 4 + 64 + 18 + 8 + 20 + 1 + 9 + 1 + 4 + 8;
const KIND_LEN: usize = 16;
const BEAD_LEN: usize = 6 * 8 + 1 + 2;

/// Size in bytes of a state with `beads` beads and `species` species.
///
/// ```
/// use swirl_kernel::snapshot::state_size;
/// assert_eq!(state_size(0, 1), 175);
/// assert_eq!(state_size(2, 1) - state_size(1, 1), 51);
/// ```
pub const fn state_size(beads: usize, species: usize) -> usize {
    FIXED_LEN + KIND_LEN * species + BEAD_LEN * beads
}

/// Why a state could not be written or read.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SnapshotError {
    /// The output buffer is smaller than the state.
    BufferTooSmall {
        /// Bytes the state needs.
        needed: usize,
    },
    /// The bytes do not start with [`MAGIC`].
    NotAState,
    /// A layout version this kernel cannot read.
    UnsupportedVersion {
        /// The version found.
        found: u16,
    },
    /// Fewer bytes than the layout needs.
    Truncated,
    /// The checksum does not match: the bytes were changed or cut.
    Checksum,
    /// The state was written by a world of another scalar type.
    ScalarMismatch {
        /// The scalar type of the world reading it.
        expected: &'static str,
    },
    /// The state was written by a world of another capacity.
    CapacityMismatch {
        /// The capacity stored.
        found: u32,
        /// The capacity of the world reading it.
        expected: usize,
    },
    /// A field holds a value no world can have.
    Invalid {
        /// Which field.
        field: &'static str,
    },
    /// The stored parameters or a stored species fail validation.
    Params(Error),
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SnapshotError::BufferTooSmall { needed } => {
                write!(f, "the state needs a buffer of {needed} bytes")
            }
            SnapshotError::NotAState => write!(f, "not a swirl kernel state (bad magic)"),
            SnapshotError::UnsupportedVersion { found } => write!(
                f,
                "state layout version {found} is not supported (this kernel reads {VERSION})"
            ),
            SnapshotError::Truncated => write!(f, "the state is truncated"),
            SnapshotError::Checksum => {
                write!(
                    f,
                    "the state's checksum does not match (corrupted or truncated)"
                )
            }
            SnapshotError::ScalarMismatch { expected } => {
                write!(f, "the state was not written by a {expected} world")
            }
            SnapshotError::CapacityMismatch { found, expected } => write!(
                f,
                "the state was written by a world of capacity {found}, not {expected}"
            ),
            SnapshotError::Invalid { field } => write!(f, "the state's {field} is invalid"),
            SnapshotError::Params(e) => write!(f, "the state's parameters are invalid: {e}"),
        }
    }
}

impl core::error::Error for SnapshotError {}

/// FNV-1a 64 of `bytes`.
///
/// ```
/// assert_eq!(swirl_kernel::snapshot::fnv1a(b""), 0xcbf2_9ce4_8422_2325);
/// ```
pub fn fnv1a(bytes: &[u8]) -> u64 {
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(PRIME)
    })
}

/// Copies `src` into `dst` as far as both reach (`copy_from_slice` would
/// keep a panic path for unequal lengths).
fn copy(dst: &mut [u8], src: &[u8]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = *s;
    }
}

/// Sequential writer into a buffer already known to be large enough
/// (writes past the end are dropped, never panic).
struct Writer<'a> {
    out: &'a mut [u8],
    at: usize,
}

impl Writer<'_> {
    fn bytes(&mut self, b: &[u8]) {
        let end = self.at.saturating_add(b.len());
        if let Some(dst) = self.out.get_mut(self.at..end) {
            copy(dst, b);
        }
        self.at = end;
    }
    fn u8(&mut self, v: u8) {
        self.bytes(&[v]);
    }
    fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn scalar<S: Scalar>(&mut self, v: S) {
        self.u64(v.to_bits_u64());
    }
}

/// Sequential reader; every read past the end is [`SnapshotError::Truncated`].
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const K: usize>(&mut self) -> Result<[u8; K], SnapshotError> {
        let end = self.at.saturating_add(K);
        let mut a = [0u8; K];
        copy(
            &mut a,
            self.bytes
                .get(self.at..end)
                .ok_or(SnapshotError::Truncated)?,
        );
        self.at = end;
        Ok(a)
    }
    fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take::<1>()?[0])
    }
    fn u16(&mut self) -> Result<u16, SnapshotError> {
        Ok(u16::from_le_bytes(self.take()?))
    }
    fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.take()?))
    }
    fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.take()?))
    }
    fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A scalar whose bit pattern round-trips.
    fn bits<S: Scalar>(&mut self, field: &'static str) -> Result<S, SnapshotError> {
        let bits = self.u64()?;
        let v = S::from_bits_u64(bits);
        if v.to_bits_u64() == bits {
            Ok(v)
        } else {
            Err(SnapshotError::Invalid { field })
        }
    }
    /// A finite scalar whose bit pattern round-trips.
    fn scalar<S: Scalar>(&mut self, field: &'static str) -> Result<S, SnapshotError> {
        let v: S = self.bits(field)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(SnapshotError::Invalid { field })
        }
    }
    fn vec2<S: Scalar>(&mut self, field: &'static str) -> Result<Vec2<S>, SnapshotError> {
        Ok(Vec2::new(self.scalar(field)?, self.scalar(field)?))
    }
}

/// [`Scalar::NAME`] zero-padded (or cut) to [`NAME_LEN`] bytes.
fn scalar_name<S: Scalar>() -> [u8; NAME_LEN] {
    let mut name = [0u8; NAME_LEN];
    for (d, s) in name.iter_mut().zip(S::NAME.bytes()) {
        *d = s;
    }
    name
}

impl<S: Scalar, const N: usize> World<S, N> {
    /// The largest state any world of this type writes, in bytes: a buffer
    /// of this size always suffices for [`World::write_state`].
    pub const MAX_STATE_LEN: usize = state_size(N, MAX_SPECIES);

    /// Size in bytes of this world's state as [`World::write_state`] writes
    /// it.
    pub fn state_len(&self) -> usize {
        state_size(self.len, self.kinds.len())
    }

    /// Writes the state (layout in the [module docs](self)) to the start of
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Bead;

    fn world() -> World<f64, 16> {
        let mut w = World::<f64, 16>::new(&Params::default()).unwrap();
        w.add_bead(Bead::intruder(0.0, 0.0, 0.67, 10.04)).unwrap();
        w.add_bead(Bead::background(1.0, 0.0).moving(-20.0, 1.0))
            .unwrap();
        w.add_bead(Bead::background(-1.0, 0.3)).unwrap();
        w.run(300).unwrap();
        w
    }

    #[test]
    fn round_trip_continues_bit_exactly() {
        let mut w = world();
        let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        let n = w.write_state(&mut buf).unwrap();
        assert_eq!(n, w.state_len());
        assert_eq!(n, state_size(3, 2));
        let mut back = World::<f64, 16>::read_state(&buf[..n]).unwrap();
        assert_eq!(back.state_digest(), w.state_digest());
        assert_eq!(back.drive_direction(), w.drive_direction());
        for _ in 0..500 {
            w.step().unwrap();
            back.step().unwrap();
        }
        assert_eq!(back.state_digest(), w.state_digest());
        assert_eq!(back.steps(), w.steps());
        // The written state of the copy is the same bytes.
        let mut again = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        let m = back.write_state(&mut again).unwrap();
        let n = w.write_state(&mut buf).unwrap();
        assert_eq!(buf[..n], again[..m]);
    }

    #[test]
    fn every_cut_and_every_flipped_bit_is_rejected() {
        let w = world();
        let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        let n = w.write_state(&mut buf).unwrap();
        for cut in 0..n {
            assert!(
                World::<f64, 16>::read_state(&buf[..cut]).is_err(),
                "cut {cut}"
            );
        }
        for byte in 0..n {
            for bit in 0..8 {
                let mut b = buf;
                b[byte] ^= 1 << bit;
                assert!(
                    World::<f64, 16>::read_state(&b[..n]).is_err(),
                    "{byte}.{bit}"
                );
            }
        }
    }

    #[test]
    fn a_blown_up_state_is_not_written() {
        let mut w = world();
        w.vel[1].x = f64::NAN;
        let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        assert_eq!(
            w.write_state(&mut buf),
            Err(SnapshotError::Invalid { field: "velocity" })
        );
    }

    #[test]
    fn wrong_type_capacity_or_buffer() {
        let w = world();
        let mut buf = [0u8; World::<f64, 16>::MAX_STATE_LEN];
        assert_eq!(
            w.write_state(&mut buf[..10]),
            Err(SnapshotError::BufferTooSmall {
                needed: w.state_len()
            })
        );
        let n = w.write_state(&mut buf).unwrap();
        assert_eq!(
            World::<f32, 16>::read_state(&buf[..n]).unwrap_err(),
            SnapshotError::ScalarMismatch { expected: "f32" }
        );
        assert_eq!(
            World::<f64, 32>::read_state(&buf[..n]).unwrap_err(),
            SnapshotError::CapacityMismatch {
                found: 16,
                expected: 32
            }
        );
        buf[4] = 9;
        assert_eq!(
            World::<f64, 16>::read_state(&buf[..n]).unwrap_err(),
            SnapshotError::UnsupportedVersion { found: 9 }
        );
        buf[0] = b'X';
        assert_eq!(
            World::<f64, 16>::read_state(&buf[..n]).unwrap_err(),
            SnapshotError::NotAState
        );
    }
}
