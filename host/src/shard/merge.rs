//! [`combine`]: checked shard files into the whole list's results.

use super::{ShardError, ShardFile, Sharded, files, name, read};
use std::path::PathBuf;

/// Missing shard files named in a message, at most (then "and N more").
const SHOWN: usize = 5;

/// Reads every shard file in `dirs` ([`read`] checks each) and
/// [`combine`]s them; also returns how many files there were.
pub fn read_all<D: Sharded>(dirs: &[PathBuf]) -> Result<(D, Vec<D::Result>, usize), ShardError> {
    let mut shards = Vec::new();
    for p in files(dirs)? {
        let s = read::<D>(&p)?;
        shards.push((p, s));
    }
    if shards.is_empty() {
        return Err(ShardError::NoFiles {
            dirs: dirs
                .iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(" "),
        });
    }
    let count = shards.len();
    let (def, results) = combine(shards)?;
    Ok((def, results, count))
}

/// Combines shards, each already checked by [`super::decode`], into the
/// definition and every result in index order. Refuses shards of
/// different definitions or of different splits (`N`), a shard given
/// twice, and missing shards, naming the files to rerun and their
/// `--shard` flags.
pub fn combine<D: Sharded>(
    shards: Vec<(PathBuf, ShardFile<D>)>,
) -> Result<(D, Vec<D::Result>), ShardError> {
    let Some((first_path, first)) = shards.first() else {
        return Err(ShardError::NoFiles {
            dirs: String::new(),
        });
    };
    let (first_path, definition, (first_k, n)) =
        (first_path.clone(), first.definition.clone(), first.shard);
    let total = definition.total().map_err(|why| ShardError::Damaged {
        path: first_path.clone(),
        why: why.to_string(),
    })?;
    // The file holding each K seen, sorted by K.
    let mut by_k: std::collections::BTreeMap<usize, (PathBuf, Vec<D::Result>)> =
        std::collections::BTreeMap::new();
    for (path, s) in shards {
        if s.definition != definition {
            return Err(ShardError::Foreign {
                path,
                first: first_path,
                whole: D::WHOLE,
                parts: D::PARTS,
            });
        }
        let (k, sn) = s.shard;
        if sn != n {
            return Err(ShardError::Split {
                path,
                k,
                n: sn,
                first: first_path,
                first_k,
                first_n: n,
            });
        }
        if let Some((other, _)) = by_k.get(&k) {
            return Err(ShardError::Duplicate {
                path,
                other: other.clone(),
                k,
                n,
            });
        }
        by_k.insert(k, (path, s.results));
    }
    // Slices that hold at least one item and have no file.
    let missing_ks: Vec<usize> = (1..=n.min(total))
        .filter(|k| !by_k.contains_key(k))
        .collect();
    if !missing_ks.is_empty() {
        let missing: usize = missing_ks.iter().map(|&k| (total - k) / n + 1).sum();
        let more = missing_ks.len().saturating_sub(SHOWN);
        let tail = if more > 0 {
            format!(" and {more} more")
        } else {
            String::new()
        };
        let shown = &missing_ks[..missing_ks.len().min(SHOWN)];
        let files: Vec<String> = shown.iter().map(|&k| name(k, n)).collect();
        let flags: Vec<String> = shown.iter().map(|&k| format!("--shard {k}/{n}")).collect();
        return Err(ShardError::Missing {
            missing,
            total,
            item: D::ITEM,
            files: files.join(", ") + &tail,
            flags: flags.join(", ") + &tail,
        });
    }
    // Interleave the slices back into index order: index i is item
    // i / n of slice i % n + 1.
    let mut slices: Vec<std::vec::IntoIter<D::Result>> = by_k
        .into_values()
        .map(|(_, results)| results.into_iter())
        .collect();
    let mut all = Vec::with_capacity(total);
    for i in 0..total {
        match slices.get_mut(i % n).and_then(Iterator::next) {
            Some(r) => all.push(r),
            None => {
                return Err(ShardError::Damaged {
                    path: first_path,
                    why: format!("{} {i} not found in any shard", D::ITEM),
                });
            }
        }
    }
    Ok((definition, all))
}
