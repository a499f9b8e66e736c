//! The bench numbers `docs/performance.md` and the README's numbers row
//! quote are those of the files `swirl-bench` wrote into `docs/data/`
//! (`bench-speed.csv`, `bench-ratios.csv`, `bench-scaling.csv`,
//! `bench-cores.csv`, `bench-memory.csv`, `bench.md`; the doc names the
//! commands), and the
//! instruction counts those of `instructions.csv`
//! (`scripts/count-instructions.sh`). Each check
//! names an anchor in the doc (found once) and the values the numbers
//! after it, up to the end of their paragraph or table, must equal at the
//! precision they are printed with: `3.5×` to the tenth, `13.55` to the
//! hundredth, `1.8e-10` to a tenth of its mantissa; a label or a goal in
//! between (`N = 5000`, `1.8×`) is passed over. Not checked here: the
//! negative controls of the physics check and
//! the split of a count into parts (from callgrind's annotations), which
//! are in no data file.
//! A number changed in the doc but not in its file, or the other way
//! round, fails here.

use swirl_tests::quoted::{self, Table, after_once, agrees, json, numbers_as_written, read, table};

/// The data files the docs quote.
struct Data {
    speed: Table,
    ratios: Table,
    scaling: Table,
    cores: Table,
    /// `size_of` of the worlds (`--memory`).
    memory: Table,
    /// Callgrind's counts.
    instructions: Table,
    /// `bench.md`, the whole report.
    report: String,
}

/// The value of `column` in the one row of `t` whose cells read `keys`.
fn cell(t: &Table, name: &str, keys: &[(&str, &str)], column: &str) -> f64 {
    let index = |c: &str| {
        t.head
            .iter()
            .position(|h| h == c)
            .unwrap_or_else(|| panic!("{name}: no column {c}"))
    };
    let keys: Vec<(usize, &str)> = keys.iter().map(|(c, v)| (index(c), *v)).collect();
    let rows: Vec<usize> = (0..t.text.len())
        .filter(|&r| keys.iter().all(|(i, v)| t.text[r][*i] == *v))
        .collect();
    assert_eq!(rows.len(), 1, "{name}: rows at {keys:?}");
    t.rows[rows[0]][index(column)]
}

impl Data {
    fn load() -> Self {
        Data {
            speed: table("docs/data/bench-speed.csv"),
            ratios: table("docs/data/bench-ratios.csv"),
            scaling: table("docs/data/bench-scaling.csv"),
            cores: table("docs/data/bench-cores.csv"),
            memory: table("docs/data/bench-memory.csv"),
            instructions: table("docs/data/instructions.csv"),
            report: read("docs/data/bench.md"),
        }
    }

    /// swirl375's `column` of `side` (`swirl f32`, `LAMMPS gravity`).
    fn speed(&self, side: &str, column: &str) -> f64 {
        cell(&self.speed, "bench-speed.csv", &[("side", side)], column)
    }

    /// Median CPU ns per bead-step of `side`.
    fn cpu(&self, side: &str) -> f64 {
        self.speed(side, "cpu_ns_per_bead_step")
    }

    /// A ratio of `bench-ratios.csv` on the CPU (`cpu`) or wall clock.
    fn ratio(&self, ratio: &str, clock: &str) -> f64 {
        cell(&self.ratios, "bench-ratios.csv", &[("ratio", ratio)], clock)
    }

    fn scaling(&self, beads: &str, world: &str, column: &str) -> f64 {
        let keys = [("beads", beads), ("world", world)];
        cell(&self.scaling, "bench-scaling.csv", &keys, column)
    }

    /// The largest of `column` over the sizes of `world`, and its N.
    fn scaling_max(&self, world: &str, column: &str) -> (f64, f64) {
        let sizes = self.column(&self.scaling, "beads");
        let values = sizes.iter().map(|n| {
            let v = self.scaling(&format!("{n}"), world, column);
            (v, *n)
        });
        values.fold(
            (f64::NEG_INFINITY, f64::NAN),
            |a, b| if b.0 > a.0 { b } else { a },
        )
    }

    fn cores(&self, beads: &str, world: &str, threads: &str, column: &str) -> f64 {
        let keys = [("beads", beads), ("world", world), ("threads", threads)];
        cell(&self.cores, "bench-cores.csv", &keys, column)
    }

    /// The wall time of `a` over that of `b` at `beads` (`world`,
    /// `threads` each).
    fn cores_wall(&self, beads: &str, a: (&str, &str), b: (&str, &str)) -> f64 {
        let wall = |(w, t): (&str, &str)| self.cores(beads, w, t, "wall_ns_per_bead_step");
        wall(a) / wall(b)
    }

    /// `column` of `World<scalar, capacity>` in `bench-memory.csv`.
    fn memory(&self, scalar: &str, capacity: &str, column: &str) -> f64 {
        let keys = [("scalar", scalar), ("capacity", capacity)];
        cell(&self.memory, "bench-memory.csv", &keys, column)
    }

    /// A memory table row: the sizes at every capacity, then the fit's
    /// bytes per bead and fixed bytes.
    fn memory_row(&self, scalar: &str) -> Vec<Option<f64>> {
        let mut row: Vec<Option<f64>> = self
            .column(&self.memory, "capacity")
            .iter()
            .map(|n| Some(self.memory(scalar, &format!("{n}"), "world_bytes")))
            .collect();
        for fit in ["fit_bytes_per_bead", "fit_fixed_bytes"] {
            row.push(Some(self.memory(scalar, "64", fit)));
        }
        row
    }

    /// Instructions per bead-step of `run` (`worker`, `cores-steps`).
    fn ins(&self, run: &str, world: &str, scalar: &str) -> f64 {
        let keys = [("run", run), ("world", world), ("scalar", scalar)];
        let t = &self.instructions;
        cell(t, "instructions.csv", &keys, "instructions_per_bead_step")
    }

    /// The CPU time of the threaded world on 2 threads over that on 1.
    fn cpu_2_over_1(&self, beads: &str) -> f64 {
        let cpu = |t| self.cores(beads, "threads", t, "cpu_ns_per_bead_step");
        cpu("2") / cpu("1")
    }

    /// The distinct values of a numeric column, in file order.
    fn column(&self, t: &Table, column: &str) -> Vec<f64> {
        let i = t.head.iter().position(|h| h == column).expect("column");
        let mut out: Vec<f64> = Vec::new();
        for r in &t.rows {
            if !out.contains(&r[i]) {
                out.push(r[i]);
            }
        }
        out
    }

    /// The one value of `runs` (or of timed bead-steps, beads times
    /// `timed_steps`) over all rows of `t`: NaN when the rows differ, so
    /// that the doc's one number fails.
    fn same_in_every_row(t: &Table, f: impl Fn(&dyn Fn(&str) -> f64) -> f64) -> f64 {
        let values: Vec<f64> = t
            .rows
            .iter()
            .map(|r| {
                let get = |c: &str| r[t.head.iter().position(|h| h == c).expect("column")];
                f(&get)
            })
            .collect();
        if values.iter().all(|v| *v == values[0]) {
            values[0]
        } else {
            f64::NAN
        }
    }

    fn runs(t: &Table) -> f64 {
        Self::same_in_every_row(t, |get| get("runs"))
    }

    fn bead_steps(t: &Table) -> f64 {
        Self::same_in_every_row(t, |get| get("beads") * get("timed_steps"))
    }

    /// The 1-minute load average bench.md records at the start.
    fn start_load(&self) -> f64 {
        let after = after_once(&self.report, "load average ").expect("bench.md: a load average");
        numbers_as_written(after)[0].parse().expect("a number")
    }
}

/// The anchors of `docs/performance.md` and the values after each.
fn performance(d: &Data) -> Vec<(String, Vec<Option<f64>>)> {
    let cpu = |side: &str| Some(d.cpu(side));
    let ratio = |r: &str| Some(d.ratio(r, "cpu"));
    let ins = |world: &str, scalar: &str| Some(d.ins("worker", world, scalar));
    let check_dr = |side: &str| Some(d.speed(side, "check_max_dr_d"));
    let rel = |n: &str, w: &str| Some(d.scaling(n, w, "relative_to_n185"));
    let (f32_worst, f32_worst_n) = d.scaling_max("f32-pairs", "relative_to_n185");
    // What the pair list adds per bead at `P = 4 N` (the fits' difference).
    let list_per_bead = d.memory("f32-pairs", "64", "fit_bytes_per_bead")
        - d.memory("f32", "64", "fit_bytes_per_bead");
    let (f64_worst, f64_worst_n) = d.scaling_max("f64-pairs", "relative_to_n185");
    let cores_row = |n: &str, w: &str, t: &str| {
        vec![
            Some(d.cores(n, w, t, "wall_ns_per_bead_step")),
            Some(d.cores(n, w, t, "cpu_ns_per_bead_step")),
            Some(d.cores(n, w, t, "wall_speedup")),
        ]
    };
    let speedup = |n: &str| Some(d.cores(n, "threads", "2", "wall_speedup"));
    let pairs_over_2 = |n: &str| Some(d.cores_wall(n, ("pairs", "1"), ("threads", "2")));
    let two_over_pairs = |n: &str| Some(d.cores_wall(n, ("threads", "2"), ("pairs", "1")));
    let load = |n: &str| Some(d.cores(n, "threads", "1", "load_average"));
    let (scaling_runs, cores_runs) = (Some(Data::runs(&d.scaling)), Some(Data::runs(&d.cores)));
    let cores_bead_steps = Some(Data::bead_steps(&d.cores));
    let speed_runs = Some(Data::runs(&d.speed));

    let mut scaling_rows = Vec::new();
    for n in d.column(&d.scaling, "beads") {
        let n = format!("{n}");
        let s = |c: &str| Some(d.scaling(&n, "f32-pairs", c));
        scaling_rows.extend([
            n.parse().ok(),
            s("plate_radius_cm"),
            s("cpu_ns_per_bead_step"),
            Some(d.scaling(&n, "f64-pairs", "cpu_ns_per_bead_step")),
            s("relative_to_n185"),
            Some(d.scaling(&n, "f64-pairs", "relative_to_n185")),
        ]);
    }
    // `5000 | pairs | 1 | ...`; `50 000` reads as two numbers, passed over.
    let mut cores_rows = Vec::new();
    for (n, label) in [("5000", vec![Some(5000.0)]), ("50000", vec![None, None])] {
        for (w, t) in [("pairs", "1"), ("threads", "1"), ("threads", "2")] {
            cores_rows.extend(label.iter().copied());
            cores_rows.push(t.parse().ok());
            cores_rows.extend(cores_row(n, w, t));
        }
    }
    let owned = |v: Vec<(&str, Vec<Option<f64>>)>| {
        v.into_iter()
            .map(|(a, v)| (a.to_owned(), v))
            .collect::<Vec<_>>()
    };
    owned(vec![
        // The harness's commands: runs, and bead-steps of `--cores`.
        (
            "bench-ratios.csv\ncargo run --release -p swirl-bench -- --cases swirl375 --runs ",
            vec![speed_runs],
        ),
        (
            "bench-scaling.csv\ncargo run --release -p swirl-bench -- --cases none --scaling --runs ",
            vec![scaling_runs],
        ),
        (
            "bench-cores.csv\ncargo run --release -p swirl-bench -- --cases none --cores --runs ",
            vec![cores_runs, cores_bead_steps],
        ),
        // The physics check's first rows.
        ("| LAMMPS, as set up | ", vec![check_dr("LAMMPS gravity")]),
        ("| swirl I16F48 | ", vec![check_dr("swirl fixed")]),
        (
            "| swirl f32 (round-off of f32) | ",
            vec![check_dr("swirl f32")],
        ),
        // Today's numbers, one core.
        (
            "```sh\ncargo run --release -p swirl-bench -- --cases swirl375 --runs ",
            vec![speed_runs],
        ),
        (
            "bench.md records a load average of\n",
            vec![Some(d.start_load()), speed_runs],
        ),
        (
            "| swirl375 | 375 | `World` | ",
            vec![
                cpu("swirl f32"),
                cpu("swirl f64"),
                cpu("swirl fixed"),
                cpu("LAMMPS addforce"),
                cpu("LAMMPS gravity"),
            ],
        ),
        (
            "| swirl375 | 375 | `PairListWorld` | ",
            vec![cpu("swirl f32-pairs"), cpu("swirl f64-pairs")],
        ),
        (
            "both pass\nthe trajectory check (",
            vec![Some(
                d.speed("LAMMPS addforce", "check_max_dr_d")
                    .max(d.speed("LAMMPS gravity", "check_max_dr_d")),
            )],
        ),
        (
            "| f32 / f64 | I16F48 cost / f32 cost |\n| --- | --- | --- | --- | --- | --- | --- |\n| swirl375 | ",
            vec![
                ratio("f32 / LAMMPS"),
                ratio("f64 / LAMMPS"),
                ratio("f32-pairs / LAMMPS"),
                ratio("f64-pairs / LAMMPS"),
                ratio("f32 / f64"),
                ratio("fixed cost / f32 cost"),
            ],
        ),
        (
            "The `addforce` deck takes ",
            vec![
                // Per cent longer than `gravity`.
                Some(100.0 * (d.cpu("LAMMPS addforce") / d.cpu("LAMMPS gravity") - 1.0)),
                ratio("f32 / LAMMPS addforce"),
                ratio("f32-pairs / LAMMPS addforce"),
                Some(d.ratio("f32 / LAMMPS", "wall")),
                Some(d.ratio("f32-pairs / LAMMPS", "wall")),
            ],
        ),
        (
            "per bead. Callgrind counts ",
            vec![
                ins("pairs", "f32"),
                ins("plain", "f32"),
                ins("pairs", "f64"),
                ins("plain", "f64"),
                ins("pairs", "fixed"),
                ins("plain", "fixed"),
                // The command's seed, warm-up and steps.
                None,
                None,
                None,
                None,
                ins("pairs", "f32"),
            ],
        ),
        (
            "1.99× at N = 50 000. On one thread the threaded world takes ",
            vec![
                Some(d.ins("cores-steps", "threads", "f32")),
                None,
                Some(d.ins("cores-steps", "pairs", "f32")),
            ],
        ),
        (
            "| swirl375, instructions per bead-step (x86_64) | f32 | f64 | I16F48 |\n| --- | --- | --- | --- |\n| `World` | ",
            vec![
                ins("plain", "f32"),
                ins("plain", "f64"),
                ins("plain", "fixed"),
                ins("pairs", "f32"),
                ins("pairs", "f64"),
                ins("pairs", "fixed"),
            ],
        ),
        (
            "The f32 step runs at about ",
            vec![
                Some(d.ins("worker", "plain", "f32") / d.cpu("swirl f32")),
                // I16F48 over f32, `World`.
                Some(d.ins("worker", "plain", "fixed") / d.ins("worker", "plain", "f32")),
            ],
        ),
        (
            "(f64 against f64 with the list: ",
            vec![check_dr("swirl f64-pairs")],
        ),
        // Cost against N.
        (
            "and has no contacts for many periods); about ",
            vec![Some(
                d.scaling("185", "f32-pairs", "beads")
                    * d.scaling("185", "f32-pairs", "timed_steps"),
            )],
        ),
        (
            "written in the same idle sitting by\n`cargo run --release -p swirl-bench -- --cases none --scaling --runs ",
            vec![scaling_runs, scaling_runs],
        ),
        (
            "| f32-pairs / N=185 | f64-pairs / N=185 |\n| --- | --- | --- | --- | --- | --- |\n",
            scaling_rows,
        ),
        (
            "At N = 5000 a bead-step costs ",
            vec![
                rel("5000", "f32-pairs"),
                rel("5000", "f64-pairs"),
                None,
                Some(f32_worst_n),
                Some(f32_worst),
                Some(f64_worst_n),
                Some(f64_worst),
            ],
        ),
        (
            "`contacts_per_bead`, f32: ",
            vec![
                Some(d.scaling_max("f32-pairs", "contacts_per_bead").0),
                Some(d.scaling("185", "f32-pairs", "contacts_per_bead")),
                None,
                Some(d.scaling("5000", "f32-pairs", "contacts_per_bead")),
            ],
        ),
        // One world on every core.
        (
            "`cargo run --release -p swirl-bench -- --cases none --cores --runs ",
            vec![
                cores_runs,
                cores_bead_steps,
                cores_runs,
                None,
                load("5000"),
                None,
                load("50000"),
            ],
        ),
        (
            "| wall speed-up over threads on 1 |\n| --- | --- | --- | --- | --- | --- |\n",
            cores_rows,
        ),
        (
            "One to two cores speeds the threaded world up ",
            vec![
                speedup("5000"),
                None,
                speedup("50000"),
                None,
                None,
                // The goal, 1.8×, and `N = 5000`.
                None,
                None,
                two_over_pairs("5000"),
                // A step's wall time on two threads, in µs.
                Some(5000.0 * d.cores("5000", "threads", "2", "wall_ns_per_bead_step") / 1e3),
                Some(d.cpu_2_over_1("5000")),
                None,
                None,
                Some(d.cpu_2_over_1("50000")),
                pairs_over_2("50000"),
            ],
        ),
        // The goals.
        (
            "| f32 ≥ 10× LAMMPS's fastest deck | ",
            vec![ratio("f32-pairs / LAMMPS"), ratio("f32 / LAMMPS")],
        ),
        (
            "| f64 ≥ 5× LAMMPS's fastest deck | ",
            vec![ratio("f64-pairs / LAMMPS"), ratio("f64 / LAMMPS")],
        ),
        (
            "| fixed point ≤ 2× f32's cost | ",
            vec![ratio("fixed cost / f32 cost")],
        ),
        (
            "| cost per bead-step from N = 185 to 5000 within 1.15× | ",
            vec![
                rel("5000", "f32-pairs"),
                rel("5000", "f64-pairs"),
                None,
                Some(f32_worst),
                Some(f32_worst_n),
                Some(f64_worst),
                Some(f64_worst_n),
            ],
        ),
        ("| `World<f32, N>` (bytes) | ", d.memory_row("f32")),
        ("| `World<f64, N>` (bytes) | ", d.memory_row("f64")),
        (
            "| `PairListWorld<f32, N, 4 N>` (bytes) | ",
            d.memory_row("f32-pairs"),
        ),
        (
            "| `PairListWorld<f64, N, 4 N>` (bytes) | ",
            d.memory_row("f64-pairs"),
        ),
        (
            "adds `4 P` bytes and its counts: with `P = 4 N`,",
            vec![
                Some(list_per_bead),
                Some(d.memory("f32-pairs", "64", "fit_bytes_per_bead")),
                Some(d.memory("f64-pairs", "64", "fit_bytes_per_bead")),
                Some(d.memory("f32", "64", "fit_bytes_per_bead")),
            ],
        ),
        (
            "the pair list's room at 4 pairs per bead (from the memory table below):",
            vec![
                Some(d.memory("f32", "64", "fit_bytes_per_bead")),
                Some(d.memory("f64", "64", "fit_bytes_per_bead")),
                Some(list_per_bead),
                Some(d.memory("f32-pairs", "64", "fit_bytes_per_bead")),
                Some(d.memory("f64-pairs", "64", "fit_bytes_per_bead")),
            ],
        ),
        (
            "| one world ≥ 1.8× faster on 2 cores at N = 50 000 | ",
            vec![speedup("50000"), speedup("5000")],
        ),
        (
            "| threaded world on 2 cores faster than the pair-list world on 1 | ",
            vec![pairs_over_2("50000"), None, None, two_over_pairs("5000")],
        ),
        (
            "Why the first is not met: 10× LAMMPS's `fix gravity` deck is about ",
            vec![
                Some(d.cpu("LAMMPS gravity") / 10.0),
                cpu("swirl f32-pairs"),
                ins("pairs", "f32"),
                cpu("swirl f32-pairs"),
                // The instructions that fit 10× LAMMPS at that rate.
                Some(
                    d.ins("worker", "pairs", "f32") * d.cpu("LAMMPS gravity")
                        / 10.0
                        / d.cpu("swirl f32-pairs"),
                ),
            ],
        ),
    ])
}

/// The anchors of the README's numbers row and the values after each.
fn readme(d: &Data) -> Vec<(String, Vec<Option<f64>>)> {
    let cpu = |side: &str| Some(d.cpu(side));
    let ratio = |r: &str| Some(d.ratio(r, "cpu"));
    vec![(
        "| step cost, swirl375 (N = 375), one x86_64 core | f32 ".to_owned(),
        vec![
            cpu("swirl f32"),
            cpu("swirl f64"),
            cpu("swirl fixed"),
            cpu("swirl f32-pairs"),
            cpu("swirl f64-pairs"),
            ratio("f32 / LAMMPS"),
            ratio("f32-pairs / LAMMPS"),
            ratio("f64 / LAMMPS"),
            ratio("f64-pairs / LAMMPS"),
            // The command's `--runs`.
            Some(Data::runs(&d.speed)),
        ],
    )]
}

fn mismatches(doc: &str, checks: &[(String, Vec<Option<f64>>)]) -> Vec<String> {
    checks
        .iter()
        .flat_map(|(anchor, values)| quoted::mismatches(doc, anchor, values))
        .collect()
}

#[test]
fn the_performance_doc_quotes_the_data_files() {
    let d = Data::load();
    let bad = mismatches(&read("docs/performance.md"), &performance(&d));
    assert!(bad.is_empty(), "docs/performance.md:\n{}", bad.join("\n"));
}

#[test]
fn the_readme_numbers_row_quotes_the_data_files() {
    let d = Data::load();
    let bad = mismatches(&read("README.md"), &readme(&d));
    assert!(bad.is_empty(), "README.md:\n{}", bad.join("\n"));
}

/// The goals table's verdicts follow from the files' numbers.
#[test]
fn the_goals_verdicts_follow_the_data_files() {
    let d = Data::load();
    let doc = read("docs/performance.md");
    let verdict = |goal: &str| {
        let row = doc
            .lines()
            .find(|l| {
                l.strip_prefix("| ")
                    .and_then(|l| l.strip_prefix(goal))
                    .is_some_and(|rest| rest.starts_with(" |"))
            })
            .unwrap_or_else(|| panic!("no goal {goal:?}"));
        row.trim_end_matches('|')
            .rsplit('|')
            .next()
            .expect("a cell")
            .trim()
            .to_owned()
    };
    let ratio = |r: &str| d.ratio(r, "cpu");
    let yes_no = |met: bool| if met { "yes" } else { "no" };
    let f64_met = match (
        ratio("f64-pairs / LAMMPS") >= 5.0,
        ratio("f64 / LAMMPS") >= 5.0,
    ) {
        (_, true) => "yes",
        (true, false) => "with the pair list",
        (false, false) => "no",
    };
    let rel = |n: &str, w: &str| d.scaling(n, w, "relative_to_n185");
    let ends = rel("5000", "f32-pairs") <= 1.15 && rel("5000", "f64-pairs") <= 1.15;
    let every = d.scaling_max("f32-pairs", "relative_to_n185").0 <= 1.15
        && d.scaling_max("f64-pairs", "relative_to_n185").0 <= 1.15;
    let scaling_met = match (ends, every) {
        (_, true) => "yes",
        (true, false) => "at the ends, not at every size",
        (false, false) => "no",
    };
    let faster = |n: &str| d.cores_wall(n, ("pairs", "1"), ("threads", "2")) > 1.0;
    let threads_met = match (faster("50000"), faster("5000")) {
        (true, true) => "yes",
        (true, false) => "at N = 50 000, not at 5000",
        (false, true) => "at N = 5000, not at 50 000",
        (false, false) => "no",
    };
    let speedup = d.cores("50000", "threads", "2", "wall_speedup");
    for (goal, want) in [
        (
            "f32 ≥ 10× LAMMPS's fastest deck",
            yes_no(ratio("f32-pairs / LAMMPS").max(ratio("f32 / LAMMPS")) >= 10.0),
        ),
        ("f64 ≥ 5× LAMMPS's fastest deck", f64_met),
        (
            "fixed point ≤ 2× f32's cost",
            yes_no(ratio("fixed cost / f32 cost") <= 2.0),
        ),
        (
            "cost per bead-step from N = 185 to 5000 within 1.15×",
            scaling_met,
        ),
        (
            "one world ≥ 1.8× faster on 2 cores at N = 50 000",
            yes_no(speedup >= 1.8),
        ),
        (
            "threaded world on 2 cores faster than the pair-list world on 1",
            threads_met,
        ),
    ] {
        assert_eq!(verdict(goal), want, "{goal}");
    }
}

/// The checker itself: a digit planted in a quoted number fails, and
/// only that number; a missing anchor fails.
#[test]
fn a_planted_digit_is_caught() {
    assert!(agrees("3.5", 3.5304) && !agrees("3.6", 3.5304));
    assert!(agrees("1.8e-10", 1.8e-10) && !agrees("1.9e-10", 1.8e-10));
    assert!(agrees("60000000", 6e7) && !agrees("11", 12.0));
    let d = Data::load();
    let checks = performance(&d);
    let doc = read("docs/performance.md");
    assert!(mismatches(&doc, &checks).is_empty());
    // f32's ns per bead-step, one more in its leading digit.
    let bad = mismatches(
        &quoted::planted(&doc, "| swirl375 | 375 | `World` | "),
        &checks,
    );
    assert_eq!(bad.len(), 1, "{bad:?}");
    assert!(bad[0].contains("#0"), "{bad:?}");
    assert!(!quoted::mismatches(&doc, "no such anchor in the doc", &[None]).is_empty());
}

/// Every data file quoted here has its units sidecar, naming each of its
/// columns with a unit.
#[test]
fn every_quoted_file_has_its_units() {
    for stem in [
        "bench-speed",
        "bench-ratios",
        "bench-scaling",
        "bench-cores",
        "bench-memory",
        "instructions",
    ] {
        let t = table(&format!("docs/data/{stem}.csv"));
        let units = json(&format!("docs/data/{stem}.units.json"));
        let columns = units["columns"].as_array().expect("columns");
        for column in &t.head {
            let entry = columns.iter().find(|c| c["name"] == column.as_str());
            let unit = entry.and_then(|c| c["unit"].as_str());
            assert!(unit.is_some(), "{stem}.units.json: no unit for {column}");
        }
    }
}
