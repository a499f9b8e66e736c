//! `swirl merge` of damaged, forged and foreign shard files: every one is
//! refused with exit 2 and one line naming the file (and the run where one
//! run is at fault), nothing is written, nothing panics; the good shards
//! still merge.

mod common;

use common::{scratch, swirl_in};
use serde_json::Value;
use std::path::Path;

/// A small plate, 2 points x 2 seeds of 0.3 periods.
const SCENARIO: &str = "\
N = 12
d = 0.3
m = 0.39
R = 2.0
A = 1.0
w = 7.54
periods = 0.3
seed = 5

[[intruder]]
D = 0.45
M = 0.5
r0 = 1.0

[sweep]
grid = [\"N=8,12\"]
seeds = 2
";

/// The file with its body edited by `edit`; the digest recomputed when
/// `forge`, else kept.
fn rewrite(path: &Path, forge: bool, edit: impl Fn(&mut Value)) {
    let mut f: Value = serde_json::from_slice(&std::fs::read(path).unwrap()).unwrap();
    edit(&mut f["body"]);
    let body = serde_json::to_string(&f["body"]).unwrap();
    let digest = if forge {
        format!(
            "fnv1a64:{:016x}",
            swirl_kernel::snapshot::fnv1a(body.as_bytes())
        )
    } else {
        f["digest"].as_str().unwrap().to_owned()
    };
    let text = format!(
        "{{\"format\":{},\"digest\":\"{digest}\",\"body\":{body}}}\n",
        f["format"]
    );
    std::fs::write(path, text).unwrap();
}

#[test]
fn damaged_forged_and_foreign_shards_are_refused_by_name() {
    let dir = scratch("shards", "faults");
    let file = dir.join("plate.toml");
    std::fs::write(&file, SCENARIO).unwrap();
    let f = file.to_str().unwrap();
    let good = dir.join("good");
    for k in ["1/2", "2/2"] {
        let (code, err) = swirl_in(
            None,
            &[
                "sweep",
                f,
                "--shard",
                k,
                "--quiet",
                "--out",
                good.to_str().unwrap(),
            ],
        );
        assert_eq!(code, 0, "{err}");
    }
    let out = dir.join("out");
    let merge = |d: &Path| {
        swirl_in(
            None,
            &["merge", d.to_str().unwrap(), "--out", out.to_str().unwrap()],
        )
    };
    type Edit = fn(&mut Value);
    let cases: [(&str, bool, Edit, &str); 9] = [
        (
            "value edited",
            false,
            |b| b["results"][0]["values"][0] = 1.5.into(),
            "damaged: its content digest",
        ),
        (
            "K/0",
            true,
            |b| b["shard"] = serde_json::json!([1, 0]),
            "damaged: shard 1/0: needs 1 <= K <= N",
        ),
        (
            "K > N",
            true,
            |b| b["shard"] = serde_json::json!([3, 2]),
            "damaged: shard 3/2",
        ),
        (
            "no values",
            true,
            |b| b["results"][0]["values"] = serde_json::json!([]),
            "damaged: run 0: 0 values for 9 observables",
        ),
        (
            "wrong seed",
            true,
            |b| b["results"][1]["seed"] = 99.into(),
            "damaged: run 2: seed 99 where the sweep gives 5",
        ),
        (
            "index not of K",
            true,
            |b| b["results"][0]["index"] = 1.into(),
            "damaged: run 1: not in shard 1/2",
        ),
        (
            "run dropped",
            true,
            |b| {
                b["results"].as_array_mut().unwrap().pop();
            },
            "damaged: run 2: missing",
        ),
        (
            "no state digest",
            true,
            |b| b["results"][0]["state_digest"] = "".into(),
            "damaged: run 0: state digest",
        ),
        (
            "no seeds",
            true,
            |b| b["definition"]["seeds"] = 0.into(),
            "damaged: its sweep: a sweep needs at least 1 seed",
        ),
    ];
    for (what, forge, edit, want) in cases {
        let d = dir.join("t");
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        for k in 1..=2 {
            let name = format!("shard-{k}-of-2.json");
            std::fs::copy(good.join(&name), d.join(&name)).unwrap();
        }
        rewrite(&d.join("shard-1-of-2.json"), forge, edit);
        let (code, err) = merge(&d);
        assert_eq!(code, 2, "{what}: {err}");
        assert_eq!(err.lines().count(), 1, "{what}: {err}");
        assert!(
            err.contains("shard-1-of-2.json: ") && err.contains(want),
            "{what}: {err}"
        );
        assert!(
            !out.exists(),
            "{what}: a refused merge wrote {}",
            out.display()
        );
    }
    // Bytes that are not a shard at all, and a truncated one.
    let d = dir.join("t");
    let whole = std::fs::read(good.join("shard-1-of-2.json")).unwrap();
    for bytes in [&b"\0\0\0"[..], b"[]", &whole[..whole.len() / 2]] {
        std::fs::write(d.join("shard-1-of-2.json"), bytes).unwrap();
        let (code, err) = merge(&d);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains("shard-1-of-2.json: "), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // A shard of another sweep (3 seeds) beside the good one.
    let other = dir.join("other");
    let (code, err) = swirl_in(
        None,
        &[
            "sweep",
            f,
            "--seeds",
            "3",
            "--shard",
            "2/2",
            "--quiet",
            "--out",
            other.to_str().unwrap(),
        ],
    );
    assert_eq!(code, 0, "{err}");
    std::fs::copy(
        good.join("shard-1-of-2.json"),
        other.join("shard-1-of-2.json"),
    )
    .unwrap();
    let (code, err) = merge(&other);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("from a different sweep"), "{err}");
    // The good shards still merge.
    let (code, err) = merge(&good);
    assert_eq!(code, 0, "{err}");
    assert!(out.join("runs.csv").is_file());
}
