//! "Friction with the wall makes the whole cluster of particles rotate
//! with respect to its center but contributes nothing to the migration of
//! the intruder toward or away from the CM": the Fig. 6 set-up
//! ([`fig6::set_up`]) for intruders on both sides of p = 1, each as two
//! ensembles, the default wall friction (`mu_k = 1e4 1/s`, `mu_c = 0.5`)
//! and none (`mu_k = mu_c = 0`). Migration is the drift of
//! `|r_i - r_cm|` ([`fig6::drift`]); the claim's test is Welch's interval
//! of the difference (off − on) per intruder; the cluster's spin `w_s`
//! shows what the friction does change. Where an intruder is thrown to
//! the rim the drift is only a window slope: [`rim`] gives the time to the
//! rim and the distance at the end.

use super::Verdict;
use super::rim::{self, Arrival, Summary};
use crate::PaperError;
use crate::columns;
use crate::ensemble::{Job, JobResult};
use crate::fig6;
use crate::report::{LEVEL, col, interval, pm, table, window_mean, write_csv};
use crate::{JobKey, Sizes};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};
use swirl_host::scenario::Override;
use swirl_host::stats::welch;
use swirl_kernel::scenes;

/// Background bead radius and mass of the Fig. 1 preset (cm, g).
const D: f64 = scenes::BEAD_RADIUS;
const M: f64 = scenes::BEAD_MASS;

/// One intruder: what it is, radius and mass (cm, g).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intruder {
    /// Short name for the report.
    pub name: &'static str,
    /// Radius `D` (cm).
    pub radius: f64,
    /// Mass `M` (g).
    pub mass: f64,
}

impl Intruder {
    /// `p = (1 + D/d) / (1 + M/m)`.
    pub fn p(&self) -> f64 {
        (1.0 + self.radius / D) / (1.0 + self.mass / M)
    }

    /// The intruder of size `dd` d with the mass that gives `p`.
    const fn of(name: &'static str, dd: f64, mm: f64) -> Self {
        Self {
            name,
            radius: dd * D,
            mass: mm * M,
        }
    }
}

/// The intruders: Fig. 1's steel one and two of Fig. 6's (full); one
/// each side of p = 1 (quick).
pub fn intruders(sizes: &Sizes) -> Vec<Intruder> {
    let all = [
        Intruder {
            name: "Fig. 1 steel",
            radius: scenes::STEEL.radius,
            mass: scenes::STEEL.mass,
        },
        // M/m = (1 + D/d) / p - 1 for p = 0.2 (D = 1.5 d) and 1.9 (2.5 d).
        Intruder::of("D = 1.5 d, p = 0.2", 1.5, 2.5 / 0.2 - 1.0),
        Intruder::of("D = 2.5 d, p = 1.9", 2.5, 3.5 / 1.9 - 1.0),
    ];
    if sizes.quick {
        vec![all[1], all[2]]
    } else {
        all.to_vec()
    }
}

/// The two friction settings: name and whether the wall has friction.
pub const FRICTION: [(&str, bool); 2] =
    [("default wall friction", true), ("no wall friction", false)];

/// The overrides of a friction setting: none, or `mu_k = mu_c = 0`.
fn friction_sets(wall_friction: bool) -> Vec<Override> {
    if wall_friction {
        Vec::new()
    } else {
        vec![Override::int("mu_k", 0), Override::int("mu_c", 0)]
    }
}

/// A job of the wall claim: the intruder, the friction setting, the run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Key {
    /// The intruder's name ([`Intruder::name`]).
    pub intruder: String,
    /// Whether the wall has its default friction (else none).
    pub wall_friction: bool,
    /// Run of the ensemble.
    pub run: usize,
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let setting = FRICTION
            .iter()
            .find(|(_, on)| *on == self.wall_friction)
            .map_or("", |(name, _)| *name);
        write!(f, "{}: {setting} run {}", self.intruder, self.run)
    }
}

/// Every intruder x friction x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(2, 6);
    let periods = sizes.periods(1.5, 12.0);
    let mut v = Vec::new();
    for b in intruders(sizes) {
        for (_, on) in FRICTION {
            for j in 0..runs {
                let index = v.len();
                let mut sets = fig6::set_up(b.radius, b.mass);
                sets.extend(friction_sets(on));
                v.push(Job {
                    key: JobKey::Wall(Key {
                        intruder: b.name.to_owned(),
                        wall_friction: on,
                        run: j,
                    }),
                    index,
                    preset: "fig1".into(),
                    sets,
                    seed: seed + index as u64,
                    periods,
                    sample_every: 0.1,
                    tracked: Vec::new(),
                });
            }
        }
    }
    v
}

/// Whether the friction changes the drift: disagrees (with "contributes
/// nothing") if any difference's interval at the Bonferroni level
/// `1 - (1 - LEVEL) / k` for `k` intruders excludes 0, agrees otherwise.
pub fn no_contribution(pairs: &[(Vec<f64>, Vec<f64>)]) -> Verdict {
    if pairs.iter().any(|(a, b)| a.len() < 2 || b.len() < 2) || pairs.is_empty() {
        return Verdict::Undecided;
    }
    let level = 1.0 - (1.0 - LEVEL) / pairs.len() as f64;
    if pairs
        .iter()
        .all(|(on, off)| welch(off, on, level).consistent())
    {
        Verdict::Agrees
    } else {
        Verdict::Disagrees
    }
}

/// One intruder's ensembles, default wall friction first.
#[derive(Clone, Debug, PartialEq)]
pub struct Measured {
    /// The intruder.
    pub intruder: Intruder,
    /// Per-run drift (cm/s): `[default friction, none]`.
    pub drifts: [Vec<f64>; 2],
    /// Per-run cluster spin `w_s` (1/s): `[default friction, none]`.
    pub w_s: [Vec<f64>; 2],
    /// Arrival at the rim: `[default friction, none]`.
    pub rim: [Summary; 2],
}

/// The measurements of the claim, as numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// Per intruder.
    pub measured: Vec<Measured>,
    /// "Contributes nothing to the migration".
    pub verdict: Verdict,
    /// Drive periods per run.
    pub periods: f64,
}

/// Every intruder's drifts with and without wall friction, and the
/// verdict.
pub fn analyse(results: &[JobResult], sizes: &Sizes) -> Result<Analysis, PaperError> {
    let mut measured = Vec::new();
    for b in intruders(sizes) {
        let mut drifts: [Vec<f64>; 2] = Default::default();
        let mut w_s: [Vec<f64>; 2] = Default::default();
        let mut arrivals: [Vec<Arrival>; 2] = Default::default();
        let mut period = 1.0;
        for (k, (_, on)) in FRICTION.iter().enumerate() {
            let mine = |key: &JobKey| matches!(key, JobKey::Wall(w) if w.intruder == b.name && w.wall_friction == *on);
            for r in results
                .iter()
                .filter(|r| r.failed.is_none() && mine(&r.job.key))
            {
                drifts[k].extend(fig6::drift(r)?);
                let t = r.column_or_empty("t");
                let s = r.job.scenario()?;
                period = s.period();
                let at = rim::rim_distance(s.plate_radius, b.radius, s.bead_radius);
                arrivals[k].extend(rim::arrival(&t, &r.column_or_empty("dist_0"), at, period));
                let from = 0.5 * t.last().copied().unwrap_or(0.0);
                w_s[k].push(window_mean(&t, &r.column_or_empty("w_s"), from));
            }
        }
        measured.push(Measured {
            intruder: b,
            drifts,
            w_s,
            rim: arrivals.map(|a| rim::summarise(&a, period)),
        });
    }
    let pairs: Vec<(Vec<f64>, Vec<f64>)> = measured
        .iter()
        .map(|m| (m.drifts[0].clone(), m.drifts[1].clone()))
        .collect();
    Ok(Analysis {
        verdict: no_contribution(&pairs),
        measured,
        periods: results.first().map_or(0.0, |r| r.job.periods),
    })
}

/// The claim's files (`wall.csv`, the chart) and its section.
pub fn report(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    render(&analyse(results, sizes)?, sizes, dir)
}

/// Writes `wall.csv` and the chart into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let mut rows = Vec::new();
    let mut cells = Vec::new();
    let mut pairs = Vec::new();
    let mut series: [Vec<(f64, f64, f64)>; 2] = Default::default();
    let mut spin = Vec::new();
    let mut arrivals = Vec::new();
    for Measured {
        intruder: b,
        drifts,
        w_s,
        rim,
    } in &a.measured
    {
        for (k, (setting, _)) in FRICTION.iter().enumerate() {
            arrivals.push((b.name.to_owned(), (*setting).to_owned(), rim[k]));
        }
        let p = b.p();
        let mut cell = vec![b.name.to_owned(), format!("{p:.3}")];
        for k in 0..2 {
            let (m, h) = interval(&drifts[k]);
            let (sm, sh) = interval(&w_s[k]);
            rows.push(vec![
                p,
                b.radius / D,
                b.mass / M,
                k as f64,
                drifts[k].len() as f64,
                m,
                h,
                sm,
                sh,
            ]);
            cell.push(pm(m, h));
            series[k].push((p, m, h));
            spin.push((b.name, k, sm, sh));
        }
        let diff = welch(&drifts[1], &drifts[0], LEVEL);
        cell.push(pm(diff.diff, diff.half_width));
        cell.push(if diff.consistent() {
            format!(
                "none detected: |Δ| < {:.3}",
                diff.diff.abs() + diff.half_width
            )
        } else {
            "**differs**".to_owned()
        });
        cells.push(cell);
        pairs.push((drifts[0].clone(), drifts[1].clone()));
    }
    write_csv(
        dir,
        "wall.csv",
        &[
            vec![
                col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
                col("D_over_d", "1", "intruder size over bead size"),
                col("M_over_m", "1", "intruder mass over bead mass"),
                col("friction_off", "1", "1 if wall friction is off, 0 if on"),
                columns::runs(),
                col(
                    "drift_cm_per_s",
                    "cm/s",
                    "mean radial drift velocity of the intruder relative to the centre of mass",
                ),
                col("drift_ci", "cm/s", "95 % interval half-width of the drift"),
            ],
            columns::spin().into(),
        ]
        .concat(),
        &rows,
    )?;
    super::wall_data::write(a, dir)?;
    let mut c = Chart::new(
        "Intruder drift with and without wall friction",
        "p = (1 + D/d) / (1 + M/m)",
        "d|r_i - r_cm|/dt (cm/s)",
    );
    let all = series.iter().flatten();
    let (lo, hi) = all.fold((0.0f64, 0.0f64), |(a, b), s| {
        (a.min(s.1 - s.2), b.max(s.1 + s.2))
    });
    let pmax = series[0].iter().map(|s| s.0).fold(1.0, f64::max) + 0.1;
    c.p_guides(pmax, (lo, hi));
    for (k, (name, colour, dx)) in [
        ("default wall friction, 95 % CI", colour::BLUE, -0.015),
        ("no wall friction, 95 % CI", colour::RED, 0.015),
    ]
    .into_iter()
    .enumerate()
    {
        c.add(
            Series::new(
                name,
                series[k].iter().map(|s| (s.0 + dx, s.1)).collect(),
                colour,
                Style::Markers(4),
            )
            .with_errors(series[k].iter().map(|s| s.2).collect()),
        );
    }
    c.save(dir, "repro-wall")?;

    let runs = pairs
        .first()
        .map_or(0, |p: &(Vec<f64>, Vec<f64>)| p.0.len());
    let periods = a.periods;
    let mut md = String::from("## Wall friction and migration\n\n");
    let _ = writeln!(
        md,
        "The paper: friction with the wall \"makes the whole cluster of particles rotate with respect to its center but contributes nothing to the migration of the intruder toward or away from the CM\". Set-up: the Fig. 6 plate (R = 6.9 cm, A = 1.8 cm, 1.2 Hz, 70 % coverage, intruder from R/2), each intruder with the default wall friction (mu_k = 1e4 1/s, mu_c = 0.5) and with none (mu_k = mu_c = 0); {runs} runs of {periods} periods per ensemble; drift = slope of |r_i - r_cm| after the first period, mean with its 95 % t interval; Δ = no friction − default, Welch's 95 % interval. {}.\n",
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![the intruder's radial drift against p with the default wall friction (blue) and without (red), ensemble means with 95 % intervals, a dashed line at p = 1](wall/repro-wall.png)\n"
    );
    md += &table(
        &[
            "intruder",
            "p",
            "window slope, default (cm/s)",
            "window slope, no friction (cm/s)",
            "Δ (cm/s)",
            "friction's contribution",
        ],
        &cells,
    );
    let _ = writeln!(
        md,
        "\nThe slopes are of a straight line through the whole run after its first period: where the intruder is thrown to the rim and stays there they average a jump over the run's length and are not migration speeds. The arrival at the rim (distance to the CM at least R − D − 2 d; time to the first such sample; last distance: mean over the last period; means with 95 % t intervals over runs):\n"
    );
    md += &rim::render(&arrivals);
    let _ = writeln!(
        md,
        "\nThe cluster's spin w_s (1/s, mean over the second half of each run), which the wall friction drives:\n"
    );
    let spin_cells: Vec<Vec<String>> = spin
        .iter()
        .map(|(n, k, m, h)| vec![(*n).to_owned(), FRICTION[*k].0.to_owned(), pm(*m, *h)])
        .collect();
    md += &table(&["intruder", "wall", "w_s (1/s)"], &spin_cells);
    let v = a.verdict;
    let _ = writeln!(
        md,
        "\nVerdict on \"contributes nothing to the migration\": **{}** ({}; the per-intruder intervals above are 95 %, the verdict uses the Bonferroni level {:.4} for {} intruders together).",
        v.word(),
        match v {
            Verdict::Agrees =>
                "no intruder's drift changes beyond its interval when the wall friction is switched off; the bound on the friction's contribution is the last column",
            Verdict::Disagrees =>
                "switching the wall friction off changes an intruder's drift beyond its interval",
            Verdict::Undecided => "too few runs for an interval",
        },
        1.0 - (1.0 - LEVEL) / pairs.len().max(1) as f64,
        pairs.len()
    );
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shift_beyond_the_noise_is_a_contribution_and_none_is_not() {
        let on = vec![0.10, 0.12, 0.08, 0.11, 0.09];
        let same = vec![0.11, 0.09, 0.10, 0.12, 0.08];
        let shifted: Vec<f64> = on.iter().map(|x| x - 0.2).collect();
        assert_eq!(
            no_contribution(&[(on.clone(), same.clone())]),
            Verdict::Agrees
        );
        assert_eq!(
            no_contribution(&[(on.clone(), same), (on.clone(), shifted)]),
            Verdict::Disagrees
        );
        assert_eq!(no_contribution(&[(on, vec![0.1])]), Verdict::Undecided);
    }

    #[test]
    fn the_intruders_sit_on_both_sides_of_p_1() {
        let full = Sizes {
            quick: false,
            runs: None,
            periods: None,
        };
        let p: Vec<f64> = intruders(&full).iter().map(Intruder::p).collect();
        assert!((p[0] - 0.1209).abs() < 1e-4, "{p:?}");
        for (got, want) in p[1..].iter().zip([0.2, 1.9]) {
            assert!((got - want).abs() < 1e-12, "{p:?}");
        }
    }
}
