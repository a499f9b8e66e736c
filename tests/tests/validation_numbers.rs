//! The numbers and verdicts of `docs/validation.md`'s "Results" are those
//! of the files `scripts/refresh-validation-data.sh` writes into
//! `docs/data/validation/`: `RUN.json` (`swirl validate --json` of one
//! run: preset, scalar, mode) and `RUN.time.json` (its wall and CPU time).
//! Numbers the section derives (times from steps and `dt`, e-folding times
//! from growth rates, steps per period) are derived here from the files'
//! values and the presets. Each check names a table or paragraph (found
//! once in the section), a row of it (found once in it), and the values
//! its numbers must equal in order, each rounded to its last printed digit
//! (of the mantissa, for `6.5e-13`); a row's verdict (`pass` / `fail`, its
//! last cell) must be the file's. A number changed in the doc but not in
//! its file, or the other way round, fails here.

use serde_json::Value;
use std::collections::BTreeMap;
use swirl_host::scenario::Scenario;
use swirl_tests::quoted::{after_once, agrees, json, numbers_as_written, planted, read};

/// The runs the section quotes, as the script names their files.
const RUNS: [&str; 8] = [
    "swirl375-f64-quick",
    "swirl375-f32-quick",
    "swirl375-fixed-quick",
    "fig7-f64-quick",
    "fig7-f32-quick",
    "fig7-f64-full",
    "fig7-f64-full-16",
    "swirl375-f64-full",
];

/// The quick runs in the order of the section's tables, with the scalar's
/// name as the tables print it.
const QUICK: [(&str, &str, &str); 5] = [
    ("swirl375", "f64", "f64"),
    ("swirl375", "f32", "f32"),
    ("swirl375", "fixed", "I16F48"),
    ("fig7", "f64", "f64"),
    ("fig7", "f32", "f32"),
];

/// The ensembles' observables: the name in the report, as the tables
/// print it.
const OBSERVABLES: [(&str, &str); 4] = [
    ("r_cm", "r_cm (cm)"),
    ("theta_deg", "theta (°)"),
    ("w_s", "w_s (1/s)"),
    ("E_CM", "E_CM (erg)"),
];

/// The contact time in steps: the presets take `dt = t_c / 50`.
const CONTACT_STEPS: f64 = 50.0;

struct Data {
    reports: BTreeMap<&'static str, Value>,
    times: BTreeMap<&'static str, Value>,
}

impl Data {
    fn load() -> Self {
        let file = |run: &str, ext: &str| json(&format!("docs/data/validation/{run}.{ext}"));
        Data {
            reports: RUNS.iter().map(|r| (*r, file(r, "json"))).collect(),
            times: RUNS.iter().map(|r| (*r, file(r, "time.json"))).collect(),
        }
    }

    fn report(&self, run: &str) -> &Value {
        &self.reports[run]
    }

    /// The number at `path` (`/`-separated keys) of `run`'s report.
    fn num(&self, run: &str, path: &str) -> f64 {
        self.report(run)
            .pointer(&format!("/{path}"))
            .and_then(Value::as_f64)
            .unwrap_or_else(|| panic!("{run}: no number at {path}"))
    }

    fn time(&self, run: &str, key: &str) -> f64 {
        self.times[run][key]
            .as_f64()
            .unwrap_or_else(|| panic!("{run}.time.json: no {key}"))
    }

    fn checks(&self, run: &str) -> &Vec<Value> {
        self.report(run)["checks"].as_array().expect("checks")
    }

    /// Every check of `run` whose name starts with `prefix` passed (and
    /// there is one).
    fn passed(&self, run: &str, prefix: &str) -> bool {
        let of: Vec<&Value> = self
            .checks(run)
            .iter()
            .filter(|c| c["name"].as_str().is_some_and(|n| n.starts_with(prefix)))
            .collect();
        assert!(!of.is_empty(), "{run}: no check {prefix}");
        of.iter().all(|c| c["pass"] == true)
    }

    /// The check `name` of `run`.
    fn check(&self, run: &str, name: &str) -> &Value {
        self.checks(run)
            .iter()
            .find(|c| c["name"] == name)
            .unwrap_or_else(|| panic!("{run}: no check {name}"))
    }

    /// The numbers of the tolerance text of check `name` of `run`.
    fn tolerance(&self, run: &str, name: &str) -> Vec<f64> {
        let text = self.check(run, name)["tolerance"].as_str().expect("text");
        numbers_as_written(text)
            .iter()
            .map(|w| w.parse().expect("a number"))
            .collect()
    }

    /// The comparison of `observable` in `run`'s ensembles.
    fn compared(&self, run: &str, observable: &str) -> &Value {
        self.report(run)["ensembles"]["compared"]
            .as_array()
            .expect("compared")
            .iter()
            .find(|c| c["name"] == observable)
            .unwrap_or_else(|| panic!("{run}: no {observable}"))
    }

    /// The preset's period over the run's time step: steps per period.
    fn steps_per_period(&self, preset: &str, run: &str) -> f64 {
        let scenario = Scenario::preset(preset).expect("a preset");
        scenario.period() / self.num(run, "horizon/dt")
    }
}

/// One quoted row: the numbers after `row` (a line of the table or
/// paragraph after `block`; the whole block when `row` is empty) and the
/// verdict in its last cell.
struct Quote {
    block: &'static str,
    row: String,
    values: Vec<Option<f64>>,
    verdict: Option<bool>,
}

fn quote(block: &'static str, row: &str, values: Vec<Option<f64>>, verdict: Option<bool>) -> Quote {
    Quote {
        block,
        row: row.to_owned(),
        values,
        verdict,
    }
}

/// The "Results" section of the doc.
fn results(doc: &str) -> Result<&str, String> {
    let from = after_once(doc, "\n## Results\n")?;
    Ok(&from[..from.find("\n## ").unwrap_or(from.len())])
}

/// The text `q` quotes: its block's row after the row's anchor.
fn quoted_text<'a>(section: &'a str, q: &Quote) -> Result<&'a str, String> {
    let block = after_once(section, q.block)?;
    let block = block.split("\n\n").next().unwrap_or("");
    if q.row.is_empty() {
        return Ok(block);
    }
    let rows: Vec<&str> = block.lines().filter(|l| l.starts_with(&q.row)).collect();
    match rows[..] {
        [row] => Ok(&row[q.row.len()..]),
        _ => Err(format!(
            "{:?} / {:?}: {} rows, not one",
            q.block,
            q.row,
            rows.len()
        )),
    }
}

/// One line per number or verdict of the doc's "Results" that is not the
/// files'.
fn mismatches(doc: &str, quotes: &[Quote]) -> Vec<String> {
    let section = match results(doc) {
        Ok(s) => s,
        Err(e) => return vec![e],
    };
    let mut bad = Vec::new();
    for q in quotes {
        let text = match quoted_text(section, q) {
            Ok(t) => t,
            Err(e) => {
                bad.push(e);
                continue;
            }
        };
        let at = format!("{:?} / {:?}", q.block, q.row);
        let found = numbers_as_written(text);
        for (k, value) in q.values.iter().enumerate() {
            match (found.get(k), value) {
                (None, _) => bad.push(format!("{at} #{k}: no number in the doc")),
                (Some(_), None) => {}
                (Some(w), Some(v)) if agrees(w, *v) => {}
                (Some(w), Some(v)) => {
                    bad.push(format!("{at} #{k}: the doc says {w}, the files {v}"))
                }
            }
        }
        if found.len() > q.values.len() {
            bad.push(format!(
                "{at}: {} numbers in the doc, {} checked",
                found.len(),
                q.values.len()
            ));
        }
        if let Some(pass) = q.verdict {
            let last = text
                .trim_end()
                .trim_end_matches('|')
                .rsplit('|')
                .next()
                .unwrap_or("")
                .trim();
            let want = if pass { "pass" } else { "fail" };
            if last != want {
                bad.push(format!("{at}: the doc says {last:?}, the files {want:?}"));
            }
        }
    }
    bad
}

/// Every quoted row of the section and its values.
fn quotes(d: &Data) -> Vec<Quote> {
    let mut out = Vec::new();
    let s = Some;
    let quick = |p: &str, sc: &str| format!("{p}-{sc}-quick");
    let ms = |run: &str, steps: f64| 1e3 * steps * d.num(run, "horizon/dt");
    // The paragraph under "## Results": steps per period from the presets.
    let (s375, f7) = ("swirl375-f64-quick", "fig7-f64-quick");
    out.push(quote(
        "Ensembles of ",
        "",
        vec![
            s(d.num(s375, "ensembles/seeds")),
            s(d.num(s375, "ensembles/seeds")),
            // t_c / 50: the presets' choice (CONTACT_STEPS).
            s(CONTACT_STEPS),
            s(d.num(s375, "horizon/dt")),
            s(d.steps_per_period("swirl375", s375)),
            s(d.num(f7, "horizon/dt")),
            s(d.steps_per_period("fig7", f7)),
        ],
        None,
    ));
    // Forces.
    out.push(quote(
        "### Forces (",
        "",
        vec![s(d.num(s375, "forces/configurations"))],
        None,
    ));
    out.push(quote(
        "`F_typ` = ",
        "",
        vec![
            s(d.num(s375, "forces/typical_force")),
            s(d.num(f7, "forces/typical_force")),
        ],
        None,
    ));
    let forces_table = "| scenario | scalar | contacts (wall, intruder) |";
    for (p, sc, name) in QUICK {
        let run = quick(p, sc);
        let f = |k: &str| s(d.num(&run, &format!("forces/{k}")));
        let tol = d.tolerance(&run, "forces: contact force")[0];
        out.push(quote(
            forces_table,
            &format!("| {p} | {name} | "),
            vec![
                f("contacts"),
                f("wall_contacts"),
                f("intruder_contacts"),
                f("max_force_error"),
                f("max_bead_error"),
                f("max_wall_error"),
                f("max_intruder_error"),
                f("max_strong_error"),
                f("max_accel_error"),
                f("missed"),
                f("phantom"),
                s(tol),
            ],
            Some(d.passed(&run, "forces:")),
        ));
    }
    // Short horizon.
    let horizon_table = "| scenario | scalar | RMS > 1e-9 d at |";
    for (p, sc, name) in QUICK {
        let run = quick(p, sc);
        let h = |k: &str| d.num(&run, &format!("horizon/{k}"));
        let (close, parted, rate) = (
            h("first_above_close"),
            h("first_above_parted"),
            h("lyapunov"),
        );
        let period = d.steps_per_period(p, &run) * h("dt");
        out.push(quote(
            horizon_table,
            &format!("| {p} | {name} | "),
            vec![
                s(close),
                s(ms(&run, close)),
                s(parted),
                s(ms(&run, parted)),
                s(rate),
                s(rate * period),
                s(1e3 / rate),
                s(1.0 / (rate * CONTACT_STEPS * h("dt"))),
            ],
            Some(d.passed(&run, "horizon:")),
        ));
    }
    // Statistics.
    out.push(quote(
        "### Statistics (",
        "",
        vec![
            s(d.num(s375, "ensembles/seeds")),
            s(d.num(s375, "ensembles/seeds")),
            // The Welch interval's level, the checks' constant.
            s(99.0),
        ],
        None,
    ));
    for (anchor, run) in [("Full mode (", "swirl375-f64-full"), ("Quick mode (", s375)] {
        out.push(quote(
            anchor,
            "",
            vec![
                s(d.num(run, "ensembles/window/periods")),
                s(d.num(run, "ensembles/window/from")),
                s(d.num(run, "ensembles/window/periods")),
            ],
            None,
        ));
    }
    let full_table = "| scenario | observable | kernel | reference |";
    for p in ["swirl375", "fig7"] {
        let run = format!("{p}-f64-full");
        for (obs, name) in OBSERVABLES {
            let c = d.compared(&run, obs);
            let n = |a: &str, b: &str| c[a][b].as_f64();
            out.push(quote(
                full_table,
                &format!("| {p} | {name} | "),
                vec![
                    n("kernel", "mean"),
                    n("kernel", "half_width"),
                    n("reference", "mean"),
                    n("reference", "half_width"),
                    n("difference", "diff"),
                    n("difference", "half_width"),
                ],
                Some(d.passed(&run, &format!("statistics: {obs}"))),
            ));
        }
    }
    // The full fig7 run's failures: the level of the Welch intervals and
    // its exit status (the failing rows are checked above).
    out.push(quote(
        "fig7's full run fails",
        "",
        vec![s(99.0), s(d.time("fig7-f64-full", "exit"))],
        None,
    ));
    // The same run with twice the seeds: every difference and its
    // interval, then r_cm's difference at 8 and at 16 seeds.
    let (eight, sixteen) = ("fig7-f64-full", "fig7-f64-full-16");
    let diff = |run: &str, obs: &str| d.compared(run, obs)["difference"]["diff"].as_f64();
    let mut doubled = vec![
        s(d.num(sixteen, "ensembles/seeds")),
        s(d.num(sixteen, "ensembles/seeds")),
        s(d.num(eight, "ensembles/seeds")),
    ];
    for (obs, _) in OBSERVABLES {
        let c = &d.compared(sixteen, obs)["difference"];
        doubled.extend([c["diff"].as_f64(), c["half_width"].as_f64()]);
    }
    doubled.extend([diff(eight, "r_cm"), diff(sixteen, "r_cm")]);
    // "about 4 %" (the level's consequence, above), "the 8-seed failure"
    // and the run's name: not numbers of the files.
    doubled.extend([None, None, None]);
    out.push(quote("With twice the seeds (", "", doubled, None));
    let quick_table = "| scenario | scalar | r_cm (cm) | theta (°) |";
    for (p, sc, name) in QUICK {
        let run = quick(p, sc);
        let values = OBSERVABLES
            .iter()
            .flat_map(|(obs, _)| {
                let c = &d.compared(&run, obs)["difference"];
                [c["diff"].as_f64(), c["half_width"].as_f64()]
            })
            .collect();
        out.push(quote(
            quick_table,
            &format!("| {p} | {name} | "),
            values,
            Some(d.passed(&run, "statistics:")),
        ));
    }
    // Wall and CPU time.
    let times_table = "| run | wall (s) | CPU, user (s) |";
    for run in RUNS {
        let mut parts = run.splitn(3, '-');
        let (p, sc, mode) = (
            parts.next().expect("preset"),
            parts.next().expect("scalar"),
            parts.next().expect("mode"),
        );
        let name = QUICK.iter().find(|q| q.1 == sc).expect("a scalar").2;
        let phase = |k: usize| s(d.num(run, &format!("wall_time_s/{k}")));
        out.push(quote(
            times_table,
            &format!("| {p} {name} {mode} | "),
            vec![
                s(d.time(run, "wall_s")),
                s(d.time(run, "cpu_user_s")),
                phase(0),
                phase(1),
                phase(2),
            ],
            None,
        ));
    }
    // Fixed point: the tolerances of f64 and f32 and the one derived for
    // I16F48 (`validate::force_tolerance`), then its measurements.
    let fixed = "swirl375-fixed-quick";
    let tol = |run: &str| d.tolerance(run, "forces: contact force")[0];
    let f32_ulp = 2f64.powi(-24);
    // The fixed tolerance is tol_f32 (q / F_typ) / 2^-24: q / F_typ from it.
    let relative = tol(fixed) * f32_ulp / tol("swirl375-f32-quick");
    out.push(quote(
        "The force tolerances of f64 (",
        "",
        vec![
            s(tol(s375)),
            s(tol("swirl375-f32-quick")),
            s(tol("swirl375-f32-quick") / f32_ulp),
            s(tol("swirl375-f32-quick")),
            // The bases of 2⁻²⁴ and 2⁻⁴⁸, whose exponents are no digits.
            s(2.0),
            s(2.0),
            s(2f64.powi(-48) / relative),
            s(relative),
            s(tol("swirl375-f32-quick")),
            s(2.0),
            s(tol(fixed)),
        ],
        None,
    ));
    let fixed_table = "| check | I16F48 | tolerance |";
    let f = |k: &str| s(d.num(fixed, &format!("forces/{k}")));
    let close = d.tolerance(fixed, "horizon: divergence");
    for (row, values, prefix) in [
        (
            "| contact force | ",
            vec![f("max_force_error"), s(tol(fixed))],
            "forces: contact force",
        ),
        (
            "| acceleration | ",
            vec![f("max_accel_error"), s(tol(fixed))],
            "forces: acceleration",
        ),
        (
            "| contact set | ",
            vec![f("missed"), f("phantom"), s(0.0)],
            "forces: contact set",
        ),
        (
            "| horizon | ",
            vec![
                s(close[0]),
                s(d.num(fixed, "horizon/first_above_close")),
                s(close[0]),
                s(close[1]),
            ],
            "horizon:",
        ),
        // 0 inside each 99 % interval: the check's statement.
        ("| statistics | ", vec![s(0.0), s(99.0)], "statistics:"),
    ] {
        out.push(quote(
            fixed_table,
            row,
            values,
            Some(d.passed(fixed, prefix)),
        ));
    }
    // The plot's PARTED level, twice.
    out.push(quote(
        "The f64 curve is a straight line",
        "",
        vec![s(1e-3), s(1e-3)],
        None,
    ));
    // The images' alt texts: where each curve starts (the f32 curve is
    // the f32 run's).
    for p in ["swirl375", "fig7"] {
        let first = |sc: &str| s(d.num(&quick(p, sc), "horizon/curve/0/1"));
        out.push(quote(
            if p == "swirl375" {
                "![swirl375: "
            } else {
                "![fig7: "
            },
            "",
            vec![
                s(d.num(&quick(p, "f64"), "horizon/curve/0/1")),
                first("f32"),
                // The plot's fixed lines: horizon::CLOSE and PARTED.
                s(1e-9),
                s(1e-3),
            ],
            None,
        ));
    }
    out
}

#[test]
fn the_validation_results_quote_the_data_files() {
    let d = Data::load();
    let bad = mismatches(&read("docs/validation.md"), &quotes(&d));
    assert!(bad.is_empty(), "docs/validation.md:\n{}", bad.join("\n"));
}

/// What the section says of the files beyond their numbers: full mode
/// checks the very configurations of quick mode, each statistics verdict
/// is its interval's (kernel − reference inside ± half-width), and the
/// checks that fail are those the text names (fig7's full r_cm and E_CM).
#[test]
fn the_files_hold_what_the_section_says_of_them() {
    let d = Data::load();
    let failing: Vec<String> = RUNS
        .iter()
        .flat_map(|run| {
            d.checks(run)
                .iter()
                .filter(|c| c["pass"] != true)
                .map(move |c| format!("{run}: {}", c["name"].as_str().unwrap_or("?")))
        })
        .collect();
    assert_eq!(
        failing,
        [
            "fig7-f64-full: statistics: r_cm",
            "fig7-f64-full: statistics: E_CM"
        ],
        "the failing checks the section names"
    );
    for p in ["swirl375", "fig7"] {
        let (quick, full) = (format!("{p}-f64-quick"), format!("{p}-f64-full"));
        assert_eq!(
            d.report(&quick)["forces"],
            d.report(&full)["forces"],
            "{p}: the force check differs between quick and full mode"
        );
    }
    for run in RUNS {
        for (obs, _) in OBSERVABLES {
            let c = &d.compared(run, obs)["difference"];
            let inside = c["diff"].as_f64().expect("diff").abs()
                <= c["half_width"].as_f64().expect("half-width");
            assert_eq!(
                inside,
                d.passed(run, &format!("statistics: {obs}")),
                "{run}: {obs}"
            );
        }
        // The time file's exit status is the report's verdict.
        let all = d.checks(run).iter().all(|c| c["pass"] == true);
        assert_eq!(d.time(run, "exit") == 0.0, all, "{run}: exit status");
    }
}

/// The checker itself: a digit planted in a quoted number fails, and only
/// that number; a flipped verdict fails; a missing anchor fails.
#[test]
fn a_planted_digit_is_caught() {
    assert!(agrees("6.5e-13", 6.5304e-13) && !agrees("6.6e-13", 6.5304e-13));
    assert!(agrees("-0.0077", -0.00771) && !agrees("0.0077", -0.00771));
    let d = Data::load();
    let checks = quotes(&d);
    let doc = read("docs/validation.md");
    assert!(mismatches(&doc, &checks).is_empty());
    // swirl375 f64's contact count, one more in its leading digit.
    let bad = mismatches(&planted(&doc, "| swirl375 | f64 | "), &checks);
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].contains("#0"), "{bad:?}");
    // The first verdict of the section flipped.
    let section = doc.find("\n## Results\n").expect("Results");
    let at = section + doc[section..].find("| pass |").expect("a verdict");
    let flipped = format!("{}| fail |{}", &doc[..at], &doc[at + "| pass |".len()..]);
    assert_eq!(mismatches(&flipped, &checks).len(), 1);
    let missing = [quote("no such anchor in the doc", "", vec![None], None)];
    assert!(!mismatches(&doc, &missing).is_empty());
}

/// The "Findings" quote today's force errors of the quick reports: f32's
/// worst (swirl375, fig7; fig7's is at the wall), f64's worst, its margin
/// against the 1e-12 tolerance, and f64's bead-bead error. The numbers
/// from before the compensated overlaps (1.7e-4, 7.9e-13) are history and
/// are passed over.
#[test]
fn the_findings_quote_todays_force_errors() {
    let d = Data::load();
    let err = |run: &str, k: &str| d.num(run, &format!("forces/{k}"));
    let f64_worst = err("swirl375-f64-quick", "max_force_error");
    let f64_tol = d.tolerance("swirl375-f64-quick", "forces: contact force")[0];
    let doc = read("docs/validation.md");
    let findings = after_once(&doc, "\n## Findings\n").expect("Findings");
    let checks: [(&str, Vec<Option<f64>>); 4] = [
        (
            "(measured ",
            vec![
                None,
                Some(err("swirl375-f32-quick", "max_force_error")),
                Some(err("fig7-f32-quick", "max_force_error")),
            ],
        ),
        (
            "The worst f32 error left is bead-wall on fig7 (",
            vec![Some(err("fig7-f32-quick", "max_wall_error"))],
        ),
        (
            "**The f64 margin is ",
            vec![Some(f64_tol / f64_worst), Some(f64_worst), Some(f64_tol)],
        ),
        (
            "purpose (short and readable); bead-bead contacts away from the wall:\n  ",
            vec![Some(err("swirl375-f64-quick", "max_bead_error"))],
        ),
    ];
    let mut bad = Vec::new();
    for (anchor, values) in checks {
        let text = match after_once(findings, anchor) {
            Ok(t) => t,
            Err(e) => {
                bad.push(e);
                continue;
            }
        };
        let found = numbers_as_written(text);
        for (k, v) in values.iter().enumerate() {
            match (found.get(k), v) {
                (Some(w), Some(v)) if !agrees(w, *v) => {
                    bad.push(format!("{anchor:?} #{k}: the doc says {w}, the files {v}"))
                }
                (None, _) => bad.push(format!("{anchor:?} #{k}: no number")),
                _ => {}
            }
        }
    }
    assert!(
        bad.is_empty(),
        "docs/validation.md Findings:\n{}",
        bad.join("\n")
    );
}
