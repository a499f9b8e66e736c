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
//! stored as its [`Scalar::to_bits_u64`](crate::Scalar::to_bits_u64) pattern in 8 bytes:
//!
//! | bytes | content |
//! |---|---|
//! | 4 | magic [`MAGIC`] |
//! | 2 | version `u16` |
//! | 16 | [`Scalar::NAME`](crate::Scalar::NAME), zero-padded |
//! | 4 | capacity `N`, `u32` |
//! | 72 | `d, m, R, A, w, eps, mu_k, mu_c, mu_b` as `f64` bits |
//! | 9 + 9 | stiffness and time step: tag `u8` (0 = direct, 1 = per overlap / per contact) and `f64` |
//! | 8 | steps taken, `u64` |
//! | 16 + 4 | drive direction `(x, y)`, steps since renormalisation `u32` |
//! | 1 | forces current, `0` or `1` |
//! | 1 + 8 | cell list built, `0` or `1`; drift bound since (scalar) |
//! | 1 + 16 k | `k` species, each radius and mass (`f64`, physical units) |
//! | 4 + 51 n | `n` beads, each `x, y, v_x, v_y, f_x, f_y` (scaled), species `u8` and cell-list bucket `u16` |
//! | 8 | FNV-1a 64 of all bytes before it |
//!
//! Version 2, the layout before bottom friction, is the same without
//! `mu_b`; it is still read, as `mu_b = 0`.

use crate::Error;
use core::fmt;

mod bytes;
mod read;
#[cfg(test)]
mod tests;
mod write;

/// First four bytes of every state.
pub const MAGIC: [u8; 4] = *b"SWKS";
/// Layout version written by [`World::write_state`](crate::World::write_state).
pub const VERSION: u16 = 3;
/// The older layout [`World::read_state`](crate::World::read_state) still
/// reads: version 2, without `mu_b` (read as zero).
pub const VERSION_WITHOUT_MU_B: u16 = 2;

const NAME_LEN: usize = 16;
const FIXED_LEN: usize = 4 + 2 + NAME_LEN + 4 + 72 + 18 + 8 + 20 + 1 + 9 + 1 + 4 + 8;
const KIND_LEN: usize = 16;
const BEAD_LEN: usize = 6 * 8 + 1 + 2;

/// Size in bytes of a state with `beads` beads and `species` species.
///
/// ```
/// use swirl_kernel::snapshot::state_size;
/// assert_eq!(state_size(0, 1), 183);
/// assert_eq!(state_size(2, 1) - state_size(1, 1), 51);
/// ```
pub const fn state_size(beads: usize, species: usize) -> usize {
    FIXED_LEN + KIND_LEN * species + BEAD_LEN * beads
}

/// Why a state could not be written or read.
///
/// ```
/// use swirl_kernel::{Params, World, snapshot::SnapshotError};
/// let w = World::<f32, 8>::new(&Params::default()).unwrap();
/// let mut small = [0u8; 16];
/// assert!(matches!(w.write_state(&mut small), Err(SnapshotError::BufferTooSmall { .. })));
/// assert_eq!(World::<f32, 8>::read_state(b"not a state").unwrap_err(), SnapshotError::Truncated);
/// assert_eq!(SnapshotError::Checksum.to_string(),
///            "the state's checksum does not match (corrupted or truncated)");
/// ```
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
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
                "state layout version {found} is not supported (this kernel reads {VERSION_WITHOUT_MU_B} and {VERSION})"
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
