//! The measured numbers `docs/fixed-point.md` quotes are those of the
//! files ignored tests write: `docs/data/fixed-point-restitution.csv`
//! (`fixed_point_rebound_table` of `restitution.rs`; its `f64` column from
//! `integrator-restitution.csv`), `fixed-point-drive.csv` and
//! `fixed-point-lag.csv` (`fixed_point_tables` of `fixed_point.rs`); the
//! doc names the command next to each table. As in `integrator_numbers.rs`, each check
//! names an anchor (found once) and the values of the numbers after it at
//! their printed precision; the claims read off the table (every case
//! within its bounds, I16F48's contacts never a step longer or shorter)
//! are checked against the file. Not checked, being in no file: the
//! rounding alternatives not kept (truncation, ties up), the `l Δθ`
//! estimates of the position differences and the one-off cluster runs.

use swirl_tests::quoted::{Table, assert_generated_by, mismatches, read, table};

const DOC: &str = "docs/fixed-point.md";
const FIXED: &str = "docs/data/fixed-point-restitution.csv";
const F64: &str = "docs/data/integrator-restitution.csv";
const DRIVE: &str = "docs/data/fixed-point-drive.csv";
const LAG: &str = "docs/data/fixed-point-lag.csv";

/// The drive phase and lag anchors and the values after each.
fn drive_and_lag() -> Vec<(&'static str, Vec<Option<f64>>)> {
    let (drive, lag) = (table(DRIVE), table(LAG));
    let d = |scalar: &str, c: &str| Some(drive.cell(&[("scalar", scalar)], c));
    let l = |scalar: &str, a: &str, c: &str| {
        Some(lag.cell(&[("scalar", scalar), ("amplitude_cm", a)], c))
    };
    let mut lag_rows = Vec::new();
    for a in ["2.5", "4"] {
        lag_rows.extend([
            a.parse().ok(),
            l("I16F48", a, "formula_deg"),
            l("I16F48", a, "f64_deg"),
        ]);
        for (scalar, columns) in [
            ("I16F48", &["lag_deg", "diff_deg", "predicted_deg"][..]),
            (
                "I32F32",
                &["lag_deg", "diff_deg", "predicted_deg", "largest_deg"][..],
            ),
        ] {
            lag_rows.extend(columns.iter().map(|c| l(scalar, a, c)));
        }
    }
    // Both scalars' runs share the formula and the f64 run.
    for a in ["2.5", "4"] {
        for c in ["formula_deg", "f64_deg"] {
            assert_eq!(l("I16F48", a, c), l("I32F32", a, c), "{c} at {a}");
        }
    }
    let max_abs = |scalar: &str, c: &str| {
        Some(
            ["2.5", "4"]
                .iter()
                .map(|a| l(scalar, a, c).expect("cell").abs())
                .fold(0.0, f64::max),
        )
    };
    let steps = drive.distinct("steps");
    let steps = Some(if steps.len() == 1 {
        steps[0].parse().expect("steps")
    } else {
        f64::NAN
    });
    vec![
        (
            "| | bound after 1 period | measured |\n| --- | --- | --- |\n",
            vec![
                d("I16F48", "bound_rad"),
                d("I16F48", "phase_error_rad"),
                d("I32F32", "bound_rad"),
                d("I32F32", "phase_error_rad"),
                d("f32", "phase_error_rad"),
            ],
        ),
        ("so after one period (", vec![steps]),
        (
            "| I32F32 (diff., predicted, largest possible) |\n| --- | --- | --- | --- | --- |\n",
            lag_rows,
        ),
        (
            "The bead's position after one period differs from `f64` by ",
            vec![
                max_abs("I16F48", "drift_d"),
                None,
                l("I32F32", "2.5", "drift_d"),
                l("I32F32", "4", "drift_d"),
            ],
        ),
        (
            "the single-bead Coulomb lag to ",
            vec![max_abs("I16F48", "diff_deg")],
        ),
        (
            "shifts\nthe lag by up to ",
            vec![max_abs("I32F32", "largest_deg")],
        ),
        (
            "| to nearest, ties to even (kept) | ",
            vec![
                l("I32F32", "2.5", "lag_deg"),
                l("I32F32", "2.5", "diff_deg"),
            ],
        ),
        (
            "lag at `A = 2.5 cm`, f64: ",
            vec![l("I32F32", "2.5", "f64_deg")],
        ),
    ]
}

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
    let mut checks: Vec<(&str, Vec<Option<f64>>)> = vec![
        ("`\\|e/e_f64 - 1\\|` (bound), phases of ", rows),
        ("radial bead-wall at 10 cm/s, ", vec![Some(phases)]),
        (
            "(rebound\nrestitution to ",
            vec![Some(i16("diff_same_steps").max(i16("diff_shifted")))],
        ),
    ];
    checks.extend(drive_and_lag());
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
    let drive = table(DRIVE);
    for (r, text) in drive.rows.iter().zip(&drive.text) {
        let (err, bound) = (
            r[drive.index("phase_error_rad")],
            r[drive.index("bound_rad")],
        );
        assert!(err.abs() < bound, "{text:?}");
    }
    let (s, n) = (t.index("scalar"), t.index("shifted_phases"));
    for (r, text) in t.rows.iter().zip(&t.text) {
        if text[s] == "I16F48" {
            assert_eq!(r[n], 0.0, "{text:?}");
        }
    }
}

/// Each file's command follows its name in the doc, and is the one the
/// generator's comment gives; every column has its unit.
#[test]
fn fixed_point_doc_names_the_commands_that_write_its_files() {
    let doc = read(DOC);
    for (file, test) in [
        ("fixed-point-restitution.csv", "restitution"),
        ("fixed-point-drive.csv", "fixed_point"),
        ("fixed-point-lag.csv", "fixed_point"),
    ] {
        assert_generated_by(DOC, &doc, file, test, file.trim_end_matches(".csv"));
    }
}
