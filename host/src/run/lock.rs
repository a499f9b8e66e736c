//! One writer per directory: an exclusive, non-blocking `flock` on the
//! directory itself (no lock file: a refused command changes nothing).
//! The kernel drops the lock when its holder exits, `kill -9` included, so
//! a lock is never stale. A second process is refused with the holder's
//! pid (from `/proc/locks` on Linux).

use std::fs::{self, File, TryLockError};
use std::io;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

/// Why a directory could not be locked.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    /// Another process holds the lock.
    #[error(
        "{} is in use by {holder}: one process at a time writes a run directory (wait for it, or stop it)",
        dir.display()
    )]
    Held {
        /// The directory.
        dir: PathBuf,
        /// `process 1234 (swirl)`, or `another process`.
        holder: String,
    },
    /// The directory was replaced between opening and locking it.
    #[error("{} was replaced while it was being locked; try again", dir.display())]
    Replaced {
        /// The directory.
        dir: PathBuf,
    },
    /// Opening or locking failed.
    #[error("cannot lock {}: {source}", dir.display())]
    Io {
        /// The directory.
        dir: PathBuf,
        /// The system's error.
        source: io::Error,
    },
}

/// An exclusive lock on a directory, held until dropped (or the process
/// ends).
#[derive(Debug)]
pub struct DirLock {
    _dir: File,
}

impl DirLock {
    /// Locks the existing directory `dir`, or says who holds it.
    pub fn acquire(dir: &Path) -> Result<Self, LockError> {
        let io = |source| LockError::Io {
            dir: dir.to_path_buf(),
            source,
        };
        let file = File::open(dir).map_err(io)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                return Err(LockError::Held {
                    dir: dir.to_path_buf(),
                    holder: holder(dir),
                });
            }
            Err(TryLockError::Error(e)) => return Err(io(e)),
        }
        // A directory renamed or removed meanwhile is not the one named.
        let (held, named) = (file.metadata().map_err(io)?, fs::metadata(dir).map_err(io)?);
        if (held.dev(), held.ino()) != (named.dev(), named.ino()) {
            return Err(LockError::Replaced {
                dir: dir.to_path_buf(),
            });
        }
        Ok(Self { _dir: file })
    }
}

/// The refusal of `dir` when another live process holds its lock (read
/// from `/proc/locks`, without locking it), `None` if none does (or this
/// process does): a directory another run is still creating or writing is
/// named with its holder.
pub(crate) fn in_use(dir: &Path) -> Option<LockError> {
    let me = std::process::id().to_string();
    let holder = holder_pid(dir)
        .filter(|pid| *pid != me)
        .map(|pid| described(&pid))?;
    Some(LockError::Held {
        dir: dir.to_path_buf(),
        holder,
    })
}

/// The process holding the `flock` of `dir`, or `another process`.
fn holder(dir: &Path) -> String {
    holder_pid(dir).map_or_else(|| "another process".into(), |pid| described(&pid))
}

/// `process PID (NAME)`, its name from `/proc/PID/comm`.
fn described(pid: &str) -> String {
    let comm = fs::read_to_string(format!("/proc/{pid}/comm")).unwrap_or_default();
    match comm.trim() {
        "" => format!("process {pid}"),
        name => format!("process {pid} ({name})"),
    }
}

/// The pid holding the `flock` of `dir`, from `/proc/locks` (lines
/// `1: FLOCK ADVISORY WRITE PID MAJ:MIN:INODE 0 EOF`).
fn holder_pid(dir: &Path) -> Option<String> {
    (|| {
        let ino = fs::metadata(dir).ok()?.ino();
        let locks = fs::read_to_string("/proc/locks").ok()?;
        locks.lines().find_map(|line| {
            let f: Vec<&str> = line.split_whitespace().collect();
            let (kind, pid, id) = (f.get(1)?, f.get(4)?, f.get(5)?);
            let inode: u64 = id.rsplit(':').next()?.parse().ok()?;
            (*kind == "FLOCK" && inode == ino).then(|| pid.to_string())
        })
    })()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_is_refused_with_the_holder() {
        let dir = std::env::temp_dir().join(format!("swirl-lock-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        let first = DirLock::acquire(&dir).unwrap();
        let e = DirLock::acquire(&dir).unwrap_err().to_string();
        let me = format!("process {}", std::process::id());
        assert!(e.contains(&me), "{e}");
        assert!(in_use(&dir).is_none(), "its own lock is no refusal");
        drop(first);
        let again = DirLock::acquire(&dir).unwrap();
        drop(again);
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 0, "no lock file");
        fs::remove_dir_all(&dir).unwrap();
    }
}
