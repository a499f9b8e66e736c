//! Fig. 1's files (`fig1.csv`, `fig1_summary.csv`, three charts) and its markdown, from its
//! [`Analysis`].

use super::{Analysis, Drift};
use crate::PaperError;
use crate::Sizes;
use crate::report::{col, pm, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, circle, colour};

/// `fig1_summary.csv`: the numbers the section quotes, one row (NaN
/// where the fit failed).
fn write_summary(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let (slope, inward) = match (&a.fit, a.drift) {
        (Some(f), Some(d)) => (f.slope, f64::from(u8::from(d == Drift::Inward))),
        _ => (f64::NAN, f64::NAN),
    };
    write_csv(
        dir,
        "fig1_summary.csv",
        &[
            col("p", "1", "the intruder's p = (1 + D/d) / (1 + M/m)"),
            col(
                "distance_start_cm",
                "cm",
                "intruder-CM distance at the start of the fit window (one period)",
            ),
            col("distance_end_cm", "cm", "intruder-CM distance at the end"),
            col(
                "drift_cm_per_s",
                "cm/s",
                "slope of the intruder-CM distance from one period on",
            ),
            col(
                "drift_ci95",
                "cm/s",
                "95 % half-width of the slope (least squares, optimistic)",
            ),
            col(
                "inward",
                "1",
                "1 if the whole interval is below zero, else 0",
            ),
        ],
        &[vec![
            a.setup.p,
            a.distance.0,
            a.distance.1,
            slope,
            a.slope_ci,
            inward,
        ]],
    )
}

/// Writes `fig1.csv`, `fig1_summary.csv` and the charts into `dir`;
/// returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let (s, p) = (&a.setup, &a.paths);
    let rows: Vec<Vec<f64>> = (0..p.t.len())
        .map(|i| {
            vec![
                p.t[i],
                p.intruder[i].0,
                p.intruder[i].1,
                p.cm[i].0,
                p.cm[i].1,
                p.bead[i].0,
                p.bead[i].1,
                p.distance[i],
            ]
        })
        .collect();
    write_csv(
        dir,
        "fig1.csv",
        &[
            col("t", "s", "simulated time"),
            col("intruder_x", "cm", "intruder x, plate frame"),
            col("intruder_y", "cm", "intruder y, plate frame"),
            col("cm_x", "cm", "background centre of mass x, plate frame"),
            col("cm_y", "cm", "background centre of mass y, plate frame"),
            col("bead_x", "cm", "tracked background bead x, plate frame"),
            col("bead_y", "cm", "tracked background bead y, plate frame"),
            col(
                "intruder_cm_distance",
                "cm",
                "distance of the intruder from the background centre of mass",
            ),
        ],
        &rows,
    )?;
    write_summary(a, dir)?;
    let mut plate = Chart::new("Fig. 1: plate frame (cm)", "x (cm)", "y (cm)");
    plate.equal_aspect = true;
    plate.add(Series::new(
        "plate rim",
        circle(s.plate_radius),
        colour::GREY,
        Style::Line(1),
    ));
    plate.add(
        Series::new(
            "background bead",
            p.bead.clone(),
            colour::BLUE,
            Style::Line(1),
        )
        .alpha(0.6),
    );
    plate.add(Series::new(
        "intruder",
        p.intruder.clone(),
        colour::RED,
        Style::Line(2),
    ));
    plate.save(dir, "repro-fig1-plate")?;
    let mut relative = Chart::new(
        "Fig. 1: intruder relative to the CM (cm)",
        "x - x_cm (cm)",
        "y - y_cm (cm)",
    );
    relative.equal_aspect = true;
    relative.add(Series::new(
        "intruder - CM",
        p.intruder
            .iter()
            .zip(&p.cm)
            .map(|(i, c)| (i.0 - c.0, i.1 - c.1))
            .collect(),
        colour::RED,
        Style::Line(1),
    ));
    relative.save(dir, "repro-fig1-relative")?;
    let mut distance = Chart::new(
        "Fig. 1: intruder distance to the CM",
        "t (s)",
        "|r_i - r_cm| (cm)",
    );
    distance.add(Series::new(
        "measured",
        p.t.iter()
            .copied()
            .zip(p.distance.iter().copied())
            .collect(),
        colour::RED,
        Style::Line(1),
    ));
    if let Some(f) = &a.fit {
        distance.add(Series::new(
            "linear fit",
            a.fit_t
                .iter()
                .map(|&x| (x, f.intercept + f.slope * x))
                .collect(),
            colour::BLUE,
            Style::Dashed,
        ));
    }
    distance.save(dir, "repro-fig1-distance")?;
    let mut md = String::from("## Fig. 1: intruder trajectory (cyclic spiral)\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `fig1` (N = {}, R = {} cm, A = {} cm, f = 1.2 Hz, steel intruder D = {} cm, M = {} g, p = {:.3}), {} periods, seed {}. {}.\n",
        s.n_beads,
        s.plate_radius,
        s.amplitude,
        s.intruder_radius,
        s.intruder_mass,
        s.p,
        s.periods,
        s.seed,
        sizes.describe()
    );
    let (d0, d1) = a.distance;
    let _ = writeln!(
        md,
        "![plate frame](fig1/repro-fig1-plate.png) ![relative to CM](fig1/repro-fig1-relative.png) ![distance](fig1/repro-fig1-distance.png)\n"
    );
    let _ = writeln!(md, "| quantity | measured | paper |\n|---|---|---|");
    let _ = writeln!(
        md,
        "| intruder-CM distance at t = 1 period → end | {d0:.3} → {d1:.3} cm | decreases (inward, p < 1) |"
    );
    if let (Some(f), Some(drift)) = (&a.fit, a.drift) {
        let _ = writeln!(
            md,
            "| mean radial drift (linear fit, t ≥ 1 period) | {} cm/s (95 % CI, serially correlated residuals: optimistic) | negative |",
            pm(f.slope, a.slope_ci)
        );
        let verdict = match drift {
            Drift::Inward => "inward, as the paper says for p < 1",
            Drift::NotSignificant => "not significantly inward in this run",
        };
        let _ = writeln!(md, "\nVerdict: {verdict}.");
    }
    if let Some(e) = &a.failed {
        let _ = writeln!(md, "\nThe run stopped early: {e}.");
    }
    Ok(md)
}
