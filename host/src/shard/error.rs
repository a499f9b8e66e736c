//! [`ShardError`]: why a shard file cannot be written, read or merged;
//! every one names the file, and the run where one run is at fault.

use std::path::PathBuf;

/// A shard problem. Everything except [`ShardError::Write`] is bad input
/// (`swirl merge` exits 2): a file that is not a shard, a damaged one,
/// one of another run or another split, a duplicate or a gap.
#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    /// A directory or file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Read {
        /// The directory or file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// No `shard-*.json` file in the directories given.
    #[error("no shard-K-of-N.json files in {dirs}")]
    NoFiles {
        /// The directories, as given.
        dirs: String,
    },
    /// Not JSON with a format tag.
    #[error("{}: not a shard file ({why})", path.display())]
    NotShard {
        /// The file.
        path: PathBuf,
        /// What is wrong, one line.
        why: String,
    },
    /// A shard of another command, or of another version of this one.
    #[error("{} is a `{found}` file, not a {whole} shard (`{want}`); merge the shards of one command, written by this swirl", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// Its format tag.
        found: String,
        /// The tag expected.
        want: &'static str,
        /// The whole, in words (`sweep`).
        whole: &'static str,
    },
    /// The content digest does not match: the file was changed after it
    /// was written.
    #[error("{}: damaged: its content digest is {computed}, the file says {stored}; rerun this shard", path.display())]
    Digest {
        /// The file.
        path: PathBuf,
        /// The digest it carries.
        stored: String,
        /// The digest of its content.
        computed: String,
    },
    /// The file as a whole is inconsistent (its `K/N`, its definition,
    /// its list of runs).
    #[error("{}: damaged: {why}", path.display())]
    Damaged {
        /// The file.
        path: PathBuf,
        /// What is wrong, one line.
        why: String,
    },
    /// One run (or job) in the file is inconsistent with the definition.
    #[error("{}: damaged: {item} {index}: {why}", path.display())]
    DamagedItem {
        /// The file.
        path: PathBuf,
        /// `run` or `job`.
        item: &'static str,
        /// The run's global index.
        index: usize,
        /// What is wrong, one line.
        why: String,
    },
    /// Shards of two different whole lists.
    #[error("{} is from a different {whole} than {} ({parts} differ)", path.display(), first.display())]
    Foreign {
        /// The odd file.
        path: PathBuf,
        /// The first file read.
        first: PathBuf,
        /// `sweep`, `reproduction`.
        whole: &'static str,
        /// What may differ.
        parts: &'static str,
    },
    /// Shards of two different `--shard K/N` splits.
    #[error("{} is shard {k}/{n}, {} shard {first_k}/{first_n}; merge the shards of one --shard K/N split", path.display(), first.display())]
    Split {
        /// The odd file.
        path: PathBuf,
        /// Its `K/N`.
        k: usize,
        /// Its `N`.
        n: usize,
        /// The first file read.
        first: PathBuf,
        /// Its `K`.
        first_k: usize,
        /// Its `N`.
        first_n: usize,
    },
    /// The same shard given twice.
    #[error("{} and {} are both shard {k}/{n}; merge each shard once", path.display(), other.display())]
    Duplicate {
        /// The second file.
        path: PathBuf,
        /// The first file with that `K`.
        other: PathBuf,
        /// `K`.
        k: usize,
        /// `N`.
        n: usize,
    },
    /// Shards not found.
    #[error("{missing} of {total} {item}s missing: {files} not found (rerun with {flags})")]
    Missing {
        /// Items missing.
        missing: usize,
        /// Items in the whole.
        total: usize,
        /// `run`, `job`.
        item: &'static str,
        /// The missing files' names (the first few).
        files: String,
        /// Their `--shard K/N` flags (the first few).
        flags: String,
    },
    /// The shard could not be encoded or written.
    #[error("cannot write {}: {why}", path.display())]
    Write {
        /// The shard file.
        path: PathBuf,
        /// Why.
        why: String,
    },
}

impl ShardError {
    /// Whether the error is the input's fault (exit 2) rather than the
    /// system's (a write that failed, exit 1).
    pub fn is_bad_input(&self) -> bool {
        !matches!(self, Self::Write { .. })
    }
}
