//! Output directories that appear whole or not at all: a staging
//! directory beside the target, renamed onto it at the end, so a failed
//! run leaves no half-written output directory; and the checks that a
//! target may be written before a run starts.

use super::checkpoint::FILE as CHECKPOINT;
use super::output::SUMMARY;
use super::resume::never_checkpointed;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// `Ok` if the absent `target` can be created: its nearest existing
/// ancestor is a directory that takes a new entry (probed with an empty
/// file, removed at once), so that an unwritable `--out` is bad input
/// before the run rather than a failure after it.
fn creatable(target: &Path) -> Result<(), String> {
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
    let why = |reason: String| {
        format!(
            "cannot create output directory {}: {} {reason}",
            target.display(),
            dir.display()
        )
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

/// A staging directory beside `target`, renamed onto it by
/// [`Staging::commit`]; removed when dropped uncommitted.
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    /// Removed when dropped (tempfile), unless committed.
    dir: tempfile::TempDir,
}

/// `Ok` if `target` may be written: absent, an empty directory, or — with
/// `force` — a previous run's output directory (one holding
/// `summary.json`, a checkpoint, or a `scenario.toml` of a run stopped
/// before its first checkpoint). `--force` never deletes any other directory, and the
/// target must have a name of its own (not `.`, `..` or `/`). The message
/// says why not.
pub fn check_target(target: &Path, force: bool) -> Result<(), String> {
    let shown = target.display();
    if target.file_name().is_none() {
        return Err(format!(
            "output directory {shown} has no name of its own; give --out a new directory"
        ));
    }
    match fs::read_dir(target) {
        Ok(mut entries) => {
            let run = target.join(SUMMARY).is_file()
                || target.join(CHECKPOINT).is_file()
                || never_checkpointed(target);
            if entries.next().is_none() || (force && run) {
                Ok(())
            } else if force {
                Err(format!(
                    "output directory {shown} is not a swirl output (no {SUMMARY}); --force replaces only those"
                ))
            } else if target.join(CHECKPOINT).is_file() {
                Err(format!(
                    "output directory {shown} holds a run (continue it with --resume {shown}, replace it with --force, or --out elsewhere)"
                ))
            } else {
                Err(format!(
                    "output directory {shown} exists and is not empty (use --force to replace it, or --out elsewhere)"
                ))
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => creatable(target),
        Err(_) if target.exists() => Err(format!(
            "output path {shown} exists and is not a readable directory"
        )),
        Err(e) => Err(format!("cannot use output directory {shown}: {e}")),
    }
}

impl Staging {
    /// Creates the staging directory `.<name>.partial-XXXXXX` beside
    /// `target` (and `target`'s parent if needed), a tempfile directory.
    pub fn create(target: &Path) -> io::Result<Self> {
        let name = target
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent)?;
        let dir = tempfile::Builder::new()
            .prefix(&format!(".{name}.partial-"))
            .tempdir_in(&parent)?;
        Ok(Self {
            target: target.to_path_buf(),
            dir,
        })
    }

    /// Path of `file` inside the staging directory.
    pub fn path(&self, file: &str) -> PathBuf {
        self.dir.path().join(file)
    }

    /// Writes `contents` to `file` in the staging directory.
    pub fn write(&self, file: &str, contents: &[u8]) -> io::Result<()> {
        fs::write(self.path(file), contents)
    }

    /// Replaces `target` (absent, empty, or — with `force` — anything)
    /// by the staging directory.
    pub fn commit(self, force: bool) -> io::Result<PathBuf> {
        if self.target.is_dir() {
            if force {
                fs::remove_dir_all(&self.target)?;
            } else {
                fs::remove_dir(&self.target)?;
            }
        }
        fs::rename(self.dir.path(), &self.target)?;
        // Renamed away: nothing is left for the TempDir to remove.
        let _ = self.dir.keep();
        Ok(self.target)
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
        drop(st);
        assert!(!partial.exists());
        assert!(!target.exists());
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
