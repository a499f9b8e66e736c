//! The rebound numbers `docs/fixed-point.md` quotes are those of
//! `docs/data/fixed-point-restitution.csv`, which the ignored
//! `fixed_point_rebound_table` of `restitution.rs` writes (its `f64`
//! column those of `integrator-restitution.csv`); the doc names the
//! command next to the table. As in `integrator_numbers.rs`, each check
//! names an anchor (found once) and the values of the numbers after it at
//! their printed precision; the claims read off the table (every case
//! within its bounds, I16F48's contacts never a step longer or shorter)
//! are checked against the file. The drive phase and Coulomb lag tables
//! are printed by the tests of `fixed_point.rs`, not written to a file,
//! and are not checked here.

use swirl_tests::quoted::{Table, mismatches, read, table};

const DOC: &str = "docs/fixed-point.md";
const FIXED: &str = "docs/data/fixed-point-restitution.csv";
const F64: &str = "docs/data/integrator-restitution.csv";

/// `column` of `scalar`'s `contact` at `eps`, `steps`.
fn value(t: &Table, scalar: &str, contact: &str, eps: &str, steps: &str, column: &str) -> f64 {
    let keys = [
        ("scalar", scalar),
        ("contact", contact),
        ("eps", eps),
        ("steps_per_contact", steps),
    ];
    t.cell(&keys, column)
}

/// The column over every row.
fn all<'a>(t: &'a Table, column: &str) -> impl Iterator<Item = f64> + 'a {
    let i = t.index(column);
    t.rows.iter().map(move |r| r[i])
}

#[test]
fn fixed_point_doc_quotes_its_data_file() {
    let doc = read(DOC);
    let (t, f64s) = (table(FIXED), table(F64));
    let phases = all(&t, "phases").fold(f64::NAN, |a, p| {
        if a.is_nan() || a == p {
            p
        } else {
            f64::INFINITY
        }
    });
    let mut rows = vec![Some(phases)];
    // The cases in file order (the I16F48 bead-bead rows'): `eps, steps`.
    let i = |c: &str| t.index(c);
    let cases: Vec<(String, String)> = t
        .text
        .iter()
        .filter(|r| r[i("scalar")] == "I16F48" && r[i("contact")] == "bead-bead")
        .map(|r| (r[i("eps")].clone(), r[i("steps_per_contact")].clone()))
        .collect();
    for (eps, steps) in &cases {
        let v =
            |scalar: &str, column: &str| Some(value(&t, scalar, "bead-bead", eps, steps, column));
        let keys = [
            ("contact", "bead-bead"),
            ("eps", eps.as_str()),
            ("steps_per_contact", steps.as_str()),
        ];
        rows.extend([
            eps.parse().ok(),
            steps.parse().ok(),
            Some(f64s.cell(&keys, "restitution_error")),
            v("I16F48", "restitution_error"),
            v("I32F32", "restitution_error"),
            v("I16F48", "diff_same_steps"),
            v("I16F48", "bound_same_steps"),
            v("I32F32", "diff_same_steps"),
            v("I32F32", "bound_same_steps"),
        ]);
        // "none" when no phase's contact lasted one step more or less.
        if v("I32F32", "shifted_phases") != Some(0.0) {
            rows.extend([
                v("I32F32", "diff_shifted"),
                v("I32F32", "bound_shifted"),
                v("I32F32", "shifted_phases"),
            ]);
        }
    }
    // I16F48's largest difference from f64, over every case.
    let i16 = |c: &str| {
        t.rows
            .iter()
            .zip(&t.text)
            .filter(|(_, text)| text[t.index("scalar")] == "I16F48")
            .map(|(r, _)| r[t.index(c)])
            .fold(0.0, f64::max)
    };
    let checks: [(&str, Vec<Option<f64>>); 3] = [
        ("`\\|e/e_f64 - 1\\|` (bound), phases of ", rows),
        ("radial bead-wall at 10 cm/s, ", vec![Some(phases)]),
        (
            "(rebound\nrestitution to ",
            vec![Some(i16("diff_same_steps").max(i16("diff_shifted")))],
        ),
    ];
    let mut bad = Vec::new();
    for (anchor, values) in checks {
        bad.extend(mismatches(&doc, anchor, &values));
    }
    assert!(bad.is_empty(), "{DOC}:\n{}", bad.join("\n"));
}

/// The claims read off the table: every case of both formats and both
/// contacts is within 1 % of `eps` and within its bounds, and I16F48's
/// contacts lasted as many steps as `f64`'s in every phase.
#[test]
fn fixed_point_doc_claims_hold_in_its_data_file() {
    let t = table(FIXED);
    assert!(all(&t, "restitution_error").all(|e| e < 0.01));
    for (diff, bound) in [
        ("diff_same_steps", "bound_same_steps"),
        ("diff_shifted", "bound_shifted"),
    ] {
        assert!(
            all(&t, diff).zip(all(&t, bound)).all(|(d, b)| d < b),
            "{diff}"
        );
    }
    let (s, n) = (t.index("scalar"), t.index("shifted_phases"));
    for (r, text) in t.rows.iter().zip(&t.text) {
        if text[s] == "I16F48" {
            assert_eq!(r[n], 0.0, "{text:?}");
        }
    }
}

/// The file's command follows its name in the doc, and is the one the
/// generator's comment gives.
#[test]
fn fixed_point_doc_names_the_command_that_writes_its_file() {
    let doc = read(DOC);
    let command = "cargo test --release -p swirl-tests --test restitution -- --ignored";
    let at = doc
        .find("`docs/data/fixed-point-restitution.csv`")
        .expect("the doc names its file");
    let next = doc[at..].find("```sh\n").map(|i| at + i + 6);
    assert!(next.is_some_and(|i| doc[i..].starts_with(command)));
    let source = read("tests/tests/restitution.rs");
    assert!(source.contains(command) && source.contains("fixed-point-restitution.csv"));
    let units = read("docs/data/fixed-point-restitution.units.json");
    for column in table(FIXED).head {
        assert!(
            units.contains(&format!("\"name\": \"{column}\"")),
            "no unit for {column}"
        );
    }
}
