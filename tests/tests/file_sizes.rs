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

/// `true` for a test-only file: in a `tests` directory, or named `tests.rs`
/// or `tests_*.rs`.
fn test_only(path: &Path) -> bool {
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    stem == "tests"
        || stem.starts_with("tests_")
        || path.components().any(|c| c.as_os_str() == "tests")
}

/// The file's lines with string and character literals and comments
/// blanked out, so that only code braces and semicolons remain.
fn code_lines(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let (mut i, mut block_depth) = (0, 0usize);
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    while i < chars.len() {
        let c = chars[i];
        let next = chars.get(i + 1).copied();
        if block_depth > 0 {
            if c == '*' && next == Some('/') {
                block_depth -= 1;
                i += 2;
            } else if c == '/' && next == Some('*') {
                block_depth += 1;
                i += 2;
            } else {
                out.push(if c == '\n' { '\n' } else { ' ' });
                i += 1;
            }
            continue;
        }
        match c {
            '/' if next == Some('/') => {
                while i < chars.len() && chars[i] != '\n' {
                    i += 1;
                }
            }
            '/' if next == Some('*') => {
                block_depth = 1;
                i += 2;
            }
            'r' if (i == 0 || !ident(chars[i - 1]))
                && matches!(next, Some('"') | Some('#'))
                && chars[i + 1..]
                    .iter()
                    .find(|&&c| c != '#')
                    .is_some_and(|&c| c == '"') =>
            {
                let hashes = chars[i + 1..].iter().take_while(|&&c| c == '#').count();
                i += 2 + hashes;
                while i < chars.len() {
                    if chars[i] == '"' && chars[i + 1..].iter().take(hashes).all(|&c| c == '#') {
                        let enough = chars.len() - (i + 1) >= hashes;
                        if enough {
                            i += 1 + hashes;
                            break;
                        }
                    }
                    out.push(if chars[i] == '\n' { '\n' } else { ' ' });
                    i += 1;
                }
                out.push('"');
            }
            '"' => {
                i += 1;
                while i < chars.len() && chars[i] != '"' {
                    if chars[i] == '\\' {
                        i += 1;
                    }
                    if chars.get(i) == Some(&'\n') {
                        out.push('\n');
                    }
                    i += 1;
                }
                i += 1;
                out.push('"');
            }
            '\'' if next == Some('\\') => {
                i += 2;
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
                out.push('\'');
            }
            '\'' if chars.get(i + 2) == Some(&'\'') => {
                i += 3;
                out.push('\'');
            }
            _ => {
                out.push(c);
                i += 1;
            }
        }
    }
    out.lines().map(str::to_owned).collect()
}

/// `true` for an attribute that compiles its item only in tests.
fn test_attribute(line: &str) -> bool {
    let l: String = line.chars().filter(|c| !c.is_whitespace()).collect();
    l.starts_with("#[cfg(test)]") || l.starts_with("#[cfg(all(test,")
}

/// Non-test lines of a file, and the names of test modules declared as
/// files (`#[cfg(test)] mod name;`).
fn count(text: &str) -> (usize, Vec<String>) {
    let lines = code_lines(text);
    if lines
        .iter()
        .any(|l| l.trim_start().starts_with("#![cfg(test)]"))
    {
        return (0, Vec::new());
    }
    let (mut test_lines, mut modules, mut i) = (0, Vec::new(), 0);
    while i < lines.len() {
        if !test_attribute(&lines[i]) {
            i += 1;
            continue;
        }
        let start = i;
        i += 1;
        // Further attributes of the same item.
        while i < lines.len() && lines[i].trim_start().starts_with("#[") {
            i += 1;
        }
        let mut depth = 0i64;
        let mut opened = false;
        while i < lines.len() {
            let line = &lines[i];
            let item = line.trim_start();
            if !opened
                && depth == 0
                && let Some(name) = item.strip_prefix("mod ").or(item.strip_prefix("pub mod "))
                && let Some(name) = name.trim_end().strip_suffix(';')
            {
                modules.push(name.trim().to_owned());
            }
            let mut ended = false;
            for c in line.chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    ';' if !opened && depth == 0 => ended = true,
                    _ => {}
                }
                if ended || (opened && depth == 0) {
                    break;
                }
            }
            i += 1;
            if ended || (opened && depth == 0) {
                break;
            }
        }
        test_lines += i - start;
    }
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
        if !test_only(relative) && lines > LIMIT {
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
    assert!(test_only(Path::new("kernel/src/world/tests/lazy_grid.rs")));
    assert!(test_only(Path::new("kernel/src/fixed/tests.rs")));
    assert!(!test_only(Path::new("kernel/src/world/step.rs")));
}
