//! The sweep's default plots: each observable's point means (with their
//! 95 % intervals) against the first axis, one line per value of the
//! second; with more axes, one chart per combination of the others. Drawn
//! with the reproduction's charts ([`crate::chart`]).

use super::runs::Definition;
use super::tables::Point;
use crate::chart::{Chart, PALETTE, Series, Style, colour};
use std::path::Path;

/// Line colours, in order (then repeated).
const COLOURS: [(u8, u8, u8); 6] = [
    PALETTE[0],
    PALETTE[1],
    PALETTE[2],
    colour::RED,
    colour::GREY,
    colour::BLACK,
];

/// Writes `dir/NAME[_KEY=VALUE...].svg` (and `.png` where the system has a
/// font) per observable; returns the file stems, or why there are none.
pub fn draw(
    def: &Definition,
    points: &[Point],
    names: &[String],
    dir: &Path,
) -> Result<Result<Vec<String>, String>, String> {
    let axes = &def.grid.axes;
    let Some(first) = axes.first() else {
        return Ok(Err("no axis to plot against".into()));
    };
    let Some(xs) = first.numbers() else {
        return Ok(Err(format!(
            "the first axis, {}, is not numeric",
            first.key
        )));
    };
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    // Points grouped by the values of the axes after the second.
    let rest = |p: &Point| p.indices.get(2..).unwrap_or(&[]).to_vec();
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for p in points {
        if !groups.contains(&rest(p)) {
            groups.push(rest(p));
        }
    }
    let mut stems = Vec::new();
    for (o, name) in names.iter().enumerate() {
        for g in &groups {
            let fixed: Vec<String> = g
                .iter()
                .zip(axes.iter().skip(2))
                .map(|(&i, a)| format!("{}={}", a.key, a.label(i)))
                .collect();
            let mut title = format!("{name} against {}", first.key);
            if !fixed.is_empty() {
                title += &format!(" ({})", fixed.join(", "));
            }
            title += &format!(", mean of {} seeds", def.seeds);
            let mut chart = Chart::new(&title, &first.key, &format!("{name} ({})", unit(name)));
            let lines = axes.get(1).map_or(1, |a| a.values.len());
            for line in 0..lines {
                let mine: Vec<&Point> = points
                    .iter()
                    .filter(|p| rest(p) == *g && p.indices.get(1).copied().unwrap_or(0) == line)
                    .collect();
                let pts: Vec<(f64, f64)> =
                    mine.iter().map(|p| (xs[p.indices[0]], p.mean[o])).collect();
                let errs: Vec<f64> = mine.iter().map(|p| p.half_width[o]).collect();
                let colour = COLOURS[line % COLOURS.len()];
                let label = axes
                    .get(1)
                    .map_or(String::new(), |a| format!("{}={}", a.key, a.label(line)));
                chart.add(Series::new(&label, pts.clone(), colour, Style::Line(2)));
                chart.add(Series::new("", pts, colour, Style::Markers(3)).with_errors(errs));
            }
            let stem = std::iter::once(name.clone())
                .chain(fixed.iter().map(|f| sanitize(f)))
                .collect::<Vec<_>>()
                .join("_");
            chart.save(dir, &stem).map_err(|e| e.to_string())?;
            stems.push(stem);
        }
    }
    Ok(Ok(stems))
}

/// The unit of an observable, in the scenario's units.
fn unit(name: &str) -> &'static str {
    match name {
        "theta_deg" => "degrees",
        "theta_resultant" => "1",
        "w_s" => "rad/time",
        "e_cm" | "kinetic_energy" => "energy",
        "v_r" => "length/time",
        n if n.starts_with("drift_") => "length/time",
        _ => "length",
    }
}

/// A file-name-safe form of `KEY=VALUE`.
fn sanitize(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "=.-_".contains(c) {
                c
            } else {
                '-'
            }
        })
        .collect()
}
