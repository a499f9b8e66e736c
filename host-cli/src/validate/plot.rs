//! The divergence plot: RMS position difference against time, log scale,
//! one line per kernel scalar (SVG via plotters).

use super::horizon::{CLOSE, Divergence, PARTED};
use plotters::prelude::*;
use std::path::Path;

/// Draws the curves into an SVG file at `path`; `title` names the scenario.
pub fn divergence_svg(path: &Path, title: &str, curves: &[Divergence]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let points = |c: &Divergence| -> Vec<(f64, f64)> {
        c.curve
            .iter()
            .filter(|(_, r)| *r > 0.0 && r.is_finite())
            .map(|&(s, r)| (s as f64 * c.dt * 1e3, r))
            .collect()
    };
    let t_max = curves
        .iter()
        .flat_map(|c| points(c).last().map(|p| p.0))
        .fold(1e-6, f64::max);
    let y_min = curves
        .iter()
        .flat_map(points)
        .map(|p| p.1)
        .fold(1e-3, f64::min)
        .max(1e-18);
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("kernel vs f64 reference, RMS position difference: {title}"),
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_max, (y_min..1e-1).log_scale())
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc("time since common start (ms)")
        .y_desc("RMS |r_kernel - r_ref| / d")
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .draw()
        .map_err(|e| err(&e))?;
    for (level, name, colour) in [
        (CLOSE, "1e-9 d (f64 bound)", RGBColor(0, 150, 0)),
        (PARTED, "1e-3 d (parted)", RGBColor(200, 120, 0)),
    ] {
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, level), (t_max, level)],
                8,
                5,
                colour.stroke_width(1),
            ))
            .map_err(|e| err(&e))?
            .label(name)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
    }
    for (c, colour) in curves.iter().zip([BLUE, RED, MAGENTA]) {
        chart
            .draw_series(LineSeries::new(points(c), colour.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(c.scalar)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}
