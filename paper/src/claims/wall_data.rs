//! The wall claim's numbers beside `wall.csv`: `wall_delta.csv` (the
//! drift's change when the wall friction is switched off, per intruder)
//! and `wall_rim.csv` (each ensemble's arrival at the rim).

use super::wall::{Analysis, FRICTION};
use crate::PaperError;
use crate::columns;
use crate::report::{LEVEL, col, write_csv};
use std::path::Path;
use swirl_host::stats::welch;

/// Writes both tables into `dir`.
pub fn write(a: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let rows: Vec<Vec<f64>> = a
        .measured
        .iter()
        .map(|m| {
            let d = welch(&m.drifts[1], &m.drifts[0], LEVEL);
            vec![
                m.intruder.p(),
                d.diff,
                d.half_width,
                f64::from(u8::from(!d.consistent())),
            ]
        })
        .collect();
    write_csv(
        dir,
        "wall_delta.csv",
        &[
            col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
            col(
                "delta_drift",
                "cm/s",
                "drift without wall friction - drift with the default",
            ),
            col(
                "delta_ci95",
                "cm/s",
                "Welch's 95 % half-width of delta_drift",
            ),
            col("differs", "1", "1 if the interval excludes 0, else 0"),
        ],
        &rows,
    )?;
    let mut rows = Vec::new();
    for m in &a.measured {
        for (k, (_, on)) in FRICTION.iter().enumerate() {
            let s = &m.rim[k];
            let mut r = vec![
                m.intruder.p(),
                f64::from(u8::from(!on)),
                s.runs as f64,
                s.reached as f64,
            ];
            for (v, h) in [s.periods_to_rim, s.start, s.peak, s.last, s.slide_back] {
                r.extend([v, h]);
            }
            rows.push(r);
        }
    }
    let ci = |of: &str, unit: &'static str| {
        col(
            format!("{of}_ci95"),
            unit,
            format!("95 % t half-width of {of}"),
        )
    };
    write_csv(
        dir,
        "wall_rim.csv",
        &[
            col("p", "1", "p = (1 + D/d) / (1 + M/m)"),
            col("friction_off", "1", "1 if wall friction is off, 0 if on"),
            columns::runs(),
            col("reached", "1", "runs reaching the rim distance R - D - 2 d"),
            col(
                "periods_to_rim",
                "1",
                "drive periods to the rim, over the runs that reach it",
            ),
            ci("periods_to_rim", "1"),
            col("start_cm", "cm", "intruder-CM distance at the start"),
            ci("start_cm", "cm"),
            col("peak_cm", "cm", "largest intruder-CM distance"),
            ci("peak_cm", "cm"),
            col("last_cm", "cm", "intruder-CM distance over the last period"),
            ci("last_cm", "cm"),
            col("slide_back_cm", "cm", "peak_cm - last_cm"),
            ci("slide_back_cm", "cm"),
        ],
        &rows,
    )
}
