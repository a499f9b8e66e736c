//! Fig. 1: the 375-bead set-up with the steel intruder (p ≈ 0.12): the
//! intruder's path in the plate frame and relative to the CM (the cyclic
//! spiral), one background bead's path, and the intruder's distance to
//! the CM against time (docs/physics.md §4: `|r_intruder - r_cm|`).

use super::ensemble::{Job, JobResult};
use super::fit::line;
use super::report::{col, pm, t95, write_csv};
use super::{JobKey, Sizes};
use crate::PaperError;
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, circle, colour};

/// Index of the recorded background bead (intruder is 0).
const BEAD: usize = 188;

/// The single run.
pub fn jobs(sizes: &Sizes, seed: u64) -> Vec<Job> {
    vec![Job {
        key: JobKey::Fig1,
        index: 0,
        preset: "fig1".into(),
        sets: Vec::new(),
        seed,
        periods: sizes.periods(2.0, 30.0),
        sample_every: 0.02,
        tracked: vec![0, BEAD],
    }]
}

/// Plots, CSV and the section.
pub fn analyse(results: &[JobResult], sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let r = results.first().ok_or(PaperError::NoRuns("fig1"))?;
    let (t, cx, cy) = (
        r.column_or_empty("t"),
        r.column_or_empty("cm_x"),
        r.column_or_empty("cm_y"),
    );
    let (ix, iy) = (r.column_or_empty("x_0"), r.column_or_empty("y_0"));
    let (bx, by) = (
        r.column_or_empty(&format!("x_{BEAD}")),
        r.column_or_empty(&format!("y_{BEAD}")),
    );
    let dist = r.column_or_empty("dist_0");
    let s = r.job.scenario()?;
    let period = s.period();
    let n = t.len();
    let rows: Vec<Vec<f64>> = (0..n)
        .map(|i| vec![t[i], ix[i], iy[i], cx[i], cy[i], bx[i], by[i], dist[i]])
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
    let mut a = Chart::new("Fig. 1: plate frame (cm)", "x (cm)", "y (cm)");
    a.equal_aspect = true;
    a.add(Series::new(
        "plate rim",
        circle(s.plate_radius),
        colour::GREY,
        Style::Line(1),
    ));
    a.add(
        Series::new(
            "background bead",
            bx.iter().copied().zip(by.iter().copied()).collect(),
            colour::BLUE,
            Style::Line(1),
        )
        .alpha(0.6),
    );
    a.add(Series::new(
        "intruder",
        ix.iter().copied().zip(iy.iter().copied()).collect(),
        colour::RED,
        Style::Line(2),
    ));
    a.save(dir, "repro-fig1-plate")?;
    let mut b = Chart::new(
        "Fig. 1: intruder relative to the CM (cm)",
        "x - x_cm (cm)",
        "y - y_cm (cm)",
    );
    b.equal_aspect = true;
    b.add(Series::new(
        "intruder - CM",
        (0..n).map(|i| (ix[i] - cx[i], iy[i] - cy[i])).collect(),
        colour::RED,
        Style::Line(1),
    ));
    b.save(dir, "repro-fig1-relative")?;
    // Distance after the first period (the cluster forms from the lattice).
    let from = period;
    let (ft, fd): (Vec<f64>, Vec<f64>) = t
        .iter()
        .zip(&dist)
        .filter(|(t, _)| **t >= from)
        .map(|(a, b)| (*a, *b))
        .unzip();
    let fit = line(&ft, &fd, None);
    let mut c = Chart::new(
        "Fig. 1: intruder distance to the CM",
        "t (s)",
        "|r_i - r_cm| (cm)",
    );
    c.add(Series::new(
        "measured",
        t.iter().copied().zip(dist.iter().copied()).collect(),
        colour::RED,
        Style::Line(1),
    ));
    if let Some(f) = &fit {
        c.add(Series::new(
            "linear fit",
            ft.iter().map(|&x| (x, f.intercept + f.slope * x)).collect(),
            colour::BLUE,
            Style::Dashed,
        ));
    }
    c.save(dir, "repro-fig1-distance")?;
    let p = s
        .intruders
        .first()
        .map_or(f64::NAN, |b| b.p(s.bead_radius, s.bead_mass));
    let mut md = String::from("## Fig. 1: intruder trajectory (cyclic spiral)\n\n");
    let _ = writeln!(
        md,
        "Set-up: preset `fig1` (N = {}, R = {} cm, A = {} cm, f = 1.2 Hz, steel intruder D = {} cm, M = {} g, p = {p:.3}), {} periods, seed {}. {}.\n",
        s.n_beads,
        s.plate_radius,
        s.amplitude,
        s.intruders.first().map_or(f64::NAN, |b| b.radius),
        s.intruders.first().map_or(f64::NAN, |b| b.mass),
        r.job.periods,
        r.job.seed,
        sizes.describe()
    );
    let (d0, d1) = (
        fd.first().copied().unwrap_or(f64::NAN),
        dist.last().copied().unwrap_or(f64::NAN),
    );
    let _ = writeln!(
        md,
        "![plate frame](fig1/repro-fig1-plate.png) ![relative to CM](fig1/repro-fig1-relative.png) ![distance](fig1/repro-fig1-distance.png)\n"
    );
    let _ = writeln!(md, "| quantity | measured | paper |\n|---|---|---|");
    let _ = writeln!(
        md,
        "| intruder-CM distance at t = 1 period → end | {d0:.3} → {d1:.3} cm | decreases (inward, p < 1) |"
    );
    if let Some(f) = &fit {
        let _ = writeln!(
            md,
            "| mean radial drift (linear fit, t ≥ 1 period) | {} cm/s (95 % CI, serially correlated residuals: optimistic) | negative |",
            pm(f.slope, t95(f.dof) * f.se_slope)
        );
        let verdict = if f.slope + t95(f.dof) * f.se_slope < 0.0 {
            "inward, as the paper says for p < 1"
        } else {
            "not significantly inward in this run"
        };
        let _ = writeln!(md, "\nVerdict: {verdict}.");
    }
    if let Some(e) = &r.failed {
        let _ = writeln!(md, "\nThe run stopped early: {e}.");
    }
    Ok(md)
}
