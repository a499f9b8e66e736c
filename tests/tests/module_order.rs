//! The module order `host/src/lib.rs` states and the kernel layers
//! `docs/architecture.md` draws, checked against what the code uses.
//! `lib.rs` lists the host's top-level modules in an order in which,
//! outside its tests, each uses only those above it; the drawing stacks the
//! kernel's, each using only its own layer and those below.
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

/// Width of the module column of `docs/architecture.md`'s kernel drawing:
/// the names stand in the first `NAMES` characters of a line, the
/// description after them.
const NAMES: usize = 34;

/// The kernel's layers as `docs/architecture.md` draws them, top first:
/// the code block after "A layer cake", rows split by lines of `─`, the
/// module names (`grid/` is `grid`) in each row's left column.
fn kernel_layers(doc: &str) -> Vec<Vec<String>> {
    let block = doc
        .lines()
        .skip_while(|l| !l.starts_with("A layer cake"))
        .skip_while(|l| !l.starts_with("```"))
        .skip(1)
        .take_while(|l| !l.starts_with("```"));
    let mut rows = vec![Vec::new()];
    for line in block {
        if line.contains('─') {
            rows.push(Vec::new());
            continue;
        }
        let names: String = line.chars().take(NAMES).collect();
        let row = rows.last_mut().expect("one row");
        row.extend(
            names
                .split_whitespace()
                .map(|n| n.trim_end_matches('/').to_owned()),
        );
    }
    rows.retain(|r| !r.is_empty());
    rows
}

/// The uses against a layer drawing: one line per use of a module in a
/// higher layer, or of a module the drawing does not show.
fn broken_layers(uses: &BTreeMap<String, BTreeSet<String>>, layers: &[Vec<String>]) -> Vec<String> {
    // Each module's layer, counted from the bottom.
    let rank: BTreeMap<&str, usize> = layers
        .iter()
        .rev()
        .enumerate()
        .flat_map(|(i, row)| row.iter().map(move |m| (m.as_str(), i)))
        .collect();
    let mut out = Vec::new();
    for (module, used) in uses {
        let Some(&own) = rank.get(module.as_str()) else {
            out.push(format!("{module}: not in the drawing"));
            continue;
        };
        for u in used {
            match rank.get(u.as_str()) {
                None => out.push(format!("{module} uses crate::{u}, not in the drawing")),
                Some(&r) if r > own => {
                    out.push(format!("{module} uses {u}, which is in a higher layer"))
                }
                Some(_) => {}
            }
        }
    }
    out
}

#[test]
fn the_kernel_modules_use_only_their_layer_and_those_below() {
    let lib = fs::read_to_string(tree::root().join("kernel/src/lib.rs")).expect("lib.rs");
    let doc = fs::read_to_string(tree::root().join("docs/architecture.md")).expect("doc");
    let layers = kernel_layers(&doc);
    let mut drawn: Vec<String> = layers.iter().flatten().cloned().collect();
    drawn.sort();
    let root = root_of(&lib);
    assert_eq!(
        drawn,
        root.modules.iter().cloned().collect::<Vec<_>>(),
        "docs/architecture.md's kernel drawing and kernel/src/lib.rs's `mod` lines differ \
         (each module once)"
    );
    let uses = uses("kernel/src", &root);
    assert!(
        uses.len() >= 10,
        "found the files of {} modules",
        uses.len()
    );
    let bad = broken_layers(&uses, &layers);
    assert!(
        bad.is_empty(),
        "docs/architecture.md's kernel layers:\n{}",
        bad.join("\n")
    );
}

#[test]
fn layers_are_read_as_drawn() {
    let doc = "# x\nA layer cake: text.\n\n```\n   top                             \
               uses all\n   ──────\n   mid/  side                      two\n\
               \x20                                  more text here\n   ──────\n   \
               low                             the base\n```\nafter\n";
    let layers = kernel_layers(doc);
    assert_eq!(layers, [vec!["top"], vec!["mid", "side"], vec!["low"]]);
    let uses = BTreeMap::from([
        (
            "top".to_owned(),
            BTreeSet::from(["low".to_owned(), "mid".to_owned()]),
        ),
        (
            "mid".to_owned(),
            BTreeSet::from(["side".to_owned(), "low".to_owned()]),
        ),
        ("side".to_owned(), BTreeSet::from(["top".to_owned()])),
        ("low".to_owned(), BTreeSet::from(["gone".to_owned()])),
    ]);
    assert_eq!(
        broken_layers(&uses, &layers),
        [
            "low uses crate::gone, not in the drawing",
            "side uses top, which is in a higher layer"
        ]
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
