//! Figs. 4 and 5: one sweep of N for A in {1, 1.5, 2} cm (R = 4.5 cm,
//! d = 0.3 cm, w = 7.54 1/s, preset `fig45`). Fig. 4: `<v_r>` and `E_CM`
//! against N with `½ N m (R - rho)^2 w^2`; Fig. 5: `theta(N)` with Eq. (4)
//! and `w_s(N)` with Eqs. (3) + (5), and our own `c1`, `c2` (PHYSICS.md §3).
//!
//! Every run's means are taken over its second half. `<v_r>` as the paper
//! writes it (mean of the signed radial velocity over beads) is ~0 by
//! symmetry whenever the cluster does not expand or shrink, so Fig. 4 also
//! shows `<|v_r|>` (mean over beads and time of the radial speed), which
//! measures the gas-like agitation that vanishes in the collective state.

use super::Sizes;
use super::ensemble::{Job, JobResult};
use super::fit::levenberg_marquardt;
use super::plot::{BLACK_, Chart, PALETTE, Series, Style};
use super::report::{interval, pm, sig, table, window_circular, window_mean, write_csv};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

/// The amplitudes (cm).
pub const AMPLITUDES: [f64; 3] = [1.0, 1.5, 2.0];
/// Paper's `c1`, `c2` of Eq. (5).
pub const PAPER_C: (f64, f64) = (0.228, 0.024);
/// Resultant length of `e^{i theta}` above which the cluster is
/// phase-locked to the drive (the collective state).
pub const LOCKED: f64 = 0.9;

fn n_values(sizes: &Sizes) -> Vec<usize> {
    if sizes.quick {
        vec![40, 100, 160]
    } else {
        // Below 20 too: the phase lock sets in at N <= 20 for every A;
        // steps of 10 above, to place the sign change of w_s.
        [5, 10, 15]
            .into_iter()
            .chain((2..=16).map(|k| 10 * k))
            .collect()
    }
}

/// The sweep: every amplitude x N x run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    let runs = sizes.runs(1, 3);
    let periods = sizes.periods(2.0, 12.0);
    let mut v = Vec::new();
    for a in AMPLITUDES {
        for n in n_values(sizes) {
            for k in 0..runs {
                let index = v.len();
                v.push(Job {
                    group: "fig45".into(),
                    index,
                    label: format!("A={a} N={n} run {k}"),
                    preset: "fig45".into(),
                    sets: vec![format!("A={a}"), format!("N={n}")],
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

/// One (A, N) point: run means and their spread.
#[derive(Clone, Debug)]
pub struct Point {
    /// Amplitude.
    pub a: f64,
    /// Beads.
    pub n: usize,
    /// `(mean, 95 % half-width)` over runs of each run's window mean.
    pub v_r: (f64, f64),
    /// `<|v_r|>`.
    pub v_r_abs: (f64, f64),
    /// `E_CM`.
    pub e_cm: (f64, f64),
    /// `theta` (degrees, circular per run).
    pub theta: (f64, f64),
    /// Mean resultant length of theta.
    pub resultant: f64,
    /// `w_s`.
    pub w_s: (f64, f64),
    /// `r_cm`.
    pub r_cm: (f64, f64),
    /// Runs.
    pub runs: usize,
}

/// `rho = d sqrt(N eta)`.
pub fn rho(n: f64, d: f64) -> f64 {
    d * (n * 2.0 * 3f64.sqrt() / PI).sqrt()
}

/// Eq. (4): `theta` in degrees, `None` where `|cos| > 1`.
pub fn theta_eq4(n: f64, d: f64, r: f64, a: f64) -> Option<f64> {
    let p = rho(n, d);
    let c = p / r - (r - p) / a;
    (c.abs() <= 1.0).then(|| c.acos().to_degrees())
}

/// Eqs. (3) + (5): `w_s = w [R sin(theta) / (c1 e^{c2 N}) - (R - rho)] / rho`.
pub fn w_s_model(n: f64, d: f64, r: f64, w: f64, theta_deg: f64, c: (f64, f64)) -> f64 {
    let p = rho(n, d);
    w * (r * theta_deg.to_radians().sin() / (c.0 * (c.1 * n).exp()) - (r - p)) / p
}

/// The sweep's points, by amplitude then N.
pub fn points(results: &[JobResult]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::new();
    for a in AMPLITUDES {
        let mut ns: Vec<usize> = results
            .iter()
            .filter_map(|r| {
                r.job
                    .scenario()
                    .ok()
                    .filter(|s| s.amplitude == a)
                    .map(|s| s.n_beads)
            })
            .collect();
        ns.sort_unstable();
        ns.dedup();
        for n in ns {
            let runs: Vec<&JobResult> = results
                .iter()
                .filter(|r| {
                    r.failed.is_none()
                        && r.job
                            .scenario()
                            .is_ok_and(|s| s.amplitude == a && s.n_beads == n)
                })
                .collect();
            if runs.is_empty() {
                continue;
            }
            let mut m: [Vec<f64>; 6] = Default::default();
            let mut res = Vec::new();
            for r in &runs {
                let t = r.col("t");
                let from = 0.5 * t.last().copied().unwrap_or(0.0);
                for (k, c) in ["v_r", "v_r_abs", "e_cm", "w_s", "r_cm"].iter().enumerate() {
                    m[k].push(window_mean(&t, &r.col(c), from));
                }
                let (th, rl) = window_circular(&t, &r.col("theta_deg"), from);
                m[5].push(th);
                res.push(rl);
            }
            out.push(Point {
                a,
                n,
                v_r: interval(&m[0]),
                v_r_abs: interval(&m[1]),
                e_cm: interval(&m[2]),
                w_s: interval(&m[3]),
                r_cm: interval(&m[4]),
                theta: interval(&m[5]),
                resultant: res.iter().sum::<f64>() / res.len() as f64,
                runs: runs.len(),
            });
        }
    }
    out
}

/// N_c per amplitude: the smallest swept N from which on (for it and every
/// larger swept N) the cluster is phase-locked (`resultant >= LOCKED`).
pub fn critical(points: &[Point], a: f64) -> Option<usize> {
    let mine: Vec<&Point> = points.iter().filter(|p| p.a == a).collect();
    let mut nc = None;
    for p in mine.iter().rev() {
        if p.resultant >= LOCKED {
            nc = Some(p.n)
        } else {
            break;
        }
    }
    nc
}

fn setup(results: &[JobResult]) -> Result<(f64, f64, f64, f64), String> {
    let s = results.first().ok_or("fig4/5: no runs")?.job.scenario()?;
    Ok((
        s.bead_radius,
        s.bead_mass,
        s.plate_radius,
        s.frequency.omega(),
    ))
}

/// Fig. 4.
pub fn analyse_fig4(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, String> {
    let (d, m, r, w) = setup(results)?;
    let pts = points(results);
    let e_disk = |n: f64| 0.5 * n * m * (r - rho(n, d)).powi(2) * w * w;
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|p| {
            vec![
                p.a,
                p.n as f64,
                p.runs as f64,
                p.v_r.0,
                p.v_r.1,
                p.v_r_abs.0,
                p.v_r_abs.1,
                p.e_cm.0,
                p.e_cm.1,
                e_disk(p.n as f64),
                p.resultant,
                p.r_cm.0,
                r - rho(p.n as f64, d),
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig4.csv",
        &[
            "A",
            "N",
            "runs",
            "v_r",
            "v_r_ci",
            "v_r_abs",
            "v_r_abs_ci",
            "e_cm",
            "e_cm_ci",
            "e_disk",
            "theta_resultant",
            "r_cm",
            "R_minus_rho",
        ],
        &rows,
    )?;
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    let curve: Vec<(f64, f64)> = (1..=100)
        .map(|k| {
            let n = nmax * f64::from(k) / 100.0;
            (n, e_disk(n))
        })
        .collect();
    let mut e = Chart::new("Fig. 4: E_CM against N", "N", "E_CM (erg)");
    let mut v = Chart::new("Fig. 4: radial velocity against N", "N", "velocity (cm/s)");
    for (k, a) in AMPLITUDES.iter().enumerate() {
        let mine: Vec<&Point> = pts.iter().filter(|p| p.a == *a).collect();
        e.add(
            Series::new(
                &format!("A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.e_cm.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.e_cm.1).collect()),
        );
        v.add(
            Series::new(
                &format!("<|v_r|>, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.v_r_abs.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.v_r_abs.1).collect()),
        );
        v.add(
            Series::new(
                &format!("<v_r>, A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.v_r.0)).collect(),
                PALETTE[k],
                Style::Markers(2),
            )
            .alpha(0.5),
        );
    }
    e.add(Series::new(
        "½ N m (R - rho)² w²",
        curve,
        BLACK_,
        Style::Dashed,
    ));
    e.save(dir, "repro-fig4-ecm")?;
    v.save(dir, "repro-fig4-vr")?;
    let mut md = String::from("## Fig. 4: collective motion above N_c\n\n");
    let runs = pts.first().map_or(0, |p| p.runs);
    let _ = writeln!(
        md,
        "Set-up: preset `fig45` (R = {r} cm, d = {d} cm, w = {w} 1/s) with N and A swept, {runs} run(s) per point, {} periods each, means over the second half. {}. At most about 170 beads of radius 0.3 cm fit in R = 4.5 cm, so the sweep stops at N = {}.\n",
        results.first().map_or(0.0, |x| x.job.periods),
        sizes.describe(),
        nmax
    );
    let _ = writeln!(
        md,
        "`<v_r>` (paper) = mean over beads of the signed radial velocity; it averages to ~0 by symmetry in steady state, collective or not, so `<|v_r|>` (mean radial speed) is shown as the measure of agitation. N_c criterion: the smallest swept N from which on the phase lag theta is steady (resultant length of the mean of e^(i theta) ≥ {LOCKED}).\n"
    );
    let _ = writeln!(
        md,
        "![E_CM](fig4/repro-fig4-ecm.png) ![v_r](fig4/repro-fig4-vr.png)\n"
    );
    let mut cells = Vec::new();
    for p in &pts {
        let ed = e_disk(p.n as f64);
        cells.push(vec![
            format!("{}", p.a),
            p.n.to_string(),
            sig(p.v_r.0, 3),
            pm(p.v_r_abs.0, p.v_r_abs.1),
            pm(p.e_cm.0, p.e_cm.1),
            sig(ed, 4),
            format!("{:.2}", p.e_cm.0 / ed),
            format!("{:.2}", p.resultant),
            format!("{:.3}", p.r_cm.0),
            format!("{:.3}", r - rho(p.n as f64, d)),
        ]);
    }
    md += &table(
        &[
            "A (cm)",
            "N",
            "<v_r> (cm/s)",
            "<|v_r|> (cm/s)",
            "E_CM (erg)",
            "½Nm(R-rho)²w²",
            "ratio",
            "theta resultant",
            "r_cm (cm)",
            "R - rho (cm)",
        ],
        &cells,
    );
    let ncs: Vec<Option<usize>> = AMPLITUDES.iter().map(|a| critical(&pts, *a)).collect();
    let _ = writeln!(
        md,
        "\nN_c by the criterion: {}.",
        AMPLITUDES
            .iter()
            .zip(&ncs)
            .map(|(a, n)| format!(
                "A = {a} cm: {}",
                n.map_or("none in the sweep".to_owned(), |n| n.to_string())
            ))
            .collect::<Vec<_>>()
            .join("; ")
    );
    let known: Vec<usize> = ncs.iter().flatten().copied().collect();
    let falls = known.len() == ncs.len() && known.windows(2).all(|w| w[1] <= w[0]);
    let _ = writeln!(
        md,
        "Paper: N_c is smaller for larger A. Here: {}.",
        if known.len() < 2 {
            "not enough amplitudes reach the collective state to tell".to_owned()
        } else if falls {
            "N_c does not grow with A (consistent, at the sweep's resolution)".to_owned()
        } else {
            "N_c does not fall monotonically with A (disagrees at this resolution)".to_owned()
        }
    );
    let _ = writeln!(
        md,
        "E_CM/(½ N m (R - rho)² w²) below 1 follows from r_cm < R - rho: the simulated cluster is not a compact disk pressed to the rim."
    );
    Ok(md)
}

/// Fig. 5.
pub fn analyse_fig5(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, String> {
    let (d, _, r, w) = setup(results)?;
    let pts = points(results);
    let nmax = pts.iter().map(|p| p.n).max().unwrap_or(1) as f64;
    // Fit points: collective (N >= N_c) and Eq. (4) defined.
    let fit_pts: Vec<&Point> = pts
        .iter()
        .filter(|p| {
            critical(&pts, p.a).is_some_and(|nc| p.n >= nc)
                && theta_eq4(p.n as f64, d, r, p.a).is_some()
        })
        .collect();
    let fit_with = |measured: bool| {
        if fit_pts.len() < 3 {
            return None;
        }
        levenberg_marquardt(&[PAPER_C.0, PAPER_C.1], false, |c, out| {
            out.clear();
            for p in &fit_pts {
                let th = if measured {
                    p.theta.0
                } else {
                    theta_eq4(p.n as f64, d, r, p.a).unwrap_or(0.0)
                };
                out.push(w_s_model(p.n as f64, d, r, w, th, (c[0], c[1])) - p.w_s.0);
            }
        })
    };
    let (own, own_measured) = (fit_with(false), fit_with(true));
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
            "A",
            "N",
            "theta_deg",
            "theta_ci",
            "theta_eq4_deg",
            "w_s",
            "w_s_ci",
            "w_s_eq3_5_paper",
        ],
        &rows,
    )?;
    let mut th = Chart::new("Fig. 5: phase lag theta against N", "N", "theta (deg)");
    let mut ws = Chart::new("Fig. 5: spin w_s against N", "N", "w_s (1/s)");
    for (k, a) in AMPLITUDES.iter().enumerate() {
        let mine: Vec<&Point> = pts.iter().filter(|p| p.a == *a).collect();
        let grid: Vec<f64> = (1..=200).map(|i| nmax * f64::from(i) / 200.0).collect();
        th.add(
            Series::new(
                &format!("A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.theta.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.theta.1).collect()),
        );
        th.add(Series::new(
            "",
            grid.iter()
                .filter_map(|&n| Some((n, theta_eq4(n, d, r, *a)?)))
                .collect(),
            PALETTE[k],
            Style::Line(2),
        ));
        ws.add(
            Series::new(
                &format!("A = {a} cm"),
                mine.iter().map(|p| (p.n as f64, p.w_s.0)).collect(),
                PALETTE[k],
                Style::Markers(4),
            )
            .with_errors(mine.iter().map(|p| p.w_s.1).collect()),
        );
        ws.add(Series::new(
            "",
            grid.iter()
                .filter_map(|&n| Some((n, w_s_model(n, d, r, w, theta_eq4(n, d, r, *a)?, PAPER_C))))
                .collect(),
            PALETTE[k],
            Style::Line(2),
        ));
        if let Some(f) = &own {
            ws.add(Series::new(
                "",
                grid.iter()
                    .filter_map(|&n| {
                        Some((
                            n,
                            w_s_model(
                                n,
                                d,
                                r,
                                w,
                                theta_eq4(n, d, r, *a)?,
                                (f.params[0], f.params[1]),
                            ),
                        ))
                    })
                    .collect(),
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
        "Same sweep as Fig. 4. {}. Solid curves: Eq. (4) for theta and Eqs. (3) + (5) with the paper's c1 = 0.228, c2 = 0.024 (theta from Eq. 4); dashed: Eqs. (3) + (5) with our fitted c1, c2.\n",
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![theta](fig5/repro-fig5-theta.png) ![w_s](fig5/repro-fig5-ws.png)\n"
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
    let _ = writeln!(
        md,
        "\nLeast-squares c1, c2 (w_s of the {} collective points with Eq. 4 defined, all amplitudes together; standard errors scaled by the residual variance):\n",
        fit_pts.len()
    );
    let _ = writeln!(
        md,
        "| fit | c1 | c2 | RMS residual (1/s) |\n|---|---|---|---|\n| paper | 0.228 | 0.024 | - |"
    );
    for (name, f) in [
        ("ours, theta from Eq. (4)", &own),
        ("ours, measured theta", &own_measured),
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
                let _ = writeln!(md, "| {name} | - | - | too few collective points |");
            }
        }
    }
    let _ = writeln!(
        md,
        "\nN where w_s changes sign (linear interpolation between swept N; model: Eqs. 3 + 5 with the paper's c, theta from Eq. 4):\n"
    );
    for a in AMPLITUDES {
        let mine: Vec<&Point> = pts.iter().filter(|p| p.a == a).collect();
        let measured = mine
            .windows(2)
            .find(|w| w[0].w_s.0 * w[1].w_s.0 < 0.0)
            .map(|w| {
                let (n0, n1, y0, y1) = (w[0].n as f64, w[1].n as f64, w[0].w_s.0, w[1].w_s.0);
                n0 + (n1 - n0) * y0 / (y0 - y1)
            });
        let mut model = None;
        let mut prev: Option<(f64, f64)> = None;
        for i in 1..=4000 {
            let n = f64::from(i) * 0.1;
            if let Some(t) = theta_eq4(n, d, r, a) {
                let v = w_s_model(n, d, r, w, t, PAPER_C);
                if let Some((_, pv)) = prev
                    && pv * v < 0.0
                    && model.is_none()
                {
                    model = Some(n);
                }
                prev = Some((n, v));
            }
        }
        let _ = writeln!(
            md,
            "- A = {a} cm: measured {}; model {}.",
            measured.map_or("no sign change in the sweep".into(), |n| format!(
                "N ≈ {n:.0}"
            )),
            model.map_or("none below N = 400".into(), |n| format!("N ≈ {n:.0}"))
        );
    }
    Ok(md)
}
