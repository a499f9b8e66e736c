//! The numbers `docs/embedded.md` quotes are those of the files the tools
//! wrote: `docs/data/firmware.json` (the example firmware,
//! `bash ports/cortex-m-example/numbers.sh`) and `docs/data/embedded.json`
//! (the golden scene, `bash ports/embedded-counts.sh`). Each check names an
//! anchor in the doc (found once) and the values the numbers right after it
//! must equal at the precision they are printed with: `104 000` to the
//! thousand, `278` to one, `54.6` to the tenth. A number changed in the doc
//! but not in its file, or the other way round, fails here.

use serde_json::Value;
use swirl_tests::quoted::{after_once, at, json, numbers, read, rounds_to};

/// One line per quoted number of `doc` that is not its value in the files.
fn mismatches(doc: &str, firmware: &Value, golden: &Value) -> Vec<String> {
    let run = |name: &str, key: &str| at(firmware, &format!("runs/{name}/{key}"));
    let text = |name: &str| at(firmware, &format!("firmware/{name}/text_bytes")) / 1024.0;
    let (m4f, m3) = ("m4f-text-periods", "m3-text-period");
    let per_second = |name: &str, hz: f64| hz / run(name, "instructions_per_step");
    let dt = run(m4f, "dt_s");
    let runs: Vec<&str> = firmware["runs"]
        .as_object()
        .expect("runs")
        .keys()
        .map(String::as_str)
        .collect();
    let observe: Vec<f64> = runs
        .iter()
        .map(|r| run(r, "observe_instructions"))
        .collect();
    let (lo, hi) = observe
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    let background = run(m4f, "beads") - 1.0;
    let golden = |target: &str, scalar: &str| {
        let runs = golden["runs"].as_array().expect("runs");
        let r = runs
            .iter()
            .find(|r| r["profile"] == "release" && r["target"] == target)
            .unwrap_or_else(|| panic!("no release run on {target}"));
        at(r, &format!("instructions_per_bead_step/{scalar}"))
    };
    let checks: Vec<(&str, Vec<f64>)> = vec![
        (
            "| Cortex-M4F, f32, text (`core::fmt`) |",
            vec![run("m4f-text-1000", "stack_peak_bytes")],
        ),
        (
            "| Cortex-M4F, f32, defmt |",
            vec![run("m4f-defmt-1000", "stack_peak_bytes")],
        ),
        (
            "| Cortex-M3, Q16_48, text (`core::fmt`) |",
            vec![run("m3-text-1000", "stack_peak_bytes")],
        ),
        (
            "| Cortex-M3, Q16_48, defmt |",
            vec![run("m3-defmt-1000", "stack_peak_bytes")],
        ),
        (
            "Two whole drive periods on the M4F (CI's run) peak at",
            vec![run(m4f, "stack_peak_bytes")],
        ),
        (
            "example firmware: Cortex-M4F f32",
            vec![text("m4f-text"), text("m4f-defmt")],
        ),
        ("Cortex-M3 Q16_48", vec![text("m3-text"), text("m3-defmt")]),
        (
            "| Cortex-M4F, f32 |",
            vec![
                run(m4f, "instructions_per_step"),
                run(m4f, "instructions_per_bead_step"),
                per_second(m4f, 64e6),
                per_second(m4f, 168e6),
            ],
        ),
        (
            "| Cortex-M3, Q16_48 (first period) |",
            vec![
                run(m3, "instructions_per_step"),
                run(m3, "instructions_per_bead_step"),
                per_second(m3, 64e6),
                per_second(m3, 168e6),
            ],
        ),
        ("The time step of this plate is", vec![dt * 1e6]),
        ("one simulated second is", vec![1.0 / dt]),
        // The fraction of real time, 1/x: steps/s over steps per second.
        ("at most 1/", vec![1.0 / dt / per_second(m4f, 168e6)]),
        (
            "before the beads touch much, it is",
            vec![run("m3-defmt-1000", "instructions_per_bead_step")],
        ),
        (
            "One `observe` costs",
            vec![lo / 1e6, hi / 1e6, lo / background, hi / background],
        ),
        (
            "(single-precision FPU) | `f32` |",
            vec![
                golden("thumbv7em-none-eabihf", "I16F48") / golden("thumbv7em-none-eabihf", "f32"),
            ],
        ),
        (
            "| `Q16_48` (feature `fixed`) |",
            vec![golden("thumbv7m-none-eabi", "f32") / golden("thumbv7m-none-eabi", "I16F48")],
        ),
    ];
    let mut out = Vec::new();
    for (anchor, values) in checks {
        let after = match after_once(doc, anchor) {
            Ok(after) => after,
            Err(e) => {
                out.push(e);
                continue;
            }
        };
        let quoted = numbers(after, values.len());
        for (k, &value) in values.iter().enumerate() {
            match quoted.get(k) {
                // The doc's number is the value rounded to its last digit.
                Some(&(q, half)) if rounds_to(q, half, value) => {}
                Some(&(q, _)) => out.push(format!(
                    "{anchor:?} #{k}: the doc says {q}, the file {value}"
                )),
                None => out.push(format!("{anchor:?} #{k}: no number in the doc")),
            }
        }
    }
    // The example output is the two-period run's, line for line.
    let printed: Vec<&str> = firmware["runs"][m4f]["printed"]
        .as_array()
        .expect("printed")
        .iter()
        .map(|l| l.as_str().expect("a line"))
        .collect();
    let shown: Vec<&str> = doc
        .split("```text\n")
        .nth(1)
        .and_then(|s| s.split("```").next())
        .map(|s| s.lines().collect())
        .unwrap_or_default();
    if shown != printed {
        out.push("the example output is not m4f-text-periods' printed lines".to_owned());
    }
    out
}

#[test]
fn the_embedded_doc_quotes_the_data_files() {
    let bad = mismatches(
        &read("docs/embedded.md"),
        &json("docs/data/firmware.json"),
        &json("docs/data/embedded.json"),
    );
    assert!(bad.is_empty(), "docs/embedded.md:\n{}", bad.join("\n"));
}

#[test]
fn a_changed_number_is_caught() {
    let doc = read("docs/embedded.md");
    let (firmware, golden) = (
        json("docs/data/firmware.json"),
        json("docs/data/embedded.json"),
    );
    let row = "| Cortex-M3, Q16_48 (first period) | ";
    let at = doc.find(row).expect("the M3 row") + row.len();
    // The per-step count, one more in its leading digit.
    let lead = doc[at..]
        .chars()
        .next()
        .and_then(|c| c.to_digit(10))
        .expect("a digit");
    let changed = format!("{}{}{}", &doc[..at], (lead + 1) % 10, &doc[at + 1..]);
    let bad = mismatches(&changed, &firmware, &golden);
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].contains("#0"), "{bad:?}");
}
