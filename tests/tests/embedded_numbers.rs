//! The numbers `docs/embedded.md` and `docs/ports.md` quote are those of
//! the files the tools wrote: `docs/data/firmware.json` (the example
//! firmware, `bash ports/cortex-m-example/numbers.sh`) and
//! `docs/data/embedded.json` (the golden scene, the firmware's flash sizes
//! and the host's world sizes, `bash ports/embedded-counts.sh`). Numbers
//! the docs derive (bytes per bead, the largest capacity per RAM size,
//! ratios) are derived here from the files' values. Each check names an
//! anchor in the doc (found once) and the values the numbers right after it
//! must equal at the precision they are printed with: `104 000` to the
//! thousand, `278` to one, `54.6` to the tenth. A number changed in the doc
//! but not in its file, or the other way round, fails here.

use serde_json::Value;
use swirl_kernel::World;
use swirl_tests::quoted::{after_once, at, json, numbers, planted, read, rounds_to};

/// The values of one data file set: the example firmware's
/// (`firmware.json`) and the golden scene's (`embedded.json`).
struct Files<'a> {
    firmware: &'a Value,
    golden: &'a Value,
}

impl Files<'_> {
    fn run(&self, name: &str, key: &str) -> f64 {
        at(self.firmware, &format!("runs/{name}/{key}"))
    }

    /// The golden scene's run on `target` in `profile`.
    fn golden_run(&self, target: &str, profile: &str) -> &Value {
        self.golden["runs"]
            .as_array()
            .expect("runs")
            .iter()
            .find(|r| r["profile"] == profile && r["target"] == target)
            .unwrap_or_else(|| panic!("no {profile} run on {target}"))
    }

    fn ipbs(&self, target: &str, profile: &str, scalar: &str) -> f64 {
        at(
            self.golden_run(target, profile),
            &format!("instructions_per_bead_step/{scalar}"),
        )
    }

    /// `size_of::<World<S, n>>()` on the 32-bit targets (the M4F's firmware;
    /// [`Files::ram_disagreements`] checks that the others print the same).
    fn ram32(&self, scalar: &str, n: u32) -> f64 {
        at(
            self.golden_run("thumbv7em-none-eabihf", "release"),
            &format!("ram_bytes/{scalar}/{n}"),
        )
    }

    fn host_ram(&self, scalar: &str, n: u32) -> f64 {
        at(self.golden, &format!("host/ram_bytes/{scalar}/{n}"))
    }

    /// Bytes per bead and the fixed part of a 32-bit world of `scalar`
    /// (`f32` or `I16F48`, the example firmware's): the slope between
    /// N = 64 (golden firmware) and N = 376 (example firmware), both
    /// multiples of 8, so that neither size holds padding to the world's
    /// 8-byte alignment, and the size at N = 64 less 64 beads.
    fn per_bead_and_fixed(&self, scalar: &str) -> (f64, f64) {
        let run = match scalar {
            "f32" => "m4f-text-1000",
            _ => "m3-text-1000",
        };
        assert_eq!(self.run(run, "beads"), 376.0, "{run}'s capacity");
        let (small, large) = (self.ram32(scalar, 64), self.run(run, "world_bytes"));
        let per_bead = (large - small) / (376.0 - 64.0);
        (per_bead, small - 64.0 * per_bead)
    }

    /// The largest capacity whose world of `scalar` leaves 4 KiB of `ram`
    /// (bytes) for the stack.
    fn largest_capacity(&self, scalar: &str, ram: f64) -> f64 {
        let (per_bead, fixed) = self.per_bead_and_fixed(scalar);
        ((ram - 4096.0 - fixed) / per_bead).floor()
    }

    /// The code (KB) reachable from `part` (`step`, `scene`) of each
    /// scalar on `target`.
    fn code_kb(&self, target: &str, part: &str) -> Vec<f64> {
        SCALARS
            .iter()
            .map(|s| {
                at(
                    self.golden,
                    &format!("flash/{target}/{part}_code_bytes/{s}"),
                ) / 1e3
            })
            .collect()
    }

    /// Where the files do not hold what the docs' grouping of them says:
    /// every 32-bit run prints the same world sizes, and the three 8-byte
    /// scalars' worlds are of one size (on the 32-bit targets and the host).
    fn ram_disagreements(&self) -> Vec<String> {
        let mut out = Vec::new();
        for run in self.golden["runs"].as_array().expect("runs") {
            if run["ram_bytes"] != self.golden_run("thumbv7em-none-eabihf", "release")["ram_bytes"]
            {
                out.push(format!(
                    "{}'s world sizes differ from the M4F's",
                    run["target"]
                ));
            }
        }
        for n in [64, 375] {
            for s in ["f64", "I32F32"] {
                if self.ram32(s, n) != self.ram32("I16F48", n)
                    || self.host_ram(s, n) != self.host_ram("I16F48", n)
                {
                    out.push(format!(
                        "the {s} world at N = {n} is not the I16F48 one's size"
                    ));
                }
            }
        }
        out
    }
}

const SCALARS: [&str; 4] = ["f32", "f64", "I16F48", "I32F32"];

/// One line per quoted number of `doc` that is not its value in `checks`:
/// each anchor must be in the doc once, and the numbers right after it are
/// the values rounded to their last printed digit.
fn compare(doc: &str, checks: Vec<(&str, Vec<f64>)>) -> Vec<String> {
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
    out
}

/// One line per quoted number of `docs/embedded.md` that is not its value
/// in the files.
fn mismatches(doc: &str, firmware: &Value, golden: &Value) -> Vec<String> {
    let files = Files { firmware, golden };
    let run = |name: &str, key: &str| files.run(name, key);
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
    let m3_observe: Vec<f64> = runs
        .iter()
        .filter(|r| r.starts_with("m3-"))
        .map(|r| run(r, "observe_instructions"))
        .collect();
    let m3_lo = m3_observe.iter().copied().fold(f64::INFINITY, f64::min);
    let m3_hi = m3_observe.iter().copied().fold(0.0, f64::max);
    let (v7em, v7m) = ("thumbv7em-none-eabihf", "thumbv7m-none-eabi");
    let ram = |scalar: &str, world_run: &str| {
        let (per_bead, fixed) = files.per_bead_and_fixed(scalar);
        vec![per_bead, fixed, run(world_run, "world_bytes")]
    };
    let capacities = |kib: f64| {
        ["f32", "I16F48"]
            .map(|s| files.largest_capacity(s, kib * 1024.0))
            .to_vec()
    };
    // The scene code of the example's two cores, KB: the printed ranges'
    // ends are the smallest rounded down and the largest rounded up.
    let scene_range = |scalars: [&str; 2]| {
        let kb: Vec<f64> = [v7em, v7m]
            .iter()
            .flat_map(|t| {
                scalars.map(|s| at(golden, &format!("flash/{t}/scene_code_bytes/{s}")) / 1e3)
            })
            .collect();
        let lo = kb.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = kb.iter().copied().fold(0.0, f64::max);
        vec![lo.floor(), hi.ceil()]
    };
    let per_period = run(m4f, "steps") / run(m4f, "lines");
    let checks: Vec<(&str, Vec<f64>)> = vec![
        (
            "The firmware runs 4 drive periods (",
            vec![4.0 * per_period],
        ),
        (
            "at the board's nominal clock (",
            vec![at(
                files.golden_run(v7em, "release"),
                "instructions_per_tick",
            )],
        ),
        ("\n| `f32` |", ram("f32", "m4f-text-1000")),
        (
            "\n| `f64`, `Q16_48`, `Q32_32` |",
            ram("I16F48", "m3-text-1000"),
        ),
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
            "`World::<S, N>::MAX_STATE_LEN` bytes, about",
            vec![
                (World::<f32, 376>::MAX_STATE_LEN - World::<f32, 64>::MAX_STATE_LEN) as f64 / 312.0,
            ],
        ),
        ("| 16 KiB |", capacities(16.0)),
        ("| 64 KiB |", capacities(64.0)),
        ("| 256 KiB |", capacities(256.0)),
        (
            "example firmware: Cortex-M4F f32",
            vec![text("m4f-text"), text("m4f-defmt")],
        ),
        ("Cortex-M3 Q16_48", vec![text("m3-text"), text("m3-defmt")]),
        (
            "the code reachable from one scalar's set-up, steps and digest\nis",
            [
                scene_range(["f32", "f64"]),
                scene_range(["I16F48", "I32F32"]),
            ]
            .concat(),
        ),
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
        // The M3's observe and step beside the micromath costs.
        ("0.1 million of its", vec![m3_lo / 1e6, m3_hi / 1e6]),
        (
            "while a single step costs",
            vec![run(m3, "instructions_per_step") / 1e6],
        ),
        (
            "(single-precision FPU) | `f32` |",
            vec![files.ipbs(v7em, "release", "I16F48") / files.ipbs(v7em, "release", "f32")],
        ),
        (
            "| `Q16_48` (feature `fixed`) |",
            vec![files.ipbs(v7m, "release", "f32") / files.ipbs(v7m, "release", "I16F48")],
        ),
    ];
    let mut out = compare(doc, checks);
    out.extend(files.ram_disagreements());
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

/// One line per quoted number of `docs/ports.md`'s Numbers that is not its
/// value in the files.
fn ports_mismatches(doc: &str, firmware: &Value, golden: &Value) -> Vec<String> {
    let files = Files { firmware, golden };
    let (v7em, v7m, v6m) = (
        "thumbv7em-none-eabihf",
        "thumbv7m-none-eabi",
        "thumbv6m-none-eabi",
    );
    let ipbs = |target: &str, profile: &str| {
        SCALARS
            .iter()
            .map(|s| files.ipbs(target, profile, s))
            .collect::<Vec<_>>()
    };
    let flash = |target: &str| {
        [
            vec![at(golden, &format!("flash/{target}/text_bytes"))],
            files.code_kb(target, "step"),
            files.code_kb(target, "scene"),
        ]
        .concat()
    };
    // The two rows of one table block: N = 64, its four sizes, N = 375, its.
    let ram = |size: &dyn Fn(&str, u32) -> f64| {
        [64, 375]
            .iter()
            .flat_map(|&n| {
                std::iter::once(f64::from(n)).chain(SCALARS.iter().map(move |s| size(s, n)))
            })
            .collect::<Vec<_>>()
    };
    let example = |run: &str| {
        vec![
            files.run(run, "world_bytes"),
            files.run(run, "stack_peak_bytes"),
        ]
    };
    let stack =
        |target: &str, profile: &str| at(files.golden_run(target, profile), "stack_peak_bytes");
    let (f32_bead, f32_fixed) = files.per_bead_and_fixed("f32");
    let (wide_bead, _) = files.per_bead_and_fixed("I16F48");
    let checks: Vec<(&str, Vec<f64>)> = vec![
        (
            "| Cortex-M4F (FPU), release (`opt-level = \"s\"`) |",
            ipbs(v7em, "release"),
        ),
        (
            "| Cortex-M4F, debug (`opt-level = 1`) |",
            ipbs(v7em, "debug"),
        ),
        ("| Cortex-M3 (no FPU), release |", ipbs(v7m, "release")),
        (
            "the fixed-point step is the fastest scalar (",
            vec![files.ipbs(v7m, "release", "f32") / files.ipbs(v7m, "release", "I16F48")],
        ),
        (
            "single-precision FPU, f32 is",
            vec![files.ipbs(v7em, "release", "I16F48") / files.ipbs(v7em, "release", "f32")],
        ),
        ("| thumbv7em-none-eabihf |", flash(v7em)),
        ("| thumbv7m-none-eabi |", flash(v7m)),
        ("| thumbv6m-none-eabi |", flash(v6m)),
        ("| Cortex-M (32-bit) |", ram(&|s, n| files.ram32(s, n))),
        ("| x86_64 |", ram(&|s, n| files.host_ram(s, n))),
        ("That is about", vec![f32_bead, wide_bead]),
        ("scalars, plus\nabout", vec![f32_fixed / 1e3]),
        (
            "the golden firmware's stack peaks at",
            vec![
                stack(v7m, "release"),
                stack(v7em, "release"),
                stack(v7em, "debug"),
            ],
        ),
        (
            "Each\nscalar's world (",
            vec![files.ram32("I16F48", 64) / 1e3],
        ),
        ("| Cortex-M4F, f32, text |", example("m4f-text-1000")),
        ("| Cortex-M4F, f32, defmt |", example("m4f-defmt-1000")),
        (
            "| Cortex-M3 (64 KiB), Q16_48, text |",
            example("m3-text-1000"),
        ),
        (
            "| Cortex-M3 (64 KiB), Q16_48, defmt |",
            example("m3-defmt-1000"),
        ),
    ];
    let mut out = compare(doc, checks);
    out.extend(files.ram_disagreements());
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
fn the_ports_doc_quotes_the_data_files() {
    let bad = ports_mismatches(
        &read("docs/ports.md"),
        &json("docs/data/firmware.json"),
        &json("docs/data/embedded.json"),
    );
    assert!(bad.is_empty(), "docs/ports.md:\n{}", bad.join("\n"));
}

#[test]
fn a_changed_number_is_caught() {
    let (firmware, golden) = (
        json("docs/data/firmware.json"),
        json("docs/data/embedded.json"),
    );
    // The M3's per-step count; the f32 world's bytes per bead, from which
    // the doc derives nothing else it prints.
    let embedded = read("docs/embedded.md");
    for (row, k) in [
        ("| Cortex-M3, Q16_48 (first period) | ", "#0"),
        ("\n| `f32` | ", "#0"),
        ("| 64 KiB | ", "#0"),
    ] {
        let bad = mismatches(&planted(&embedded, row), &firmware, &golden);
        assert_eq!(bad.len(), 1, "{row:?}: {bad:?}");
        assert!(bad[0].contains(k), "{bad:?}");
    }
    // The x86_64 f32 world at N = 64; the M3's whole firmware text.
    let ports = read("docs/ports.md");
    for (row, k) in [
        ("| x86_64 | 64 | ", "#1"),
        ("| thumbv7m-none-eabi | ", "#0"),
    ] {
        let bad = ports_mismatches(&planted(&ports, row), &firmware, &golden);
        assert_eq!(bad.len(), 1, "{row:?}: {bad:?}");
        assert!(bad[0].contains(k), "{bad:?}");
    }
}
