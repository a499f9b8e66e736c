//! The divergence plot: RMS position difference against time, log scale,
//! one line per kernel scalar, drawn by [`crate::chart`].

use super::horizon::{CLOSE, Divergence, PARTED};
use crate::chart::{Chart, ChartError, Series, Style, colour};
use std::path::Path;

/// Draws the curves into an SVG file at `path`; `title` names the scenario.
pub fn divergence_svg(path: &Path, title: &str, curves: &[Divergence]) -> Result<(), ChartError> {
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
    let mut chart = Chart::new(
        &format!("kernel vs f64 reference, RMS position difference: {title}"),
        "time since common start (ms)",
        "RMS |r_kernel - r_ref| / d",
    )
    .y_limits(y_min, 1e-1)
    .log_y();
    for (level, name, c) in [
        (CLOSE, "1e-9 d (f64 bound)", colour::GREEN),
        (PARTED, "1e-3 d (parted)", colour::ORANGE),
    ] {
        chart.add(Series::new(
            name,
            vec![(0.0, level), (t_max, level)],
            c,
            Style::Dashed,
        ));
    }
    for (c, colour) in curves
        .iter()
        .zip([colour::BLUE, colour::RED, colour::BLACK])
    {
        chart.add(Series::new(c.scalar, points(c), colour, Style::Line(2)));
    }
    let svg = chart.svg((1050, 500))?;
    std::fs::write(path, svg).map_err(|source| ChartError::Write {
        path: path.to_owned(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plot_has_a_curve_per_scalar_on_a_log_axis() {
        let curve = |scalar, growth: f64| Divergence {
            scalar,
            dt: 1e-4,
            curve: (0..50u32)
                .map(|s| (u64::from(s) * 10, 1e-15 * growth.powi(s as i32)))
                .collect(),
            ..Divergence::default()
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("divergence.svg");
        divergence_svg(&path, "test", &[curve("f64", 1.5), curve("f32", 1.2)]).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in [
            "f64",
            "f32",
            "1e-9 d (f64 bound)",
            "1e-3 d (parted)",
            "1e-9",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        let bad = dir.path().join("no/such/dir.svg");
        assert!(matches!(
            divergence_svg(&bad, "test", &[]),
            Err(ChartError::Write { .. })
        ));
    }
}
