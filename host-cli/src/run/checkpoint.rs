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
//! File layout, version [`VERSION`], integers little-endian:
//! magic [`MAGIC`] (8 bytes), version `u32`, body length `u64`, the body,
//! then the FNV-1a 64 of everything before it. The body: label, preset,
//! file and scenario TOML as length-prefixed (`u32`) UTF-8 strings; the
//! next sample index, the two file lengths, the dump and checkpoint
//! intervals in steps (0: none) as `u64`; the kernel state
//! (length-prefixed bytes).
//!
//! Writes are atomic: a temporary file beside the target, synced, then
//! renamed over it, so a crash leaves the previous checkpoint or the new
//! one, never half of one.

use crate::scenario::Scenario;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use swirl_kernel::snapshot::fnv1a;

/// First eight bytes of every checkpoint file.
pub const MAGIC: [u8; 8] = *b"SWIRLCKP";
/// Layout version written (version 1 held every sample; it is not read).
pub const VERSION: u32 = 2;
/// The checkpoint's file name in a run directory.
pub const FILE: &str = "checkpoint.bin";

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
    /// Index of the next sample ([`super::Plan::sample_step`]).
    pub next_sample: u64,
    /// Bytes of `timeseries.csv` written before that sample.
    pub timeseries_len: u64,
    /// Bytes of `trajectory.xyz` written up to this step (0: no dump).
    pub trajectory_len: u64,
    /// Steps between trajectory frames (0: no dump).
    pub dump_every: u64,
    /// Steps between checkpoints (0: only at the end and on a signal).
    pub checkpoint_every: u64,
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
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if n > self.bytes.len() {
            return Err("truncated".into());
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    fn u32(&mut self) -> Result<u32, String> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn u64(&mut self) -> Result<u64, String> {
        let mut a = [0u8; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
    fn bytes(&mut self) -> Result<Vec<u8>, String> {
        let n = self.u32()? as usize;
        Ok(self.take(n)?.to_vec())
    }
    fn string(&mut self) -> Result<String, String> {
        String::from_utf8(self.bytes()?).map_err(|_| "a text field is not UTF-8".into())
    }
    fn optional(&mut self) -> Result<Option<String>, String> {
        let s = self.string()?;
        Ok((!s.is_empty()).then_some(s))
    }
}

impl Checkpoint {
    /// The file's bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut body = Vec::new();
        put_str(&mut body, &self.label);
        put_str(&mut body, self.preset.as_deref().unwrap_or(""));
        put_str(&mut body, self.file.as_deref().unwrap_or(""));
        put_str(&mut body, &self.scenario);
        for x in [
            self.next_sample,
            self.timeseries_len,
            self.trajectory_len,
            self.dump_every,
            self.checkpoint_every,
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

    /// A checkpoint from a file's bytes. Errors name what is wrong: not a
    /// checkpoint, an unsupported version, truncated, checksum mismatch
    /// (corrupted), or a malformed field.
    pub fn decode(bytes: &[u8]) -> Result<Self, String> {
        let magic = bytes.get(..8).unwrap_or(bytes);
        if magic != MAGIC {
            return Err(if MAGIC.starts_with(magic) {
                "truncated".into()
            } else {
                "not a swirl checkpoint (bad magic)".into()
            });
        }
        let r = &mut Reader { bytes: &bytes[8..] };
        let version = r.u32()?;
        if version != VERSION {
            return Err(format!(
                "checkpoint version {version} is not supported (this swirl reads {VERSION})"
            ));
        }
        let len = usize::try_from(r.u64()?).map_err(|_| "truncated".to_owned())?;
        let end = 20usize.checked_add(len).ok_or("truncated")?;
        if bytes.len() < end.saturating_add(8) {
            return Err("truncated".into());
        }
        if bytes.len() > end + 8 {
            return Err("trailing bytes after the checksum (corrupted)".into());
        }
        let mut sum = [0u8; 8];
        sum.copy_from_slice(&bytes[end..end + 8]);
        if fnv1a(&bytes[..end]) != u64::from_le_bytes(sum) {
            return Err("checksum mismatch (corrupted)".into());
        }
        let r = &mut Reader {
            bytes: &bytes[20..end],
        };
        let label = r.string()?;
        let preset = r.optional()?;
        let file = r.optional()?;
        let scenario = r.string()?;
        let next_sample = r.u64()?;
        let timeseries_len = r.u64()?;
        let trajectory_len = r.u64()?;
        let dump_every = r.u64()?;
        let checkpoint_every = r.u64()?;
        let state = r.bytes()?;
        if !r.bytes.is_empty() {
            return Err("malformed body (extra bytes)".into());
        }
        Ok(Self {
            label,
            preset,
            file,
            scenario,
            next_sample,
            timeseries_len,
            trajectory_len,
            dump_every,
            checkpoint_every,
            state,
        })
    }

    /// Reads and decodes `path`; errors name the file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let shown = path.display();
        let bytes = fs::read(path).map_err(|e| format!("cannot read checkpoint {shown}: {e}"))?;
        Self::decode(&bytes).map_err(|e| format!("checkpoint {shown}: {e}"))
    }

    /// Writes `path` atomically: a temporary file beside it, synced, then
    /// renamed over it.
    pub fn save(&self, path: &Path) -> io::Result<()> {
        let name = path
            .file_name()
            .map_or_else(|| "checkpoint".into(), |n| n.to_string_lossy().into_owned());
        let tmp = path.with_file_name(format!(".{name}.tmp-{}", std::process::id()));
        let written = (|| {
            let mut f = fs::File::create(&tmp)?;
            f.write_all(&self.encode())?;
            f.sync_all()?;
            fs::rename(&tmp, path)
        })();
        if written.is_err() {
            let _ = fs::remove_file(&tmp);
        }
        written
    }

    /// The scenario, parsed and validated again.
    pub fn scenario(&self) -> Result<Scenario, String> {
        Scenario::from_toml_str(&self.scenario)
            .map_err(|e| format!("the checkpoint's scenario is invalid: {e}"))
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
            next_sample: 4,
            timeseries_len: 1234,
            trajectory_len: 0,
            dump_every: 0,
            checkpoint_every: 500,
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
            assert!(e.contains("truncated") || e.contains("magic"), "{cut}: {e}");
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x10;
            assert!(Checkpoint::decode(&b).is_err(), "byte {i}");
        }
        let mut b = bytes.clone();
        b[30] ^= 1;
        assert_eq!(
            Checkpoint::decode(&b),
            Err("checksum mismatch (corrupted)".into())
        );
    }
}
