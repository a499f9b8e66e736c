//! The repository's own files, for the tests that check rules over the
//! tree (file sizes, error types, the paths the docs name, the module
//! order): the files, and their code without comments, literals and tests.

use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The repository root (the parent of this crate's directory).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace root")
        .to_path_buf()
}

/// Every `.rs` file under each of `dirs` (relative to [`root`]), build
/// outputs (`target/`) left out; full paths, in directory order.
pub fn sources(dirs: &[&str]) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in dirs {
        walk(&root().join(dir), &mut out);
    }
    out
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "target") {
                walk(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `true` for a test-only file: in a `tests` directory, or named `tests.rs`
/// or `tests_*.rs`.
pub fn test_only(path: &Path) -> bool {
    let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("");
    stem == "tests"
        || stem.starts_with("tests_")
        || path.components().any(|c| c.as_os_str() == "tests")
}

/// The file's lines with string and character literals and comments
/// blanked out, so that only code braces and semicolons remain.
pub fn code_lines(text: &str) -> Vec<String> {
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

/// The test items of a file's [`code_lines`]: the line ranges of the
/// items marked `#[cfg(test)]` (from the attribute to the item's closing
/// brace or semicolon; the whole file under `#![cfg(test)]`), and the names
/// of the test modules declared as files (`#[cfg(test)] mod name;`).
pub fn test_items(lines: &[String]) -> (Vec<Range<usize>>, Vec<String>) {
    if lines
        .iter()
        .any(|l| l.trim_start().starts_with("#![cfg(test)]"))
    {
        let whole = 0..lines.len();
        return (Vec::from([whole]), Vec::new());
    }
    let (mut items, mut modules, mut i) = (Vec::new(), Vec::new(), 0);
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
        items.push(start..i);
    }
    (items, modules)
}
