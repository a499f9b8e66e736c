//! The error rule (CONTRIBUTING, "Errors"): errors are typed (`thiserror`
//! enums per layer), and `String` is an error type only at the very top,
//! the `swirl` binary's command dispatch (`host-cli/src/main.rs`). This
//! test fails on any `Result<T, String>` in the code of `host/`, `paper/`
//! or `host-cli/` elsewhere, tests included.
//!
//! Comments and string literals are blanked first; a `Result<...>` counts
//! when its last of two or more type arguments is `String` (one-argument
//! aliases such as `io::Result<String>` carry their own error type).

use std::fs;
use std::path::Path;
use swirl_tests::tree;

/// The directories the rule covers, from the repository root.
const ROOTS: [&str; 3] = ["host", "paper", "host-cli"];

/// The files where `String` may be the error: the top of the binary.
const TOP: [&str; 1] = ["host-cli/src/main.rs"];

/// `text` with comments and the insides of string and character literals
/// replaced by spaces (line breaks kept, so offsets give line numbers).
fn code(text: &str) -> Vec<char> {
    let c: Vec<char> = text.chars().collect();
    let mut out = c.clone();
    let blank = |out: &mut Vec<char>, i: usize| {
        if out[i] != '\n' {
            out[i] = ' ';
        }
    };
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                blank(&mut out, i);
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0usize;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    blank(&mut out, i);
                    i += 1;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    blank(&mut out, i);
                    blank(&mut out, i + 1);
                    i += 1;
                    if depth == 0 {
                        i += 1;
                        break;
                    }
                }
                blank(&mut out, i);
                i += 1;
            }
        } else if c[i] == 'r' && matches!(next, Some('"' | '#')) && (i == 0 || !ident(c[i - 1])) {
            // A raw string: r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                i += 1;
                continue;
            }
            j += 1;
            while j < c.len() {
                if c[j] == '"' && (1..=hashes).all(|h| c.get(j + h) == Some(&'#')) {
                    break;
                }
                blank(&mut out, j);
                j += 1;
            }
            i = j + hashes + 1;
        } else if c[i] == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    blank(&mut out, i);
                    i += 1;
                }
                if i < c.len() {
                    blank(&mut out, i);
                }
                i += 1;
            }
            i += 1;
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '\''), not a lifetime ('a).
            let close = if next == Some('\\') { 3 } else { 2 };
            let end = (i + close..(i + close + 8).min(c.len())).find(|&j| c[j] == '\'');
            match end {
                Some(end) if next == Some('\\') || end == i + 2 => {
                    (i + 1..end).for_each(|j| blank(&mut out, j));
                    i = end + 1;
                }
                _ => i += 1,
            }
        } else {
            i += 1;
        }
    }
    out
}

fn ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The type arguments of the `Result<` whose `<` is at `open`, split at
/// top-level commas (`->` is no bracket).
fn arguments(c: &[char], open: usize) -> Vec<String> {
    let (mut depth, mut args, mut arg) = (0usize, Vec::new(), String::new());
    let mut i = open;
    while i < c.len() {
        let ch = c[i];
        if ch == '-' && c.get(i + 1) == Some(&'>') {
            arg.push_str("->");
            i += 2;
            continue;
        }
        match ch {
            '<' | '(' | '[' => {
                depth += 1;
                if depth > 1 {
                    arg.push(ch);
                }
            }
            '>' | ')' | ']' => {
                depth -= 1;
                if depth == 0 {
                    args.push(arg.trim().to_owned());
                    // A trailing comma leaves an empty last argument.
                    args.retain(|a| !a.is_empty());
                    return args;
                }
                arg.push(ch);
            }
            ',' if depth == 1 => args.push(std::mem::take(&mut arg).trim().to_owned()),
            _ => arg.push(ch),
        }
        i += 1;
    }
    args
}

/// `path:line: Result<...>` for every `Result` with a `String` error.
fn string_errors(path: &Path, text: &str) -> Vec<String> {
    let c = code(text);
    let mut found = Vec::new();
    let word: Vec<char> = "Result<".chars().collect();
    for i in 0..c.len().saturating_sub(word.len()) {
        if c[i..i + word.len()] != word[..] || (i > 0 && ident(c[i - 1])) {
            continue;
        }
        let args = arguments(&c, i + word.len() - 1);
        let last = args
            .last()
            .map(|a| a.split_whitespace().collect::<String>());
        if args.len() >= 2 && matches!(last.as_deref(), Some("String" | "std::string::String")) {
            let line = c[..i].iter().filter(|&&ch| ch == '\n').count() + 1;
            found.push(format!(
                "{}:{line}: Result<{}>",
                path.display(),
                args.join(", ")
            ));
        }
    }
    found
}

#[test]
fn no_string_errors_below_the_top() {
    let root = tree::root();
    let files = tree::sources(&ROOTS);
    assert!(files.len() > 100, "found only {} files", files.len());
    let mut bad = Vec::new();
    for f in &files {
        let rel = f.strip_prefix(&root).unwrap_or(f);
        if TOP.iter().any(|t| Path::new(t) == rel) {
            continue;
        }
        let text = fs::read_to_string(f).unwrap();
        bad.extend(string_errors(rel, &text));
    }
    assert!(
        bad.is_empty(),
        "Result<_, String> below the top level (give the layer a thiserror enum):\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_scan_finds_string_errors_and_nothing_else() {
    let p = Path::new("x.rs");
    let hits = |t: &str| string_errors(p, t).len();
    assert_eq!(hits("fn f() -> Result<u8, String> {}"), 1);
    assert_eq!(
        hits("fn f() -> Result<\n    Vec<(u8, u16)>,\n    String,\n> {}"),
        1
    );
    assert_eq!(hits("fn f(g: impl Fn(u8) -> Result<(), String>) {}"), 1);
    assert_eq!(hits("type F = Result<Box<dyn Fn(u8) -> String>, E>;"), 0);
    assert_eq!(hits("fn f() -> io::Result<String> {}"), 0);
    assert_eq!(hits("fn f() -> Result<String, Error> {}"), 0);
    assert_eq!(hits("fn f() -> PyResult<u8, String> {}"), 0);
    assert_eq!(hits("// fn f() -> Result<u8, String>\n"), 0);
    assert_eq!(hits("let s = \"Result<u8, String>\";"), 0);
    assert_eq!(
        hits("let c = '<'; fn f<'a>() -> Result<&'a str, String> {}"),
        1
    );
}
