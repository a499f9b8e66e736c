//! A map of one field on the plate grid as a picture: cells coloured on
//! the viridis scale from 0 to the field's largest value, cells without a
//! value white, the plate's rim drawn, a colour bar with its range and
//! unit. Drawn as SVG (plotters) and rasterised with [`crate::chart::png`]
//! (the `png` feature; without it there is no picture).

use plotters::prelude::*;

/// Viridis at 0, 1/4, 1/2, 3/4, 1 (matplotlib's values).
const VIRIDIS: [(f64, f64, f64); 5] = [
    (68.0, 1.0, 84.0),
    (59.0, 82.0, 139.0),
    (33.0, 145.0, 140.0),
    (94.0, 201.0, 98.0),
    (253.0, 231.0, 37.0),
];

/// The viridis colour of `t` in [0, 1] (clamped), linearly between stops.
pub(crate) fn viridis(t: f64) -> RGBColor {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * 4.0;
    let k = (x.floor() as usize).min(3);
    let f = x - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// plotters could not draw a map (its message).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub(crate) struct DrawError(pub String);

/// One map to draw.
pub(crate) struct Map<'a> {
    /// Caption.
    pub(crate) title: &'a str,
    /// The colour bar's label (quantity and unit).
    pub(crate) label: &'a str,
    /// Values cell by cell, `x` fastest, `cells`² of them.
    pub(crate) values: &'a [f64],
    /// Cells per side.
    pub(crate) cells: usize,
    /// Half the side of the square they cover (length).
    pub(crate) reach: f64,
    /// The plate's radius, drawn as a circle.
    pub(crate) plate_radius: f64,
    /// The axes' label (`x (cm)`).
    pub(crate) axis: &'a str,
}

impl Map<'_> {
    /// The map as SVG text.
    pub(crate) fn svg(&self) -> Result<String, DrawError> {
        let mut text = String::new();
        self.draw(&mut text).map_err(|e| DrawError(e.to_string()))?;
        Ok(text)
    }

    /// The map as PNG bytes; `None` without the `png` feature or fonts.
    pub(crate) fn png(&self) -> Result<Option<Vec<u8>>, DrawError> {
        Ok(crate::chart::png(&self.svg()?))
    }

    fn draw(&self, text: &mut String) -> Result<(), Box<dyn std::error::Error + '_>> {
        let top = self
            .values
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max);
        let scale = if top > 0.0 { top } else { 1.0 };
        let root = SVGBackend::with_string(text, (600, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot, bar) = root.split_horizontally(500);
        let l = self.reach;
        let mut chart = ChartBuilder::on(&plot)
            .caption(self.title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(44)
            .build_cartesian_2d(-l..l, -l..l)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(self.axis)
            .y_desc(self.axis)
            .draw()?;
        let h = 2.0 * l / self.cells as f64;
        chart.draw_series(self.values.iter().enumerate().filter_map(|(k, v)| {
            let (i, j) = ((k % self.cells) as f64, (k / self.cells) as f64);
            let (x0, y0) = (-l + i * h, -l + j * h);
            v.is_finite()
                .then(|| Rectangle::new([(x0, y0), (x0 + h, y0 + h)], viridis(v / scale).filled()))
        }))?;
        chart.draw_series(std::iter::once(PathElement::new(
            crate::chart::circle(self.plate_radius),
            BLACK.stroke_width(1),
        )))?;
        let mut legend = ChartBuilder::on(&bar)
            .margin_top(40)
            .margin_bottom(46)
            .margin_right(30)
            .y_label_area_size(0)
            .right_y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, 0.0..scale)?
            .set_secondary_coord(0.0..1.0, 0.0..scale);
        let ticks = crate::chart::tick_format(0.0, scale);
        legend
            .configure_secondary_axes()
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .y_desc(self.label)
            .y_label_formatter(&|v| ticks(*v))
            .draw()?;
        let steps = 64;
        legend.draw_series((0..steps).map(|k| {
            let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
            Rectangle::new([(0.0, a * scale), (1.0, b * scale)], viridis(a).filled())
        }))?;
        root.present()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_runs_from_purple_to_yellow() {
        assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
        assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
        assert_eq!(viridis(2.0), viridis(1.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(0.125), RGBColor(64, 42, 112));
    }

    #[test]
    fn a_map_draws_every_finite_cell() {
        let values = [0.0, 0.5, f64::NAN, 1.0];
        let m = Map {
            title: "phi",
            label: "phi (1)",
            values: &values,
            cells: 2,
            reach: 1.0,
            plate_radius: 0.9,
            axis: "x (cm)",
        };
        let svg = m.svg().unwrap();
        assert!(svg.contains("<svg"));
        // Three cells and 64 colour-bar steps, plus the background.
        assert!(svg.matches("<rect").count() >= 3 + 64, "{svg}");
    }
}
