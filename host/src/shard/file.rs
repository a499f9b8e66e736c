//! The shard file: `{"format": TAG, "digest": "fnv1a64:HEX", "body":
//! {"shard": [K, N], "definition": ..., "results": [...]}}`, the digest
//! taken over the exact bytes of the body as written (any edit, a value,
//! a seed, a dropped run, even reformatting, shows), and its checks on
//! reading.

use super::{ShardError, Sharded, name};
use serde::{Deserialize, Serialize};
use serde_json::value::RawValue;
use std::path::{Path, PathBuf};
use swirl_kernel::snapshot::fnv1a;

/// One shard: which slice of which whole list, and its items' results.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct ShardFile<D: Sharded> {
    /// `(K, N)`: shard `K` of `N` (1-based).
    pub shard: (usize, usize),
    /// What the whole list is.
    pub definition: D,
    /// The shard's results, in index order.
    pub results: Vec<D::Result>,
}

/// The parts of the file around its body (the format tag is read first,
/// as [`Tag`]).
#[derive(Deserialize)]
struct Envelope<'a> {
    digest: String,
    #[serde(borrow)]
    body: &'a RawValue,
}

/// Just the format tag.
#[derive(Deserialize)]
struct Tag {
    format: String,
}

/// The digest of a body's text.
fn digest(body: &str) -> String {
    format!("fnv1a64:{:016x}", fnv1a(body.as_bytes()))
}

/// The file's text.
pub fn encode<D: Sharded>(file: &ShardFile<D>) -> Result<String, serde_json::Error> {
    let body = serde_json::to_string(file)?;
    let format = serde_json::to_string(D::FORMAT)?;
    Ok(format!(
        "{{\"format\":{format},\"digest\":\"{}\",\"body\":{body}}}\n",
        digest(&body)
    ))
}

/// Writes shard `(k, n)` of `definition` into `dir` atomically
/// ([`crate::run::atomic::write`]): the file is whole or absent; a killed
/// earlier writer's temporary of it is removed first. Returns its path.
pub fn write<D: Sharded>(
    dir: &Path,
    definition: D,
    (k, n): (usize, usize),
    results: Vec<D::Result>,
) -> Result<PathBuf, ShardError> {
    let path = dir.join(name(k, n));
    let fail = |why: String| ShardError::Write {
        path: path.clone(),
        why,
    };
    let file = ShardFile {
        shard: (k, n),
        definition,
        results,
    };
    let text = encode(&file).map_err(|e| fail(format!("cannot encode the shard: {e}")))?;
    std::fs::create_dir_all(dir).map_err(|e| fail(e.to_string()))?;
    // A killed writer of this shard left its temporary (or, before, a
    // `.partial`); the other shards' writers may be running beside it.
    crate::run::atomic::sweep_stale_of(&path).map_err(|e| fail(e.to_string()))?;
    crate::run::atomic::write(&path, text.as_bytes()).map_err(|e| fail(e.to_string()))?;
    Ok(path)
}

/// The `shard-*.json` files in `dirs`, sorted per directory.
pub fn files(dirs: &[PathBuf]) -> Result<Vec<PathBuf>, ShardError> {
    let mut out = Vec::new();
    for d in dirs {
        let entries = std::fs::read_dir(d).map_err(|source| ShardError::Read {
            path: d.clone(),
            source,
        })?;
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

/// The format tag of the first shard file in `dirs`: which command's
/// merge to run.
pub fn format_in(dirs: &[PathBuf]) -> Result<String, ShardError> {
    let first = files(dirs)?
        .into_iter()
        .next()
        .ok_or_else(|| ShardError::NoFiles {
            dirs: dirs
                .iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(" "),
        })?;
    let bytes = std::fs::read(&first).map_err(|source| ShardError::Read {
        path: first.clone(),
        source,
    })?;
    tag_of(&first, &bytes)
}

fn tag_of(path: &Path, bytes: &[u8]) -> Result<String, ShardError> {
    serde_json::from_slice::<Tag>(bytes)
        .map(|t| t.format)
        .map_err(|e| ShardError::NotShard {
            path: path.to_owned(),
            why: e.to_string(),
        })
}

/// Reads one shard file of `D`'s format and checks it ([`decode`]).
pub fn read<D: Sharded>(path: &Path) -> Result<ShardFile<D>, ShardError> {
    let bytes = std::fs::read(path).map_err(|source| ShardError::Read {
        path: path.to_owned(),
        source,
    })?;
    decode(path, &bytes)
}

/// A shard file's bytes (named `path` in errors), checked: the format
/// tag, the digest, `1 <= K <= N`, the definition, and that the results
/// are exactly the indices of slice `K` in order, each passing
/// [`Sharded::check`].
pub fn decode<D: Sharded>(path: &Path, bytes: &[u8]) -> Result<ShardFile<D>, ShardError> {
    let damaged = |why: String| ShardError::Damaged {
        path: path.to_owned(),
        why,
    };
    let found = tag_of(path, bytes)?;
    if found != D::FORMAT {
        return Err(ShardError::Format {
            path: path.to_owned(),
            found: crate::text::clip(&found),
            want: D::FORMAT,
            whole: D::WHOLE,
        });
    }
    let envelope: Envelope = serde_json::from_slice(bytes).map_err(|e| damaged(e.to_string()))?;
    let body = envelope.body.get();
    let computed = digest(body);
    if envelope.digest != computed {
        return Err(ShardError::Digest {
            path: path.to_owned(),
            stored: crate::text::clip(&envelope.digest),
            computed,
        });
    }
    let file: ShardFile<D> = serde_json::from_str(body).map_err(|e| damaged(e.to_string()))?;
    let (k, n) = file.shard;
    if k < 1 || k > n {
        return Err(damaged(format!("shard {k}/{n}: needs 1 <= K <= N")));
    }
    let total = file
        .definition
        .total()
        .map_err(|e| damaged(format!("its {}: {e}", D::WHOLE)))?;
    // Slice K holds indices K - 1, K - 1 + N, ... below `total`.
    let count = if total >= k { (total - k) / n + 1 } else { 0 };
    let expected = |j: usize| (j < count).then(|| k - 1 + j * n);
    let item = |index: usize, why: String| ShardError::DamagedItem {
        path: path.to_owned(),
        item: D::ITEM,
        index,
        why,
    };
    for (j, r) in file.results.iter().enumerate() {
        let i = D::index(r);
        match expected(j) {
            Some(want) if want == i => {}
            Some(want) if i >= total => {
                return Err(item(
                    i,
                    format!("out of range (0..{total}; expected {want})"),
                ));
            }
            Some(want) => {
                return Err(item(
                    i,
                    format!(
                        "not in shard {k}/{n} at this place (expected {} {want})",
                        D::ITEM
                    ),
                ));
            }
            None => {
                return Err(item(
                    i,
                    format!("one more than the {count} of shard {k}/{n}"),
                ));
            }
        }
        file.definition
            .check(r)
            .map_err(|why| item(i, why.to_string()))?;
    }
    if let Some(want) = expected(file.results.len()) {
        return Err(item(
            want,
            format!(
                "missing (the file holds {} of the {count} {}s of shard {k}/{n})",
                file.results.len(),
                D::ITEM
            ),
        ));
    }
    Ok(file)
}
