//! Fig. 5: `theta(N)` against Eq. (4), `w_s(N)` against Eqs. (3) + (5),
//! the sign changes of `w_s` ([`super::crossing`]) and our own `c1`, `c2`.

use super::crossing::{Direction, measured_down, model_crossings, n_full, threshold};
use super::{AMPLITUDES, PAPER_C, Point, critical, curve, points, setup, theta_eq4, w_s_model};
use crate::ensemble::JobResult;
use crate::fit::{Nonlinear, levenberg_marquardt};
use crate::report::{col, pm, table, write_csv};
use crate::{PaperError, Sizes};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, PALETTE, Series, Style};

/// Points whose Eq. (4) `theta` is above this (degrees) sit at its
/// threshold and stay out of the `c1`, `c2` fit: there `sin(theta) < 0.5`,
/// `d theta / d N` grows without bound and Eqs. (3) + (5) hardly depend on
/// `c1`, `c2`, so a point says more about the compact-disk `rho` than
/// about `mu_eff`.
pub const AT_THRESHOLD_DEG: f64 = 150.0;

/// The sensitivity fit uses only `N >= FAR_N`, where Eq. (4) is below
/// 131° at every amplitude of the sweep.
pub const FAR_N: usize = 100;

/// Least squares of `c1`, `c2` over `fit`, `theta` from Eq. (4) or measured.
fn fit_c(fit: &[&Point], d: f64, r: f64, w: f64, measured: bool) -> Option<Nonlinear> {
    if fit.len() < 3 {
        return None;
    }
    levenberg_marquardt(&[PAPER_C.0, PAPER_C.1], false, |c, out| {
        out.clear();
        for p in fit {
            let th = if measured {
                p.theta.0
            } else {
                theta_eq4(p.n as f64, d, r, p.a).unwrap_or(0.0)
            };
            out.push(w_s_model(p.n as f64, d, r, w, th, (c[0], c[1])) - p.w_s.0);
        }
    })
}

/// The analysis: `fig5.csv`, two charts and the markdown section.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (d, _, r, w) = setup(results)?;
    let pts = points(results);
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    let collective = |p: &Point| critical(&pts, p.a).is_some_and(|nc| p.n >= nc);
    let fit_pts: Vec<&Point> = pts
        .iter()
        .filter(|p| {
            collective(p) && theta_eq4(p.n as f64, d, r, p.a).is_some_and(|t| t <= AT_THRESHOLD_DEG)
        })
        .collect();
    let at_threshold = pts
        .iter()
        .filter(|p| {
            collective(p) && theta_eq4(p.n as f64, d, r, p.a).is_some_and(|t| t > AT_THRESHOLD_DEG)
        })
        .count();
    let (own, own_measured) = (
        fit_c(&fit_pts, d, r, w, false),
        fit_c(&fit_pts, d, r, w, true),
    );
    // The same fit without the points nearest Eq. (4)'s threshold: how much
    // the constants depend on them.
    let far: Vec<&Point> = fit_pts.iter().copied().filter(|p| p.n >= FAR_N).collect();
    let own_far = fit_c(&far, d, r, w, false);
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|p| {
            let eq4 = theta_eq4(p.n as f64, d, r, p.a);
            vec![
                p.a,
                p.n as f64,
                p.theta.0,
                p.theta.1,
                eq4.unwrap_or(f64::NAN),
                p.w_s.0,
                p.w_s.1,
                eq4.map_or(f64::NAN, |t| w_s_model(p.n as f64, d, r, w, t, PAPER_C)),
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig5.csv",
        &[
            col("A", "cm", "drive amplitude"),
            col("N", "1", "number of background beads"),
            col(
                "theta_deg",
                "deg",
                "mean phase lag of the CM behind the drive",
            ),
            col("theta_ci", "deg", "95 % interval half-width of theta_deg"),
            col(
                "theta_eq4_deg",
                "deg",
                "the paper's Eq. (4); NaN below its threshold",
            ),
            col("w_s", "1/s", "mean cluster spin about the centre of mass"),
            col("w_s_ci", "1/s", "95 % interval half-width of w_s"),
            col("w_s_eq3_5_paper", "1/s", "spin of the paper's Eqs. (3)-(5)"),
        ],
        &rows,
    )?;
    let mut th = Chart::new("Fig. 5: phase lag theta against N", "N", "theta (deg)");
    // The y range of the measured points (with their intervals) and a
    // margin: the model curves dive to -w (R - rho) / rho at Eq. (4)'s
    // threshold and would squeeze the data to a line.
    let (lo, hi) = pts.iter().fold((0.0f64, 0.0f64), |(l, h), p| {
        (l.min(p.w_s.0 - p.w_s.1), h.max(p.w_s.0 + p.w_s.1))
    });
    let margin = 0.25 * (hi - lo).max(0.1);
    let mut ws = Chart::new(
        "Fig. 5: spin w_s against N (model curves cut at the frame)",
        "N",
        "w_s (1/s)",
    )
    .y_limits(lo - margin, hi + margin);
    for (k, a) in AMPLITUDES.iter().enumerate() {
        let mine: Vec<&Point> = pts.iter().filter(|p| p.a == *a).collect();
        th.add(
            Series::new(
                &format!("measured, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.theta.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.theta.1).collect()),
        );
        th.add(Series::new(
            &format!("Eq. (4), A = {a} cm"),
            curve(nmax, |n| theta_eq4(n, d, r, *a)),
            PALETTE[k],
            Style::Line(2),
        ));
        ws.add(
            Series::new(
                &format!("measured, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.w_s.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.w_s.1).collect()),
        );
        ws.add(Series::new(
            &format!("Eqs. (3)+(5), paper c, A = {a} cm"),
            curve(nmax, |n| {
                Some(w_s_model(n, d, r, w, theta_eq4(n, d, r, *a)?, PAPER_C))
            }),
            PALETTE[k],
            Style::Line(2),
        ));
        if let Some(f) = &own {
            let c = (f.params[0], f.params[1]);
            ws.add(Series::new(
                &format!("Eqs. (3)+(5), fitted c, A = {a} cm"),
                curve(nmax, |n| {
                    Some(w_s_model(n, d, r, w, theta_eq4(n, d, r, *a)?, c))
                }),
                PALETTE[k],
                Style::Dashed,
            ));
        }
    }
    th.save(dir, "repro-fig5-theta")?;
    ws.save(dir, "repro-fig5-ws")?;

    let mut md = String::from("## Fig. 5: phase lag and spin against N\n\n");
    let _ = writeln!(
        md,
        "Same sweep as Fig. 4. {}. Solid curves: Eq. (4) for theta, and Eqs. (3) + (5) for w_s with the paper's c1 = 0.228, c2 = 0.024 and theta from Eq. (4); dashed: Eqs. (3) + (5) with our fitted c1, c2 (theta from Eq. 4).\n",
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![theta against N, measured and Eq. (4), three amplitudes](fig5/repro-fig5-theta.png) ![w_s against N, measured and Eqs. (3)+(5)](fig5/repro-fig5-ws.png)\n"
    );
    let mut cells = Vec::new();
    for p in &pts {
        let eq4 = theta_eq4(p.n as f64, d, r, p.a);
        cells.push(vec![
            format!("{}", p.a),
            p.n.to_string(),
            pm(p.theta.0, p.theta.1),
            eq4.map_or("no solution".into(), |t| format!("{t:.1}")),
            pm(p.w_s.0, p.w_s.1),
            eq4.map_or("-".into(), |t| {
                format!("{:.3}", w_s_model(p.n as f64, d, r, w, t, PAPER_C))
            }),
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "N",
            "theta (deg)",
            "Eq. (4) (deg)",
            "w_s (1/s)",
            "Eqs. (3)+(5), paper c (1/s)",
        ],
        &cells,
    );
    md += &theta_verdict(&pts, d, r, &collective);
    md += &fit_section(&fit_pts, at_threshold, &own, &own_measured, &own_far);
    md += &crossing_section(&pts, d, r, w);
    Ok(md)
}

/// theta against Eq. (4), over the phase-locked points where it is defined.
fn theta_verdict(pts: &[Point], d: f64, r: f64, collective: &dyn Fn(&Point) -> bool) -> String {
    let mut md = String::from("\n### theta against Eq. (4)\n\n");
    let mut off = 0;
    let mut both = 0;
    let (mut flat, mut steep, mut worst) = (0.0f64, f64::MAX, 0.0f64);
    for a in AMPLITUDES {
        let mine: Vec<(&Point, f64)> = pts
            .iter()
            .filter(|p| p.a == a && collective(p))
            .filter_map(|p| Some((p, theta_eq4(p.n as f64, d, r, a)?)))
            .collect();
        let locked: Vec<&Point> = pts.iter().filter(|p| p.a == a && collective(p)).collect();
        let span = |v: &mut dyn Iterator<Item = f64>| {
            v.fold((f64::MAX, f64::MIN), |(l, h), x| (l.min(x), h.max(x)))
        };
        let (mlo, mhi) = span(&mut locked.iter().map(|p| p.theta.0));
        let (elo, ehi) = span(&mut mine.iter().map(|(_, t)| *t));
        off += mine
            .iter()
            .filter(|(p, t)| (p.theta.0 - t).abs() > p.theta.1)
            .count();
        worst = mine
            .iter()
            .map(|(p, t)| (p.theta.0 - t).abs())
            .fold(worst, f64::max);
        flat = flat.max(mhi - mlo);
        if !mine.is_empty() {
            steep = steep.min(ehi - elo);
        }
        both += mine.len();
        if locked.is_empty() {
            let _ = writeln!(md, "- A = {a} cm: no phase-locked point.");
            continue;
        }
        let (n0, n1) = (locked[0].n, locked[locked.len() - 1].n);
        let _ = writeln!(
            md,
            "- A = {a} cm: measured theta {mlo:.0}-{mhi:.0}° over the phase-locked N = {n0}-{n1}; Eq. (4) {}.",
            if mine.is_empty() {
                "has no solution there".to_owned()
            } else {
                format!(
                    "falls from {ehi:.0}° to {elo:.0}° over N = {}-{}",
                    mine[0].0.n,
                    mine[mine.len() - 1].0.n
                )
            }
        );
    }
    let _ = writeln!(
        md,
        "\nVerdict: **{}**. The measured lag changes by at most {flat:.0}° over the whole phase-locked range of an amplitude, while Eq. (4) falls by {steep:.0}° or more over the part of it where it has a solution, from near 180° at its threshold; the two cross once, at large N. {off} of {both} points where both exist differ by more than the measured interval, by up to {worst:.0}°.",
        if both > 0 && 2 * off > both {
            "disagrees"
        } else {
            "agrees at most points"
        }
    );
    md
}

/// The `c1`, `c2` fits.
fn fit_section(
    fit_pts: &[&Point],
    at_threshold: usize,
    own: &Option<Nonlinear>,
    own_measured: &Option<Nonlinear>,
    own_far: &Option<Nonlinear>,
) -> String {
    let mut md = String::from("\n### c1, c2 of Eq. (5)\n\n");
    let _ = writeln!(
        md,
        "Least squares over the w_s of the {} phase-locked points with Eq. (4) defined and below {AT_THRESHOLD_DEG:.0}° (all amplitudes together; standard errors scaled by the residual variance). {at_threshold} phase-locked point{} with Eq. (4) above {AT_THRESHOLD_DEG:.0}° stay out: at its threshold sin(theta) → 0, theta changes without bound with N, and Eqs. (3) + (5) hardly depend on c1, c2 there.\n",
        fit_pts.len(),
        if at_threshold == 1 { "" } else { "s" }
    );
    let _ = writeln!(
        md,
        "| fit | c1 | c2 | RMS residual (1/s) |\n|---|---|---|---|\n| paper | 0.228 | 0.024 | - |"
    );
    let far_name = format!("ours, theta from Eq. (4), N >= {FAR_N} only");
    for (name, f) in [
        ("ours, theta from Eq. (4)", own),
        ("ours, measured theta", own_measured),
        (far_name.as_str(), own_far),
    ] {
        match f {
            Some(f) => {
                let _ = writeln!(
                    md,
                    "| {name} | {} | {} | {:.3} |",
                    pm(f.params[0], f.se[0]),
                    pm(f.params[1], f.se[1]),
                    (f.chi2 / (f.dof + 2.0)).sqrt()
                );
            }
            None => {
                let _ = writeln!(md, "| {name} | - | - | too few points |");
            }
        }
    }
    md
}

/// Every sign change of the model and the measured downward one.
fn crossing_section(pts: &[Point], d: f64, r: f64, w: f64) -> String {
    let mut md = String::from("\n### Where w_s changes sign\n\n");
    let _ = writeln!(
        md,
        "The paper gives no N for the sign change. Its introduction says (of its Ref. [18]) that the spin \"decreases with increasing packing density\" and that \"at a certain critical packing density, the angular velocity becomes negative, i.e., the cluster and the plate rotate in opposite directions\": the **downward** crossing. Eqs. (3) + (5) with theta from Eq. (4) also change sign upward just above Eq. (4)'s threshold, where theta comes down from 180° and sin(theta) from 0 (an artefact of the threshold, not the effect), and upward again near rho = R (N ≈ {:.0}), beyond the ~170 beads that fit. Measured: the downward crossing is the zero of a straight line through every run's w_s at the two swept N either side of the last positive-to-negative change of the point means (95 % interval by the delta method); the raw sign changes of the means are listed too.\n",
        n_full(d, r)
    );
    let mut cells = Vec::new();
    for a in AMPLITUDES {
        let model = model_crossings(d, r, w, a, PAPER_C);
        let down = model.iter().find(|c| c.direction == Direction::Down);
        let series: Vec<(usize, Vec<f64>)> = pts
            .iter()
            .filter(|p| p.a == a)
            .map(|p| (p.n, p.w_s_runs.clone()))
            .collect();
        let measured = measured_down(&series);
        let verdict = match (down, &measured) {
            (Some(m), Some(x)) if x.half_width.is_finite() => {
                let diff = x.n - m.n;
                format!(
                    "{:+.0} ± {:.0}: {}",
                    diff,
                    x.half_width,
                    if diff.abs() <= x.half_width {
                        "agrees"
                    } else {
                        "**disagrees**"
                    }
                )
            }
            (Some(_), Some(_)) => "measured slope not significant: undecided".into(),
            _ => "no downward crossing to compare".into(),
        };
        cells.push(vec![
            format!("{a}"),
            threshold(d, r, a).map_or("-".into(), |n| format!("{n:.0}")),
            model
                .iter()
                .map(|c| {
                    format!(
                        "{} at {:.0} (θ = {:.0}°)",
                        c.direction.name(),
                        c.n,
                        c.theta_deg
                    )
                })
                .collect::<Vec<_>>()
                .join("; "),
            measured.as_ref().map_or("none in the sweep".into(), |m| {
                m.raw
                    .iter()
                    .map(|(n, dir)| format!("{} near {n:.0}", dir.name()))
                    .collect::<Vec<_>>()
                    .join("; ")
            }),
            measured.as_ref().map_or("-".into(), |m| {
                format!(
                    "{} (line over N = {})",
                    pm(m.n, m.half_width),
                    m.window
                        .iter()
                        .map(|n| n.to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }),
            verdict,
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "Eq. (4) threshold N",
            "model crossings (paper c)",
            "measured sign changes of the means",
            "measured downward crossing N",
            "measured - model (downward)",
        ],
        &cells,
    );
    md
}
