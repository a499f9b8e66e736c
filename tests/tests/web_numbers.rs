//! The WASM module sizes that `docs/web.md` and the npm package's README
//! (`ports/wasm/pkg/README.md`) quote are those `bash ports/wasm/build.sh
//! --json docs/data/web-size.json` wrote: each module's row in each doc
//! holds its bytes and gzipped bytes as printed there (`111 140`, digits
//! in groups of three), so a size changed in a doc but not in the file, or
//! the other way round, fails here.

use swirl_tests::quoted::{json, read};

/// `n` as the docs print it: groups of three digits split by spaces.
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(c);
    }
    out
}

#[test]
fn grouping_is_the_docs() {
    assert_eq!(grouped(317_048), "317 048");
    assert_eq!(grouped(44_337), "44 337");
    assert_eq!(grouped(1_000), "1 000");
    assert_eq!(grouped(999), "999");
}

#[test]
fn module_sizes_in_the_docs_are_the_data_files() {
    let data = json("docs/data/web-size.json");
    let modules = data["modules"].as_array().expect("modules");
    assert_eq!(modules.len(), 2, "swirl-f32.wasm and swirl.wasm");
    for doc in ["docs/web.md", "ports/wasm/pkg/README.md"] {
        let text = read(doc);
        for m in modules {
            let name = m["module"].as_str().expect("module");
            let [bytes, gz] = ["bytes", "gzip9_bytes"].map(|k| m[k].as_u64().expect(k));
            // The table row that names the module (in backticks).
            let row = text
                .lines()
                .find(|l| l.starts_with('|') && l.contains(&format!("`{name}`")))
                .unwrap_or_else(|| panic!("{doc}: no table row for `{name}`"));
            let want = format!("| {} | {} |", grouped(bytes), grouped(gz));
            assert!(
                row.ends_with(&want),
                "{doc}: `{name}` row {row:?} should end {want:?}"
            );
        }
    }
}
