//! Shard files of a job list, for `swirl reproduce` and `swirl sweep`
//! alike: `--shard K/N` runs the items whose index is `K - 1 mod N` and
//! writes them, with what defines the whole list, to
//! `DIR/shard-K-of-N.json`; `swirl merge DIR...` reads the shard files
//! back and [`combine`]s them.
//!
//! A shard file is one JSON object: the format tag (which command wrote
//! it, so `swirl merge` picks its merge by [`format_in`], not by guessing), an
//! FNV-1a digest of the exact text of its body, and the body: `K/N`, the
//! definition and the results, each result with its run's final kernel
//! state digest. [`read`] refuses, naming the file and the run, any file
//! whose body does not match its digest, whose `K/N` is not
//! `1 <= K <= N`, whose runs are not exactly those of slice `K` (by
//! index), or whose runs disagree with the definition (a seed, a value
//! count, [`Sharded::check`]); [`combine`] refuses shards of another run
//! or another split, a shard given twice, and names the shard files that
//! are missing with the flag that reruns them.
//!
//! - `error`: [`ShardError`].
//! - `file`: the file format, [`write`], [`read`], [`files`], [`format_in`].
//! - `merge`: [`combine`], [`read_all`].

mod error;
mod file;
mod merge;

pub use error::ShardError;
pub use file::{ShardFile, decode, encode, files, format_in, read, write};
pub use merge::{combine, read_all};

use serde::Serialize;
use serde::de::DeserializeOwned;

/// Items in a whole list, at most: a definition asking for more is
/// damaged (a merge holds one result per item in memory).
pub const MAX_ITEMS: usize = 10_000_000;

/// What a sharded command's list is defined by (two shards belong
/// together when their definitions are equal) and what each item leaves.
pub trait Sharded: Clone + PartialEq + Serialize + DeserializeOwned {
    /// One item's result.
    type Result: Clone + Serialize + DeserializeOwned;
    /// Format tag of the shard files.
    const FORMAT: &'static str;
    /// The whole, in messages: `sweep`, `reproduction`.
    const WHOLE: &'static str;
    /// One item, in messages: `run`, `job`.
    const ITEM: &'static str;
    /// What two definitions may differ in, in messages.
    const PARTS: &'static str;
    /// Why a definition or a result is not a valid one (one line).
    type Invalid: std::error::Error;
    /// Items in the whole list, or why the definition is not a valid one
    /// (at most [`MAX_ITEMS`]).
    fn total(&self) -> Result<usize, Self::Invalid>;
    /// The global index of a result.
    fn index(result: &Self::Result) -> usize;
    /// Whether `result` can be item [`Sharded::index`] of this list: its
    /// seed, its value count, its state digest; one line if not.
    fn check(&self, result: &Self::Result) -> Result<(), Self::Invalid>;
}

/// The file name of shard `k` of `n`.
pub(crate) fn name(k: usize, n: usize) -> String {
    format!("shard-{k}-of-{n}.json")
}

/// `--shard` text that is not `K/N` with `1 <= K <= N` (bad input).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("--shard `{0}`: expected K/N with 1 <= K <= N")]
pub struct ShardFlagError(pub String);

/// Parses `--shard K/N` (`1 <= K <= N`).
pub fn parse(s: &str) -> Result<(usize, usize), ShardFlagError> {
    let bad = || ShardFlagError(crate::text::clip(s));
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let k: usize = k.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if k == 0 || k > n {
        return Err(bad());
    }
    Ok((k, n))
}

/// The indices shard `K/N` runs out of `total` (all of them without a
/// shard).
pub fn indices(shard: Option<(usize, usize)>, total: usize) -> Vec<usize> {
    match shard {
        Some((k, n)) if k >= 1 && n >= 1 => (k - 1..total).step_by(n).collect(),
        Some(_) => Vec::new(),
        None => (0..total).collect(),
    }
}

/// Whether `s` is a kernel state digest as the files write it: 16
/// lowercase hexadecimal digits.
pub fn is_state_digest(s: &str) -> bool {
    s.len() == 16
        && s.bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

#[cfg(test)]
mod tests;
