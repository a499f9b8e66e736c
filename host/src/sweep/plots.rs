//! The sweep's default plots: each observable's point means with their
//! 95 % intervals (the intervals of [`super::tables::range`]) against the
//! first axis, one line per value of the second, every seed's value drawn
//! faintly behind its mean; with more axes, one chart per combination of
//! the others. Axes carry the scenario's units; the caption says what the
//! error bars are. Drawn with the reproduction's charts
//! ([`crate::chart`]).

use super::SweepError;
use super::runs::Definition;
use super::tables::{LEVEL, Point, observable, range};
use crate::chart::{Chart, PALETTE, Series, Style, colour};
use crate::stats::bounded::{Range, wrap_deg};
use crate::text::count;
use crate::units::UnitSystem;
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

/// Opacity of the single seeds' points behind the means.
const FAINT: f64 = 0.25;

/// The error bar of a point as drawn: `lo` to `hi`, an angle's ends
/// unwrapped around its mean (the whole circle: ±180°).
fn bar(r: Range, mean: f64, lo: f64, hi: f64) -> (f64, f64) {
    if r != Range::AngleDeg || lo.is_nan() {
        return (lo, hi);
    }
    if lo == hi {
        return (mean - 180.0, mean + 180.0);
    }
    (
        mean - wrap_deg(mean - lo).abs(),
        mean + wrap_deg(hi - mean).abs(),
    )
}

/// Why a sweep has no plots (a note, not an error of the sweep).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NoPlots {
    /// The grid has no axis.
    #[error("no axis to plot against")]
    NoAxis,
    /// The first axis's values are not all numbers.
    #[error("the first axis, {0}, is not numeric")]
    NotNumeric(String),
}

/// Writes `dir/NAME[_KEY=VALUE...].svg` (and `.png` where the system has a
/// font) per observable; returns the file stems, or why there are none.
pub fn draw(
    def: &Definition,
    points: &[Point],
    names: &[String],
    system: UnitSystem,
    dir: &Path,
) -> Result<Result<Vec<String>, NoPlots>, SweepError> {
    let axes = &def.grid.axes;
    let Some(first) = axes.first() else {
        return Ok(Err(NoPlots::NoAxis));
    };
    let Some(xs) = first.numbers() else {
        return Ok(Err(NoPlots::NotNumeric(first.key.clone())));
    };
    std::fs::create_dir_all(dir).map_err(|e| SweepError::write(dir, e))?;
    // Points grouped by the values of the axes after the second.
    let rest = |p: &Point| p.indices.get(2..).unwrap_or(&[]).to_vec();
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for p in points {
        if !groups.contains(&rest(p)) {
            groups.push(rest(p));
        }
    }
    let x_label = axis_label(&first.key, system);
    let mut stems = Vec::new();
    for (o, name) in names.iter().enumerate() {
        let r = range(name);
        let unit = system.unit(observable(name).0);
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
            title += &format!(
                "; bars: {} % {} over {}, faint: each seed",
                LEVEL * 100.0,
                if r == Range::AngleDeg {
                    "circular t interval"
                } else {
                    "t interval"
                },
                count(def.seeds as f64, "seed")
            );
            let mut chart = Chart::new(&title, &x_label, &format!("{name} ({unit})"));
            let lines = axes.get(1).map_or(1, |a| a.values.len());
            for line in 0..lines {
                let mine: Vec<&Point> = points
                    .iter()
                    .filter(|p| rest(p) == *g && p.indices.get(1).copied().unwrap_or(0) == line)
                    .collect();
                let colour = COLOURS[line % COLOURS.len()];
                let seeds: Vec<(f64, f64)> = mine
                    .iter()
                    .flat_map(|p| {
                        let x = xs[p.indices[0]];
                        let m = p.mean[o];
                        p.values[o].iter().map(move |&v| {
                            // An angle drawn on the mean's side of the cut.
                            let v = if r == Range::AngleDeg {
                                m + wrap_deg(v - m)
                            } else {
                                v
                            };
                            (x, v)
                        })
                    })
                    .collect();
                chart.add(Series::new("", seeds, colour, Style::Markers(2)).alpha(FAINT));
                let pts: Vec<(f64, f64)> =
                    mine.iter().map(|p| (xs[p.indices[0]], p.mean[o])).collect();
                let bars: Vec<(f64, f64)> = mine
                    .iter()
                    .map(|p| bar(r, p.mean[o], p.lo[o], p.hi[o]))
                    .collect();
                let label = axes
                    .get(1)
                    .map_or(String::new(), |a| format!("{}={}", a.key, a.label(line)));
                chart.add(Series::new(&label, pts.clone(), colour, Style::Line(2)));
                chart.add(Series::new("", pts, colour, Style::Markers(3)).with_bounds(bars));
            }
            let stem = std::iter::once(name.clone())
                .chain(fixed.iter().map(|f| sanitize(f)))
                .collect::<Vec<_>>()
                .join("_");
            chart.save(dir, &stem)?;
            stems.push(stem);
        }
    }
    Ok(Ok(stems))
}

/// The x-axis label of a swept key: the key and its unit, when the key is
/// a scenario key with one.
fn axis_label(key: &str, system: UnitSystem) -> String {
    use crate::units::Dim;
    let leaf = key.rsplit('.').next().unwrap_or(key);
    let dim = match leaf {
        "d" | "R" | "A" | "D" | "r0" => Some(Dim::Length),
        "m" | "M" => Some(Dim::Mass),
        "dt" | "average_from" => Some(Dim::Time),
        "w" => Some(Dim::AngularVelocity),
        "angle_deg" => Some(Dim::Degrees),
        _ => None,
    };
    let unit = match leaf {
        "f" => Some("Hz"),
        "mu_k" | "mu_b" => Some("1/s"),
        "periods" | "sample_every" => Some("drive periods"),
        "k" => Some(["N/m", "dyn/cm"][usize::from(system == UnitSystem::Cgs)]),
        _ => dim.map(|d| system.unit(d)),
    };
    match unit {
        Some(u) => format!("{key} ({u})"),
        None => format!("{key} (1)"),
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
