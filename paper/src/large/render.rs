//! The large-intruder claim's files (`large.csv`, the paths and drift
//! charts) and its markdown section, from its [`Analysis`].

use super::{Analysis, Case, windows};
use crate::PaperError;
use crate::Sizes;
use crate::columns;
use crate::report::{col, count, pm, table, write_csv};
use std::fmt::Write as _;
use std::path::Path;
use swirl_host::chart::{Chart, Series, Style, colour};

const COLOURS: [(u8, u8, u8); 5] = [
    colour::BLACK,
    colour::RED,
    colour::ORANGE,
    colour::GREEN,
    colour::BLUE,
];

/// Writes the files into `dir`; returns the section.
pub fn render(a: &Analysis, sizes: &Sizes, dir: &Path) -> Result<String, PaperError> {
    let outs = &a.outcomes;
    let periods = a.periods;
    let e = windows(periods);
    let rows: Vec<Vec<f64>> = outs
        .iter()
        .enumerate()
        .map(|(k, o)| {
            let mut r = vec![
                k as f64,
                o.case.size,
                o.case.p,
                o.case.mass_ratio(),
                o.case.r0,
                o.case.coverage,
                o.case.beads() as f64,
                o.runs as f64,
                o.drift.0,
                o.drift.1,
            ];
            for w in o.by_window {
                r.extend([w.0, w.1]);
            }
            r.extend([o.start.0, o.start.1, o.end.0, o.end.1]);
            r
        })
        .collect();
    write_csv(
        dir,
        "large.csv",
        &[
            col("case", "1", "index of the case"),
            col("D_over_d", "1", "intruder diameter over bead diameter"),
            col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
            col("M_over_m", "1", "intruder mass over bead mass"),
            col(
                "r0_cm",
                "cm",
                "intruder's starting distance from the plate centre",
            ),
            col(
                "coverage",
                "1",
                "area fraction of the plate covered by beads",
            ),
            columns::beads(),
            columns::runs(),
            col(
                "drift_cm_per_period",
                "cm/period",
                "mean radial drift of the intruder relative to the centre of mass",
            ),
            col(
                "drift_ci95",
                "cm/period",
                "95 % interval half-width of the drift",
            ),
            col(
                "window1_drift",
                "cm/period",
                "drift over the first third of the run",
            ),
            col(
                "window1_ci95",
                "cm/period",
                "95 % interval half-width of window1_drift",
            ),
            col(
                "window2_drift",
                "cm/period",
                "drift over the second third of the run",
            ),
            col(
                "window2_ci95",
                "cm/period",
                "95 % interval half-width of window2_drift",
            ),
            col(
                "window3_drift",
                "cm/period",
                "drift over the third third of the run",
            ),
            col(
                "window3_ci95",
                "cm/period",
                "95 % interval half-width of window3_drift",
            ),
            col(
                "start_dist_cm",
                "cm",
                "intruder distance from the centre of mass at the first window edge",
            ),
            col(
                "start_ci95",
                "cm",
                "95 % interval half-width of start_dist_cm",
            ),
            col(
                "end_dist_cm",
                "cm",
                "intruder distance from the centre of mass at the end",
            ),
            col("end_ci95", "cm", "95 % interval half-width of end_dist_cm"),
        ],
        &rows,
    )?;
    let mut paths = Chart::new(
        "Large intruders: mean distance to the CM (controlled runs)",
        "t (s)",
        "mean |r_i - r_cm| (cm)",
    );
    for (k, o) in outs.iter().enumerate() {
        paths.add(Series::new(
            &format!("{}: {}", o.case.name, short(o.case)),
            a.paths[k].clone(),
            COLOURS[k % COLOURS.len()],
            Style::Line(2),
        ));
    }
    paths.save(dir, "repro-large-paths")?;
    let mut drift = Chart::new(
        "Large intruders: drift per third of the run",
        "window centre (drive periods)",
        "drift of |r_i - r_cm| (cm per period)",
    );
    drift.add(Series::new(
        "",
        vec![(0.0, 0.0), (periods, 0.0)],
        colour::GREY,
        Style::Line(1),
    ));
    for (k, o) in outs.iter().enumerate() {
        // Offsets keep the cases' error bars apart.
        let dx = (k as f64 - 2.0) * 0.02 * periods;
        drift.add(
            Series::new(
                o.case.name,
                (0..3)
                    .map(|w| (0.5 * (e[w] + e[w + 1]) + dx, o.by_window[w].0))
                    .collect(),
                COLOURS[k % COLOURS.len()],
                Style::Markers(4),
            )
            .with_errors(o.by_window.iter().map(|w| w.1).collect()),
        );
    }
    drift.save(dir, "repro-large-drift")?;

    let runs = outs.first().map_or(0, |o| o.runs);
    let mut md = String::from("## Fig. 6's large intruders: controlled runs\n\n");
    let _ = writeln!(
        md,
        "Set-up: the Fig. 6 plate (R = 6.9 cm, A = 1.8 cm, f = 1.2 Hz), intruder at angle 180° (opposite the initial drive direction); base case D/d = 2.5, p = 0.5 (M/m = 6), r0 = R/2, 70 % coverage; each other case changes one thing. {} per case, {periods} periods each (Fig. 6: 12). Drift = slope of |r_i - r_cm| per run, in cm per drive period (× 1.2 for cm/s), over periods {:.1}-{:.1} and over each third ({:.1}-{:.1}, {:.1}-{:.1}, {:.1}-{:.1}); mean over runs with its 95 % t interval. {}.\n",
        count(runs, "run"),
        e[0],
        e[3],
        e[0],
        e[1],
        e[1],
        e[2],
        e[2],
        e[3],
        sizes.describe()
    );
    let _ = writeln!(
        md,
        "![mean distance to the CM per case](large/repro-large-paths.png)\n"
    );
    let _ = writeln!(
        md,
        "![drift per window and case](large/repro-large-drift.png)\n"
    );
    let cells: Vec<Vec<String>> = outs
        .iter()
        .map(|o| {
            vec![
                o.case.name.to_owned(),
                o.case.change.to_owned(),
                o.case.beads().to_string(),
                pm(o.drift.0, o.drift.1),
                pm(o.by_window[0].0, o.by_window[0].1),
                pm(o.by_window[1].0, o.by_window[1].1),
                pm(o.by_window[2].0, o.by_window[2].1),
                format!("{} → {}", pm(o.start.0, o.start.1), pm(o.end.0, o.end.1)),
                format!(
                    "{}{}",
                    o.direction().name(),
                    if o.settled() { "" } else { " (not settled)" }
                ),
            ]
        })
        .collect();
    md += &table(
        &[
            "case",
            "change",
            "N",
            "drift (cm/period)",
            "1st third",
            "2nd third",
            "3rd third",
            "distance (cm)",
            "direction",
        ],
        &cells,
    );
    if let Some(base) = outs.first() {
        let flips = &a.reversing;
        let _ = writeln!(
            md,
            "\nBase case: {} over the whole run{}. Changes that give a different direction: {}.",
            base.direction().name(),
            if base.settled() {
                ", the same in every third where decided"
            } else {
                ", not settled"
            },
            if flips.is_empty() {
                "none".to_owned()
            } else {
                flips.join(", ")
            }
        );
    }
    Ok(md)
}

/// A case's legend text.
fn short(c: Case) -> String {
    format!(
        "D/d {}, p {}, r0 {:.2} cm, {:.0} %",
        c.size,
        c.p,
        c.r0,
        100.0 * c.coverage
    )
}
