use super::*;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A list of `0` items whose result `(i, v)` must have `v = 10 i`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct List(usize);

impl Sharded for List {
    type Result = (usize, f64);
    const FORMAT: &'static str = "test-shard/1";
    const WHOLE: &'static str = "list";
    const ITEM: &'static str = "item";
    const PARTS: &'static str = "lengths";
    type Invalid = Invalid;
    fn total(&self) -> Result<usize, Invalid> {
        if self.0 > MAX_ITEMS {
            return Err(Invalid::Total(self.0));
        }
        Ok(self.0)
    }
    fn index(r: &(usize, f64)) -> usize {
        r.0
    }
    fn check(&self, r: &(usize, f64)) -> Result<(), Invalid> {
        if r.1 == 10.0 * r.0 as f64 {
            Ok(())
        } else {
            Err(Invalid::Value(r.1, r.0))
        }
    }
}

/// Why a [`List`] or its result is not valid.
#[derive(Debug, thiserror::Error)]
enum Invalid {
    #[error("{0} items, more than {MAX_ITEMS}")]
    Total(usize),
    #[error("value {0} is not 10 x {1}")]
    Value(f64, usize),
}

fn file(total: usize, k: usize, n: usize) -> ShardFile<List> {
    let results = indices(Some((k, n)), total)
        .into_iter()
        .map(|i| (i, 10.0 * i as f64))
        .collect();
    ShardFile {
        shard: (k, n),
        definition: List(total),
        results,
    }
}

fn shard(total: usize, k: usize, n: usize) -> (PathBuf, ShardFile<List>) {
    (PathBuf::from(name(k, n)), file(total, k, n))
}

/// The file's text with its body edited by `edit` and the digest kept
/// (a damaged file) or recomputed (`resign`: a forged one).
fn edited(f: &ShardFile<List>, edit: impl Fn(&str) -> String, resign: bool) -> Vec<u8> {
    let text = encode(f).unwrap();
    let (head, body) = text.split_once(",\"body\":").unwrap();
    let body = body.trim_end().strip_suffix('}').unwrap();
    let new = edit(body);
    let head = if resign {
        format!(
            "{{\"format\":\"test-shard/1\",\"digest\":\"fnv1a64:{:016x}\"",
            swirl_kernel::snapshot::fnv1a(new.as_bytes())
        )
    } else {
        head.to_owned()
    };
    format!("{head},\"body\":{new}}}\n").into_bytes()
}

fn decoded(bytes: &[u8]) -> Result<ShardFile<List>, ShardError> {
    decode::<List>(Path::new("s.json"), bytes)
}

#[test]
fn shards_partition_the_indices() {
    let all: std::collections::BTreeSet<usize> =
        (1..=3).flat_map(|k| indices(Some((k, 3)), 10)).collect();
    assert_eq!(all.into_iter().collect::<Vec<_>>(), indices(None, 10));
    assert_eq!(indices(Some((2, 3)), 10), [1, 4, 7]);
    assert_eq!(indices(Some((5, 5)), 3), Vec::<usize>::new());
    assert!(parse("0/3").is_err() && parse("4/3").is_err() && parse("2-3").is_err());
    assert!(parse("1/0").is_err());
    assert_eq!(parse(" 2 / 3").unwrap(), (2, 3));
}

#[test]
fn a_written_shard_reads_back_and_tags_its_format() {
    let dir = tempfile::tempdir().unwrap();
    let f = file(7, 2, 3);
    let path = write(dir.path(), f.definition.clone(), (2, 3), f.results.clone()).unwrap();
    assert_eq!(read::<List>(&path).unwrap(), f);
    assert_eq!(format_in(&[dir.path().to_owned()]).unwrap(), "test-shard/1");
    // Nothing but the shard is left in the directory.
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn damage_is_refused_naming_the_file_and_the_item() {
    let f = file(7, 1, 3);
    // Every single-byte change of the body is seen.
    let good = encode(&f).unwrap().into_bytes();
    let start = good.windows(7).position(|w| w == b"\"body\":").unwrap() + 7;
    for at in start..good.len() - 2 {
        let mut bad = good.clone();
        bad[at] ^= 0x01;
        assert!(decoded(&bad).is_err(), "flip at {at} accepted");
    }
    let e = decoded(&edited(&f, |b| b.replace("30.0", "31.0"), false)).unwrap_err();
    assert!(matches!(e, ShardError::Digest { .. }), "{e}");
    assert!(e.to_string().starts_with("s.json: damaged"), "{e}");
    // Forged files (digest recomputed) are still checked item by item.
    let cases: [(&str, &str, &str); 7] = [
        ("[1,3]", "[1,0]", "shard 1/0: needs 1 <= K <= N"),
        ("[1,3]", "[4,3]", "shard 4/3: needs 1 <= K <= N"),
        ("[3,30.0]", "[3,31.0]", "item 3: value 31 is not 10 x 3"),
        (
            "[3,30.0],",
            "",
            "item 6: not in shard 1/3 at this place (expected item 3)",
        ),
        ("[[0,0.0],[3,30.0],[6,60.0]]", "[]", "item 0: missing"),
        (
            "[6,60.0]",
            "[6,60.0],[9,90.0]",
            "item 9: one more than the 3 of shard 1/3",
        ),
        (
            "[3,30.0]",
            "[30,300.0]",
            "item 30: out of range (0..7; expected 3)",
        ),
    ];
    for (from, to, want) in cases {
        let bytes = edited(&f, |b| b.replacen(from, to, 1), true);
        let e = decoded(&bytes).unwrap_err();
        assert!(e.to_string().contains(want), "{from} -> {to}: {e}");
        assert!(e.is_bad_input());
    }
    let e = decoded(&edited(
        &f,
        |b| b.replace("\"definition\":7", "\"definition\":20000000"),
        true,
    ))
    .unwrap_err();
    assert!(e.to_string().contains("more than 10000000"), "{e}");
}

#[test]
fn not_a_shard_and_another_format_are_named() {
    for bytes in [&b""[..], b"{", b"[1,2]", b"{\"format\":3}", b"\xff\xfe"] {
        let e = decoded(bytes).unwrap_err();
        assert!(matches!(e, ShardError::NotShard { .. }), "{e}");
    }
    let e = decoded(b"{\"format\":\"swirl-sweep-shard/1\",\"definition\":{}}").unwrap_err();
    assert!(
        e.to_string()
            .contains("a `swirl-sweep-shard/1` file, not a list shard"),
        "{e}"
    );
    let e = decoded(b"{\"format\":\"test-shard/1\",\"body\":{}}").unwrap_err();
    assert!(matches!(e, ShardError::Damaged { .. }), "{e}");
}

#[test]
fn combine_names_missing_foreign_and_doubled_shards() {
    let (def, r) = combine(vec![shard(7, 2, 3), shard(7, 1, 3), shard(7, 3, 3)]).unwrap();
    assert_eq!(def, List(7));
    assert_eq!(r.iter().map(|x| x.0).collect::<Vec<_>>(), indices(None, 7));
    // More shards than items: the empty ones may be absent.
    let (_, r) = combine(vec![shard(2, 1, 4), shard(2, 2, 4)]).unwrap();
    assert_eq!(r.len(), 2);
    let e = combine(vec![shard(7, 1, 3)]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "4 of 7 items missing: shard-2-of-3.json, shard-3-of-3.json not found (rerun with --shard 2/3, --shard 3/3)"
    );
    let e = combine(vec![shard(100, 1, 50)]).unwrap_err().to_string();
    assert!(
        e.contains("shard-6-of-50.json and 44 more not found"),
        "{e}"
    );
    let e = combine(vec![shard(7, 1, 3), shard(8, 2, 3)]).unwrap_err();
    assert!(matches!(e, ShardError::Foreign { .. }), "{e}");
    assert!(e.to_string().contains("lengths differ"), "{e}");
    let e = combine(vec![shard(7, 1, 3), shard(7, 2, 2)]).unwrap_err();
    assert!(e.to_string().contains("one --shard K/N split"), "{e}");
    let e = combine(vec![shard(7, 1, 3), shard(7, 1, 3)]).unwrap_err();
    assert!(e.to_string().contains("are both shard 1/3"), "{e}");
}

#[test]
fn state_digests_are_sixteen_hex_digits() {
    assert!(is_state_digest("0123456789abcdef"));
    for bad in [
        "",
        "0123456789abcde",
        "0123456789ABCDEF",
        "0123456789abcdeg",
    ] {
        assert!(!is_state_digest(bad), "{bad}");
    }
}
