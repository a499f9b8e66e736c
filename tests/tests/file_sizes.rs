//! The repository's file-size rule (CONTRIBUTING, "Where a test goes"): no
//! `.rs` file under `kernel/`, `host/`, `paper/`, `host-cli/` or `bench/`
//! has more than [`LIMIT`] non-test lines, and test-only files carry test
//! names.
//!
//! Non-test lines are every line of a file (code, comments and blank lines)
//! outside the items marked `#[cfg(test)]` (from the attribute to the
//! item's closing brace or semicolon). Test-only files are not counted:
//! those in a `tests/` directory, and those named `tests.rs` or
//! `tests_*.rs`. A `#[cfg(test)] mod name;` must name such a file, so that
//! a test never looks like a feature.

use std::fs;
use std::path::Path;
use swirl_tests::tree;

/// Most non-test lines in one file.
const LIMIT: usize = 400;

/// The directories the rule covers, from the repository root.
const ROOTS: [&str; 5] = ["kernel", "host", "paper", "host-cli", "bench"];

/// Non-test lines of a file, and the names of test modules declared as
/// files (`#[cfg(test)] mod name;`).
fn count(text: &str) -> (usize, Vec<String>) {
    let lines = tree::code_lines(text);
    let (items, modules) = tree::test_items(&lines);
    let test_lines: usize = items.iter().map(|r| r.len()).sum();
    (lines.len().saturating_sub(test_lines), modules)
}

#[test]
fn no_file_over_the_limit_and_test_files_have_test_names() {
    let root = tree::root();
    let files = tree::sources(&ROOTS);
    assert!(files.len() > 50, "found only {} files", files.len());
    let mut over = Vec::new();
    let mut misnamed = Vec::new();
    for path in &files {
        let text = fs::read_to_string(path).expect("readable source");
        let (lines, modules) = count(&text);
        let relative = path.strip_prefix(&root).expect("under the root");
        let shown = relative.display().to_string();
        for m in modules
            .iter()
            .filter(|m| *m != "tests" && !m.starts_with("tests_"))
        {
            misnamed.push(format!("{shown}: #[cfg(test)] mod {m};"));
        }
        if !tree::test_only(relative) && lines > LIMIT {
            over.push((lines, shown));
        }
    }
    over.sort_unstable_by(|a, b| b.cmp(a));
    let listed: Vec<String> = over.iter().map(|(n, f)| format!("{n:5} {f}")).collect();
    println!(
        "{} files; over {LIMIT} non-test lines:\n{}",
        files.len(),
        listed.join("\n")
    );
    assert!(
        misnamed.is_empty(),
        "test-only modules named like features: {misnamed:?}"
    );
    assert!(
        over.is_empty(),
        "files over {LIMIT} non-test lines:\n{}",
        listed.join("\n")
    );
}

#[test]
fn counting_skips_test_items_and_literals() {
    let text = "fn a() {\n    let s = \"}\";\n    let c = '{';\n}\n\
                #[cfg(test)]\nmod tests {\n    fn b() { let r = r#\"{\"#; }\n}\n\
                #[cfg(test)]\nmod tests_more;\n// }\nfn z<'a>(x: &'a str) {}\n";
    let (lines, modules) = count(text);
    // 4 lines of `a`, the comment and `z`.
    assert_eq!(lines, 6);
    assert_eq!(modules, ["tests_more"]);
    assert!(tree::test_only(Path::new(
        "kernel/src/world/tests/lazy_grid.rs"
    )));
    assert!(tree::test_only(Path::new("kernel/src/fixed/tests.rs")));
    assert!(!tree::test_only(Path::new("kernel/src/world/step.rs")));
}
