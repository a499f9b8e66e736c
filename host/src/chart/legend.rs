//! The legend panel right of a chart's plot: one entry per named series.

use super::Style;
use plotters::prelude::*;

/// Width of the legend panel right of the plot (pixels).
pub(super) const LEGEND_WIDTH: u32 = 250;
/// Height of one legend entry (pixels).
const LEGEND_ROW: i32 = 18;

/// Legend entry `k` in the panel: a sample of the style and the name.
pub(super) fn legend_entry(
    panel: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
    k: usize,
    name: &str,
    style: Style,
    colour: RGBAColor,
) -> Result<(), Box<dyn std::error::Error>> {
    let y = 40 + LEGEND_ROW * k as i32;
    match style {
        Style::Markers(r) => panel.draw(&Circle::new((14, y), r, colour.filled()))?,
        Style::Line(w) => {
            panel.draw(&PathElement::new([(4, y), (26, y)], colour.stroke_width(w)))?
        }
        Style::Dashed => {
            panel.draw(&PathElement::new([(4, y), (11, y)], colour.stroke_width(2)))?;
            panel.draw(&PathElement::new(
                [(16, y), (26, y)],
                colour.stroke_width(2),
            ))?;
        }
    }
    panel.draw(&Text::new(
        name.to_owned(),
        (32, y - 7),
        ("sans-serif", 13).into_font(),
    ))?;
    Ok(())
}
