//! swirl alone: cost per bead-step against `N` at constant coverage
//! (`--scaling`), and ensemble throughput on one core against two
//! (`--ensemble`).

use crate::cases::{Case, SCALING_BEADS};
use crate::check::{kicked, write_state};
use crate::harness::{Bench, SwirlRun};
use crate::sample::Sample;
use crate::table::{Table, median, sig};
use crate::worker::{Precision, placed_positions};

/// The worlds of the size scaling: the default ones of `swirl run` (the
/// pair list).
const PRECISIONS: [Precision; 2] = [Precision::F32Pairs, Precision::F64Pairs];

/// The columns of `bench-scaling.csv` (written by [`sizes`] into `--data`):
/// name, unit, meaning.
const SCALING_COLUMNS: [(&str, &str, &str); 8] = [
    ("beads", "1", "background beads N"),
    (
        "plate_radius_cm",
        "cm",
        "plate radius R (swirl375's coverage)",
    ),
    ("timed_steps", "1", "steps timed per run"),
    ("runs", "1", "timed runs, interleaved with the other sizes"),
    ("world", "1", "the world and scalar stepped"),
    (
        "cpu_ns_per_bead_step",
        "ns",
        "median CPU time per bead and step",
    ),
    (
        "relative_to_n185",
        "1",
        "this cost over the cost at N = 185",
    ),
    (
        "contacts_per_bead",
        "1",
        "touching pairs per bead at the end of the first run",
    ),
];

fn med(samples: &[Sample], f: fn(&Sample) -> f64) -> f64 {
    median(&samples.iter().map(f).collect::<Vec<_>>()).unwrap_or(f64::NAN)
}

/// Timed steps for `beads` beads: about `bead_steps` bead-steps, at least
/// 100 steps.
pub fn steps_for(beads: usize, bead_steps: u64) -> u64 {
    (bead_steps / beads.max(1) as u64).max(100)
}

/// Cost per bead-step for every size of [`SCALING_BEADS`], both scalars
/// with the pair list, interleaved `runs` times on core 0; with `data`,
/// also `DIR/bench-scaling.csv` (one row per size and world).
pub fn sizes(
    bench: &Bench,
    runs: usize,
    bead_steps: u64,
    data: Option<&std::path::Path>,
) -> Result<String, String> {
    let cases: Vec<Case> = SCALING_BEADS.iter().map(|&n| Case::scaled(n)).collect();
    let mut starts = Vec::with_capacity(cases.len());
    for case in &cases {
        let speed = case.params.amplitude * case.params.omega;
        let state = kicked(&placed_positions(case, bench.seed)?, speed, bench.seed);
        let path = bench.dir.join(format!("{}.kicked.state", case.name));
        write_state(&path, &state)?;
        starts.push(path);
    }
    let mut samples: Vec<[Vec<Sample>; 2]> =
        cases.iter().map(|_| [Vec::new(), Vec::new()]).collect();
    for rep in 0..runs {
        for ((case, per), start) in cases.iter().zip(samples.iter_mut()).zip(&starts) {
            for (p, out) in PRECISIONS.iter().zip(per.iter_mut()) {
                let s = bench.swirl(&SwirlRun {
                    case,
                    precision: *p,
                    cpus: "0",
                    threads: 1,
                    in_turn: (1, false),
                    warmup: bench.warmup,
                    steps: steps_for(case.beads, bead_steps),
                    initial: Some(start),
                    dump: None,
                })?;
                eprintln!(
                    "scaling {}/{runs} N={} {}: {} CPU ns/bead-step, {:.2} contacts/bead",
                    rep + 1,
                    case.beads,
                    p.label(),
                    sig(s.cpu_ns_per_bead_step()),
                    s.contacts_per_bead
                );
                out.push(s);
            }
        }
    }
    let mut t = Table::new([
        "N",
        "R (cm)",
        "timed steps",
        "f32-pairs CPU ns/bead-step",
        "f64-pairs CPU ns/bead-step",
        "f32-pairs / N=185",
        "f64-pairs / N=185",
        "contacts/bead (end)",
    ]);
    let mut csv = format!("{}\n", SCALING_COLUMNS.map(|c| c.0).join(","));
    let base: Vec<f64> = samples
        .first()
        .map(|per| {
            per.iter()
                .map(|s| med(s, Sample::cpu_ns_per_bead_step))
                .collect()
        })
        .unwrap_or_default();
    let mut worst = [1.0f64; 2];
    for (case, per) in cases.iter().zip(&samples) {
        let ns: Vec<f64> = per
            .iter()
            .map(|s| med(s, Sample::cpu_ns_per_bead_step))
            .collect();
        let rel: Vec<f64> = ns.iter().zip(&base).map(|(a, b)| a / b).collect();
        for (w, r) in worst.iter_mut().zip(&rel) {
            *w = w.max(*r).max(1.0 / r);
        }
        for ((p, ns), (r, s)) in PRECISIONS.iter().zip(&ns).zip(rel.iter().zip(per)) {
            let contacts = s.first().map_or(f64::NAN, |s| s.contacts_per_bead);
            csv.push_str(&format!(
                "{},{:.4},{},{runs},{},{ns:.4},{r:.4},{contacts:.4}\n",
                case.beads,
                case.params.plate_radius,
                steps_for(case.beads, bead_steps),
                p.label(),
            ));
        }
        t.row([
            case.beads.to_string(),
            format!("{:.2}", case.params.plate_radius),
            steps_for(case.beads, bead_steps).to_string(),
            sig(ns.first().copied().unwrap_or(f64::NAN)),
            sig(ns.get(1).copied().unwrap_or(f64::NAN)),
            format!("{:.2}", rel.first().copied().unwrap_or(f64::NAN)),
            format!("{:.2}", rel.get(1).copied().unwrap_or(f64::NAN)),
            format!(
                "{:.2}",
                per.first()
                    .and_then(|s| s.first())
                    .map_or(f64::NAN, |s| s.contacts_per_bead)
            ),
        ]);
    }
    let text = format!(
        "### Cost per bead-step against N (swirl, one core)\n\n\
         `swirl375` grown at its coverage `N d²/R² = {:.1} %`, started from the placed beads \
         with random velocities up to `A w` (so that every size has contacts everywhere; from \
         rest the bulk of a large plate moves in phase without contacts for many periods); \
         median of {runs} interleaved runs, {} warm-up steps, about {bead_steps} timed bead-steps per run, {}, \
         time on the CPU, the pair-list worlds of `swirl run`. Largest/smallest cost over the \
         sizes: f32-pairs {:.2}×, f64-pairs {:.2}×.\n\n{}",
        100.0 * Case::swirl375().coverage(),
        bench.warmup,
        bench.pinning.describe("0"),
        worst[0],
        worst[1],
        t.render()
    );
    if let Some(dir) = data {
        crate::cores::write_with_units(dir, "bench-scaling.csv", &csv, &SCALING_COLUMNS)?;
    }
    Ok(text)
}

/// Beads stepped in turn on one thread by [`predictor`]: about the largest
/// size of [`SCALING_BEADS`].
const IN_TURN_BEADS: usize = 5000;

/// Worlds of `case` stepped in turn by [`predictor`].
fn in_turn_worlds(case: &Case) -> usize {
    (IN_TURN_BEADS / case.beads.max(1)).max(2)
}

/// Timed steps per world of every layout of `case` in [`predictor`], the
/// same for all three so that each world's timed window covers the same
/// stretch of its evolution: about `4 bead_steps` bead-steps for the worlds
/// in turn.
fn in_turn_steps(case: &Case, bead_steps: u64) -> u64 {
    steps_for(case.beads * in_turn_worlds(case), 4 * bead_steps)
}

/// What the branch predictor learns: the cost per bead-step of `fig7` and
/// `swirl375` as one world, as copies of that world stepped in turn, and as
/// as many distinct worlds stepped in turn (about [`IN_TURN_BEADS`] beads
/// in all), every scalar, interleaved `runs` times on core 0.
///
/// The copies do the same work as one world in a state as large as the
/// distinct worlds', with a sequence of branches that repeats every step;
/// the distinct worlds' does not. So copies against one world measure the
/// cost of the memory, distinct worlds against copies that of the branches
/// the predictor can no longer learn.
pub fn predictor(bench: &Bench, runs: usize, bead_steps: u64) -> Result<String, String> {
    let cases = [Case::fig7(), Case::swirl375()];
    let layouts = |case: &Case| {
        let k = in_turn_worlds(case);
        [(1, false), (k, true), (k, false)]
    };
    let mut samples: Vec<Vec<Vec<Sample>>> = cases
        .iter()
        .map(|_| vec![Vec::new(); 3 * Precision::ALL.len()])
        .collect();
    for rep in 0..runs {
        for (case, per) in cases.iter().zip(samples.iter_mut()) {
            let runs_of = layouts(case)
                .into_iter()
                .flat_map(|l| Precision::ALL.map(|p| (l, p)));
            for (((k, copies), p), out) in runs_of.zip(per.iter_mut()) {
                let s = bench.swirl(&SwirlRun {
                    case,
                    precision: p,
                    cpus: "0",
                    threads: 1,
                    in_turn: (k, copies),
                    warmup: bench.warmup,
                    steps: in_turn_steps(case, bead_steps),
                    initial: None,
                    dump: None,
                })?;
                eprintln!(
                    "predictor {}/{runs} {} x{k}{} {}: {} CPU ns/bead-step",
                    rep + 1,
                    case.name,
                    if copies { " copies" } else { "" },
                    p.name(),
                    sig(s.cpu_ns_per_bead_step())
                );
                out.push(s);
            }
        }
    }
    let mut header = vec![
        "case".to_string(),
        "worlds on the thread".to_string(),
        "timed steps per world".to_string(),
    ];
    header.extend(
        Precision::ALL
            .iter()
            .map(|p| format!("{} CPU ns/bead-step", p.name())),
    );
    let mut t = Table::new(header);
    for (case, per) in cases.iter().zip(&samples) {
        for (l, ((k, copies), row)) in layouts(case)
            .into_iter()
            .zip(per.chunks(Precision::ALL.len()))
            .enumerate()
        {
            let what = match (l, copies) {
                (0, _) => "1".to_string(),
                (_, true) => format!("{k} copies of it, in turn"),
                _ => format!("{k} distinct, in turn"),
            };
            let steps = in_turn_steps(case, bead_steps).to_string();
            let mut cells = vec![case.name.clone(), what, steps];
            cells.extend(
                row.iter()
                    .map(|s| sig(med(s, Sample::cpu_ns_per_bead_step))),
            );
            t.row(cells);
        }
    }
    Ok(format!(
        "### What the branch predictor learns (one core)\n\n\
         Each case as one world, as copies of that world stepped in turn (one step each), \
         and as as many distinct worlds (seeds {} on) stepped in turn: about {IN_TURN_BEADS} \
         beads on the thread. The copies repeat one world's sequence of branches in a state \
         as large as the distinct worlds'. Median of {runs} interleaved runs, {} warm-up \
         steps per world, then the same timed steps per world in each layout of a case (about \
         {} bead-steps for the worlds in turn), {}, time on the CPU.\n\n{}",
        bench.seed,
        bench.warmup,
        4 * bead_steps,
        bench.pinning.describe("0"),
        t.render()
    ))
}

/// Throughput of one world on core 0 against two independent worlds in
/// two threads on cores 0 and 1, both scalars, interleaved `runs` times.
pub fn ensemble(bench: &Bench, runs: usize, steps: u64) -> Result<String, String> {
    let case = Case::swirl375();
    let mut samples: [[Vec<Sample>; 2]; 2] = Default::default();
    for rep in 0..runs {
        for (p, per) in PRECISIONS.iter().zip(samples.iter_mut()) {
            for (threads, out) in [1usize, 2].into_iter().zip(per.iter_mut()) {
                let s = bench.swirl(&SwirlRun {
                    case: &case,
                    precision: *p,
                    cpus: if threads == 1 { "0" } else { "0,1" },
                    threads,
                    in_turn: (1, false),
                    warmup: bench.warmup,
                    steps,
                    initial: None,
                    dump: None,
                })?;
                eprintln!(
                    "ensemble {}/{runs} {} x{threads}: {} steps/s",
                    rep + 1,
                    p.name(),
                    sig(s.steps_per_second())
                );
                out.push(s);
            }
        }
    }
    let mut t = Table::new([
        "scalar",
        "1 world, core 0 (steps/s)",
        "2 worlds, cores 0-1 (steps/s, total)",
        "wall-clock speed-up",
        "CPU-time speed-up",
    ]);
    for (p, per) in PRECISIONS.iter().zip(&samples) {
        let one = med(&per[0], Sample::steps_per_second);
        let two = med(&per[1], Sample::steps_per_second);
        let cpu = |s: &[Sample]| med(s, Sample::steps_per_cpu_second);
        t.row([
            p.name().to_string(),
            sig(one),
            sig(two),
            format!("{:.2}×", two / one),
            format!("{:.2}×", 2.0 * cpu(&per[1]) / cpu(&per[0])),
        ]);
    }
    Ok(format!(
        "### Ensemble scaling, one core to two (swirl375)\n\n\
         Independent worlds (seeds {} and {}) in parallel threads of one process; the clock \
         runs from the end of the warm-ups ({} steps) to the end of the last world's {steps} \
         steps. Median of {runs} interleaved runs. Wall-clock speed-up: total steps per wall \
         second, two worlds over one; it counts whatever else runs on the two cores. CPU-time \
         speed-up: the same from the worlds' time on the CPU, i.e. how much the two worlds \
         slow each other down (shared cache and memory) when each has a core.\n\n{}",
        bench.seed,
        bench.seed + 1,
        bench.warmup,
        t.render()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worlds_in_turn_hold_about_the_largest_size() {
        assert_eq!(in_turn_worlds(&Case::fig7()), 27);
        assert_eq!(in_turn_worlds(&Case::swirl375()), 13);
        assert_eq!(in_turn_worlds(&Case::scaled(5000)), 2);
        // 4 * 7.5e6 bead-steps over 27 worlds of 185 beads.
        assert_eq!(in_turn_steps(&Case::fig7(), 7_500_000), 6006);
    }

    #[test]
    fn steps_keep_bead_steps_roughly_constant() {
        assert_eq!(steps_for(375, 7_500_000), 20_000);
        assert_eq!(steps_for(5000, 7_500_000), 1_500);
        assert_eq!(steps_for(5000, 1000), 100);
    }
}
