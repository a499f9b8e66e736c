//! Figs. 7 and 8's files (`fig7_outward.csv`, `fig7_inward.csv`, a chart
//! each, `fig7_fits.csv`) and their markdown, from the [`Analysis`].

use super::{Analysis, Case, Sign};
use crate::PaperError;
use crate::Sizes;
use crate::columns;
use crate::report::{col, count, pm, t95, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};

/// `fig7_fits.csv`: one row per ensemble, the fits to its mean path
/// (NaN where a fit does not exist or failed).
fn write_fits(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let nan = f64::NAN;
    let rows: Vec<Vec<f64>> = a
        .ensembles
        .iter()
        .map(|c| {
            let (fm, line, law) = (&c.fit_mean, c.line.as_ref(), c.law.as_ref());
            let ls = line.map_or([nan; 4], |l| {
                let f = &l.fit;
                [f.slope, t95(f.dof) * f.se_slope, f.r2, l.chi2]
            });
            let inward = law.map_or([nan; 9], |l| {
                let f = &l.fit;
                let sq = &f.inverse_square;
                [
                    f.r0,
                    t95(f.dof) * f.se_r0,
                    f.beta,
                    t95(f.dof) * f.se_beta,
                    l.jackknife.0,
                    l.jackknife.1,
                    l.r2,
                    l.chi2,
                    sq.r2,
                ]
            });
            let sign = match c.sign {
                Sign::Positive => 1.0,
                Sign::Negative => -1.0,
                Sign::Undecided => 0.0,
            };
            let mut r = vec![
                f64::from(u8::from(c.case == Case::Inward)),
                c.p,
                c.paths.len() as f64,
                fm.first().copied().unwrap_or(nan),
                fm.last().copied().unwrap_or(nan),
            ];
            r.extend(ls);
            r.extend([c.speed.0, c.speed.1]);
            r.extend(inward);
            r.push(sign);
            r
        })
        .collect();
    write_csv(
        dir,
        "fig7_fits.csv",
        &[
            col("case", "1", "0: outward, 1: inward"),
            col("p", "1", "the intruder's p"),
            columns::runs(),
            col(
                "start_d",
                "d",
                "mean distance at the start of the fit window",
            ),
            col("end_d", "d", "mean distance at the end"),
            col(
                "v_ls",
                "d/s",
                "slope of the straight line through the mean path",
            ),
            col("v_ls_ci95", "d/s", "its 95 % half-width (least squares)"),
            col("line_r2", "1", "R² of the straight line"),
            col("line_chi2", "1", "χ²/dof of the straight line, SEM as σ"),
            col("v_runs", "d/s", "mean of the runs' own slopes"),
            col("v_runs_ci95", "d/s", "its 95 % t half-width"),
            col("r0", "d", "r0 of r0 / sqrt(1 - beta t) (inward only)"),
            col("r0_ci95", "d", "its 95 % half-width (least squares)"),
            col("beta", "1/s", "beta of the inward law, least squares"),
            col("beta_ci95", "1/s", "its 95 % half-width"),
            col("beta_jackknife", "1/s", "beta from a jackknife over runs"),
            col("beta_jackknife_ci95", "1/s", "its 95 % half-width"),
            col("law_r2", "1", "R² of the inward law"),
            col("law_chi2", "1", "χ²/dof of the inward law, SEM as σ"),
            col("inverse_square_r2", "1", "R² of 1/r² linear in t"),
            col(
                "sign",
                "1",
                "the verdict's sign: 1 positive, -1 negative, 0 undecided",
            ),
        ],
        &rows,
    )
}

/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    write_fits(a, dir)?;
    let mut md = String::from("## Figs. 7 and 8: radial trajectories and migration speed\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `fig7` (N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96), {} per case ({} periods each; the paper: 60 runs), seeds base + index. Outward: D = 2 d, M = m (p = 1.5) from r0 = d. Inward: D = 2 d, M = 6 m (p = 0.43) from r0 = R - D - 0.1 d. Assumed, not in the paper: the bead size and mass (d = 0.3 cm, m = 0.39 g, those of Fig. 1) and both intruders' D and M (the paper gives only p > 1 and p < 1). Distances are |r_i - r_cm| in units of d; fits use t ≥ 1 period (the cluster first settles from the lattice). {}.\n",
        count(a.runs, "run"),
        a.periods,
        sizes.describe()
    );
    for c in &a.ensembles {
        let name = c.case.name();
        let (t, mean, sem) = (&c.t, &c.mean, &c.sem);
        let n = mean.len();
        let rows: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                let mut r = vec![t[i], mean[i], sem[i]];
                r.extend(c.paths.iter().map(|p| p[i]));
                r
            })
            .collect();
        let mut header = vec![
            col("t", "s", "simulated time"),
            col(
                "mean_d",
                "d",
                "mean intruder distance |r_i - r_cm| over runs, in bead diameters",
            ),
            col("sem_d", "d", "standard error of mean_d"),
        ];
        header.extend((0..c.paths.len()).map(|k| {
            col(
                format!("run_{k}"),
                "d",
                format!("|r_i - r_cm| of run {k}, in bead diameters"),
            )
        }));
        write_csv(dir, &format!("fig7_{name}.csv"), &header, &rows)?;
        let (ft, fm) = (&c.fit_t, &c.fit_mean);
        let mut chart = Chart::new(
            &format!("Figs. 7/8: {name} (p = {:.2})", c.p),
            "t (s)",
            "|r_i - r_cm| / d",
        );
        for p in &c.paths {
            chart.add(
                Series::new(
                    "",
                    t.iter().copied().zip(p.iter().copied()).collect(),
                    colour::GREY,
                    Style::Line(1),
                )
                .alpha(0.35),
            );
        }
        let step = (n / 40).max(1);
        chart.add(Series::new(
            "mean",
            (0..n).step_by(step).map(|i| (t[i], mean[i])).collect(),
            colour::BLACK,
            Style::Markers(3),
        ));
        let _ = writeln!(md, "### {name} (p = {:.2})\n", c.p);
        let _ = writeln!(
            md,
            "| fit to the mean | parameters (95 % CI) | goodness of fit |\n|---|---|---|"
        );
        if let Some(l) = &c.line {
            let f = &l.fit;
            chart.add(Series::new(
                "linear fit",
                ft.iter().map(|&x| (x, f.intercept + f.slope * x)).collect(),
                colour::BLUE,
                Style::Dashed,
            ));
            let _ = writeln!(
                md,
                "| r = r0 + v t | v = {} d/s (LS on the mean); v = {} d/s (t interval of the slopes of {}) | R² = {:.3}, χ²/dof (SEM as σ) = {:.2} |",
                pm(f.slope, t95(f.dof) * f.se_slope),
                pm(c.speed.0, c.speed.1),
                count(c.slopes, "run"),
                f.r2,
                l.chi2
            );
        }
        let distance = format!(
            "mean distance {:.2} d → {:.2} d.",
            fm.first().copied().unwrap_or(f64::NAN),
            fm.last().copied().unwrap_or(f64::NAN)
        );
        match (c.case, &c.law) {
            (Case::Inward, Some(law)) => {
                let f = &law.fit;
                chart.add(Series::new(
                    "r0/sqrt(1 - beta t)",
                    ft.iter().map(|&x| (x, f.at(x))).collect(),
                    colour::RED,
                    Style::Line(2),
                ));
                let _ = writeln!(
                    md,
                    "| r = r0 / sqrt(1 - beta t) | r0 = {} d, beta = {} 1/s (LS); beta = {} 1/s (jackknife over runs) | R² = {:.3}, χ²/dof (SEM as σ) = {:.2} |",
                    pm(f.r0, t95(f.dof) * f.se_r0),
                    pm(f.beta, t95(f.dof) * f.se_beta),
                    pm(law.jackknife.0, law.jackknife.1),
                    law.r2,
                    law.chi2
                );
                let _ = writeln!(
                    md,
                    "| 1/r² = a + b t | b = {} 1/(d² s) | R² = {:.3} |",
                    pm(
                        f.inverse_square.slope,
                        t95(f.inverse_square.dof) * f.inverse_square.se_slope
                    ),
                    f.inverse_square.r2
                );
                let sign = match c.sign {
                    Sign::Negative => "beta < 0 as the inward law needs",
                    Sign::Positive => "beta > 0: not the inward law",
                    Sign::Undecided => "beta's interval contains 0",
                };
                let _ = writeln!(md, "\nInward verdict: {sign}; {distance}");
            }
            (Case::Inward, None) => {
                let _ = writeln!(
                    md,
                    "\nThe r0/sqrt(1 - beta t) fit failed (1/r² line has no positive intercept)."
                );
            }
            (Case::Outward, _) => {
                let sign = match c.sign {
                    Sign::Positive => "outward speed > 0 (significant)",
                    Sign::Negative | Sign::Undecided => "outward speed not significant",
                };
                let _ = writeln!(md, "\nOutward verdict: {sign}; {distance}");
            }
        }
        chart.save(dir, &format!("repro-fig7-{name}"))?;
        let _ = writeln!(md, "\n![{name}](fig7/repro-fig7-{name}.png)\n");
    }
    Ok(md)
}
