//! A run directory written as the run goes: `timeseries.csv` a row per
//! sample, `trajectory.xyz` a frame per dump interval, and the latest
//! [`Checkpoint`] beside them. Memory does not grow with the run's length.
//! A resumed run cuts both files back to the lengths its checkpoint
//! recorded and appends.

use super::checkpoint::{self, Checkpoint};
use super::driver::{Ended, Hooks, Sample};
use super::dump::{TRAJECTORY, write_state};
use super::output::{TIMESERIES, Timeseries};
use super::world::Simulation;
use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// A buffered file that counts the bytes it is given.
struct Counting {
    inner: BufWriter<File>,
    bytes: u64,
}

impl Write for Counting {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.bytes += n as u64;
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

/// `path` opened for appending after its first `len` bytes (cut there);
/// created empty if `len` is 0 and it does not exist.
fn reopen(path: &Path, len: u64) -> io::Result<Counting> {
    let mut f = OpenOptions::new()
        .create(len == 0)
        .truncate(false)
        .write(true)
        .open(path)?;
    if f.metadata()?.len() < len {
        return Err(io::Error::other(format!(
            "{} is shorter than its checkpoint says ({len} bytes)",
            path.display()
        )));
    }
    f.set_len(len)?;
    f.seek(SeekFrom::Start(len))?;
    Ok(Counting {
        inner: BufWriter::new(f),
        bytes: len,
    })
}

/// The hooks of a run that writes its directory as it goes.
pub struct Recorder<F: FnMut(u64)> {
    dir: PathBuf,
    csv: Timeseries<Counting>,
    /// Bytes of `timeseries.csv` before the last sample's row.
    before_last: u64,
    xyz: Option<Counting>,
    /// Label, origin, scenario and intervals of every checkpoint written.
    template: Checkpoint,
    progress: F,
}

impl<F: FnMut(u64)> Recorder<F> {
    /// Starts the files of a run in the existing directory `dir`: fresh
    /// ones, or (`resumed`) the files cut back to its checkpoint's lengths.
    /// `template` gives the checkpoints' fixed fields (its `dump_every`
    /// decides whether frames are written).
    pub fn open(
        dir: &Path,
        template: Checkpoint,
        resumed: bool,
        intruders: usize,
        progress: F,
    ) -> io::Result<Self> {
        let (csv_len, xyz_len) = if resumed {
            (template.timeseries_len, template.trajectory_len)
        } else {
            (0, 0)
        };
        let csv = Timeseries::new(reopen(&dir.join(TIMESERIES), csv_len)?, intruders, !resumed)?;
        let xyz = (template.dump_every > 0)
            .then(|| reopen(&dir.join(TRAJECTORY), xyz_len))
            .transpose()?;
        Ok(Self {
            dir: dir.to_path_buf(),
            before_last: csv.get_ref().bytes,
            csv,
            xyz,
            template,
            progress,
        })
    }

    /// Flushes the files and saves the checkpoint of `sim` with
    /// `next_sample` next, `timeseries_len` bytes of `timeseries.csv`
    /// belonging to the run before it.
    fn save(
        &mut self,
        sim: &dyn Simulation,
        next_sample: u64,
        timeseries_len: u64,
    ) -> Result<(), String> {
        let failed = |e: io::Error| format!("cannot write to {}: {e}", self.dir.display());
        self.csv.flush().map_err(failed)?;
        if let Some(x) = &mut self.xyz {
            x.flush().map_err(failed)?;
        }
        let path = self.dir.join(checkpoint::FILE);
        Checkpoint {
            next_sample,
            timeseries_len,
            trajectory_len: self.xyz.as_ref().map_or(0, |x| x.bytes),
            state: sim.write_state()?,
            ..self.template.clone()
        }
        .save(&path)
        .map_err(|e| format!("cannot write checkpoint {}: {e}", path.display()))
    }

    /// The checkpoint of a run that `ended` in `sim`: at its end, it holds
    /// the state before the last sample's row, so that `--resume` with more
    /// `--periods` goes on exactly like one longer run.
    pub fn finish(&mut self, sim: &dyn Simulation, ended: Ended) -> Result<(), String> {
        match ended {
            Ended::Finished { last_sample } => self.save(sim, last_sample, self.before_last),
            Ended::Interrupted { next_sample } => {
                let len = self.csv.get_ref().bytes;
                self.save(sim, next_sample, len)
            }
        }
    }
}

impl<F: FnMut(u64)> Hooks for Recorder<F> {
    fn sample(&mut self, _sim: &dyn Simulation, sample: Sample) -> Result<(), String> {
        self.before_last = self.csv.get_ref().bytes;
        self.csv
            .row(&sample)
            .map_err(|e| format!("cannot write {}: {e}", self.dir.join(TIMESERIES).display()))
    }

    fn frame(&mut self, sim: &dyn Simulation) -> Result<(), String> {
        let Some(out) = &mut self.xyz else {
            return Ok(());
        };
        write_state(out, sim)
            .map_err(|e| format!("cannot write {}: {e}", self.dir.join(TRAJECTORY).display()))
    }

    fn checkpoint(&mut self, sim: &dyn Simulation, next_sample: u64) -> Result<(), String> {
        let len = self.csv.get_ref().bytes;
        self.save(sim, next_sample, len)
    }

    fn progress(&mut self, done: u64) {
        (self.progress)(done);
    }
}
