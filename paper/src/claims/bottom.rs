//! "The friction with the plate bottom is not essential in the sense that
//! for any value of this friction from 0 to a certain value, the general
//! behavior of the beads are qualitatively the same": the optional bottom
//! drag `-mu_b m v` (plate frame, scenario key `mu_b`, 1/s) swept from 0,
//! with two measurements per value: the swirl of the `fig45` preset
//! (N = 100, A = 1.5 cm: `w_s`, `theta`, phase lock, via
//! [`fig45::points`]) and the migration of Fig. 1's steel intruder in the
//! Fig. 6 set-up ([`fig6::set_up`], [`fig6::drift`]). Each quantity at
//! each `mu_b` is compared with `mu_b = 0` by Welch's interval; "a certain
//! value" is bracketed by the largest swept `mu_b` with no change and the
//! smallest with one.

use crate::PaperError;
use crate::ensemble::{Job, JobResult};
use crate::fig6;
use crate::fig45::{self, LOCKED};
use crate::report::{LEVEL, count, interval, pm, table, write_csv};
use crate::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};
use swirl_host::scenario::Override;
use swirl_host::stats::welch;

/// Background beads of the swirl runs.
pub const SWIRL_N: usize = 100;
/// The steel intruder of Fig. 1 (cm, g): p = 0.12, inward.
const STEEL: (f64, f64) = (0.67, 10.04);

/// The bottom drag values (1/s), 0 first; the drive is 7.54 1/s.
pub fn mu_values(sizes: &Sizes) -> Vec<f64> {
    if sizes.quick {
        vec![0.0, 3.0]
    } else {
        vec![0.0, 0.3, 1.0, 3.0, 10.0]
    }
}

/// The two measurements at each `mu_b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Measurement {
    /// The `fig45` swirl: `w_s`, `theta`, the phase lock.
    Swirl,
    /// The steel intruder's drift in the Fig. 6 set-up.
    Migration,
}

/// A job of the bottom-friction claim: what it measures, `mu_b` (1/s),
/// run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// What the run measures.
    pub measurement: Measurement,
    /// Bottom drag `mu_b` (1/s).
    pub mu_b: f64,
    /// Run of the ensemble.
    pub run: usize,
}

impl Key {
    /// Whether the job measures `what` at `mu_b`.
    fn is(&self, what: Measurement, mu_b: f64) -> bool {
        self.measurement == what && self.mu_b == mu_b
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.measurement {
            Measurement::Swirl => "swirl",
            Measurement::Migration => "migration",
        };
        write!(f, "{what} mu_b={} run {}", self.mu_b, self.run)
    }
}

/// Every `mu_b` x (swirl, migration) x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(1, 3);
    let mut v = Vec::new();
    for mu in mu_values(sizes) {
        for j in 0..runs {
            let index = v.len();
            v.push(Job {
                key: JobKey::Bottom(Key {
                    measurement: Measurement::Swirl,
                    mu_b: mu,
                    run: j,
                }),
                index,
                preset: "fig45".into(),
                sets: vec![
                    Override::int("N", SWIRL_N as i64),
                    Override::float("mu_b", mu),
                ],
                seed: seed + index as u64,
                periods: sizes.periods(2.0, 12.0),
                sample_every: 0.05,
                tracked: Vec::new(),
            });
        }
        for j in 0..runs {
            let index = v.len();
            let mut sets = fig6::set_up(STEEL.0, STEEL.1);
            sets.push(Override::float("mu_b", mu));
            v.push(Job {
                key: JobKey::Bottom(Key {
                    measurement: Measurement::Migration,
                    mu_b: mu,
                    run: j,
                }),
                index,
                preset: "fig1".into(),
                sets,
                seed: seed + index as u64,
                periods: sizes.periods(1.5, 12.0),
                sample_every: 0.1,
                tracked: Vec::new(),
            });
        }
    }
    v
}

/// The measured quantities at one `mu_b`: per-run values.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Measured {
    /// Intruder drift (cm/s).
    pub drift: Vec<f64>,
    /// Cluster spin `w_s` (1/s).
    pub w_s: Vec<f64>,
    /// Phase lag `theta` (degrees).
    pub theta: Vec<f64>,
    /// Mean resultant length of `theta`.
    pub resultant: f64,
}

impl Measured {
    /// The quantities in report order: name, unit, values.
    fn quantities(&self) -> [(&'static str, &'static str, &Vec<f64>); 3] {
        [
            ("drift", "cm/s", &self.drift),
            ("w_s", "1/s", &self.w_s),
            ("theta", "°", &self.theta),
        ]
    }
}

/// Bonferroni level for the quantities compared at one `mu_b`.
fn level() -> f64 {
    1.0 - (1.0 - LEVEL) / 3.0
}

/// Whether any quantity at `m` differs from `base` beyond its interval
/// (Welch, Bonferroni over the three quantities).
pub fn changed(base: &Measured, m: &Measured) -> bool {
    base.quantities()
        .iter()
        .zip(m.quantities())
        .any(|((_, _, a), (_, _, b))| {
            a.len() >= 2 && b.len() >= 2 && !welch(b, a, level()).consistent()
        })
}

/// Where "a certain value" is: `(largest swept mu_b with no change from 0
/// up to it, smallest with one)`; the second is `None` if nothing changes.
pub fn certain_value(mus: &[f64], measured: &[Measured]) -> (f64, Option<f64>) {
    let Some(base) = measured.first() else {
        return (0.0, None);
    };
    let mut last = mus.first().copied().unwrap_or(0.0);
    for (mu, m) in mus.iter().zip(measured).skip(1) {
        if changed(base, m) {
            return (last, Some(*mu));
        }
        last = *mu;
    }
    (last, None)
}

/// Where "a certain value" of `mu_b` lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bracket {
    /// Fewer than 2 runs per value: no intervals.
    Undecided,
    /// No change up to `below` (1/s), a change at `above`.
    Between {
        /// Largest swept `mu_b` with no change from 0 up to it.
        below: f64,
        /// Smallest swept `mu_b` with a change.
        above: f64,
    },
    /// No change anywhere up to this largest swept `mu_b` (1/s).
    Above(f64),
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The swept `mu_b` values (1/s), 0 first.
    pub mus: Vec<f64>,
    /// Per `mu_b`, the per-run values.
    pub measured: Vec<Measured>,
    /// Where the behaviour first changes.
    pub bracket: Bracket,
    /// The `mu_b` values (1/s) where the phase lock is lost.
    pub unlocked: Vec<f64>,
    /// Runs per value (the smaller of the two measurements at 0).
    pub runs: usize,
}

/// The measurements per `mu_b` and where "a certain value" lies.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let mus = mu_values(sizes);
    let mut measured = Vec::new();
    for mu in &mus {
        let swirl: Vec<JobResult> = results
            .iter()
            .filter(|r| matches!(&r.job.key, JobKey::Bottom(k) if k.is(Measurement::Swirl, *mu)))
            .cloned()
            .collect();
        let mut m = Measured::default();
        if let Some(p) = fig45::points(&swirl).first() {
            m.w_s = p.w_s_runs.clone();
            m.theta = p.theta_runs.clone();
            m.resultant = p.resultant;
        }
        for r in results.iter().filter(|r| {
            r.failed.is_none()
                && matches!(&r.job.key, JobKey::Bottom(k) if k.is(Measurement::Migration, *mu))
        }) {
            m.drift.extend(fig6::drift(r)?);
        }
        measured.push(m);
    }
    let base = measured.first().cloned().unwrap_or_default();
    let runs = base.drift.len().min(base.w_s.len());
    let (ok, first) = certain_value(&mus, &measured);
    let bracket = match first {
        _ if runs < 2 => Bracket::Undecided,
        Some(above) => Bracket::Between { below: ok, above },
        None => Bracket::Above(ok),
    };
    let unlocked = mus
        .iter()
        .zip(&measured)
        .filter(|(_, m)| m.resultant < LOCKED)
        .map(|(mu, _)| *mu)
        .collect();
    Ok(Analysis {
        mus,
        measured,
        bracket,
        unlocked,
        runs,
    })
}

/// The claim's files (`bottom.csv`, three charts) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render(&analyse(results, sizes)?, sizes, dir)
}

/// Writes `bottom.csv` and the charts into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (mus, measured) = (&a.mus, &a.measured);
    let base = measured.first().cloned().unwrap_or_default();
    let mut rows = Vec::new();
    let mut cells = Vec::new();
    for (mu, m) in mus.iter().zip(measured) {
        let mut row = vec![*mu];
        let mut cell = vec![format!("{mu}")];
        for ((_, _, b), (_, _, x)) in base.quantities().iter().zip(m.quantities()) {
            let (mean, h) = interval(x);
            let d = welch(x, b, LEVEL);
            row.extend([x.len() as f64, mean, h, d.diff, d.half_width]);
            cell.push(pm(mean, h));
            cell.push(if *mu == 0.0 {
                "-".to_owned()
            } else {
                pm(d.diff, d.half_width)
            });
        }
        row.push(m.resultant);
        cell.push(format!("{:.2}", m.resultant));
        cell.push(if *mu == 0.0 {
            "-".to_owned()
        } else if changed(&base, m) {
            "**yes**".to_owned()
        } else {
            "no".to_owned()
        });
        rows.push(row);
        cells.push(cell);
    }
    let mut header = vec!["mu_b".to_owned()];
    for (name, _, _) in base.quantities() {
        for c in ["runs", "", "_ci", "_diff", "_diff_ci"] {
            header.push(if c == "runs" {
                format!("{name}_runs")
            } else {
                format!("{name}{c}")
            });
        }
    }
    header.push("theta_resultant".into());
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    write_csv(dir, "bottom.csv", &header, &rows)?;

    let titles = [
        "Intruder drift against bottom drag",
        "Cluster spin against bottom drag",
        "Phase lag against bottom drag",
    ];
    let stems = [
        "repro-bottom-drift",
        "repro-bottom-ws",
        "repro-bottom-theta",
    ];
    let labels = ["d|r_i - r_cm|/dt (cm/s)", "w_s (1/s)", "theta (degrees)"];
    for (k, ((title, stem), label)) in titles.iter().zip(stems).zip(labels).enumerate() {
        let mut c = Chart::new(title, "mu_b (1/s)", label);
        let pts: Vec<(f64, f64, f64)> = mus
            .iter()
            .zip(measured)
            .map(|(mu, m)| {
                let (mean, h) = interval(m.quantities()[k].2);
                (*mu, mean, h)
            })
            .collect();
        let (name, colour) = if k == 0 {
            ("Fig. 1 steel intruder (p = 0.12), 95 % CI", colour::RED)
        } else {
            ("fig45 cluster, N = 100, A = 1.5 cm, 95 % CI", colour::BLUE)
        };
        c.add(
            Series::new(
                name,
                pts.iter().map(|p| (p.0, p.1)).collect(),
                colour,
                Style::Markers(4),
            )
            .with_errors(pts.iter().map(|p| p.2).collect()),
        );
        c.save(dir, stem)?;
    }

    let runs = a.runs;
    let mut md = String::from("## Bottom friction\n\n");
    let _ = writeln!(
        md,
        "The paper: \"the friction with the plate bottom is not essential in the sense that for any value of this friction from 0 to a certain value, the general behavior of the beads are qualitatively the same as what we observed in experiments\" (it then neglects it). The model term: a drag -mu_b m v on every bead, v relative to the plate (scenario key `mu_b`, 1/s; the drive is w = 7.54 1/s). Two measurements per mu_b: the swirl of preset `fig45` with N = {SWIRL_N}, A = 1.5 cm (w_s and theta, means over the second half of {} periods), and the drift of Fig. 1's steel intruder (p = 0.12) in the Fig. 6 set-up ({} periods, slope of |r_i - r_cm| after the first period); {} each. Δ = value − value at mu_b = 0, Welch's 95 % interval; \"changed\" uses the Bonferroni level {:.4} over the three quantities. {}.\n",
        sizes.periods(2.0, 12.0),
        sizes.periods(1.5, 12.0),
        count(runs, "run"),
        level(),
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![the steel intruder's drift against mu_b with 95 % intervals](bottom/repro-bottom-drift.png) ![the cluster spin w_s against mu_b with 95 % intervals](bottom/repro-bottom-ws.png) ![the phase lag theta against mu_b with 95 % intervals](bottom/repro-bottom-theta.png)\n"
    );
    md += &table(
        &[
            "mu_b (1/s)",
            "drift (cm/s)",
            "Δ drift",
            "w_s (1/s)",
            "Δ w_s",
            "theta (°)",
            "Δ theta",
            "theta resultant",
            "changed",
        ],
        &cells,
    );
    let lost: Vec<String> = a.unlocked.iter().map(|mu| format!("{mu}")).collect();
    let _ = writeln!(
        md,
        "\nWhere \"a certain value\" is: {}. Phase lock (resultant ≥ {LOCKED}): {}. The paper gives no number for it.",
        match a.bracket {
            Bracket::Undecided => {
                "undecided (fewer than 2 runs per value: no intervals)".to_owned()
            }
            Bracket::Between {
                below: 0.0,
                above: hi,
            } => format!(
                "**between 0 and {hi} 1/s**: at {hi} 1/s, the smallest swept mu_b above 0, at least one quantity changes beyond its interval"
            ),
            Bracket::Between {
                below: ok,
                above: hi,
            } => format!(
                "**between {ok} and {hi} 1/s**: no quantity changes beyond its interval for mu_b ≤ {ok} 1/s, and at {hi} 1/s at least one does"
            ),
            Bracket::Above(ok) => format!(
                "**above {ok} 1/s**: no quantity changes beyond its interval anywhere in the sweep"
            ),
        },
        if lost.is_empty() {
            "kept at every swept mu_b".to_owned()
        } else {
            format!("lost at mu_b = {} 1/s", lost.join(", "))
        },
    );
    Ok(md)
}
