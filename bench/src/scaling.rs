//! swirl alone: cost per bead-step against `N` at constant coverage
//! (`--scaling`), and ensemble throughput on one core against two
//! (`--ensemble`).

use crate::cases::{Case, SCALING_BEADS};
use crate::check::{kicked, write_state};
use crate::harness::{Bench, SwirlRun};
use crate::sample::Sample;
use crate::table::{Table, median, sig};
use crate::worker::{Precision, placed_positions};

const PRECISIONS: [Precision; 2] = [Precision::F32, Precision::F64];

fn med(samples: &[Sample], f: fn(&Sample) -> f64) -> f64 {
    median(&samples.iter().map(f).collect::<Vec<_>>()).unwrap_or(f64::NAN)
}

/// Timed steps for `beads` beads: about `bead_steps` bead-steps, at least
/// 100 steps.
pub fn steps_for(beads: usize, bead_steps: u64) -> u64 {
    (bead_steps / beads.max(1) as u64).max(100)
}

/// Cost per bead-step for every size of [`SCALING_BEADS`], both scalars,
/// interleaved `runs` times on core 0.
pub fn sizes(bench: &Bench, runs: usize, bead_steps: u64) -> Result<String, String> {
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
                    warmup: bench.warmup,
                    steps: steps_for(case.beads, bead_steps),
                    initial: Some(start),
                    dump: None,
                })?;
                eprintln!(
                    "scaling {}/{runs} N={} {}: {} CPU ns/bead-step, {:.2} contacts/bead",
                    rep + 1,
                    case.beads,
                    p.name(),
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
        "f32 CPU ns/bead-step",
        "f64 CPU ns/bead-step",
        "f32 / f32(N=185)",
        "f64 / f64(N=185)",
        "contacts/bead (end)",
    ]);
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
    Ok(format!(
        "### Cost per bead-step against N (swirl, one core)\n\n\
         `swirl375` grown at its coverage `N d²/R² = {:.1} %`, started from the placed beads \
         with random velocities up to `A w` (so that every size has contacts everywhere; from \
         rest the bulk of a large plate moves in phase without contacts for many periods); \
         median of {runs} interleaved runs, {} warm-up steps, about {bead_steps} timed bead-steps per run, {}, \
         time on the CPU. Largest/smallest cost over the sizes: f32 {:.2}×, f64 {:.2}×.\n\n{}",
        100.0 * Case::swirl375().coverage(),
        bench.warmup,
        bench.pinning.describe("0"),
        worst[0],
        worst[1],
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
    fn steps_keep_bead_steps_roughly_constant() {
        assert_eq!(steps_for(375, 7_500_000), 20_000);
        assert_eq!(steps_for(5000, 7_500_000), 1_500);
        assert_eq!(steps_for(5000, 1000), 100);
    }
}
