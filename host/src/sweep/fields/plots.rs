//! The plots of a sweep's fields: per centre and quantity,
//! `fields/plots/NAME_Q.svg` (and `.png` where the system has a font):
//! the quantity against `r`, one line per grid point, the interval of
//! each ring's mean as a bar (none with fewer than 2 runs). Drawn with the
//! one chart type ([`crate::chart`]).

use super::aggregate::PointProfiles;
use super::{CENTRES, QUANTITIES};
use crate::chart::{Chart, PALETTE, Series, Style, colour};
use crate::fields::write::ring_columns;
use crate::sweep::SweepError;
use crate::sweep::runs::Definition;
use crate::sweep::tables::LEVEL;
use crate::text::count;
use crate::units::{Dim, UnitSystem};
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

/// Writes the plots into `dir`; returns their stems.
pub fn draw(
    def: &Definition,
    points: &[PointProfiles],
    system: UnitSystem,
    dir: &Path,
) -> Result<Vec<String>, SweepError> {
    std::fs::create_dir_all(dir).map_err(|e| SweepError::write(dir, e))?;
    let length = system.unit(Dim::Length);
    let mut stems = Vec::new();
    for (c, (name, about)) in CENTRES.iter().enumerate() {
        let columns = ring_columns(system, about);
        for (j, q) in QUANTITIES.iter().enumerate() {
            let unit = system.unit(columns[j + 1].dim);
            let title = format!(
                "{q} about {about}; bars: {} % t interval over {}",
                LEVEL * 100.0,
                count(def.seeds as f64, "seed")
            );
            let mut chart = Chart::new(&title, &format!("r ({length})"), &format!("{q} ({unit})"));
            for (k, p) in points.iter().enumerate() {
                let colour = COLOURS[k % COLOURS.len()];
                let rings = &p.profiles[c];
                let pts: Vec<(f64, f64)> = rings.iter().map(|r| (r.r, r.q[j].mean)).collect();
                let bars: Vec<(f64, f64)> = rings.iter().map(|r| (r.q[j].lo, r.q[j].hi)).collect();
                let label: Vec<String> = def
                    .grid
                    .axes
                    .iter()
                    .zip(&p.indices)
                    .map(|(a, &i)| format!("{}={}", a.key, a.label(i)))
                    .collect();
                chart.add(Series::new(
                    &label.join(" "),
                    pts.clone(),
                    colour,
                    Style::Line(2),
                ));
                chart.add(Series::new("", pts, colour, Style::Markers(2)).with_bounds(bars));
            }
            let stem = format!("{name}_{q}");
            chart.save(dir, &stem)?;
            stems.push(stem);
        }
    }
    Ok(stems)
}
