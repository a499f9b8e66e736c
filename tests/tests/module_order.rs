//! The module order `host/src/lib.rs` states, checked against what the
//! code uses: it lists the host's top-level modules in an order in which,
//! outside its tests, each uses only those above it.
//!
//! A module's uses are the `crate::` paths in its files (`use crate::x`,
//! `use crate::{x, y::z}`, `crate::x::f()`, `$crate::x` in macros), with
//! comments, literals and test items left out ([`tree::code_lines`],
//! [`tree::test_items`]) and test-only files skipped. A path to a name the
//! crate root re-exports (`crate::World`) counts as a use of the module
//! that defines it (`pub use world::World`).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;
use swirl_tests::tree;

/// The code of a file without comments, literals and test items.
fn code(text: &str) -> String {
    let mut lines = tree::code_lines(text);
    let (items, _) = tree::test_items(&lines);
    for r in items {
        for l in &mut lines[r] {
            l.clear();
        }
    }
    lines.join("\n")
}

fn ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The first path segment of every `crate::` path in `code`, a group
/// `crate::{a, b::c}` giving each of its members' (`a`, `b`).
fn crate_paths(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(k) = rest.find("crate::") {
        let before = rest[..k].chars().next_back();
        let after = &rest[k + "crate::".len()..];
        rest = after;
        if before.is_some_and(ident) {
            continue;
        }
        if let Some(group) = after.strip_prefix('{') {
            // The group's top-level members, up to its closing brace.
            let (mut depth, mut members) = (0usize, vec![String::new()]);
            for c in group.chars() {
                match c {
                    '}' if depth == 0 => break,
                    ',' if depth == 0 => members.push(String::new()),
                    _ => {
                        depth = match c {
                            '{' => depth + 1,
                            '}' => depth - 1,
                            _ => depth,
                        };
                        members.last_mut().expect("one member").push(c);
                    }
                }
            }
            for m in members {
                out.insert(m.trim_start().chars().take_while(|&c| ident(c)).collect());
            }
        } else {
            out.insert(after.chars().take_while(|&c| ident(c)).collect());
        }
    }
    out.remove("");
    out.remove("self");
    out
}

/// A crate's top-level modules (`mod x;` in its root) and the names its
/// root re-exports, each with the module it comes from.
struct Root {
    modules: BTreeSet<String>,
    reexports: BTreeMap<String, String>,
}

fn root_of(lib: &str) -> Root {
    let code = code(lib);
    let mut modules = BTreeSet::new();
    let mut reexports = BTreeMap::new();
    for statement in code.split(';') {
        let s = statement.split_whitespace().collect::<Vec<_>>().join(" ");
        let s = s.rsplit(']').next().unwrap_or("").trim();
        let s = s
            .strip_prefix("pub(crate) ")
            .or(s.strip_prefix("pub "))
            .unwrap_or(s);
        if let Some(name) = s.strip_prefix("mod ") {
            modules.insert(name.trim().to_owned());
        } else if let Some(path) = s.strip_prefix("use ") {
            let path = path.strip_prefix("self::").unwrap_or(path);
            let Some((module, names)) = path.split_once("::") else {
                continue;
            };
            let names = names.trim_start_matches('{').trim_end_matches('}');
            for name in names.split(',') {
                let name = name.trim().rsplit("::").next().unwrap_or("").trim();
                reexports.insert(name.to_owned(), module.to_owned());
            }
        }
    }
    Root { modules, reexports }
}

/// Each top-level module's uses of the crate's other top-level modules,
/// from the files of the crate at `src` (relative to the repository root).
fn uses(src: &str, root: &Root) -> BTreeMap<String, BTreeSet<String>> {
    let base = tree::root();
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for path in tree::sources(&[src]) {
        let relative = path.strip_prefix(&base).expect("under the root");
        let inside = relative.strip_prefix(src).expect("under src");
        let Some(first) = inside.components().next() else {
            continue;
        };
        let module = Path::new(first.as_os_str())
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_owned();
        if !root.modules.contains(&module) || tree::test_only(relative) {
            continue;
        }
        let text = fs::read_to_string(&path).expect("readable source");
        let used = out.entry(module.clone()).or_default();
        for name in crate_paths(&code(&text)) {
            let target = root.reexports.get(&name).cloned().unwrap_or(name);
            if target != module {
                used.insert(target);
            }
        }
    }
    out
}

/// The uses against a stated order: `rank[m]` of each module, a module
/// using only modules of a lower rank. Returns one line per broken or
/// unknown use.
fn broken(
    uses: &BTreeMap<String, BTreeSet<String>>,
    rank: &BTreeMap<String, usize>,
) -> Vec<String> {
    let mut out = Vec::new();
    for (module, used) in uses {
        let Some(&own) = rank.get(module) else {
            out.push(format!("{module}: not in the stated order"));
            continue;
        };
        for u in used {
            match rank.get(u) {
                None => out.push(format!("{module} uses crate::{u}, not a listed module")),
                Some(&r) if r >= own => {
                    out.push(format!("{module} uses {u}, which is not below it"))
                }
                Some(_) => {}
            }
        }
    }
    out
}

/// The host's module list in `lib.rs`: the first name in backticks on each
/// `//! - ` line after "The top-level modules".
fn host_order(lib: &str) -> Vec<String> {
    lib.lines()
        .skip_while(|l| !l.contains("The top-level modules"))
        .filter_map(|l| l.strip_prefix("//! - "))
        .filter_map(|l| l.split('`').nth(1))
        .map(str::to_owned)
        .collect()
}

#[test]
fn the_host_modules_use_only_those_above_them() {
    let lib = fs::read_to_string(tree::root().join("host/src/lib.rs")).expect("lib.rs");
    let order = host_order(&lib);
    let root = root_of(&lib);
    let listed: BTreeSet<String> = order.iter().cloned().collect();
    assert_eq!(
        listed, root.modules,
        "lib.rs's list and its `mod` lines differ"
    );
    let rank = order
        .iter()
        .enumerate()
        .map(|(i, m)| (m.clone(), i))
        .collect();
    let uses = uses("host/src", &root);
    assert!(
        uses.len() >= 10,
        "found the files of {} modules",
        uses.len()
    );
    let bad = broken(&uses, &rank);
    assert!(
        bad.is_empty(),
        "host/src/lib.rs's order:\n{}",
        bad.join("\n")
    );
}

#[test]
fn paths_and_orders_are_read_as_written() {
    let text = "use crate::a::b;\nuse crate::{c, d::{e, f}, self};\n\
                // crate::commented\nlet s = \"crate::quoted\";\n\
                fn g() { crate::h::i(); swirl_crate::j(); $crate::k::l!(); }\n\
                #[cfg(test)]\nmod tests { use crate::tested; }\n";
    let found: Vec<String> = crate_paths(&code(text)).into_iter().collect();
    assert_eq!(found, ["a", "c", "d", "h", "k"]);
    let lib = "//! intro [`x`]\n//! The top-level modules:\n//! - [`p`]: one.\n\
               //! - `q` (private): two.\n\npub mod p;\npub(crate) mod q;\n\
               pub use p::{A, b::B};\npub use self::q::C;\n";
    assert_eq!(host_order(lib), ["p", "q"]);
    let root = root_of(lib);
    assert_eq!(root.modules.iter().collect::<Vec<_>>(), ["p", "q"]);
    assert_eq!(root.reexports["B"], "p");
    assert_eq!(root.reexports["C"], "q");
    let rank = BTreeMap::from([("p".to_owned(), 0), ("q".to_owned(), 1)]);
    let uses = BTreeMap::from([
        ("p".to_owned(), BTreeSet::from(["q".to_owned()])),
        (
            "q".to_owned(),
            BTreeSet::from(["p".to_owned(), "z".to_owned()]),
        ),
    ]);
    assert_eq!(
        broken(&uses, &rank),
        [
            "p uses q, which is not below it",
            "q uses crate::z, not a listed module"
        ]
    );
}
