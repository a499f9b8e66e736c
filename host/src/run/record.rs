//! A run directory written as the run goes: `timeseries.csv` a row per
//! sample, `trajectory.xyz` a frame per dump interval, and the latest
//! [`Checkpoint`] beside them, with the length and FNV-1a digest of each
//! file's bytes so far and the wall-clock time of stepping. Memory does
//! not grow with the run's length. A resumed run cuts both files back to
//! the prefixes [`super::resume::verify`] checked and appends.

use super::checkpoint::{self, Checkpoint, Digest};
use super::driver::{Ended, Hooks, Sample};
use super::dump::{TRAJECTORY, write_state};
use super::error::{RunError, StateError};
use super::output::{TIMESERIES, Timeseries};
use super::resume::{Prefix, Verified};
use super::world::Simulation;
use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// A write of the run directory failed.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A data file or the checkpoint could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// The kernel state could not be encoded.
    #[error("cannot save the kernel state: {0}")]
    State(#[from] StateError),
}

/// A buffered file that counts and digests the bytes it is given.
struct Counting {
    inner: BufWriter<File>,
    bytes: u64,
    digest: Digest,
}

impl Write for Counting {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.bytes += n as u64;
        self.digest.update(&buf[..n]);
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

/// `path` opened for appending after its checked `prefix` (cut there);
/// created if the prefix is empty and it does not exist.
fn reopen(path: &Path, prefix: Prefix) -> io::Result<Counting> {
    let mut f = OpenOptions::new()
        .create(prefix.len == 0)
        .truncate(false)
        .write(true)
        .open(path)?;
    f.set_len(prefix.len)?;
    f.seek(SeekFrom::Start(prefix.len))?;
    Ok(Counting {
        inner: BufWriter::new(f),
        bytes: prefix.len,
        digest: Digest(prefix.digest),
    })
}

/// The hooks of a run that writes its directory as it goes.
pub struct Recorder<F: FnMut(u64)> {
    dir: PathBuf,
    csv: Timeseries<Counting>,
    /// Bytes and digest of `timeseries.csv` before the last sample's row.
    before_last: Prefix,
    xyz: Option<Counting>,
    /// Label, origin, scenario, run id, intervals and the wall time before
    /// this process of every checkpoint written.
    template: Checkpoint,
    started: Instant,
    /// The wall time the last checkpoint saved holds.
    saved_wall_s: f64,
    progress: F,
}

impl<F: FnMut(u64)> Recorder<F> {
    /// Starts the files of a run in the existing directory `dir`: fresh
    /// ones, or (`resumed`) the checked prefixes. `template` gives the
    /// checkpoints' fixed fields (its `dump_every` decides whether frames
    /// are written, its `wall_time_s` the stepping time before now).
    pub fn open(
        dir: &Path,
        template: Checkpoint,
        resumed: Option<Verified>,
        intruders: usize,
        progress: F,
    ) -> Result<Self, RecordError> {
        let empty = Prefix {
            len: 0,
            digest: Digest::default().0,
        };
        let fail = |file: &str| {
            let path = dir.join(file);
            move |source| RecordError::Write { path, source }
        };
        let csv_prefix = resumed.map_or(empty, |v| v.timeseries);
        let csv = reopen(&dir.join(TIMESERIES), csv_prefix)
            .and_then(|f| Timeseries::new(f, intruders, resumed.is_none()))
            .map_err(fail(TIMESERIES))?;
        let xyz_prefix = resumed.and_then(|v| v.trajectory).unwrap_or(empty);
        let xyz = (template.dump_every > 0)
            .then(|| reopen(&dir.join(TRAJECTORY), xyz_prefix))
            .transpose()
            .map_err(fail(TRAJECTORY))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            before_last: prefix(csv.get_ref()),
            csv,
            xyz,
            template,
            started: Instant::now(),
            saved_wall_s: 0.0,
            progress,
        })
    }

    /// Wall-clock seconds of stepping over the whole run so far.
    pub(crate) fn wall_time_s(&self) -> f64 {
        self.template.wall_time_s + self.started.elapsed().as_secs_f64()
    }

    /// Wall-clock seconds of stepping up to the last checkpoint saved (the
    /// end of a finished run, its own write not counted): what a resumed
    /// run goes on counting from, so a summary's wall time never exceeds
    /// the resumed run's.
    pub fn saved_wall_time_s(&self) -> f64 {
        self.saved_wall_s
    }

    /// Flushes the files and saves the checkpoint of `sim` with
    /// `next_sample` next and `timeseries` of `timeseries.csv` belonging
    /// to the run before it.
    fn save(
        &mut self,
        sim: &dyn Simulation,
        next_sample: u64,
        timeseries: Prefix,
    ) -> Result<(), RecordError> {
        let dir = self.dir.clone();
        let fail = |file: &str| {
            let path = dir.join(file);
            move |source| RecordError::Write { path, source }
        };
        self.csv.flush().map_err(fail(TIMESERIES))?;
        if let Some(x) = &mut self.xyz {
            x.flush().map_err(fail(TRAJECTORY))?;
        }
        let state = sim.write_state()?;
        let xyz = self.xyz.as_ref().map(prefix);
        self.saved_wall_s = self.wall_time_s();
        Checkpoint {
            next_sample,
            timeseries_len: timeseries.len,
            timeseries_digest: Some(timeseries.digest),
            trajectory_len: xyz.map_or(0, |p| p.len),
            trajectory_digest: Some(xyz.map_or(Digest::default().0, |p| p.digest)),
            wall_time_s: self.saved_wall_s,
            state,
            ..self.template.clone()
        }
        .save(&self.dir.join(checkpoint::FILE))
        .map_err(fail(checkpoint::FILE))
    }

    /// The checkpoint of a fresh run before its first step (its next
    /// sample the template's first: 0, or a bare checkpoint's).
    pub fn start(&mut self, sim: &dyn Simulation) -> Result<(), RecordError> {
        let at = prefix(self.csv.get_ref());
        self.save(sim, self.template.first_sample, at)
    }

    /// The checkpoint of a run that `ended` in `sim`: at its end, it holds
    /// the state before the last sample's row, so that `--resume` with more
    /// `--periods` goes on exactly like one longer run.
    pub fn finish(&mut self, sim: &dyn Simulation, ended: Ended) -> Result<(), RecordError> {
        match ended {
            Ended::Finished { last_sample } => self.save(sim, last_sample, self.before_last),
            Ended::Interrupted { next_sample } => {
                let at = prefix(self.csv.get_ref());
                self.save(sim, next_sample, at)
            }
        }
    }
}

/// Length and digest of what `c` has been given.
fn prefix(c: &Counting) -> Prefix {
    Prefix {
        len: c.bytes,
        digest: c.digest.0,
    }
}

impl<F: FnMut(u64)> Hooks for Recorder<F> {
    fn sample(&mut self, _sim: &dyn Simulation, sample: Sample) -> Result<(), RunError> {
        self.before_last = prefix(self.csv.get_ref());
        self.csv.row(&sample).map_err(|source| {
            let path = self.dir.join(TIMESERIES);
            RecordError::Write { path, source }.into()
        })
    }

    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), RunError> {
        let Some(out) = &mut self.xyz else {
            return Ok(());
        };
        write_state(out, sim).map_err(|source| {
            let path = self.dir.join(TRAJECTORY);
            RecordError::Write { path, source }.into()
        })
    }

    fn checkpoint(&mut self, sim: &dyn Simulation, next_sample: u64) -> Result<(), RunError> {
        let at = prefix(self.csv.get_ref());
        Ok(self.save(sim, next_sample, at)?)
    }

    fn progress(&mut self, done: u64) {
        (self.progress)(done);
    }
}
