//! Shards of a sweep: `--shard K/N` runs the runs whose index is
//! `K - 1 mod N` and writes them, with the sweep's definition, to
//! `shard-K-of-N.json`; [`combine`] checks that a set of shard files
//! belongs to one sweep and holds every run exactly once, and names the
//! shards that are missing.

use super::runs::{Definition, RunResult};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Format tag of sweep shard files.
pub const FORMAT: &str = "swirl-sweep-shard/1";

/// A shard's runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardFile {
    /// [`FORMAT`].
    pub format: String,
    /// The sweep.
    pub definition: Definition,
    /// `(K, N)`: shard `K` of `N` (1-based).
    pub shard: (usize, usize),
    /// The shard's runs, by index.
    pub results: Vec<RunResult>,
}

/// The file name of shard `k` of `n` (the one reproduce uses).
pub fn name(k: usize, n: usize) -> String {
    format!("shard-{k}-of-{n}.json")
}

/// The run indices of shard `k` of `n` in a sweep of `runs` runs.
pub fn indices(k: usize, n: usize, runs: usize) -> Vec<usize> {
    (0..runs).filter(|i| i % n == k - 1).collect()
}

/// Parses `K/N` (`1 <= K <= N`).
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

/// Whether `dirs` hold sweep shards (judged by the first shard file's
/// format tag), so that `swirl merge` knows which merge to do.
pub fn holds_sweep(dirs: &[PathBuf]) -> bool {
    #[derive(Deserialize)]
    struct Tag {
        format: String,
    }
    let first = files(dirs).ok().and_then(|f| f.into_iter().next());
    first
        .and_then(|p| std::fs::read_to_string(p).ok())
        .and_then(|t| serde_json::from_str::<Tag>(&t).ok())
        .is_some_and(|t| t.format == FORMAT)
}

/// Reads one shard file.
pub fn read(path: &Path) -> Result<ShardFile, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let s: ShardFile = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a sweep shard file: {e}", path.display()))?;
    if s.format != FORMAT {
        return Err(format!(
            "{}: unknown shard format `{}`",
            path.display(),
            s.format
        ));
    }
    Ok(s)
}

/// Combines shards into the definition and every run in index order.
/// Refuses shards of different sweeps, a run given twice, and missing
/// runs, naming the shards to rerun.
pub fn combine(shards: &[(PathBuf, ShardFile)]) -> Result<(Definition, Vec<RunResult>), String> {
    let (first_path, first) = shards.first().ok_or("no shard files found")?;
    let def = &first.definition;
    let total = def.runs();
    let mut slots: Vec<Option<RunResult>> = vec![None; total];
    let mut seen: Vec<Option<(usize, usize)>> = vec![None; total];
    for (path, s) in shards {
        if s.definition != *def {
            return Err(format!(
                "{} is from a different sweep than {} (scenario, axes or seeds differ)",
                path.display(),
                first_path.display()
            ));
        }
        for r in &s.results {
            let slot = slots
                .get_mut(r.index)
                .ok_or_else(|| format!("{}: run {} out of range", path.display(), r.index))?;
            if let Some((k, n)) = seen[r.index] {
                return Err(format!(
                    "run {} is in shard {k}/{n} and in shard {}/{} ({}); merge each shard once",
                    r.index,
                    s.shard.0,
                    s.shard.1,
                    path.display()
                ));
            }
            seen[r.index] = Some(s.shard);
            *slot = Some(r.clone());
        }
    }
    let missing: Vec<usize> = (0..total).filter(|&i| slots[i].is_none()).collect();
    if !missing.is_empty() {
        let n = first.shard.1;
        let mut ks: Vec<usize> = missing.iter().map(|i| i % n + 1).collect();
        ks.dedup();
        ks.sort_unstable();
        ks.dedup();
        let files: Vec<String> = ks.iter().map(|&k| name(k, n)).collect();
        let flags: Vec<String> = ks.iter().map(|&k| format!("--shard {k}/{n}")).collect();
        return Err(format!(
            "{} of {total} runs missing: {} not found (rerun with {})",
            missing.len(),
            files.join(", "),
            flags.join(", ")
        ));
    }
    Ok((def.clone(), slots.into_iter().flatten().collect()))
}
