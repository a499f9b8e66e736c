//! Files that appear whole or not at all: a temporary file beside the
//! target (`.NAME.tmp-PID`), synced, renamed over the target, then the
//! directory synced, so that a crash or a full disk leaves the previous
//! file or the new one, never a part of one. [`sweep_stale`] removes the
//! temporaries a killed process left behind.
//!
//! For every result file: `summary.json`, checkpoints, shard files,
//! `points.*`, `runs.csv`.

use std::fs::{self, File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// What every temporary name holds between the target's name and the pid.
pub(crate) const TMP_MARK: &str = ".tmp-";

/// The directory holding `path` (`.` for a bare file name).
fn parent(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// The temporary file of this process for `path`: `.NAME.tmp-PID` beside it.
pub(crate) fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    path.with_file_name(format!(".{name}{TMP_MARK}{}", std::process::id()))
}

/// Syncs the directory `dir` (a rename or removal in it is then on disk).
pub fn sync_dir(dir: &Path) -> io::Result<()> {
    File::open(dir)?.sync_all()
}

/// Writes `contents` to `path` atomically (temporary file, fsync, rename,
/// fsync of the directory). On any error the temporary file is removed
/// and `path` is as it was.
pub fn write(path: &Path, contents: &[u8]) -> io::Result<()> {
    let tmp = temp_path(path);
    let written = (|| {
        let mut f = OpenOptions::new()
            .write(true)
            .create(true)
            .truncate(true)
            .open(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        drop(f);
        fs::rename(&tmp, path)?;
        sync_dir(parent(path))
    })();
    if written.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    written
}

/// Removes `path` if it exists and syncs its directory.
pub fn remove(path: &Path) -> io::Result<()> {
    match fs::remove_file(path) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
        Ok(()) => sync_dir(parent(path)),
    }
}

/// `true` for a temporary name this module makes (`.NAME.tmp-PID`).
pub(crate) fn is_temporary(name: &str) -> bool {
    name.starts_with('.')
        && name
            .rsplit_once(TMP_MARK)
            .is_some_and(|(_, pid)| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
}

/// Removes what a killed writer of `path` alone left beside it: its
/// temporaries `.NAME.tmp-PID` (any pid but this process's) and a
/// `STEM.partial` of older versions; returns how many. For a file one
/// process at a time writes (a sweep's shard `K` of `N`) in a directory
/// others write too, where [`sweep_stale`] would take their files.
pub(crate) fn sweep_stale_of(path: &Path) -> io::Result<usize> {
    let name = path
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let ours = temp_path(path);
    let prefix = format!(".{name}{TMP_MARK}");
    // Older versions wrote `shard-K-of-N.partial` beside `shard-K-of-N.json`.
    let partial = path
        .with_extension("partial")
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let mut removed = 0;
    for entry in fs::read_dir(parent(path))? {
        let entry = entry?;
        let n = entry.file_name().to_string_lossy().into_owned();
        let stale =
            (n.starts_with(&prefix) && is_temporary(&n) && entry.path() != ours) || n == partial;
        if stale && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    if removed > 0 {
        sync_dir(parent(path))?;
    }
    Ok(removed)
}

/// Removes every temporary file in `dir` (`is_temporary`); returns how
/// many. Only the holder of `dir`'s lock ([`super::lock::DirLock`]) may
/// call it: every writer of `dir` holds that lock, so any temporary left
/// is a dead process's.
pub fn sweep_stale(dir: &Path) -> io::Result<usize> {
    let mut removed = 0;
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        if is_temporary(&entry.file_name().to_string_lossy()) && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    if removed > 0 {
        sync_dir(dir)?;
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_whole_files_and_sweeps_temporaries() {
        let dir = std::env::temp_dir().join(format!("swirl-atomic-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("summary.json");
        write(&target, b"one").unwrap();
        write(&target, b"two").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"two");
        assert!(!temp_path(&target).exists());
        // A dead process's temporaries go; other hidden files stay.
        fs::write(dir.join(".checkpoint.bin.tmp-77"), b"x").unwrap();
        fs::write(dir.join(".notes"), b"x").unwrap();
        assert_eq!(sweep_stale(&dir).unwrap(), 1);
        assert!(dir.join(".notes").exists());
        assert!(is_temporary(".summary.json.tmp-12"));
        assert!(!is_temporary("summary.json.tmp-12"));
        assert!(!is_temporary(".a.tmp-"));
        // One file's leftovers go, another file's temporaries stay.
        fs::write(dir.join(".shard-1-of-2.json.tmp-99"), b"").unwrap();
        fs::write(dir.join("shard-1-of-2.partial"), b"").unwrap();
        fs::write(dir.join(".shard-2-of-2.json.tmp-98"), b"").unwrap();
        assert_eq!(sweep_stale_of(&dir.join("shard-1-of-2.json")).unwrap(), 2);
        assert!(dir.join(".shard-2-of-2.json.tmp-98").exists());
        // A write into a missing directory fails and leaves nothing.
        assert!(write(&dir.join("gone/x"), b"x").is_err());
        remove(&target).unwrap();
        remove(&target).unwrap();
        fs::remove_dir_all(&dir).unwrap();
    }
}
