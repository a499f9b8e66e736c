//! Fig. 5's numbers beside `fig5.csv`: `fig5_theta.csv` (the lag's
//! ranges per amplitude), `fig5_fits.csv` (`c1`, `c2`), `fig5_crossings.csv`
//! (where `w_s` changes sign) and `fig5_summary.csv` (theta against Eq. (4)).

use super::{Agreement, Analysis, Downward, FAR_N};
use crate::PaperError;
use crate::fig45::crossing::Direction;
use crate::report::{col, write_csv};
use std::path::Path;

/// Writes the four tables into `dir`.
pub fn write(an: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let span = |r: Option<((f64, f64), (usize, usize))>| match r {
        Some(((lo, hi), (n0, n1))) => [lo, hi, n0 as f64, n1 as f64],
        None => [f64::NAN; 4],
    };
    let rows: Vec<Vec<f64>> = an
        .theta
        .spans
        .iter()
        .map(|s| {
            let mut v = vec![s.a];
            v.extend(span(s.measured));
            v.extend(span(s.eq4));
            v
        })
        .collect();
    write_csv(
        dir,
        "fig5_theta.csv",
        &[
            col("A", "cm", "drive amplitude"),
            col(
                "theta_min_deg",
                "deg",
                "smallest measured theta, phase-locked N",
            ),
            col(
                "theta_max_deg",
                "deg",
                "largest measured theta, phase-locked N",
            ),
            col("N_first", "1", "first phase-locked N"),
            col("N_last", "1", "last phase-locked N"),
            col("eq4_min_deg", "deg", "smallest Eq. (4) theta there"),
            col("eq4_max_deg", "deg", "largest Eq. (4) theta there"),
            col(
                "eq4_N_first",
                "1",
                "first of those N where Eq. (4) has a solution",
            ),
            col(
                "eq4_N_last",
                "1",
                "last of those N where Eq. (4) has a solution",
            ),
        ],
        &rows,
    )?;
    let f = &an.fits;
    let rows: Vec<Vec<f64>> = [&f.own, &f.own_measured, &f.own_far]
        .iter()
        .enumerate()
        .map(|(i, fit)| match fit {
            Some(x) => vec![
                i as f64,
                x.params[0],
                x.se[0],
                x.params[1],
                x.se[1],
                (x.chi2 / (x.dof + 2.0)).sqrt(),
            ],
            None => vec![i as f64, f64::NAN, f64::NAN, f64::NAN, f64::NAN, f64::NAN],
        })
        .collect();
    write_csv(
        dir,
        "fig5_fits.csv",
        &[
            col(
                "fit",
                "1",
                format!(
                    "0: theta from Eq. (4), 1: the measured theta, 2: theta from Eq. (4), N >= {FAR_N} only"
                ),
            ),
            col("c1", "1", "c1 of Eq. (5), least squares over w_s"),
            col(
                "c1_se",
                "1",
                "standard error of c1 (scaled by the residual variance)",
            ),
            col("c2", "1", "c2 of Eq. (5)"),
            col("c2_se", "1", "standard error of c2"),
            col("rms_residual", "1/s", "RMS residual of w_s"),
        ],
        &rows,
    )?;
    let rows: Vec<Vec<f64>> = an
        .crossings
        .iter()
        .map(|x| {
            let down = x.model.iter().find(|c| c.direction == Direction::Down);
            let (m, hw) = x
                .measured
                .as_ref()
                .map_or((f64::NAN, f64::NAN), |m| (m.n, m.half_width));
            let verdict = match x.verdict {
                Downward::Agrees { .. } => 1.0,
                Downward::Disagrees { .. } => -1.0,
                Downward::Undecided => 0.0,
                Downward::Nothing => f64::NAN,
            };
            vec![
                x.a,
                x.threshold.unwrap_or(f64::NAN),
                down.map_or(f64::NAN, |c| c.n),
                m,
                hw,
                m - down.map_or(f64::NAN, |c| c.n),
                verdict,
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig5_crossings.csv",
        &[
            col("A", "cm", "drive amplitude"),
            col(
                "eq4_threshold_N",
                "1",
                "smallest N where Eq. (4) has a solution",
            ),
            col(
                "model_down_N",
                "1",
                "the model's downward zero of w_s (paper's c, to 0.1)",
            ),
            col("measured_down_N", "1", "the measured downward zero of w_s"),
            col("measured_ci95", "1", "its 95 % half-width (delta method)"),
            col("measured_minus_model", "1", "measured - model, downward"),
            col(
                "verdict",
                "1",
                "1 agrees, -1 disagrees, 0 undecided, NaN nothing to compare",
            ),
        ],
        &rows,
    )?;
    let t = &an.theta;
    write_csv(
        dir,
        "fig5_summary.csv",
        &[
            col(
                "flat_deg",
                "deg",
                "largest change of the measured theta over one amplitude",
            ),
            col(
                "steep_deg",
                "deg",
                "smallest fall of Eq. (4) over one amplitude",
            ),
            col(
                "off",
                "1",
                "points differing from Eq. (4) beyond their interval",
            ),
            col("both", "1", "points where both exist"),
            col("worst_deg", "deg", "largest difference from Eq. (4)"),
            col("fitted", "1", "points in the c1, c2 fits"),
            col(
                "at_threshold",
                "1",
                "phase-locked points left out at Eq. (4)'s threshold",
            ),
            col(
                "disagrees",
                "1",
                "1 if theta disagrees with Eq. (4), else 0",
            ),
        ],
        &[vec![
            t.flat,
            t.steep,
            t.off as f64,
            t.both as f64,
            t.worst,
            f.points as f64,
            f.at_threshold as f64,
            f64::from(u8::from(t.verdict == Agreement::Disagrees)),
        ]],
    )
}
