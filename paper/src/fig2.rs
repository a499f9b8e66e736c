//! Fig. 2: a background bead's plate-frame path decomposed as
//! `(R - rho_eff) e^{i w1 t} + r' e^{i w2 t}` (docs/physics.md §3, §5) by a
//! least-squares fit of both angular velocities; the curve is named from
//! their signs (same sign: epitrochoid, opposite: hypotrochoid).

use super::ensemble::{Job, JobResult};
use super::fit::trochoid;
use super::report::{col, pm, table, window_mean, write_csv};
use super::{JobKey, Sizes};
use crate::PaperError;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, circle, colour};

/// Background beads recorded (swirl375 has no intruder).
pub const TRACKED: [usize; 8] = [0, 47, 94, 141, 188, 235, 282, 329];

/// Transient skipped before the fit, periods.
fn transient(sizes: &Sizes) -> f64 {
    if sizes.quick { 1.0 } else { 4.0 }
}

/// The single run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    vec![Job {
        key: JobKey::Fig2,
        index: 0,
        preset: "swirl375".into(),
        sets: Vec::new(),
        seed,
        periods: sizes.periods(3.0, 12.0),
        sample_every: 0.02,
        tracked: TRACKED.to_vec(),
    }]
}

/// Fits every tracked bead, plots the best-fitted one.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let r = results.first().ok_or(PaperError::NoRuns("fig2"))?;
    let s = r.job.scenario()?;
    let w = s.frequency.omega();
    let from = transient(sizes).min(0.5 * r.job.periods) * s.period();
    let t = r.column_or_empty("t");
    let keep: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= from).collect();
    let ts: Vec<f64> = keep.iter().map(|&i| t[i]).collect();
    let w_s = window_mean(&t, &r.column_or_empty("w_s"), from);
    let rho = s.bead_radius * (s.n_beads as f64 * 2.0 * 3f64.sqrt() / std::f64::consts::PI).sqrt();
    let mut rows = Vec::new();
    let mut cells = Vec::new();
    let mut best: Option<(usize, super::fit::Trochoid, Vec<[f64; 2]>)> = None;
    for &b in &TRACKED {
        let (x, y) = (
            r.column_or_empty(&format!("x_{b}")),
            r.column_or_empty(&format!("y_{b}")),
        );
        let z: Vec<[f64; 2]> = keep.iter().map(|&i| [x[i], y[i]]).collect();
        let Some(f) = trochoid(&ts, &z, w, 3.0 * w) else {
            continue;
        };
        rows.push(vec![
            b as f64,
            f.w1,
            f.se_w1,
            f.w2,
            f.se_w2,
            f.radius1(),
            f.radius2(),
            f.relative_rms,
            f64::from(u8::from(f.w1 * f.w2 > 0.0)),
        ]);
        cells.push(vec![
            b.to_string(),
            pm(f.w1, f.se_w1),
            pm(f.w2, f.se_w2),
            format!("{:.3}", f.radius1()),
            format!("{:.3}", f.radius2()),
            format!("{:.3}", f.relative_rms),
            f.kind.name().to_owned(),
        ]);
        if best
            .as_ref()
            .is_none_or(|(_, g, _)| f.relative_rms < g.relative_rms)
        {
            best = Some((b, f, z));
        }
    }
    write_csv(
        dir,
        "fig2_fits.csv",
        &[
            col("bead", "1", "index of the fitted background bead"),
            col("w1", "1/s", "first angular frequency of the trochoid fit"),
            col("se_w1", "1/s", "standard error of w1"),
            col("w2", "1/s", "second angular frequency of the trochoid fit"),
            col("se_w2", "1/s", "standard error of w2"),
            col(
                "R_minus_rho_eff",
                "cm",
                "|a1|: radius of the first circle, R - rho_eff",
            ),
            col("r_prime", "cm", "|a2|: radius of the second circle, r'"),
            col(
                "relative_rms",
                "1",
                "RMS residual of the fit over the RMS path radius",
            ),
            col(
                "same_sign",
                "1",
                "1 if w1 and w2 have the same sign, else 0",
            ),
        ],
        &rows,
    )?;
    let mut md = String::from("## Fig. 2: background bead path as a trochoid\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `swirl375` (the Fig. 1 plate without the intruder), {} periods, fit over t ≥ {from:.2} s, seed {}. {}.\n",
        r.job.periods,
        r.job.seed,
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "Model: z(t) = a1 e^(i w1 t) + a2 e^(i w2 t) in the plate frame, w1 started at the drive's w = {w:.3} 1/s, w2 from a scan of ±3w, then all six parameters by Levenberg-Marquardt (standard errors scaled by the residual variance; the residuals are correlated, so they are optimistic).\n"
    );
    md += &table(
        &[
            "bead",
            "w1 (1/s)",
            "w2 (1/s)",
            "|a1| = R - rho_eff (cm)",
            "|a2| = r' (cm)",
            "rel. RMS residual",
            "curve",
        ],
        &cells,
    );
    let Some((b, f, z)) = best else {
        md += "\nNo bead path could be fitted.\n";
        return Ok(md);
    };
    let t0 = ts.first().copied().unwrap_or(0.0);
    let path: Vec<Vec<f64>> = ts
        .iter()
        .zip(&z)
        .map(|(&t, p)| {
            let q = f.at(t - t0);
            vec![t, p[0], p[1], q[0], q[1]]
        })
        .collect();
    write_csv(
        dir,
        "fig2_path.csv",
        &[
            col("t", "s", "simulated time"),
            col("x", "cm", "bead x, plate frame"),
            col("y", "cm", "bead y, plate frame"),
            col("fit_x", "cm", "fitted trochoid x"),
            col("fit_y", "cm", "fitted trochoid y"),
        ],
        &path,
    )?;
    let mut c = Chart::new(
        &format!("Fig. 2: bead {b}, plate frame, fitted {}", f.kind.name()),
        "x (cm)",
        "y (cm)",
    );
    c.equal_aspect = true;
    c.add(Series::new(
        "plate rim",
        circle(s.plate_radius),
        colour::GREY,
        Style::Line(1),
    ));
    c.add(Series::new(
        "bead path",
        z.iter().map(|p| (p[0], p[1])).collect(),
        colour::BLUE,
        Style::Line(1),
    ));
    c.add(Series::new(
        "fitted trochoid",
        path.iter().map(|r| (r[3], r[4])).collect(),
        colour::RED,
        Style::Dashed,
    ));
    c.save(dir, "repro-fig2")?;
    let _ = writeln!(md, "\n![trochoid fit](fig2/repro-fig2.png)\n");
    let _ = writeln!(
        md,
        "| quantity | measured | paper / expectation |\n|---|---|---|"
    );
    let _ = writeln!(
        md,
        "| w1 (best-fitted bead {b}) | {} 1/s | w = {w:.3} 1/s (CM locked to the drive) |",
        pm(f.w1, f.se_w1)
    );
    let _ = writeln!(
        md,
        "| w2 | {} 1/s | cluster spin w_s = {w_s:.3} 1/s (mean of the observable over the same window) |",
        pm(f.w2, f.se_w2)
    );
    let _ = writeln!(
        md,
        "| \\|a1\\| | {:.3} cm | R - rho = {:.3} cm for a compact disk (rho = d sqrt(N eta) = {rho:.3} cm) |",
        f.radius1(),
        s.plate_radius - rho
    );
    let _ = writeln!(
        md,
        "| curve from the signs | {} (w1 w2 {} 0) | epitrochoid if same sign, hypotrochoid if opposite (docs/physics.md §3; the caption's naming is not used) |",
        f.kind.name(),
        if f.w1 * f.w2 > 0.0 { ">" } else { "<" }
    );
    Ok(md)
}
