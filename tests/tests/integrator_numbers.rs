//! The measured numbers `docs/integrator.md` quotes are those of the files
//! the ignored generators wrote into `docs/data/`:
//! `integrator-restitution.csv` and `integrator-restitution-mean.csv`
//! (`restitution.rs`, `integrator_accuracy_table`) and `integrator-jacobi.csv` (`jacobi.rs`,
//! `jacobi_drift_table`); the doc names the command that refreshes each
//! next to its table. Each check names an anchor in the doc (found once)
//! and the values the numbers after it, up to the end of their paragraph
//! or table, must equal at the precision they are printed with (`4.27e-2`
//! to a hundredth of its mantissa, `0.163` % to the thousandth); a label in
//! between (`10 %` overlap, `eps = 0.3`) is passed over. The doc's claims
//! read off the tables (which cases meet a tolerance, which runs stay
//! within 1e-4) are checked against the files too. Not checked here,
//! being in no data file: the brute-force force comparison and the run
//! without the drive.
//! A number changed in the doc but not in its file, or the other way
//! round, fails here.

use swirl_tests::quoted::{Table, assert_generated_by, mismatches, read, table};

const DOC: &str = "docs/integrator.md";
const RESTITUTION: &str = "docs/data/integrator-restitution.csv";
const JACOBI: &str = "docs/data/integrator-jacobi.csv";
const MEAN: &str = "docs/data/integrator-restitution-mean.csv";

/// The one value of `column` over all rows: NaN when the rows differ, so
/// that the doc's one number fails.
fn same_in_every_row(t: &Table, column: &str) -> f64 {
    let i = t.index(column);
    let first = t.rows[0][i];
    if t.rows.iter().all(|r| r[i] == first) {
        first
    } else {
        f64::NAN
    }
}

/// `(restitution error, duration error)` of `contact` at `eps`, `steps`.
fn errors(t: &Table, contact: &str, eps: &str, steps: &str) -> (f64, f64) {
    let keys = [
        ("contact", contact),
        ("eps", eps),
        ("steps_per_contact", steps),
    ];
    (
        t.cell(&keys, "restitution_error"),
        t.cell(&keys, "duration_error"),
    )
}

/// The anchors of the restitution section and the values after each.
fn restitution(t: &Table) -> Vec<(String, Vec<Option<f64>>)> {
    let (eps_all, steps_all) = (t.distinct("eps"), t.distinct("steps_per_contact"));
    let num = |s: &str| Some(s.parse::<f64>().expect("a number"));
    let phases = Some(same_in_every_row(t, "phases"));
    let mut out = Vec::new();
    // The table, against bead-bead and against bead-wall: the doc says
    // they agree to the digits shown.
    for contact in ["bead-bead", "bead-wall"] {
        let mut values: Vec<Option<f64>> = steps_all.iter().map(|s| num(s)).collect();
        for eps in &eps_all {
            values.push(num(eps));
            for steps in &steps_all {
                let (e, d) = errors(t, contact, eps, steps);
                values.extend([Some(e), Some(d)]);
            }
        }
        out.push(("| eps | ".to_owned(), values));
    }
    let (e96, d96) = errors(t, "bead-bead", "0.96", "50");
    // The mean signed error at eps = 1, the same for both contacts at the
    // printed digits (NaN if not: the doc gives one number for both).
    let mean = table(MEAN);
    let mean_both = {
        let (bb, bw) = (
            mean.cell(&[("contact", "bead-bead")], "mean_restitution_error"),
            mean.cell(&[("contact", "bead-wall")], "mean_restitution_error"),
        );
        if format!("{bb:.1e}") == format!("{bw:.1e}") {
            bb
        } else {
            f64::NAN
        }
    };
    // The fewest of the table's steps per contact at which `eps`'s worst
    // restitution error is within 0.5 %, for both contacts.
    let fewest = |eps: &str| {
        let ok = |s: &String| {
            ["bead-bead", "bead-wall"]
                .iter()
                .all(|c| errors(t, c, eps, s).0 <= 0.005)
        };
        steps_all.iter().find(|s| ok(s)).and_then(|s| num(s))
    };
    // The worst restitution error at 500 steps, in per cent, and its eps.
    let (worst500, worst_eps) = t
        .rows
        .iter()
        .zip(&t.text)
        .filter(|(_, text)| text[2] == "500")
        .map(|(r, _)| (r[4], r[1]))
        .fold(
            (f64::NEG_INFINITY, f64::NAN),
            |a, b| if b.0 > a.0 { b } else { a },
        );
    out.extend([
        (
            "each cell is the **worst case over ".to_owned(),
            vec![phases, None, phases],
        ),
        (
            "`-2 ln(eps) / steps` (".to_owned(),
            vec![None, None, Some(-2.0 * 0.96f64.ln() / 50.0), Some(e96)],
        ),
        (
            "`eps = 0.96`, the restitution is within ".to_owned(),
            vec![Some(100.0 * e96), Some(100.0 * d96)],
        ),
        (
            "(worst ".to_owned(),
            vec![Some(100.0 * worst500), Some(worst_eps)],
        ),
        (
            "measured mean over ".to_owned(),
            vec![
                Some(mean.cell(&[("contact", "bead-bead")], "phases")),
                Some(mean.cell(&[("contact", "bead-bead")], "steps_per_contact")),
                Some(mean_both),
                Some(errors(t, "bead-bead", "1", "50").0),
            ],
        ),
        (
            "accuracy `eps = 0.6` needs ".to_owned(),
            vec![fewest("0.6"), None, fewest("0.3")],
        ),
        (
            "at the default 50 steps per contact: restitution within".to_owned(),
            vec![Some(100.0 * e96), Some(100.0 * d96)],
        ),
    ]);
    out
}

/// The largest `abs(J - J(0))` of the run at `overlap`, `steps`.
fn worst(t: &Table, overlap: &str, steps: &str) -> f64 {
    jacobi_cell(t, overlap, steps, "largest_abs_j_minus_j0")
}

/// `column` of the driven run (`A = 1.8 cm`) at `overlap`, `steps`.
fn jacobi_cell(t: &Table, overlap: &str, steps: &str, column: &str) -> f64 {
    let keys = [
        ("amplitude_cm", "1.8"),
        ("overlap", overlap),
        ("steps_per_contact", steps),
    ];
    t.cell(&keys, column)
}

/// The largest `abs(J - J(0))` of the run without the drive at `overlap`,
/// 50 steps per contact.
fn undriven(t: &Table, overlap: &str) -> f64 {
    let keys = [
        ("amplitude_cm", "1e-6"),
        ("overlap", overlap),
        ("steps_per_contact", "50"),
    ];
    t.cell(&keys, "largest_abs_j_minus_j0")
}

/// The anchors of the Jacobi section and the values after each.
fn jacobi(t: &Table) -> Vec<(String, Vec<Option<f64>>)> {
    let w = |o: &str, s: &str| Some(worst(t, o, s));
    let per_period = |o: &str| Some(jacobi_cell(t, o, "50", "steps_per_period"));
    // The driven runs share one start, so one scale.
    let a = t.index("amplitude_cm");
    let driven = Table {
        head: t.head.clone(),
        rows: (0..t.rows.len())
            .filter(|&r| t.text[r][a] == "1.8")
            .map(|r| t.rows[r].clone())
            .collect(),
        text: Vec::new(),
    };
    let mut table = Vec::new();
    for (o, s) in [
        ("0.1", "50"),
        ("0.1", "100"),
        ("0.1", "200"),
        ("0.1", "500"),
        ("0.01", "50"),
    ] {
        table.extend([o.parse().ok(), s.parse().ok()]);
        for c in [
            "steps_per_period",
            "contacts",
            "j_end_minus_j0",
            "largest_abs_j_minus_j0",
        ] {
            table.push(Some(jacobi_cell(t, o, s, c)));
        }
    }
    vec![
        (
            "at the\nstart (".to_owned(),
            vec![Some(same_in_every_row(&driven, "j0_scale_erg"))],
        ),
        (
            "the same 120 beads at 50 steps per contact stay\n  within ".to_owned(),
            vec![Some(undriven(t, "0.01")), None, Some(undriven(t, "0.1"))],
        ),
        (
            "| largest abs(J - J(0)) |\n| --- | --- | --- | --- | --- | --- |\n".to_owned(),
            table,
        ),
        (
            "(With overlap ".to_owned(),
            vec![
                Some(0.05),
                w("0.05", "50"),
                w("0.05", "100"),
                w("0.05", "200"),
                Some(50.0),
                Some(100.0),
                Some(200.0),
                Some(0.025),
                Some(100.0),
                w("0.025", "100"),
            ],
        ),
        (
            "contact at 10 % overlap it falls from ".to_owned(),
            vec![
                w("0.1", "50"),
                w("0.1", "500"),
                // 50 steps per contact; 10 %, 5 % and 1 %.
                None,
                None,
                None,
                None,
                per_period("0.1"),
                per_period("0.05"),
                per_period("0.01"),
                w("0.1", "50"),
                w("0.05", "50"),
                w("0.01", "50"),
            ],
        ),
        (
            "wanders by up to **".to_owned(),
            // 10 periods, a bound of 1e-4, 100 and 200 steps, 10 %.
            vec![
                w("0.01", "50"),
                None,
                None,
                None,
                w("0.1", "100"),
                None,
                None,
                w("0.1", "200"),
            ],
        ),
        (
            "the default 50 keeps `J` only to ".to_owned(),
            vec![w("0.01", "50"), None, w("0.1", "50"), w("0.05", "50")],
        ),
    ]
}

#[test]
fn integrator_doc_quotes_its_data_files() {
    let doc = read(DOC);
    let (r, j) = (table(RESTITUTION), table(JACOBI));
    let mut bad = Vec::new();
    for (anchor, values) in restitution(&r).into_iter().chain(jacobi(&j)) {
        bad.extend(mismatches(&doc, &anchor, &values));
    }
    assert!(bad.is_empty(), "{DOC}:\n{}", bad.join("\n"));
}

/// The claims read off the tables: the restitution test's tolerance (0.5 %
/// / 2 %) is met at 50 steps for `eps >= 0.9` only and at 500 steps for
/// every `eps`; the Jacobi bound 1e-4 is missed at the default (1 %, 50
/// steps) and at 100 steps (10 %), and met at 200 steps (10 %).
#[test]
fn integrator_doc_claims_hold_in_its_data_files() {
    let r = table(RESTITUTION);
    for contact in ["bead-bead", "bead-wall"] {
        for eps in r.distinct("eps") {
            let within = |steps| {
                let (e, d) = errors(&r, contact, &eps, steps);
                e <= 0.005 && d <= 0.02
            };
            let high = eps.parse::<f64>().expect("eps") >= 0.9;
            assert_eq!(within("50"), high, "{contact} eps {eps} at 50 steps");
            assert!(within("500"), "{contact} eps {eps} at 500 steps");
        }
    }
    let j = table(JACOBI);
    assert!(worst(&j, "0.01", "50") > 1e-4);
    assert!(worst(&j, "0.1", "100") > 1e-4);
    assert!(worst(&j, "0.1", "200") <= 1e-4);
}

/// Each file's generator is named next to its table by the command that
/// runs it, and that command is the one the generator's comment gives.
#[test]
fn integrator_doc_names_the_commands_that_write_its_files() {
    let doc = read(DOC);
    // The mean's file, written by the restitution command too.
    let units = read("docs/data/integrator-restitution-mean.units.json");
    for column in table(MEAN).head {
        assert!(
            units.contains(&format!("\"name\": \"{column}\"")),
            "{MEAN}: no unit for {column}"
        );
    }
    let source = read("tests/tests/restitution.rs");
    assert!(source.contains("integrator-restitution-mean") && doc.contains(&format!("`{MEAN}`")));
    for (file, test) in [
        ("integrator-restitution.csv", "restitution"),
        ("integrator-jacobi.csv", "jacobi"),
    ] {
        assert_generated_by(DOC, &doc, file, test, file);
    }
}
