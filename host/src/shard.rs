//! Shards of a job list, for `swirl reproduce` and `swirl sweep` alike:
//! `--shard K/N` runs the items whose index is `K - 1 mod N` and writes
//! them, with what defines the whole list, to `DIR/shard-K-of-N.json`;
//! `swirl merge DIR...` reads the shard files back and [`combine`]s them,
//! refusing shards of another run or another split, an item given twice,
//! and naming the shard files that are missing with the flag that reruns
//! them.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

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
    /// Items in the whole list.
    fn total(&self) -> usize;
    /// The global index of a result.
    fn index(result: &Self::Result) -> usize;
}

/// One shard: the definition, which slice, and its items' results.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct ShardFile<D: Sharded> {
    /// [`Sharded::FORMAT`].
    pub format: String,
    /// What the whole list is.
    pub definition: D,
    /// `(K, N)`: shard `K` of `N` (1-based).
    pub shard: (usize, usize),
    /// The shard's results, in index order.
    pub results: Vec<D::Result>,
}

/// The file name of shard `k` of `n`.
pub fn name(k: usize, n: usize) -> String {
    format!("shard-{k}-of-{n}.json")
}

/// Parses `--shard K/N` (`1 <= K <= N`).
pub fn parse(s: &str) -> Result<(usize, usize), String> {
    let bad = || format!("--shard `{s}`: expected K/N with 1 <= K <= N");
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
        Some((k, n)) => (0..total).filter(|i| i % n == k - 1).collect(),
        None => (0..total).collect(),
    }
}

/// Writes shard `(k, n)` of `definition` into `dir` (through a temporary
/// file beside it, so a shard file is whole or absent); returns its path.
pub fn write<D: Sharded>(
    dir: &Path,
    definition: D,
    (k, n): (usize, usize),
    results: Vec<D::Result>,
) -> Result<PathBuf, String> {
    let file = ShardFile {
        format: D::FORMAT.to_owned(),
        definition,
        shard: (k, n),
        results,
    };
    let text = serde_json::to_string(&file).map_err(|e| format!("cannot encode the shard: {e}"))?;
    let path = dir.join(name(k, n));
    let fail = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
    std::fs::create_dir_all(dir).map_err(fail)?;
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, text).map_err(fail)?;
    std::fs::rename(&tmp, &path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        fail(e)
    })?;
    Ok(path)
}

/// The `shard-*.json` files in `dirs`, sorted per directory.
pub fn files(dirs: &[PathBuf]) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for d in dirs {
        let entries =
            std::fs::read_dir(d).map_err(|e| format!("cannot read {}: {e}", d.display()))?;
        let mut names: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".json"))
            })
            .collect();
        names.sort();
        out.extend(names);
    }
    Ok(out)
}

/// The format tag of the file at `path`, if it is JSON with one.
fn format_of(path: &Path) -> Option<String> {
    #[derive(Deserialize)]
    struct Tag {
        format: String,
    }
    let text = std::fs::read_to_string(path).ok()?;
    serde_json::from_str::<Tag>(&text).ok().map(|t| t.format)
}

/// The format tag of the first shard file in `dirs` (which merge
/// `swirl merge` does follows from it).
pub fn format_in(dirs: &[PathBuf]) -> Result<String, String> {
    let first = files(dirs)?
        .into_iter()
        .next()
        .ok_or("no shard files found")?;
    format_of(&first)
        .ok_or_else(|| format!("{}: not a shard file (no format tag)", first.display()))
}

/// Reads one shard file of `D`'s format.
pub fn read<D: Sharded>(path: &Path) -> Result<ShardFile<D>, String> {
    let shown = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {shown}: {e}"))?;
    match format_of(path) {
        Some(f) if f == D::FORMAT => {}
        Some(f) => {
            return Err(format!(
                "{shown} is a `{f}` file, not a {} shard (`{}`); merge the shards of one command",
                D::WHOLE,
                D::FORMAT
            ));
        }
        None => return Err(format!("{shown}: not a shard file (no format tag)")),
    }
    serde_json::from_str(&text).map_err(|e| format!("{shown}: not a {} shard: {e}", D::WHOLE))
}

/// Reads every shard file in `dirs` and [`combine`]s them; also returns
/// how many files there were.
pub fn read_all<D: Sharded>(dirs: &[PathBuf]) -> Result<(D, Vec<D::Result>, usize), String> {
    let mut shards = Vec::new();
    for p in files(dirs)? {
        let s = read::<D>(&p)?;
        shards.push((p, s));
    }
    let (def, results) = combine(&shards)?;
    Ok((def, results, shards.len()))
}

/// Combines shards into the definition and every result in index order.
/// Refuses shards of different definitions or of different splits (`N`),
/// a result given twice, and missing results, naming the shard files to
/// rerun and their `--shard` flags.
pub fn combine<D: Sharded>(
    shards: &[(PathBuf, ShardFile<D>)],
) -> Result<(D, Vec<D::Result>), String> {
    let (first_path, first) = shards.first().ok_or("no shard files found")?;
    let def = &first.definition;
    let n = first.shard.1;
    let total = def.total();
    let mut slots: Vec<Option<D::Result>> = vec![None; total];
    let mut seen: Vec<Option<(usize, usize)>> = vec![None; total];
    for (path, s) in shards {
        if s.definition != *def {
            return Err(format!(
                "{} is from a different {} than {} ({} differ)",
                path.display(),
                D::WHOLE,
                first_path.display(),
                D::PARTS
            ));
        }
        if s.shard.1 != n {
            return Err(format!(
                "{} is shard {}/{}, {} shard {}/{n}; merge the shards of one --shard K/N split",
                path.display(),
                s.shard.0,
                s.shard.1,
                first_path.display(),
                first.shard.0
            ));
        }
        for r in &s.results {
            let i = D::index(r);
            let slot = slots.get_mut(i).ok_or_else(|| {
                format!(
                    "{}: {} {i} out of range (0..{total})",
                    path.display(),
                    D::ITEM
                )
            })?;
            if let Some((k, n)) = seen[i] {
                return Err(format!(
                    "{} {i} is in shard {k}/{n} and in shard {}/{} ({}); merge each shard once",
                    D::ITEM,
                    s.shard.0,
                    s.shard.1,
                    path.display()
                ));
            }
            seen[i] = Some(s.shard);
            *slot = Some(r.clone());
        }
    }
    let missing: Vec<usize> = (0..total).filter(|&i| slots[i].is_none()).collect();
    if !missing.is_empty() {
        let mut ks: Vec<usize> = missing.iter().map(|i| i % n + 1).collect();
        ks.sort_unstable();
        ks.dedup();
        let files: Vec<String> = ks.iter().map(|&k| name(k, n)).collect();
        let flags: Vec<String> = ks.iter().map(|&k| format!("--shard {k}/{n}")).collect();
        return Err(format!(
            "{} of {total} {}s missing: {} not found (rerun with {})",
            missing.len(),
            D::ITEM,
            files.join(", "),
            flags.join(", ")
        ));
    }
    Ok((def.clone(), slots.into_iter().flatten().collect()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
    struct List(usize);

    impl Sharded for List {
        type Result = (usize, f64);
        const FORMAT: &'static str = "test-shard/1";
        const WHOLE: &'static str = "list";
        const ITEM: &'static str = "item";
        const PARTS: &'static str = "lengths";
        fn total(&self) -> usize {
            self.0
        }
        fn index(r: &(usize, f64)) -> usize {
            r.0
        }
    }

    fn shard(total: usize, k: usize, n: usize) -> (PathBuf, ShardFile<List>) {
        let results = indices(Some((k, n)), total)
            .into_iter()
            .map(|i| (i, i as f64))
            .collect();
        let file = ShardFile {
            format: List::FORMAT.into(),
            definition: List(total),
            shard: (k, n),
            results,
        };
        (PathBuf::from(name(k, n)), file)
    }

    #[test]
    fn shards_partition_the_indices() {
        let all: Vec<usize> = (1..=3)
            .flat_map(|k| indices(Some((k, 3)), 10))
            .collect::<std::collections::BTreeSet<_>>()
            .into_iter()
            .collect();
        assert_eq!(all, indices(None, 10));
        assert_eq!(indices(Some((2, 3)), 10), [1, 4, 7]);
        assert!(parse("0/3").is_err() && parse("4/3").is_err() && parse("2-3").is_err());
        assert_eq!(parse(" 2 / 3").unwrap(), (2, 3));
    }

    #[test]
    fn combine_names_missing_and_foreign_shards() {
        let (def, r) = combine(&[shard(7, 2, 3), shard(7, 1, 3), shard(7, 3, 3)]).unwrap();
        assert_eq!(def, List(7));
        assert_eq!(r.iter().map(|x| x.0).collect::<Vec<_>>(), indices(None, 7));
        let e = combine(&[shard(7, 1, 3)]).unwrap_err();
        assert_eq!(
            e,
            "4 of 7 items missing: shard-2-of-3.json, shard-3-of-3.json not found (rerun with --shard 2/3, --shard 3/3)"
        );
        let e = combine(&[shard(7, 1, 3), shard(8, 2, 3)]).unwrap_err();
        assert!(
            e.contains("different list") && e.contains("lengths differ"),
            "{e}"
        );
        let e = combine(&[shard(7, 1, 3), shard(7, 2, 2)]).unwrap_err();
        assert!(e.contains("one --shard K/N split"), "{e}");
        let e = combine(&[shard(7, 1, 3), shard(7, 1, 3)]).unwrap_err();
        assert!(
            e.starts_with("item 0 is in shard 1/3 and in shard 1/3"),
            "{e}"
        );
    }
}
