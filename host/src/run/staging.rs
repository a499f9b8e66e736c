//! Output directories that appear whole or not at all: a staging
//! directory beside the target, its files synced, renamed onto it at the
//! end and the parent synced, so a failed or killed command leaves no
//! half-written output directory; and the checks that a target may be
//! written before a command starts. The target is locked
//! ([`super::lock::DirLock`]) from staging to commit, so two commands never
//! write one directory, and stale staging directories of killed commands
//! (`.NAME.partial-*` beside it) are removed under that lock.

use super::atomic::sync_dir;
use super::checkpoint::FILE as CHECKPOINT;
use super::lock::{DirLock, LockError};
use super::output::SUMMARY;
use super::resume::never_checkpointed;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// `Ok` if the absent `target` can be created: its nearest existing
/// ancestor is a directory that takes a new entry (probed with an empty
/// file, removed at once), so that an unwritable `--out` is bad input
/// before the run rather than a failure after it.
fn creatable(target: &Path) -> Result<(), TargetError> {
    let mut ancestor = target.parent();
    while let Some(a) = ancestor {
        if a.as_os_str().is_empty() || a.exists() {
            break;
        }
        ancestor = a.parent();
    }
    let dir = match ancestor {
        Some(a) if !a.as_os_str().is_empty() => a,
        _ => Path::new("."),
    };
    let why = |reason: String| TargetError::Uncreatable {
        target: target.to_path_buf(),
        dir: dir.to_path_buf(),
        reason,
    };
    if !dir.is_dir() {
        return Err(why("is not a directory".into()));
    }
    let probe = dir.join(format!(".swirl-probe-{}", std::process::id()));
    match fs::File::create(&probe) {
        Ok(_) => {
            let _ = fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(why(format!("is not writable ({e})"))),
    }
}

/// Why a command may not write its output directory (bad input: exit 2).
#[derive(Debug, thiserror::Error)]
pub enum TargetError {
    /// Another process holds the directory's lock.
    #[error(transparent)]
    Held(LockError),
    /// `.`, `..` or `/`.
    #[error("output directory {} has no name of its own; give --out a new directory", .0.display())]
    Nameless(PathBuf),
    /// `--force` on a directory no run wrote.
    #[error("output directory {} is not a swirl output (no {SUMMARY}); --force replaces only those", .0.display())]
    NotOutput(PathBuf),
    /// A run's directory, without `--force`.
    #[error("output directory {p} holds a run (continue it with --resume {p}, replace it with --force, or --out elsewhere)", p = .0.display())]
    HoldsRun(PathBuf),
    /// Another non-empty directory.
    #[error("output directory {} exists and is not empty (use --force to replace it, or --out elsewhere)", .0.display())]
    NotEmpty(PathBuf),
    /// A file, or a directory that cannot be listed.
    #[error("output path {} exists and is not a readable directory", .0.display())]
    Unreadable(PathBuf),
    /// Listing the directory failed otherwise.
    #[error("cannot use output directory {}: {source}", target.display())]
    Unusable {
        /// The target.
        target: PathBuf,
        /// The system's error.
        source: io::Error,
    },
    /// The absent target's nearest existing ancestor takes no new entry.
    #[error("cannot create output directory {}: {} {reason}", target.display(), dir.display())]
    Uncreatable {
        /// The target.
        target: PathBuf,
        /// Its nearest existing ancestor.
        dir: PathBuf,
        /// Why not: not a directory, or not writable.
        reason: String,
    },
}

/// Why a staging directory could not be made.
#[derive(Debug, thiserror::Error)]
pub enum StagingError {
    /// Another process writes the target (bad input: exit 2).
    #[error(transparent)]
    Held(#[from] LockError),
    /// The file system refused.
    #[error(transparent)]
    Io(#[from] io::Error),
}

/// Fsyncs every file and directory under `dir`, `dir` last.
fn sync_tree(dir: &Path) -> io::Result<()> {
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        if entry.file_type()?.is_dir() {
            sync_tree(&entry.path())?;
        } else {
            fs::File::open(entry.path())?.sync_all()?;
        }
    }
    sync_dir(dir)
}

/// A staging directory beside `target`, renamed onto it by
/// [`Staging::commit`]; removed when dropped uncommitted, with the empty
/// target it created.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    /// Removed when dropped (tempfile), unless committed.
    dir: Option<tempfile::TempDir>,
    /// Held from creation to commit.
    _lock: DirLock,
    /// The target did not exist: it was created (empty) to be locked.
    created: bool,
}

impl Drop for Staging {
    fn drop(&mut self) {
        if self.dir.is_some() && self.created {
            let _ = fs::remove_dir(&self.target);
        }
    }
}

/// `Ok` if `target` may be written: absent, an empty directory, or — with
/// `force` — a previous run's output directory (one holding
/// `summary.json`, a checkpoint, or a `scenario.toml` of a run stopped
/// before its first checkpoint). `--force` never deletes any other directory, and the
/// target must have a name of its own (not `.`, `..` or `/`). A directory
/// another process holds locked (a run still writing it) is refused naming
/// that process. The error says why not.
pub fn check_target(target: &Path, force: bool) -> Result<(), TargetError> {
    let t = || target.to_path_buf();
    if target.file_name().is_none() {
        return Err(TargetError::Nameless(t()));
    }
    match fs::read_dir(target) {
        Ok(mut entries) => {
            let run = target.join(SUMMARY).is_file()
                || target.join(CHECKPOINT).is_file()
                || never_checkpointed(target);
            let empty = entries.next().is_none();
            if let Some(held) = super::lock::in_use(target) {
                Err(TargetError::Held(held))
            } else if empty || (force && run) {
                Ok(())
            } else if force {
                Err(TargetError::NotOutput(t()))
            } else if target.join(CHECKPOINT).is_file() {
                Err(TargetError::HoldsRun(t()))
            } else {
                Err(TargetError::NotEmpty(t()))
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => creatable(target),
        Err(_) if target.exists() => Err(TargetError::Unreadable(t())),
        Err(source) => Err(TargetError::Unusable {
            target: t(),
            source,
        }),
    }
}

impl Staging {
    /// Locks `target` (creating it empty if absent, and its parent if
    /// needed), removes stale `.<name>.partial-*` directories beside it,
    /// and creates the staging directory `.<name>.partial-XXXXXX` there.
    pub fn create(target: &Path) -> Result<Self, StagingError> {
        let name = target
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent)?;
        let created = match fs::create_dir(target) {
            Ok(()) => true,
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => false,
            Err(e) => return Err(e.into()),
        };
        let lock = DirLock::acquire(target).inspect_err(|_| {
            if created {
                let _ = fs::remove_dir(target);
            }
        })?;
        let prefix = format!(".{name}.partial-");
        for entry in fs::read_dir(&parent)? {
            let entry = entry?;
            if entry.file_name().to_string_lossy().starts_with(&prefix) {
                fs::remove_dir_all(entry.path())?;
            }
        }
        let dir = tempfile::Builder::new()
            .prefix(&prefix)
            .tempdir_in(&parent)?;
        Ok(Self {
            target: target.to_path_buf(),
            dir: Some(dir),
            _lock: lock,
            created,
        })
    }

    /// Path of `file` inside the staging directory.
    pub fn path(&self, file: &str) -> PathBuf {
        match &self.dir {
            Some(d) => d.path().join(file),
            None => self.target.join(file),
        }
    }

    /// Writes `contents` to `file` in the staging directory.
    pub fn write(&self, file: &str, contents: &[u8]) -> io::Result<()> {
        fs::write(self.path(file), contents)
    }

    /// Replaces `target` (empty, or — with `force` — anything) by the
    /// staging directory: every file synced, renamed, the parent synced.
    pub fn commit(mut self, force: bool) -> io::Result<PathBuf> {
        let staged = self.path("");
        sync_tree(&staged)?;
        if force {
            fs::remove_dir_all(&self.target)?;
        } else {
            fs::remove_dir(&self.target)?;
        }
        fs::rename(&staged, &self.target)?;
        // Renamed away: nothing is left for the TempDir to remove.
        if let Some(d) = self.dir.take() {
            let _ = d.keep();
        }
        let parent = match self.target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        sync_dir(parent)?;
        Ok(self.target.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn staging_is_removed_unless_committed() {
        let base = std::env::temp_dir().join(format!("swirl-staging-{}", std::process::id()));
        let target = base.join("run");
        let st = Staging::create(&target).unwrap();
        st.write("a.txt", b"x").unwrap();
        let partial = st.path("");
        assert!(Staging::create(&target).is_err(), "one writer at a time");
        drop(st);
        assert!(!partial.exists());
        assert!(!target.exists());
        // A killed command's staging directory goes with the next one.
        let stale = base.join(".run.partial-dead");
        fs::create_dir_all(stale.join("plots")).unwrap();
        drop(Staging::create(&target).unwrap());
        assert!(!stale.exists());
        let st = Staging::create(&target).unwrap();
        st.write("a.txt", b"x").unwrap();
        st.commit(false).unwrap();
        assert!(target.join("a.txt").exists());
        assert!(check_target(&target, false).is_err());
        assert!(check_target(&target, true).is_err(), "not a run's output");
        fs::write(target.join(SUMMARY), "{}").unwrap();
        assert!(check_target(&target, true).is_ok());
        assert!(check_target(Path::new("."), true).is_err());
        assert!(check_target(Path::new("/"), true).is_err());
        fs::remove_dir_all(&base).unwrap();
    }
}
