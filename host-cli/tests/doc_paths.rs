//! CONTRIBUTING.md and docs/architecture.md describe today's tree: every
//! repository path they name exists.
//!
//! A path is a token (between backticks, in a code block or a table) that
//! starts with a top-level entry of the repository (`host/src/lib.rs`,
//! `docs/img`): it must exist as written. A file or folder named relative
//! to a crate (`world/step.rs`, `fit/mod.rs`, `claims/`) must be the end of
//! some path in the repository.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The documents checked.
const DOCS: [&str; 2] = ["CONTRIBUTING.md", "docs/architecture.md"];

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Every file and folder under `root` (relative, `/`-separated), without
/// build output and version control.
fn tree(root: &Path) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            if matches!(name.as_str(), ".git" | "target" | "node_modules") {
                continue;
            }
            let rel = p
                .strip_prefix(root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            if p.is_dir() {
                stack.push(p);
                out.insert(format!("{rel}/"));
            } else {
                out.insert(rel);
            }
        }
    }
    out
}

/// The path-like tokens of `text`: runs of path characters that contain a
/// `/` or end in `.rs`, without placeholders (`fuzz/fuzz_targets/NAME.rs`,
/// `paper/src/figN.rs`).
fn tokens(text: &str) -> BTreeSet<String> {
    let path_char = |c: char| c.is_ascii_alphanumeric() || "_-./".contains(c);
    text.split(|c: char| !path_char(c))
        .map(|t| t.trim_start_matches("./").trim_end_matches('.'))
        .filter(|t| t.contains('/') || t.ends_with(".rs"))
        .filter(|t| !t.starts_with('/') && !t.contains("//") && t.len() > 3)
        .filter(|t| !t.contains("NAME") && !t.ends_with("N.rs"))
        .map(str::to_owned)
        .collect()
}

#[test]
fn every_path_the_layout_docs_name_exists() {
    let root = repo();
    let all = tree(&root);
    let top: BTreeSet<String> = all
        .iter()
        .filter_map(|p| p.split('/').next().map(str::to_owned))
        .collect();
    let mut missing = Vec::new();
    for doc in DOCS {
        let text = std::fs::read_to_string(root.join(doc)).unwrap();
        for t in tokens(&text) {
            let first = t.split('/').next().unwrap();
            let found = if top.contains(first) {
                all.contains(&t) || all.contains(&format!("{}/", t.trim_end_matches('/')))
            } else if t.ends_with(".rs") || t.ends_with('/') {
                all.iter().any(|p| p == &t || p.ends_with(&format!("/{t}")))
            } else {
                // Output paths (`out/fig1/timeseries.csv`), units (`cm/s`)
                // and the like: not repository paths.
                true
            };
            if !found {
                missing.push(format!("{doc}: {t}"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "named but not in the tree:\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_check_catches_a_stale_name() {
    let all = tree(&repo());
    for stale in ["reproduce/fit.rs", "fig45.rs"] {
        assert!(
            !all.iter().any(|p| p.ends_with(&format!("/{stale}"))),
            "{stale} exists; pick another stale name for this test"
        );
        assert!(tokens(&format!("see `{stale}`.")).contains(stale));
    }
}
