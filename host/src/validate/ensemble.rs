//! Check (c): statistics. Two independent ensembles, kernel and reference,
//! of the same scenario from different placement seeds; each run's time
//! means of `r_cm`, `theta` (circular), `w_s` and `E_CM` over the same
//! window; per observable, Welch's 99 % interval of the difference of the
//! ensemble means must contain zero.

use super::bridge::{Tamper, bodies, placed};
use super::stepped::Stepped;
use crate::reference::Reference;
use crate::scenario::Scenario;
use crate::stats::{Difference, Estimate, circular_mean, estimate, welch, wrap};
use rayon::prelude::*;
use swirl_kernel::{Error, Scalar};

/// Reference seeds are the kernel seeds shifted by this, so the two
/// ensembles are independent samples.
pub(crate) const REFERENCE_SEED_OFFSET: u64 = 1000;

/// Samples per drive period.
pub(crate) const SAMPLES_PER_PERIOD: f64 = 50.0;

/// Run length and averaging window, in drive periods.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Window {
    /// Whole run.
    pub periods: f64,
    /// Means over `[from, periods]`.
    pub from: f64,
}

/// One run's time means.
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub(crate) struct RunMeans {
    /// `<r_cm>`.
    pub(crate) r_cm: f64,
    /// Circular mean of `theta`, radians.
    pub(crate) theta: f64,
    /// `<w_s>`.
    pub(crate) spin: f64,
    /// `<E_CM>`.
    pub(crate) e_cm: f64,
}

/// One observable compared.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Compared {
    /// Name and unit.
    pub name: &'static str,
    /// Kernel ensemble mean with its 99 % interval.
    pub(crate) kernel: Estimate,
    /// Reference ensemble mean with its 99 % interval.
    pub reference: Estimate,
    /// Welch interval of kernel minus reference.
    pub difference: Difference,
}

/// The result of the statistics check.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Ensembles {
    /// Window used.
    pub(crate) window: Window,
    /// Seeds per ensemble.
    pub seeds: usize,
    /// Per-run means, kernel.
    pub(crate) kernel_runs: Vec<RunMeans>,
    /// Per-run means, reference.
    pub(crate) reference_runs: Vec<RunMeans>,
    /// Kernel runs that stopped with a step error.
    pub(crate) kernel_failures: usize,
    /// The four comparisons.
    pub compared: Vec<Compared>,
}

/// Accumulates samples into [`RunMeans`].
#[derive(Default)]
struct Accumulator {
    n: f64,
    r_cm: f64,
    sin: f64,
    cos: f64,
    spin: f64,
    e_cm: f64,
}

impl Accumulator {
    fn add(&mut self, r_cm: f64, theta: f64, spin: f64, e_cm: f64) {
        self.n += 1.0;
        self.r_cm += r_cm;
        self.sin += theta.sin();
        self.cos += theta.cos();
        self.spin += spin;
        self.e_cm += e_cm;
    }
    fn means(&self) -> RunMeans {
        let n = self.n.max(1.0);
        RunMeans {
            r_cm: self.r_cm / n,
            theta: self.sin.atan2(self.cos),
            spin: self.spin / n,
            e_cm: self.e_cm / n,
        }
    }
}

/// Sample steps: every period / 50 from `from` to `periods` (step counts).
fn sample_steps(scenario: &Scenario, dt: f64, w: Window) -> Vec<u64> {
    let per = scenario.period() / dt;
    let (first, last) = (
        (w.from * per).round() as u64,
        (w.periods * per).round() as u64,
    );
    let every = (per / SAMPLES_PER_PERIOD).round().max(1.0) as u64;
    (0..)
        .map(|k| first + k * every)
        .take_while(|&s| s <= last)
        .collect()
}

fn kernel_run<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    seed: u64,
    w: Window,
    tamper: Tamper<'_, S, N>,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<Option<RunMeans>, Error> {
    let mut world = Stepped::new(scenario.run.world, placed::<S, N>(scenario, seed)?);
    tamper(world.world_mut());
    let mut acc = Accumulator::default();
    for s in sample_steps(scenario, world.world().resolved().dt, w) {
        let todo = s - world.world().steps();
        if world.run(todo).is_err() {
            return Ok(None);
        }
        tick(todo);
        let o = world.world().observe();
        acc.add(o.r_cm, o.theta_deg.to_radians(), o.spin, o.e_cm);
    }
    Ok(Some(acc.means()))
}

fn reference_run<const N: usize>(
    scenario: &Scenario,
    seed: u64,
    w: Window,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<RunMeans, Error> {
    let start = placed::<f64, N>(scenario, seed)?;
    let mut r = Reference::new(&scenario.params(), bodies(&start));
    let mut acc = Accumulator::default();
    for s in sample_steps(scenario, r.constants.dt, w) {
        let todo = s - r.steps();
        for _ in 0..todo {
            r.step();
        }
        tick(todo);
        let o = r.observe();
        acc.add(o.r_cm, o.theta, o.spin, o.e_cm);
    }
    Ok(acc.means())
}

/// Total steps the check will take (kernel plus reference), for progress.
pub(crate) fn total_steps(scenario: &Scenario, dt: f64, seeds: usize, w: Window) -> u64 {
    let last = sample_steps(scenario, dt, w).last().copied().unwrap_or(0);
    2 * seeds as u64 * last
}

/// Runs both ensembles in parallel (rayon) and compares them at 99 %.
pub(crate) fn check<S: Scalar + Send + Sync, const N: usize>(
    scenario: &Scenario,
    seeds: usize,
    w: Window,
    tamper: Tamper<'_, S, N>,
    tick: &(dyn Fn(u64) + Sync),
) -> Result<Ensembles, Error> {
    let base = scenario.run.seed;
    // Reference runs first: they are the slow ones, so rayon starts them
    // early and the kernel runs fill in.
    let jobs: Vec<(bool, u64)> = (0..seeds as u64)
        .map(|i| (false, base + REFERENCE_SEED_OFFSET + i))
        .chain((0..seeds as u64).map(|i| (true, base + i)))
        .collect();
    let results: Vec<Result<(bool, Option<RunMeans>), Error>> = jobs
        .par_iter()
        .map(|&(kernel, seed)| {
            if kernel {
                kernel_run::<S, N>(scenario, seed, w, tamper, tick).map(|m| (true, m))
            } else {
                reference_run::<N>(scenario, seed, w, tick).map(|m| (false, Some(m)))
            }
        })
        .collect();
    let (mut kernel_runs, mut reference_runs, mut kernel_failures) = (Vec::new(), Vec::new(), 0);
    for r in results {
        match r? {
            (true, Some(m)) => kernel_runs.push(m),
            (true, None) => kernel_failures += 1,
            (false, m) => reference_runs.extend(m),
        }
    }
    let compared = compare(&kernel_runs, &reference_runs);
    Ok(Ensembles {
        window: w,
        seeds,
        kernel_runs,
        reference_runs,
        kernel_failures,
        compared,
    })
}

/// Welch comparisons of the four observables; `theta` is unwrapped about
/// the circular mean of all runs and reported in degrees.
fn compare(k: &[RunMeans], r: &[RunMeans]) -> Vec<Compared> {
    let all_theta: Vec<f64> = k.iter().chain(r).map(|m| m.theta).collect();
    let centre = circular_mean(&all_theta);
    let theta = |m: &RunMeans| (centre + wrap(m.theta - centre)).to_degrees();
    type Field<'a> = (&'static str, &'a dyn Fn(&RunMeans) -> f64);
    let fields: [Field; 4] = [
        ("r_cm", &|m| m.r_cm),
        ("theta_deg", &theta),
        ("w_s", &|m| m.spin),
        ("E_CM", &|m| m.e_cm),
    ];
    fields
        .iter()
        .map(|(name, f)| {
            let a: Vec<f64> = k.iter().map(f).collect();
            let b: Vec<f64> = r.iter().map(f).collect();
            Compared {
                name,
                kernel: estimate(&a, 0.99),
                reference: estimate(&b, 0.99),
                difference: welch(&a, &b, 0.99),
            }
        })
        .collect()
}
