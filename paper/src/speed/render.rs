//! The speed claim's files (`speed.csv`, `speed_trends.csv`, the speed and
//! beta charts) and its markdown section, from its [`Analysis`].

use super::{Analysis, D, mass_ratio};
use crate::PaperError;
use crate::Sizes;
use crate::claims::Verdict;
use crate::columns;
use crate::report::{col, count, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};

/// `speed_trends.csv`: the straight-line trends against p, one row (NaN
/// where fewer than 3 p values).
fn write_trends(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let mut row = Vec::new();
    for t in [a.speed_trends[0], a.speed_trends[1], a.beta_trend] {
        let (s, h) = t.map_or((f64::NAN, f64::NAN), |t| (t.slope, t.half));
        row.extend([s, h]);
    }
    let line = "slope against p of the weighted straight line through";
    write_csv(
        dir,
        "speed_trends.csv",
        &[
            col(
                "inward_speed_slope",
                "cm/period",
                format!("{line} the speeds at p < 1, per unit p"),
            ),
            col(
                "inward_speed_slope_ci95",
                "cm/period",
                "its 95 % half-width",
            ),
            col(
                "outward_speed_slope",
                "cm/period",
                format!("{line} the speeds at p > 1, per unit p"),
            ),
            col(
                "outward_speed_slope_ci95",
                "cm/period",
                "its 95 % half-width",
            ),
            col(
                "beta_slope",
                "1/period",
                format!("{line} beta at p < 1, per unit p"),
            ),
            col("beta_slope_ci95", "1/period", "its 95 % half-width"),
        ],
        &[row],
    )
}

/// Speeds and betas per p, the plots, the section.
/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    write_trends(a, dir)?;
    let pts = &a.points;
    let nan = f64::NAN;
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .map(|q| {
            let b = q.beta.unwrap_or((nan, nan, nan, nan));
            vec![
                q.p,
                mass_ratio(q.p),
                q.runs as f64,
                q.r0,
                q.speed.0,
                q.speed.1,
                q.speed.0 / D,
                q.end,
                q.line_r2,
                b.0,
                b.1,
                b.2,
                b.3,
            ]
        })
        .collect();
    write_csv(
        dir,
        "speed.csv",
        &[
            col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
            col("M_over_m", "1", "intruder mass over bead mass"),
            columns::runs(),
            col(
                "r0_cm",
                "cm",
                "intruder's starting distance from the centre of mass",
            ),
            col(
                "speed_cm_per_period",
                "cm/period",
                "mean migration speed of the intruder",
            ),
            col(
                "speed_ci95",
                "cm/period",
                "95 % interval half-width of the speed",
            ),
            col(
                "speed_d_per_period",
                "d/period",
                "the speed in bead diameters d per period",
            ),
            col(
                "end_mean_d",
                "d",
                "mean final distance from the centre of mass, in bead diameters",
            ),
            col(
                "line_r2",
                "1",
                "R^2 of the straight-line fit to the mean path",
            ),
            col(
                "beta_ls_per_period",
                "1/period",
                "beta of the inward law r0 / sqrt(1 - beta t), least squares",
            ),
            col(
                "beta_jackknife_per_period",
                "1/period",
                "jackknife mean of beta over runs",
            ),
            col(
                "beta_ci95",
                "1/period",
                "95 % interval half-width of beta (jackknife)",
            ),
            col("inverse_sqrt_r2", "1", "R^2 of the inward law"),
        ],
        &rows,
    )?;
    let pmax = pts.iter().map(|q| q.p).fold(1.0, f64::max);
    let (lo, hi) = pts.iter().fold((0.0f64, 0.0f64), |(a, b), q| {
        (a.min(q.speed.0 - q.speed.1), b.max(q.speed.0 + q.speed.1))
    });
    let mut c = Chart::new(
        "Migration speed against p (D = 2 d, Figs. 7/8 set-up)",
        "p = (1 + D/d) / (1 + M/m)",
        "d|r_i - r_cm|/dt (cm per drive period)",
    );
    c.p_guides(pmax + 0.1, (lo, hi));
    c.add(
        Series::new(
            "mean over runs, 95 % CI",
            pts.iter().map(|q| (q.p, q.speed.0)).collect(),
            colour::BLUE,
            Style::Markers(4),
        )
        .with_errors(pts.iter().map(|q| q.speed.1).collect()),
    );
    c.save(dir, "repro-speed")?;
    let inward = &a.inward;
    let mut cb = Chart::new(
        "Inward law r0 / sqrt(1 - beta t): beta against p",
        "p = (1 + D/d) / (1 + M/m)",
        "beta (1 per drive period)",
    );
    if let (Some(a), Some(b)) = (inward.first(), inward.last()) {
        cb.add(Series::new(
            "",
            vec![(a.0 - 0.05, 0.0), (b.0 + 0.05, 0.0)],
            colour::GREY,
            Style::Line(1),
        ));
    }
    cb.add(
        Series::new(
            "jackknife over runs, 95 % CI",
            inward.iter().map(|b| (b.0, b.1)).collect(),
            colour::RED,
            Style::Markers(4),
        )
        .with_errors(inward.iter().map(|b| b.2).collect()),
    );
    cb.save(dir, "repro-speed-beta")?;

    let runs = pts.first().map_or(0, |q| q.runs);
    let periods = a.periods;
    let mut md = String::from("## Migration speed against p\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `fig7` (N = 185, R = 17 d, A = 1 cm, T = 1 s, eps = 0.96; d = 0.3 cm, m = 0.39 g assumed as in Figs. 7/8), intruder D = 2 d with M/m = 3/p - 1; p < 1 started at the border (r0 = R - D - 0.1 d), p > 1 near the centre (r0 = d), as in the paper's Fig. 7. {} per p, {periods} periods each. Speed = slope of |r_i - r_cm| over t ≥ 1 period, per run, in cm per drive period (= cm/s here); mean over runs with its 95 % t interval. beta: the paper's inward law r0/sqrt(1 - beta t) fitted to the mean path (in d) over t ≥ 1 period, jackknife interval over runs; beta < 0 is inward. {}.\n",
        count(runs, "run"),
        sizes.describe()
    );
    let _ = writeln!(md, "![migration speed against p](speed/repro-speed.png)\n");
    let _ = writeln!(md, "![beta against p](speed/repro-speed-beta.png)\n");
    let cells: Vec<Vec<String>> = pts
        .iter()
        .zip(&a.directions)
        .map(|(q, v)| {
            vec![
                format!("{}", q.p),
                format!("{:.3}", mass_ratio(q.p)),
                q.runs.to_string(),
                pm(q.speed.0, q.speed.1),
                v.word().to_owned(),
                format!("{:.2}", q.end),
                format!("{:.3}", q.line_r2),
                q.beta.map_or("-".into(), |b| pm(b.1, b.2)),
                q.beta.map_or("-".into(), |b| format!("{:.3}", b.3)),
            ]
        })
        .collect();
    md += &table(
        &[
            "p",
            "M/m",
            "runs",
            "speed (cm/period)",
            "sign vs paper",
            "end (d)",
            "line R²",
            "beta (1/period)",
            "law R²",
        ],
        &cells,
    );
    let agree = a
        .directions
        .iter()
        .filter(|v| **v == Verdict::Agrees)
        .count();
    let _ = writeln!(
        md,
        "\nDirection: {agree} of {} p values drift as sign(p - 1) says, beyond their intervals.",
        pts.len()
    );
    for (name, trend) in ["p < 1", "p > 1"].into_iter().zip(a.speed_trends) {
        match trend {
            Some(t) => {
                let _ = writeln!(
                    md,
                    "- Speed, {name}: slope against p {} cm per period per unit p (weighted line, 95 %): {}.",
                    pm(t.slope, t.half),
                    t.verdict().word()
                );
            }
            None => {
                let _ = writeln!(md, "- Speed, {name}: fewer than 3 p values, no trend.");
            }
        }
    }
    match a.beta_trend {
        Some(t) => {
            let _ = writeln!(
                md,
                "- beta, p < 1: slope against p {} 1/period per unit p: {}.",
                pm(t.slope, t.half),
                t.verdict().word()
            );
        }
        None => {
            let _ = writeln!(md, "- beta, p < 1: fewer than 3 p values, no trend.");
        }
    }
    let _ = writeln!(
        md,
        "\nThe paper gives no speed or beta values: it says the outward speed is \"a constant depending on the value of p only\" and beta \"a constant depending on p\" (Figs. 7/8 show one p on each side)."
    );
    Ok(md)
}
