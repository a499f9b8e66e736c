//! Reading a scenario file, refused before parsing when it is larger than
//! [`MAX_FILE_BYTES`] (a scenario is a few hundred bytes; the largest world
//! has 65 535 beads), so that no input can make the parser take gigabytes.

use std::fs::File;
use std::io::{self, Read};
use std::path::{Path, PathBuf};

/// The largest scenario file read, in bytes (1 MiB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// A scenario file that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// Larger than [`MAX_FILE_BYTES`].
    #[error("scenario {} is larger than {} KiB; a scenario file is a few hundred bytes", path.display(), MAX_FILE_BYTES / 1024)]
    TooLarge {
        /// The file.
        path: PathBuf,
    },
    /// Not readable, or not UTF-8.
    #[error("cannot read scenario {}: {source}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: io::Error,
    },
}

/// The text of the scenario file `path`, at most [`MAX_FILE_BYTES`] read
/// (a pipe or device included).
pub fn read_file(path: &Path) -> Result<String, FileError> {
    let read = |source| FileError::Read {
        path: path.to_path_buf(),
        source,
    };
    let file = File::open(path).map_err(read)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(FileError::TooLarge {
            path: path.to_path_buf(),
        });
    }
    String::from_utf8(bytes).map_err(|e| read(io::Error::new(io::ErrorKind::InvalidData, e)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_large_file_is_refused_unread() {
        let dir = std::env::temp_dir().join(format!("swirl-scenario-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let big = dir.join("big.toml");
        std::fs::write(&big, vec![b'#'; MAX_FILE_BYTES as usize + 1]).unwrap();
        assert!(matches!(read_file(&big), Err(FileError::TooLarge { .. })));
        std::fs::write(&big, "N = 3\n").unwrap();
        assert_eq!(read_file(&big).unwrap(), "N = 3\n");
        assert!(read_file(&dir.join("absent.toml")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
