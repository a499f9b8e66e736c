//! "Increasing w_p will increase the energy at equilibrium but will not
//! change N_c": an N sweep at several drive frequencies `w` at the fixed
//! amplitude A = 1.5 cm of the `fig45` preset, with the stiffness held at
//! that preset's `k` at w = 7.54 1/s, so that the beads stay the same and
//! only the drive changes. N_c at each `w` by the two criteria of the
//! Figs. 4/5 analysis ([`fig45::critical_by`]: phase lock, and the CM's
//! radial velocity below a fraction of `A w`), each with an interval from
//! the ensemble's; `E_CM` against `w` at the phase-locked N as the exponent
//! of a power law (the compact disk's `½ N m (R - rho)^2 w^2` has 2).
//!
//! With the default `max_overlap` instead of a fixed `k` the stiffness
//! grows as `w^2`, and the model (no bottom friction) would differ from a
//! rescaling of time only through the viscous branch `mu_k m |v_t|` of the
//! wall friction: the claim would be nearly built in.

use super::Verdict;
use crate::reproduce::Sizes;
use crate::reproduce::ensemble::{Job, JobResult};
use crate::reproduce::fig45::{self, LOCKED, Point, STILL, critical_by, rho};
use crate::reproduce::fit::line;
use crate::reproduce::plot::{BLACK_, BLUE_, Chart, GREEN_, ORANGE_, RED_, Series, Style};
use crate::reproduce::report::{pm, t95, table, write_csv};
use crate::scenario::Scenario;
use std::fmt::Write as _;
use std::path::Path;

/// The amplitude of the sweep (cm), the `fig45` preset's.
pub const A: f64 = 1.5;
/// The paper's drive (1/s) of Figs. 4 and 5.
pub const W_PAPER: f64 = 7.54;
/// One colour per drive frequency.
const COLOURS: [(u8, u8, u8); 4] = [BLUE_, ORANGE_, GREEN_, RED_];

/// The drive frequencies (1/s): 0.5 to 2 times the paper's (full).
pub fn w_values(sizes: &Sizes) -> Vec<f64> {
    let k: &[f64] = if sizes.quick {
        &[1.0, 2.0]
    } else {
        &[0.5, 1.0, 1.5, 2.0]
    };
    k.iter().map(|k| k * W_PAPER).collect()
}

/// The N values: steps of 5 up to 30 (where the phase lock sets in), of
/// 20 above (where the CM's radial velocity falls below the thresholds).
pub fn n_values(sizes: &Sizes) -> Vec<usize> {
    if sizes.quick {
        vec![20, 60]
    } else {
        (1..=6)
            .map(|k| 5 * k)
            .chain((2..=8).map(|k| 20 * k))
            .collect()
    }
}

/// The `fig45` preset's stiffness at A = 1.5 cm, w = 7.54 1/s (g/s²).
pub fn stiffness() -> Result<f64, String> {
    let s = Scenario::preset("fig45").ok_or("no preset fig45")?;
    Ok(s.resolved().map_err(|e| e.to_string())?.stiffness)
}

/// Every w x N x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(1, 3);
    let periods = sizes.periods(2.0, 12.0);
    let Ok(k) = stiffness() else {
        return Vec::new();
    };
    let mut v = Vec::new();
    for w in w_values(sizes) {
        for n in n_values(sizes) {
            for j in 0..runs {
                let index = v.len();
                v.push(Job {
                    group: "omega".into(),
                    index,
                    label: format!("w={w} N={n} run {j}"),
                    preset: "fig45".into(),
                    sets: vec![
                        format!("A={A}"),
                        format!("w={w}"),
                        format!("k={k}"),
                        format!("N={n}"),
                    ],
                    seed: seed + index as u64,
                    periods,
                    sample_every: 0.05,
                    tracked: Vec::new(),
                });
            }
        }
    }
    v
}

/// N_c of one `w` by one criterion: the smallest swept N from which on it
/// holds for the ensemble means (`at`), for the optimistic end of every
/// interval (`lo`) and for the pessimistic end (`hi`). `None`: beyond the
/// largest swept N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Critical {
    /// From the means.
    pub at: Option<usize>,
    /// Lower end of its interval.
    pub lo: Option<usize>,
    /// Upper end of its interval.
    pub hi: Option<usize>,
}

impl Critical {
    /// By `margin(point) >= 0` holding, with `(value, half-width)` of the
    /// margin per point.
    fn of(points: &[Point], margin: impl Fn(&Point) -> (f64, f64)) -> Self {
        Self {
            at: critical_by(points, A, |p| margin(p).0 >= 0.0),
            lo: critical_by(points, A, |p| margin(p).0 + margin(p).1 >= 0.0),
            hi: critical_by(points, A, |p| margin(p).0 - margin(p).1 >= 0.0),
        }
    }

    /// `"20 [15, 25]"`; `"> 160"` beyond the sweep.
    pub fn describe(&self, nmax: usize) -> String {
        let n = |x: Option<usize>| x.map_or(format!("> {nmax}"), |n| n.to_string());
        format!("{} [{}, {}]", n(self.at), n(self.lo), n(self.hi))
    }
}

/// Whether one N_c fits every `w`: agrees if the intervals have an N in
/// common, disagrees if two are disjoint, undecided if no `w` reaches it.
pub fn same_nc(ncs: &[Critical]) -> Verdict {
    if ncs.iter().all(|c| c.lo.is_none()) {
        return Verdict::Undecided;
    }
    let beyond = |x: Option<usize>| x.unwrap_or(usize::MAX);
    let lo = ncs.iter().map(|c| beyond(c.lo)).max().unwrap_or(0);
    let hi = ncs.iter().map(|c| beyond(c.hi)).min().unwrap_or(0);
    if lo <= hi {
        Verdict::Agrees
    } else {
        Verdict::Disagrees
    }
}

/// `E_CM ∝ w^x` at one N: `(x, 95 % half-width, runs)` from a straight
/// line through `(ln w, ln E_CM)` of every run.
pub fn exponent(points: &[&Point]) -> Option<(f64, f64, usize)> {
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for p in points {
        for e in p.e_cm_runs.iter().filter(|e| **e > 0.0) {
            xs.push(p.w.ln());
            ys.push(e.ln());
        }
    }
    let f = line(&xs, &ys, None)?;
    Some((f.slope, t95(f.dof) * f.se_slope, xs.len()))
}

/// Whether `E_CM` rises with `w`: agrees if every exponent is above 0
/// beyond its interval, disagrees if one is below 0 beyond it.
pub fn energy_rises(exponents: &[(f64, f64, usize)]) -> Verdict {
    if exponents.is_empty() {
        Verdict::Undecided
    } else if exponents.iter().all(|(x, h, _)| x - h > 0.0) {
        Verdict::Agrees
    } else if exponents.iter().any(|(x, h, _)| x + h < 0.0) {
        Verdict::Disagrees
    } else {
        Verdict::Undecided
    }
}

/// The analysis: `omega.csv`, `omega_nc.csv`, `omega_energy.csv`, three
/// charts and the section.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, String> {
    let s = results.first().ok_or("omega: no runs")?.job.scenario()?;
    let (d, m, r, k) = (s.bead_radius, s.bead_mass, s.plate_radius, stiffness()?);
    let pts = fig45::points(results);
    let mut ws: Vec<f64> = pts.iter().map(|p| p.w).collect();
    ws.dedup();
    let of_w = |w: f64| -> Vec<Point> { pts.iter().filter(|p| p.w == w).cloned().collect() };
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(0);
    let e_disk = |n: f64| 0.5 * n * m * (r - rho(n, d)).powi(2);

    // N_c per w: phase lock, and the CM's radial RMS below each threshold.
    let lock: Vec<Critical> = ws
        .iter()
        .map(|&w| Critical::of(&of_w(w), |p| (p.resultant - LOCKED, p.resultant_ci)))
        .collect();
    let still: Vec<Vec<Critical>> = STILL
        .iter()
        .map(|&f| {
            ws.iter()
                .map(|&w| Critical::of(&of_w(w), |p| (f * A * w - p.v_cm_r.0, p.v_cm_r.1)))
                .collect()
        })
        .collect();

    // E_CM against w at every N phase-locked at every w.
    let locked_from = lock
        .iter()
        .map(|c| c.at.unwrap_or(usize::MAX))
        .max()
        .unwrap_or(usize::MAX);
    let mut ns: Vec<usize> = pts.iter().map(|p| p.n).collect();
    ns.sort_unstable();
    ns.dedup();
    let exps: Vec<(usize, (f64, f64, usize))> = ns
        .iter()
        .filter(|n| **n >= locked_from)
        .filter_map(|&n| {
            let at: Vec<&Point> = pts.iter().filter(|p| p.n == n).collect();
            (at.len() == ws.len())
                .then(|| exponent(&at))
                .flatten()
                .map(|e| (n, e))
        })
        .collect();

    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|p| {
            vec![
                p.w,
                p.n as f64,
                p.runs as f64,
                p.resultant,
                p.resultant_ci,
                p.v_cm_r.0,
                p.v_cm_r.1,
                p.v_cm_r.0 / (A * p.w),
                p.e_cm.0,
                p.e_cm.1,
                p.e_cm.0 / (p.w * p.w),
                e_disk(p.n as f64) * p.w * p.w,
            ]
        })
        .collect();
    write_csv(
        dir,
        "omega.csv",
        &[
            "w",
            "N",
            "runs",
            "theta_resultant",
            "theta_resultant_ci",
            "v_cm_r_rms",
            "v_cm_r_rms_ci",
            "v_cm_r_rms_over_Aw",
            "e_cm",
            "e_cm_ci",
            "e_cm_over_w2",
            "e_disk",
        ],
        &rows,
    )?;
    let num = |x: Option<usize>| x.map_or(f64::NAN, |n| n as f64);
    let nc_rows: Vec<Vec<f64>> = ws
        .iter()
        .enumerate()
        .map(|(i, &w)| {
            let mut row = vec![w];
            for c in std::iter::once(&lock[i]).chain(still.iter().map(|s| &s[i])) {
                row.extend([num(c.at), num(c.lo), num(c.hi)]);
            }
            row
        })
        .collect();
    let mut header = vec!["w".to_owned()];
    for name in std::iter::once("lock".to_owned()).chain(STILL.iter().map(|f| format!("cm{f}"))) {
        for end in ["", "_lo", "_hi"] {
            header.push(format!("nc_{name}{end}"));
        }
    }
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    write_csv(dir, "omega_nc.csv", &header, &nc_rows)?;
    let e_rows: Vec<Vec<f64>> = exps
        .iter()
        .map(|(n, (x, h, runs))| vec![*n as f64, *x, *h, *runs as f64])
        .collect();
    write_csv(
        dir,
        "omega_energy.csv",
        &["N", "exponent", "exponent_ci", "runs"],
        &e_rows,
    )?;

    // Charts.
    let mut e = Chart::new(
        "E_CM / w² against N, four drive frequencies",
        "N",
        "E_CM / w² (erg s²)",
    );
    let mut lk = Chart::new(
        "Phase lock against N",
        "N",
        "resultant length of e^(i theta) (1)",
    );
    let mut cm = Chart::new(
        "CM radial velocity against N",
        "N",
        "RMS radial velocity of the CM / (A w) (1)",
    );
    for (i, &w) in ws.iter().enumerate() {
        let mine = of_w(w);
        let colour = COLOURS[i % COLOURS.len()];
        let name = format!("w = {w:.2} 1/s");
        let at = |f: &dyn Fn(&Point) -> f64| mine.iter().map(|p| (p.n as f64, f(p))).collect();
        let ci = |f: &dyn Fn(&Point) -> f64| mine.iter().map(f).collect();
        e.add(
            Series::new(
                &name,
                at(&|p| p.e_cm.0 / (w * w)),
                colour,
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.e_cm.1 / (w * w)))
            .positive(),
        );
        lk.add(
            Series::new(&name, at(&|p| p.resultant), colour, Style::Markers(4))
                .with_errors(ci(&|p| p.resultant_ci)),
        );
        cm.add(
            Series::new(
                &name,
                at(&|p| p.v_cm_r.0 / (A * w)),
                colour,
                Style::Markers(4),
            )
            .with_errors(ci(&|p| p.v_cm_r.1 / (A * w)))
            .positive(),
        );
    }
    let span = (0.0, nmax.max(1) as f64);
    e.add(Series::new(
        "½ N m (R - rho)²",
        (1..=100)
            .map(|j| {
                let n = span.1 * f64::from(j) / 100.0;
                (n, e_disk(n))
            })
            .collect(),
        BLACK_,
        Style::Dashed,
    ));
    lk.add(Series::new(
        &format!("lock threshold {LOCKED}"),
        vec![(span.0, LOCKED), (span.1, LOCKED)],
        BLACK_,
        Style::Dashed,
    ));
    for f in STILL {
        cm.add(Series::new(
            &format!("threshold {f}"),
            vec![(span.0, f), (span.1, f)],
            BLACK_,
            Style::Dashed,
        ));
    }
    e.save(dir, "repro-omega-energy")?;
    lk.save(dir, "repro-omega-lock")?;
    cm.save(dir, "repro-omega-cm")?;

    // The section.
    let runs = pts.first().map_or(0, |p| p.runs);
    let periods = results.first().map_or(0.0, |x| x.job.periods);
    let wlist: Vec<String> = ws.iter().map(|w| format!("{w:.2}")).collect();
    let mut md = String::from("## Drive frequency: energy and N_c\n\n");
    let _ = writeln!(
        md,
        "The paper (on Fig. 4): \"Increasing w_p will increase the energy at equilibrium but will not change N_c.\" Set-up: preset `fig45` (R = {r} cm, d = {d} cm, m = {m} g) at A = {A} cm, w = {} 1/s, the stiffness held at k = {k:.4e} g/s² (the preset's at w = {W_PAPER} 1/s: the same beads at every w), N swept; {runs} run{} per point, {periods} periods each, means over the second half. {}.\n",
        wlist.join(", "),
        if runs == 1 { "" } else { "s" },
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![E_CM divided by w squared against N, one series per drive frequency, with the compact-disk curve ½ N m (R - rho)²](omega/repro-omega-energy.png) ![the resultant length of the phase lag against N per drive frequency, with the lock threshold {LOCKED}](omega/repro-omega-lock.png) ![the CM's RMS radial velocity in units of A w against N per drive frequency, with the thresholds {} and {}](omega/repro-omega-cm.png)\n",
        STILL[0], STILL[1]
    );
    let _ = writeln!(
        md,
        "N_c per w: from the ensemble means, and in brackets the interval from the ends of the points' 95 % intervals (the smallest N from which on the criterion holds for the optimistic and for the pessimistic end; \"> {nmax}\": beyond the sweep).\n"
    );
    let mut cells = Vec::new();
    for (i, w) in ws.iter().enumerate() {
        let mut row = vec![format!("{w:.2}"), lock[i].describe(nmax)];
        row.extend(still.iter().map(|s| s[i].describe(nmax)));
        cells.push(row);
    }
    let mut head = vec![
        "w (1/s)".to_owned(),
        format!("phase lock (resultant ≥ {LOCKED})"),
    ];
    head.extend(STILL.iter().map(|f| format!("CM radial RMS < {f} A w")));
    let head: Vec<&str> = head.iter().map(String::as_str).collect();
    md += &table(&head, &cells);
    let nc_line = |name: &str, ncs: &[Critical]| -> String {
        let v = same_nc(ncs);
        let what = match v {
            Verdict::Agrees => {
                "the intervals of every w share an N: no change of N_c with w detected"
            }
            Verdict::Disagrees => "the intervals of two w are disjoint: N_c changes with w",
            Verdict::Undecided => "no w reaches it in the sweep",
        };
        format!("- {name}: **{}** ({what}).\n", v.word())
    };
    let _ = writeln!(md, "\n\"Will not change N_c\":\n");
    md += &nc_line("phase lock", &lock);
    for (f, s) in STILL.iter().zip(&still) {
        md += &nc_line(&format!("CM radial RMS < {f} A w"), s);
    }
    let _ = writeln!(
        md,
        "\n\"Will increase the energy at equilibrium\": E_CM ∝ w^x at every N phase-locked at every w (N ≥ {}), x from a straight line through (ln w, ln E_CM) of every run with its 95 % interval (the compact disk's ½ N m (R - rho)² w² has x = 2).\n",
        if locked_from == usize::MAX {
            "none".to_owned()
        } else {
            locked_from.to_string()
        }
    );
    let ecells: Vec<Vec<String>> = exps
        .iter()
        .map(|(n, (x, h, runs))| vec![n.to_string(), runs.to_string(), pm(*x, *h)])
        .collect();
    md += &table(&["N", "runs", "exponent x"], &ecells);
    let just: Vec<(f64, f64, usize)> = exps.iter().map(|e| e.1).collect();
    let two = just
        .iter()
        .filter(|(x, h, _)| (x - 2.0).abs() <= *h)
        .count();
    let (lo, hi) = just
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), e| (l.min(e.0), h.max(e.0)));
    let v = energy_rises(&just);
    let _ = writeln!(
        md,
        "\nVerdict: **{}**{}. {two} of {} exponents are consistent with 2.",
        v.word(),
        if just.is_empty() {
            String::from(" (no N is phase-locked at every w)")
        } else {
            format!(" (x = {lo:.2} to {hi:.2})")
        },
        just.len()
    );
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(at: usize, lo: usize, hi: Option<usize>) -> Critical {
        Critical {
            at: Some(at),
            lo: Some(lo),
            hi,
        }
    }

    #[test]
    fn one_nc_fits_when_the_intervals_overlap_and_not_when_they_are_disjoint() {
        assert_eq!(
            same_nc(&[c(20, 15, Some(25)), c(25, 20, Some(30))]),
            Verdict::Agrees
        );
        assert_eq!(
            same_nc(&[c(20, 15, Some(20)), c(40, 30, Some(50))]),
            Verdict::Disagrees
        );
        // Beyond the sweep is an open upper end.
        assert_eq!(
            same_nc(&[c(150, 140, None), c(160, 160, None)]),
            Verdict::Agrees
        );
        let none = Critical {
            at: None,
            lo: None,
            hi: None,
        };
        assert_eq!(same_nc(&[none, none]), Verdict::Undecided);
        assert_eq!(same_nc(&[c(20, 20, Some(20)), none]), Verdict::Disagrees);
    }

    #[test]
    fn the_energy_verdict_follows_the_exponents_intervals() {
        assert_eq!(
            energy_rises(&[(2.0, 0.1, 9), (1.8, 0.3, 9)]),
            Verdict::Agrees
        );
        assert_eq!(
            energy_rises(&[(2.0, 0.1, 9), (0.1, 0.3, 9)]),
            Verdict::Undecided
        );
        assert_eq!(energy_rises(&[(-1.0, 0.3, 9)]), Verdict::Disagrees);
        assert_eq!(energy_rises(&[]), Verdict::Undecided);
    }
}
