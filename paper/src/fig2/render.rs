//! Fig. 2's files (`fig2_fits.csv`, `fig2_summary.csv`, `fig2_path.csv`,
//! the chart) and its markdown, from its [`Analysis`].

use super::Analysis;
use crate::PaperError;
use crate::Sizes;
use crate::report::{col, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, circle, colour};

/// `fig2_summary.csv`: the window's drive and spin and the compact
/// disk's `R - rho`, beside the best-fitted bead (NaN if none).
fn write_summary(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    write_csv(
        dir,
        "fig2_summary.csv",
        &[
            col("w", "1/s", "the drive's angular frequency"),
            col(
                "w_s",
                "1/s",
                "cluster spin, mean of the observable over the fit window",
            ),
            col("rho", "cm", "compact disk radius d sqrt(N eta)"),
            col("R_minus_rho", "cm", "R - rho: the compact disk's |a1|"),
            col("fitted", "1", "beads whose path could be fitted"),
            col(
                "best_bead",
                "1",
                "index of the bead with the smallest relative residual",
            ),
        ],
        &[vec![
            a.w,
            a.w_s,
            a.rho,
            a.plate_radius - a.rho,
            a.fits.len() as f64,
            a.best.as_ref().map_or(f64::NAN, |b| b.bead.bead as f64),
        ]],
    )
}

/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let rows: Vec<Vec<f64>> = a
        .fits
        .iter()
        .map(|b| {
            let f = &b.fit;
            vec![
                b.bead as f64,
                f.w1,
                f.se_w1,
                f.w2,
                f.se_w2,
                f.radius1(),
                f.radius2(),
                f.relative_rms,
                f64::from(u8::from(f.w1 * f.w2 > 0.0)),
            ]
        })
        .collect();
    let cells: Vec<Vec<String>> = a
        .fits
        .iter()
        .map(|b| {
            let f = &b.fit;
            vec![
                b.bead.to_string(),
                pm(f.w1, f.se_w1),
                pm(f.w2, f.se_w2),
                format!("{:.3}", f.radius1()),
                format!("{:.3}", f.radius2()),
                format!("{:.3}", f.relative_rms),
                f.kind.name().to_owned(),
            ]
        })
        .collect();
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
    write_summary(a, dir)?;
    let w = a.w;
    let mut md = String::from("## Fig. 2: background bead path as a trochoid\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `swirl375` (the Fig. 1 plate without the intruder), {} periods, fit over t ≥ {:.2} s, seed {}. {}.\n",
        a.periods,
        a.from,
        a.seed,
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
    let Some(best) = &a.best else {
        md += "\nNo bead path could be fitted.\n";
        return Ok(md);
    };
    let (b, f) = (best.bead.bead, &best.bead.fit);
    let path: Vec<Vec<f64>> = a
        .times
        .iter()
        .zip(&best.path)
        .zip(&best.fitted)
        .map(|((&t, p), q)| vec![t, p[0], p[1], q[0], q[1]])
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
        circle(a.plate_radius),
        colour::GREY,
        Style::Line(1),
    ));
    c.add(Series::new(
        "bead path",
        best.path.iter().map(|p| (p[0], p[1])).collect(),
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
        "| w2 | {} 1/s | cluster spin w_s = {:.3} 1/s (mean of the observable over the same window) |",
        pm(f.w2, f.se_w2),
        a.w_s
    );
    let _ = writeln!(
        md,
        "| \\|a1\\| | {:.3} cm | R - rho = {:.3} cm for a compact disk (rho = d sqrt(N eta) = {:.3} cm) |",
        f.radius1(),
        a.plate_radius - a.rho,
        a.rho
    );
    let _ = writeln!(
        md,
        "| curve from the signs | {} (w1 w2 {} 0) | epitrochoid if same sign, hypotrochoid if opposite (docs/physics.md §3; the caption's naming is not used) |",
        f.kind.name(),
        if f.w1 * f.w2 > 0.0 { ">" } else { "<" }
    );
    Ok(md)
}
