//! `swirl merge DIR... [--out DIR]`, and the shard glue of `swirl
//! reproduce --shard K/N` and `swirl sweep --shard K/N` (the shard file
//! format itself is `swirl_host::shard`).

use crate::exit::CliError;
use clap::Args;
use std::path::{Path, PathBuf};
use swirl_host::shard::{self, ShardError, Sharded};
pub use swirl_host::shard::{indices, read_all};

/// `swirl merge` arguments.
#[derive(Args, Debug, Clone)]
pub struct MergeArgs {
    /// Directories holding shard-K-of-N.json files.
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory [default: out/reproduce-merged or
    /// out/sweep-merged].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace a previous output directory.
    #[arg(long)]
    pub force: bool,
}

/// `swirl merge`: a sweep's shards or a reproduction's, by the format
/// tag of the shard files.
pub fn command(args: MergeArgs) -> Result<(), CliError> {
    let sweep = <swirl_host::sweep::runs::Definition as Sharded>::FORMAT;
    let reproduce = <swirl_paper::Reproduction as Sharded>::FORMAT;
    let tag = shard::format_in(&args.dirs)?;
    if tag == sweep {
        crate::sweep::merge(args)
    } else if tag == reproduce {
        crate::reproduce::merge(args)
    } else {
        Err(CliError::bad_input(format!(
            "shard files of format `{}`: swirl merge reads `{sweep}` and `{reproduce}`",
            swirl_host::text::clip(&tag)
        )))
    }
}

impl From<ShardError> for CliError {
    fn from(e: ShardError) -> Self {
        if e.is_bad_input() {
            Self::bad_input(e.to_string())
        } else {
            Self::failure(e.to_string())
        }
    }
}

/// Parses `--shard K/N` (`1 <= K <= N`).
pub fn parse(s: &str) -> Result<(usize, usize), CliError> {
    shard::parse(s).map_err(CliError::bad_input)
}

/// Writes shard `(k, n)` of `definition` into `dir` and prints where,
/// with `done` (e.g. `4 runs in 2.0 s`) and the merge command.
pub fn write<D: Sharded>(
    dir: &Path,
    definition: D,
    (k, n): (usize, usize),
    results: Vec<D::Result>,
    done: &str,
) -> Result<(), CliError> {
    let path = shard::write(dir, definition, (k, n), results)?;
    println!(
        "shard {k}/{n}: {done} -> {} (combine the shards with: swirl merge {})",
        path.display(),
        dir.display()
    );
    Ok(())
}
