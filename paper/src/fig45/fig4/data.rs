//! Fig. 4's numbers beside `fig4.csv`: `fig4_nc.csv` (N_c per amplitude
//! by every criterion) and `fig4_summary.csv` (the E_CM ratios).

use super::Analysis;
use crate::PaperError;
use crate::fig45::{AMPLITUDES, LOCKED, STILL};
use crate::report::{col, write_csv};
use std::path::Path;

/// `N` as a number, NaN for none in the sweep.
fn n_or_nan(n: Option<usize>) -> f64 {
    n.map_or(f64::NAN, |n| n as f64)
}

/// `fig4_nc.csv` (N_c per amplitude by every criterion) and
/// `fig4_summary.csv` (the E_CM ratios over the sweep, one row).
pub fn write(an: &Analysis, dir: &Path) -> Result<(), PaperError> {
    let still =
        |k: usize, i: usize| n_or_nan(an.cm_still.get(k).and_then(|v| v.get(i).copied().flatten()));
    let rows: Vec<Vec<f64>> = AMPLITUDES
        .iter()
        .enumerate()
        .map(|(i, &a)| {
            vec![
                a,
                n_or_nan(an.locked[i]),
                still(0, i),
                still(1, i),
                n_or_nan(an.bead_still[i]),
            ]
        })
        .collect();
    let from = "smallest swept N from which on (NaN: none in the sweep)";
    write_csv(
        dir,
        "fig4_nc.csv",
        &[
            col("A", "cm", "drive amplitude"),
            col(
                "nc_lock",
                "1",
                format!("{from} theta's resultant length >= {LOCKED}"),
            ),
            col(
                "nc_cm_still_lo",
                "1",
                format!("{from} the CM's radial RMS < {} A w", STILL[0]),
            ),
            col(
                "nc_cm_still_hi",
                "1",
                format!("{from} the CM's radial RMS < {} A w", STILL[1]),
            ),
            col(
                "nc_bead_still",
                "1",
                format!("{from} <|v_r'|> < {} A w", STILL[0]),
            ),
        ],
        &rows,
    )?;
    let ((lo, hi), (rlo, rhi), (llo, lhi)) = (an.disk_ratio, an.ring_ratio, an.locked_ring_ratio);
    let ratio = "E_CM / (1/2 N m (R - rho)^2 w^2)";
    let ring = "E_CM / (1/2 N m r_cm^2 w^2)";
    write_csv(
        dir,
        "fig4_summary.csv",
        &[
            col("points", "1", "points of the sweep"),
            col("disk_ratio_min", "1", format!("smallest {ratio}")),
            col("disk_ratio_max", "1", format!("largest {ratio}")),
            col("ring_ratio_min", "1", format!("smallest {ring}")),
            col("ring_ratio_max", "1", format!("largest {ring}")),
            col(
                "locked_ring_ratio_min",
                "1",
                format!("smallest {ring} at the phase-locked points"),
            ),
            col(
                "locked_ring_ratio_max",
                "1",
                format!("largest {ring} at the phase-locked points"),
            ),
            col("inside", "1", "points with r_cm < R - rho"),
            col(
                "above",
                "1",
                "points with E_CM above the disk's beyond their interval",
            ),
            col(
                "below",
                "1",
                "points with E_CM below the disk's beyond their interval",
            ),
            col("rel_min", "1", "smallest <|v_r'|> / (A w) of the sweep"),
        ],
        &[vec![
            an.rows.len() as f64,
            lo,
            hi,
            rlo,
            rhi,
            llo,
            lhi,
            an.inside as f64,
            an.above as f64,
            an.below as f64,
            an.rel_min,
        ]],
    )
}
