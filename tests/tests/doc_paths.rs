//! CONTRIBUTING.md and docs/architecture.md describe today's tree: every
//! path they name exists.
//!
//! A path is a word in a code span or on a code-block line that holds a
//! `/` or ends in a source or document extension. One that starts at a
//! top-level entry of the repository (`kernel/`, `host/src/lib.rs`,
//! `.ci/run`) must exist from the root; a shorter one (`grid/sort.rs`,
//! `claims/`, `keys.rs`), named inside its section's directory, must be
//! the end of some path in the tree. `NAME`, `K`, `N` and `*` stand for
//! any name: the part before them must exist. Files the tools write
//! (`summary.json`, `jobs.csv`, wasm-pack's `pkg/`) are not in the tree
//! and are not checked.

use std::fs;
use std::path::Path;
use swirl_tests::tree;

/// The documents whose paths are checked, from the root.
const DOCS: [&str; 2] = ["CONTRIBUTING.md", "docs/architecture.md"];

/// Endings that make a word a file name.
const EXTENSIONS: [&str; 11] = [
    ".rs", ".md", ".toml", ".sh", ".py", ".mjs", ".js", ".ts", ".html", ".json", ".csv",
];

/// Written by the tools, not kept in the tree: output files (by their
/// endings and names) and wasm-pack's package directory.
const WRITTEN: [&str; 5] = [".json", ".csv", "pkg/", "report.md", "scenario.toml"];

/// The words of `doc` that name paths: code spans and code-block lines.
fn paths(doc: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut in_block = false;
    for line in doc.lines() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
            continue;
        }
        if in_block {
            words.extend(line.split_whitespace().map(str::to_owned));
        } else {
            for (i, span) in line.split('`').enumerate() {
                if i % 2 == 1 {
                    words.extend(span.split_whitespace().map(str::to_owned));
                }
            }
        }
    }
    words
        .into_iter()
        .map(|w| {
            w.trim_matches(|c: char| matches!(c, ',' | ';' | ':' | '(' | ')' | '"' | '\''))
                .trim_start_matches("./")
                .to_owned()
        })
        .filter(|w| {
            (w.contains('/') || EXTENSIONS.iter().any(|e| w.ends_with(e)))
                && w.chars().any(|c| c.is_ascii_lowercase())
                && w.chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_.-/*".contains(c))
                && !w.starts_with("..")
                && !w.starts_with("target/")
        })
        .collect()
}

/// `true` for a placeholder part of a path: `NAME`, `FILE.toml`, `K`,
/// `seed-*`, `shard-K-of-N.json`.
fn placeholder(part: &str) -> bool {
    let stem = part.split('.').next().unwrap_or("");
    part.contains('*')
        || (!stem.is_empty() && stem.chars().all(|c| c.is_ascii_uppercase()))
        || part
            .split('-')
            .any(|p| p.len() == 1 && p.chars().all(|c| c.is_ascii_uppercase()))
}

/// The part of `path` before its first placeholder (`NAME`, `K`, `N`, `*`).
fn fixed_part(path: &str) -> &str {
    let cut = path
        .split('/')
        .scan(0, |at, part| {
            let start = *at;
            *at += part.len() + 1;
            Some((start, part))
        })
        .find(|(_, part)| placeholder(part))
        .map_or(path.len(), |(start, _)| start);
    &path[..cut]
}

/// Every file and directory of the tree, relative to the root, directories
/// with a trailing `/`.
fn entries(dir: &Path, root: &Path, out: &mut Vec<String>) {
    let Ok(read) = fs::read_dir(dir) else {
        return;
    };
    for entry in read.flatten() {
        let path = entry.path();
        let name = entry.file_name();
        if name == "target" || name == ".git" || name == "node_modules" {
            continue;
        }
        let rel = path.strip_prefix(root).unwrap().display().to_string();
        if path.is_dir() {
            out.push(format!("{rel}/"));
            entries(&path, root, out);
        } else {
            out.push(rel);
        }
    }
}

#[test]
fn every_path_the_docs_name_exists() {
    let root = tree::root();
    let mut all = Vec::new();
    entries(&root, &root, &mut all);
    let top: Vec<String> = fs::read_dir(&root)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let mut missing = Vec::new();
    let mut checked = 0;
    for doc in DOCS {
        let text = fs::read_to_string(root.join(doc)).expect("the document");
        for word in paths(&text) {
            if WRITTEN.iter().any(|w| word.ends_with(w)) {
                continue;
            }
            let fixed = fixed_part(&word);
            if fixed.is_empty() {
                continue;
            }
            let first = fixed.split('/').next().unwrap_or("");
            let found = if top.iter().any(|t| t == first) {
                root.join(fixed).exists()
            } else {
                let want = fixed.trim_end_matches('/');
                all.iter().any(|e| {
                    let e = e.trim_end_matches('/');
                    // A module named by its path (`run/world`) is its file.
                    [want.to_owned(), format!("{want}.rs")]
                        .iter()
                        .any(|w| e == w || e.ends_with(&format!("/{w}")))
                })
            };
            checked += 1;
            if !found {
                missing.push(format!("{doc}: {word}"));
            }
        }
    }
    assert!(checked > 50, "only {checked} paths found in {DOCS:?}");
    assert!(
        missing.is_empty(),
        "paths named in the docs that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn paths_are_read_from_spans_and_blocks() {
    let doc = "see `host/src/lib.rs` and `bash fuzz/run.sh 40`, `--shard K/N`\n\
               ```\nkernel/   the kernel\n```\nnot/a/path outside spans";
    assert_eq!(paths(doc), ["host/src/lib.rs", "fuzz/run.sh", "kernel/"]);
    assert_eq!(fixed_part("fuzz/corpus/NAME/seed-*"), "fuzz/corpus/");
    assert_eq!(fixed_part("ports/wasm/src/*.rs"), "ports/wasm/src/");
    assert_eq!(fixed_part("tests_*.rs"), "");
    assert_eq!(fixed_part("out/shard-K-of-N.json"), "out/");
    assert_eq!(paths("`/` and `K/N` and `w²`"), Vec::<String>::new());
    // Force over mass: a placeholder first part, so nothing is checked.
    assert_eq!(fixed_part("F/m"), "");
    assert_eq!(fixed_part("kernel/src/lib.rs"), "kernel/src/lib.rs");
}
