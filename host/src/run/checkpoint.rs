//! Checkpoints of a run and resuming one (`swirl run --resume DIR`).
//!
//! A run directory keeps its latest checkpoint as [`FILE`]: written every
//! `--checkpoint-every` interval, when the run is interrupted (SIGINT,
//! SIGTERM) and when it ends, so that any run can be continued or extended
//! (`--resume DIR --periods P`). A checkpoint holds what the rest of the
//! run depends on: the scenario (as TOML, overrides applied), where it came
//! from, the index of the next sample, how many bytes of `timeseries.csv`
//! and `trajectory.xyz` belong to the run so far (a resumed run cuts the
//! files there and appends), the dump and checkpoint intervals, and the
//! kernel's own state ([`swirl_kernel::snapshot`]: positions, velocities,
//! last forces, drive direction and step count, bit for bit). A resumed
//! run therefore ends in the same state (same `state_digest`) and writes
//! the same files as one that was never interrupted.
//! [`super::world::restore`] rebuilds the world from the state,
//! [`super::driver::drive`] goes on from there.
//!
//! File layout, version `VERSION`, integers little-endian:
//! magic [`MAGIC`] (8 bytes), version `u32`, body length `u64`, the body,
//! then the FNV-1a 64 of everything before it. The body: label, preset,
//! file, scenario TOML and run id as length-prefixed (`u32`) UTF-8
//! strings; the next sample index, the two file lengths, the dump and
//! checkpoint intervals in steps (0: none), the FNV-1a 64 of the two file
//! prefixes, the wall-clock seconds of stepping so far (`f64` bits), the
//! index of the directory's first sample and the step its wall time is
//! counted from (`UNTIMED`: not known) as `u64`; the kernel state
//! (length-prefixed bytes). Version 3 (no first sample: 0, timed from step
//! 0) and version 2 (no run id, digests or wall time: not timed) are
//! still read.
//!
//! The run id and the digests tie a checkpoint to its directory: a resumed
//! run first checks that `timeseries.csv` and `trajectory.xyz` begin with
//! the very bytes the checkpoint continues ([`super::resume`]).
//!
//! Writes are atomic ([`super::atomic::write`]), so a crash leaves the
//! previous checkpoint or the new one, never half of one.

use super::atomic;
use crate::scenario::{Scenario, ScenarioError};
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use swirl_kernel::snapshot::fnv1a;

/// First eight bytes of every checkpoint file.
pub const MAGIC: [u8; 8] = *b"SWIRLCKP";
/// Layout version written (version 1 held every sample; it is not read).
pub(crate) const VERSION: u32 = 4;
/// The oldest layout version read.
pub(crate) const OLDEST: u32 = 2;
/// The checkpoint's file name in a run directory.
pub const FILE: &str = "checkpoint.bin";
/// `timed_from_step` as written when the stepping before the state was
/// not timed (`None`).
pub(crate) const UNTIMED: u64 = u64::MAX;

/// What is wrong with a checkpoint's bytes.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    /// The file ends early.
    #[error("truncated")]
    Truncated,
    /// Not a checkpoint at all.
    #[error("not a swirl checkpoint (bad magic)")]
    BadMagic,
    /// A layout this swirl does not read.
    #[error("checkpoint version {0} is not supported (this swirl reads {OLDEST} to {VERSION})")]
    Version(u32),
    /// Bytes after the checksum.
    #[error("trailing bytes after the checksum (corrupted)")]
    Trailing,
    /// The checksum does not match.
    #[error("checksum mismatch (corrupted)")]
    Checksum,
    /// A field that cannot be.
    #[error("malformed body ({0})")]
    Malformed(&'static str),
}

/// A checkpoint file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// Not readable.
    #[error("cannot read checkpoint {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// Readable but damaged.
    #[error("checkpoint {}: {error}", path.display())]
    Damaged {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        error: DecodeError,
    },
}

/// A checkpoint whose scenario is not valid (any more).
#[derive(Debug, thiserror::Error)]
#[error("the checkpoint's scenario is invalid: {0}")]
pub struct InvalidScenario(pub ScenarioError);

/// FNV-1a 64 of a byte stream, fed a piece at a time (the same value as
/// [`fnv1a`] of the whole).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Digest(pub u64);

impl Default for Digest {
    fn default() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
}

impl Digest {
    /// Feeds `bytes`.
    pub(crate) fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// A run's resumable state.
#[derive(Clone, Debug, PartialEq)]
pub struct Checkpoint {
    /// Default output directory name of the run (preset or file stem).
    pub label: String,
    /// Preset the run came from, if any.
    pub preset: Option<String>,
    /// Scenario file the run came from, if any.
    pub file: Option<String>,
    /// The scenario, overrides applied, as TOML.
    pub scenario: String,
    /// The run's id (also in `summary.json`; empty in version 2).
    pub run_id: String,
    /// Index of the next sample (`super::Plan::sample_step`).
    pub next_sample: u64,
    /// Bytes of `timeseries.csv` written before that sample.
    pub timeseries_len: u64,
    /// Bytes of `trajectory.xyz` written up to this step (0: no dump).
    pub trajectory_len: u64,
    /// Steps between trajectory frames (0: no dump).
    pub dump_every: u64,
    /// Steps between checkpoints (0: only at the end and on a signal).
    pub checkpoint_every: u64,
    /// FNV-1a 64 of the first `timeseries_len` bytes (`None` in version 2).
    pub timeseries_digest: Option<u64>,
    /// FNV-1a 64 of the first `trajectory_len` bytes (`None` in version 2).
    pub trajectory_digest: Option<u64>,
    /// Wall-clock seconds of stepping up to this state, counted from step
    /// `timed_from_step` (0 in version 2).
    pub wall_time_s: f64,
    /// Index of the first sample in the directory's `timeseries.csv`: 0,
    /// or for a run started from a bare checkpoint (`swirl run
    /// --from-checkpoint`) that checkpoint's next sample (0 before
    /// version 4).
    pub first_sample: u64,
    /// The step from which `wall_time_s` counts: 0 for a run timed from
    /// its start, the start of a run from a bare checkpoint, or the step
    /// where a run resumed from a version 2 file (which holds no wall
    /// time) began; `None` in version 2 itself (0 in version 3).
    pub timed_from_step: Option<u64>,
    /// The kernel state ([`swirl_kernel::World::write_state`]).
    pub state: Vec<u8>,
}

/// The checkpoint file of a run directory, or `path` itself if it is not
/// a directory: what `--resume PATH` reads.
pub fn path_for(path: &Path) -> PathBuf {
    if path.is_dir() {
        path.join(FILE)
    } else {
        path.to_path_buf()
    }
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

/// Reads a checkpoint body; every read past its end is "truncated".
struct Reader<'a> {
    bytes: &'a [u8],
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], DecodeError> {
        if n > self.bytes.len() {
            return Err(DecodeError::Truncated);
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    fn u32(&mut self) -> Result<u32, DecodeError> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn u64(&mut self) -> Result<u64, DecodeError> {
        let mut a = [0u8; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
    fn bytes(&mut self) -> Result<Vec<u8>, DecodeError> {
        let n = self.u32()? as usize;
        Ok(self.take(n)?.to_vec())
    }
    fn string(&mut self) -> Result<String, DecodeError> {
        String::from_utf8(self.bytes()?)
            .map_err(|_| DecodeError::Malformed("a text field is not UTF-8"))
    }
    fn optional(&mut self) -> Result<Option<String>, DecodeError> {
        let s = self.string()?;
        Ok((!s.is_empty()).then_some(s))
    }
}

impl Checkpoint {
    /// The file's bytes (layout `VERSION`).
    pub fn encode(&self) -> Vec<u8> {
        let mut body = Vec::new();
        put_str(&mut body, &self.label);
        put_str(&mut body, self.preset.as_deref().unwrap_or(""));
        put_str(&mut body, self.file.as_deref().unwrap_or(""));
        put_str(&mut body, &self.scenario);
        put_str(&mut body, &self.run_id);
        for x in [
            self.next_sample,
            self.timeseries_len,
            self.trajectory_len,
            self.dump_every,
            self.checkpoint_every,
            self.timeseries_digest.unwrap_or(0),
            self.trajectory_digest.unwrap_or(0),
            self.wall_time_s.to_bits(),
            self.first_sample,
            self.timed_from_step.unwrap_or(UNTIMED),
        ] {
            body.extend_from_slice(&x.to_le_bytes());
        }
        body.extend_from_slice(&(self.state.len() as u32).to_le_bytes());
        body.extend_from_slice(&self.state);
        let mut out = Vec::with_capacity(body.len() + 28);
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&(body.len() as u64).to_le_bytes());
        out.extend_from_slice(&body);
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// A checkpoint from a file's bytes (layout `OLDEST` to `VERSION`).
    pub fn decode(bytes: &[u8]) -> Result<Self, DecodeError> {
        let magic = bytes.get(..8).unwrap_or(bytes);
        if magic != MAGIC {
            return Err(if MAGIC.starts_with(magic) {
                DecodeError::Truncated
            } else {
                DecodeError::BadMagic
            });
        }
        let r = &mut Reader { bytes: &bytes[8..] };
        let version = r.u32()?;
        if !(OLDEST..=VERSION).contains(&version) {
            return Err(DecodeError::Version(version));
        }
        let len = usize::try_from(r.u64()?).map_err(|_| DecodeError::Truncated)?;
        let end = 20usize.checked_add(len).ok_or(DecodeError::Truncated)?;
        if bytes.len() < end.saturating_add(8) {
            return Err(DecodeError::Truncated);
        }
        if bytes.len() > end + 8 {
            return Err(DecodeError::Trailing);
        }
        let mut sum = [0u8; 8];
        sum.copy_from_slice(&bytes[end..end + 8]);
        if fnv1a(&bytes[..end]) != u64::from_le_bytes(sum) {
            return Err(DecodeError::Checksum);
        }
        let r = &mut Reader {
            bytes: &bytes[20..end],
        };
        let (v3, v4) = (version >= 3, version >= 4);
        let label = r.string()?;
        let preset = r.optional()?;
        let file = r.optional()?;
        let scenario = r.string()?;
        let run_id = if v3 { r.string()? } else { String::new() };
        let mut ints = [0u64; 10];
        for x in ints.iter_mut().take(match (v3, v4) {
            (_, true) => 10,
            (true, false) => 8,
            _ => 5,
        }) {
            *x = r.u64()?;
        }
        let state = r.bytes()?;
        if !r.bytes.is_empty() {
            return Err(DecodeError::Malformed("extra bytes"));
        }
        let [
            next_sample,
            timeseries_len,
            trajectory_len,
            dump_every,
            checkpoint_every,
            ts,
            xyz,
            wall,
            first_sample,
            timed_from,
        ] = ints;
        let wall_time_s = f64::from_bits(wall);
        if !(wall_time_s.is_finite() && wall_time_s >= 0.0) {
            return Err(DecodeError::Malformed("wall time"));
        }
        if first_sample > next_sample {
            return Err(DecodeError::Malformed("first sample after the next one"));
        }
        let timed_from_step = match (v3, timed_from) {
            (false, _) | (true, UNTIMED) => None,
            (true, t) => Some(t),
        };
        Ok(Self {
            label,
            preset,
            file,
            scenario,
            run_id,
            next_sample,
            timeseries_len,
            trajectory_len,
            dump_every,
            checkpoint_every,
            timeseries_digest: v3.then_some(ts),
            trajectory_digest: v3.then_some(xyz),
            wall_time_s,
            first_sample,
            timed_from_step,
            state,
        })
    }

    /// Reads and decodes `path`; errors name the file.
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        let bytes = fs::read(path).map_err(|source| LoadError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::decode(&bytes).map_err(|error| LoadError::Damaged {
            path: path.to_path_buf(),
            error,
        })
    }

    /// Writes `path` atomically ([`atomic::write`]).
    pub fn save(&self, path: &Path) -> io::Result<()> {
        atomic::write(path, &self.encode())
    }

    /// The scenario, parsed and validated again.
    pub fn scenario(&self) -> Result<Scenario, InvalidScenario> {
        Scenario::from_toml_str(&self.scenario).map_err(InvalidScenario)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> Checkpoint {
        Checkpoint {
            label: "fig1".into(),
            preset: Some("fig1".into()),
            file: None,
            scenario: "N = 3\n".into(),
            run_id: "0123456789abcdef".into(),
            next_sample: 4,
            timeseries_len: 1234,
            trajectory_len: 0,
            dump_every: 0,
            checkpoint_every: 500,
            timeseries_digest: Some(7),
            trajectory_digest: Some(0),
            wall_time_s: 1.5,
            first_sample: 2,
            timed_from_step: Some(100),
            state: vec![1, 2, 3, 4, 5],
        }
    }

    #[test]
    fn encodes_and_decodes_exactly() {
        let c = example();
        assert_eq!(Checkpoint::decode(&c.encode()), Ok(c));
    }

    #[test]
    fn every_cut_and_flipped_byte_is_refused() {
        let bytes = example().encode();
        for cut in 0..bytes.len() {
            let e = Checkpoint::decode(&bytes[..cut]).unwrap_err();
            assert!(
                matches!(e, DecodeError::Truncated | DecodeError::BadMagic),
                "{cut}: {e}"
            );
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x10;
            assert!(Checkpoint::decode(&b).is_err(), "byte {i}");
        }
        let mut b = bytes.clone();
        b[30] ^= 1;
        assert_eq!(Checkpoint::decode(&b), Err(DecodeError::Checksum));
    }

    /// A version 3 file (no first sample, timed from step 0) is still read.
    #[test]
    fn reads_version_3() {
        let c = example();
        let v4 = c.encode();
        // Version 3: the same body without its last two integers.
        let state_at = v4.len() - 8 - 4 - c.state.len();
        let mut body = v4[20..state_at - 16].to_vec();
        body.extend_from_slice(&v4[state_at..v4.len() - 8]);
        let mut old = MAGIC.to_vec();
        old.extend_from_slice(&3u32.to_le_bytes());
        old.extend_from_slice(&(body.len() as u64).to_le_bytes());
        old.extend_from_slice(&body);
        old.extend_from_slice(&fnv1a(&old).to_le_bytes());
        let read = Checkpoint::decode(&old).unwrap();
        let want = Checkpoint {
            first_sample: 0,
            timed_from_step: Some(0),
            ..c
        };
        assert_eq!(read, want);
    }

    #[test]
    fn a_first_sample_after_the_next_is_refused() {
        let c = Checkpoint {
            first_sample: 5,
            ..example()
        };
        assert!(matches!(
            Checkpoint::decode(&c.encode()),
            Err(DecodeError::Malformed(_))
        ));
    }

    /// A version 2 file (no run id, digests or wall time) is still read.
    #[test]
    fn reads_version_2() {
        let c = example();
        let mut body = Vec::new();
        for s in [&c.label, "fig1", "", &c.scenario] {
            put_str(&mut body, s);
        }
        for x in [4u64, 1234, 0, 0, 500] {
            body.extend_from_slice(&x.to_le_bytes());
        }
        body.extend_from_slice(&5u32.to_le_bytes());
        body.extend_from_slice(&c.state);
        let mut old = MAGIC.to_vec();
        old.extend_from_slice(&2u32.to_le_bytes());
        old.extend_from_slice(&(body.len() as u64).to_le_bytes());
        old.extend_from_slice(&body);
        old.extend_from_slice(&fnv1a(&old).to_le_bytes());
        let read = Checkpoint::decode(&old).unwrap();
        assert_eq!(read.run_id, "");
        assert_eq!((read.timeseries_digest, read.wall_time_s), (None, 0.0));
        assert_eq!((read.next_sample, read.timeseries_len), (4, 1234));
        assert_eq!((read.first_sample, read.timed_from_step), (0, None));
        let mut d = Digest::default();
        d.update(b"ab");
        d.update(b"c");
        assert_eq!(d.0, fnv1a(b"abc"));
    }
}
