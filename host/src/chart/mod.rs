//! Charts of the reproduction and of sweeps: plotters draws the SVG;
//! with the `png` feature resvg rasterises it to a PNG (with the system's
//! fonts; without the feature or without any font the PNG is skipped and
//! the SVG remains). Every named series has a legend entry in
//! a panel right of the plot, so the legend never covers data; tick labels
//! carry only the decimals the tick spacing needs; a positive quantity's
//! error bars stop at zero.

mod legend;
mod png;

use legend::{LEGEND_WIDTH, legend_entry};

use plotters::prelude::*;
pub(crate) use png::png;
use std::path::{Path, PathBuf};

/// Why a chart could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ChartError {
    /// plotters could not draw it.
    #[error("cannot draw the chart: {0}")]
    Draw(String),
    /// Its file could not be written.
    #[error("{}: {source}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Style {
    /// Solid line of this width (pixels).
    Line(u32),
    /// Dashed line.
    Dashed,
    /// Filled circles of this radius, with vertical error bars if given.
    Markers(u32),
}

/// One series.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend entry (`None`: not in the legend).
    pub(crate) name: Option<String>,
    /// Points.
    pub(crate) points: Vec<(f64, f64)>,
    /// Vertical half-widths per point (empty: none).
    pub(crate) errors: Vec<f64>,
    /// Lower and upper end per point's error bar (empty: from `errors`).
    pub(crate) bounds: Vec<(f64, f64)>,
    /// Colour (r, g, b) and opacity.
    pub(crate) colour: (u8, u8, u8, f64),
    /// Drawing style.
    pub(crate) style: Style,
    /// A quantity that cannot be negative: error bars stop at zero.
    pub(crate) positive: bool,
}

impl Series {
    /// A named series.
    pub fn new(name: &str, points: Vec<(f64, f64)>, colour: (u8, u8, u8), style: Style) -> Self {
        Self {
            name: (!name.is_empty()).then(|| name.to_owned()),
            points,
            errors: Vec::new(),
            bounds: Vec::new(),
            colour: (colour.0, colour.1, colour.2, 1.0),
            style,
            positive: false,
        }
    }

    /// With error bars from `lo` to `hi` per point (asymmetric).
    pub(crate) fn with_bounds(mut self, bounds: Vec<(f64, f64)>) -> Self {
        self.bounds = bounds;
        self
    }

    /// With error bars of half-widths `errors`.
    pub fn with_errors(mut self, errors: Vec<f64>) -> Self {
        self.errors = errors;
        self
    }

    /// Of a quantity that cannot be negative (error bars stop at zero).
    pub fn positive(mut self) -> Self {
        self.positive = true;
        self
    }

    /// Lower and upper end of point `i`'s error bar (the point itself
    /// without one).
    fn bar(&self, i: usize) -> (f64, f64) {
        if let Some(&(lo, hi)) = self
            .bounds
            .get(i)
            .filter(|(lo, hi)| lo.is_finite() && hi.is_finite())
        {
            return (lo, hi);
        }
        let y = self.points[i].1;
        let e = self
            .errors
            .get(i)
            .copied()
            .filter(|e| e.is_finite() && *e > 0.0)
            .unwrap_or(0.0);
        let lo = if self.positive {
            (y - e).max(0.0)
        } else {
            y - e
        };
        (lo, y + e)
    }

    /// With opacity `alpha`.
    pub fn alpha(mut self, alpha: f64) -> Self {
        self.colour.3 = alpha;
        self
    }
}

/// The colours of every chart (RGB), named apart from plotters' own.
pub mod colour {
    /// Blue.
    pub const BLUE: (u8, u8, u8) = (31, 119, 180);
    /// Orange.
    pub const ORANGE: (u8, u8, u8) = (255, 127, 14);
    /// Green.
    pub const GREEN: (u8, u8, u8) = (44, 160, 44);
    /// Red.
    pub const RED: (u8, u8, u8) = (214, 39, 40);
    /// Grey.
    pub const GREY: (u8, u8, u8) = (120, 120, 120);
    /// Black.
    pub const BLACK: (u8, u8, u8) = (0, 0, 0);
}

/// The three amplitudes' colours.
pub const PALETTE: [(u8, u8, u8); 3] = [colour::BLUE, colour::ORANGE, colour::GREEN];

/// A chart: axes, labels and series.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// Caption.
    pub(crate) title: String,
    /// x-axis label.
    pub(crate) x_label: String,
    /// y-axis label.
    pub(crate) y_label: String,
    /// Series in drawing order.
    pub(crate) series: Vec<Series>,
    /// Same scale on both axes (trajectories).
    pub equal_aspect: bool,
    /// Fixed y range (curves leaving it are cut at the frame).
    pub(crate) y_limits: Option<(f64, f64)>,
    /// Logarithmic y axis: values at or below 0, and error bars, are not
    /// drawn; `y_limits` are then in the values' own unit.
    pub(crate) log_y: bool,
}

impl Chart {
    /// An empty chart.
    pub fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Self {
            title: title.to_owned(),
            x_label: x_label.to_owned(),
            y_label: y_label.to_owned(),
            series: Vec::new(),
            equal_aspect: false,
            y_limits: None,
            log_y: false,
        }
    }

    /// With a logarithmic y axis.
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// The chart drawn on a linear axis of `log10 y`.
    fn logarithmic(&self) -> Self {
        let mut c = self.clone();
        for s in &mut c.series {
            for p in &mut s.points {
                p.1 = if p.1 > 0.0 { p.1.log10() } else { f64::NAN };
            }
            s.errors.clear();
        }
        c.y_limits = self.y_limits.map(|(lo, hi)| (lo.log10(), hi.log10()));
        c
    }

    /// With a fixed y range.
    pub fn y_limits(mut self, lo: f64, hi: f64) -> Self {
        self.y_limits = Some((lo, hi));
        self
    }

    /// Adds a series.
    pub fn add(&mut self, s: Series) -> &mut Self {
        self.series.push(s);
        self
    }

    /// The guides of a drift-against-p chart: a grey zero line from p = 0
    /// to `p_end` and a dashed, labelled `p = 1` marker spanning `y`.
    pub fn p_guides(&mut self, p_end: f64, y: (f64, f64)) -> &mut Self {
        self.add(Series::new(
            "",
            vec![(0.0, 0.0), (p_end, 0.0)],
            colour::GREY,
            Style::Line(1),
        ));
        self.add(Series::new(
            "p = 1",
            vec![(1.0, y.0), (1.0, y.1)],
            colour::BLACK,
            Style::Dashed,
        ))
    }

    fn ranges(&self, size: (u32, u32)) -> ((f64, f64), (f64, f64)) {
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for s in &self.series {
            for (i, &(x, y)) in s.points.iter().enumerate() {
                if !(x.is_finite() && y.is_finite()) {
                    continue;
                }
                let (lo, hi) = s.bar(i);
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(lo.min(y));
                y1 = y1.max(hi.max(y));
            }
        }
        if x0 > x1 {
            return ((0.0, 1.0), (0.0, 1.0));
        }
        let pad = |a: f64, b: f64| {
            let w = (b - a).abs().max(1e-12 * a.abs().max(1.0));
            (a - 0.05 * w, b + 0.05 * w)
        };
        let (mut xr, mut yr) = (pad(x0, x1), self.y_limits.unwrap_or(pad(y0, y1)));
        if self.equal_aspect {
            let (pw, ph) = (f64::from(size.0 - 100), f64::from(size.1 - 100));
            let per = ((xr.1 - xr.0) / pw).max((yr.1 - yr.0) / ph);
            let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
            xr = (cx - 0.5 * per * pw, cx + 0.5 * per * pw);
            yr = (cy - 0.5 * per * ph, cy + 0.5 * per * ph);
        }
        (xr, yr)
    }

    /// The chart as SVG text of `size` pixels.
    pub(crate) fn svg(&self, size: (u32, u32)) -> Result<String, ChartError> {
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
            let log = self.log_y.then(|| self.logarithmic());
            log.as_ref()
                .unwrap_or(self)
                .draw(&root, size)
                .map_err(|e| ChartError::Draw(e.to_string()))?;
            root.present()
                .map_err(|e| ChartError::Draw(e.to_string()))?;
        }
        Ok(text)
    }

    fn draw(
        &self,
        root: &DrawingArea<SVGBackend<'_>, plotters::coord::Shift>,
        size: (u32, u32),
    ) -> Result<(), Box<dyn std::error::Error + '_>> {
        root.fill(&WHITE)?;
        let named = self.series.iter().filter(|s| s.name.is_some()).count();
        let (plot, panel) = if named > 0 {
            root.split_horizontally(size.0 - LEGEND_WIDTH)
        } else {
            root.split_horizontally(size.0)
        };
        let plot_size = (size.0 - if named > 0 { LEGEND_WIDTH } else { 0 }, size.1);
        let ((x0, x1), (y0, y1)) = self.ranges(plot_size);
        let xf = tick_format(x0, x1);
        let yf: Box<dyn Fn(f64) -> String> = if self.log_y {
            Box::new(|v: f64| format!("{:.0e}", 10f64.powf(v)))
        } else {
            Box::new(tick_format(y0, y1))
        };
        let mut chart = ChartBuilder::on(&plot)
            .caption(&self.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .x_label_formatter(&|v| xf(*v))
            .y_label_formatter(&|v| yf(*v))
            .light_line_style(WHITE)
            .draw()?;
        let mut entry = 0;
        for s in &self.series {
            let (r, g, b, a) = s.colour;
            let colour = RGBAColor(r, g, b, a);
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect();
            match s.style {
                Style::Line(w) => {
                    chart.draw_series(LineSeries::new(pts, colour.stroke_width(w)))?;
                }
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(pts, 6, 4, colour.stroke_width(2)))?;
                }
                Style::Markers(radius) => {
                    for (i, &(x, y)) in s.points.iter().enumerate() {
                        let (lo, hi) = s.bar(i);
                        if hi > lo && x.is_finite() && y.is_finite() {
                            chart.draw_series(std::iter::once(PathElement::new(
                                [(x, lo), (x, hi)],
                                colour.stroke_width(1),
                            )))?;
                        }
                    }
                    chart.draw_series(
                        pts.into_iter()
                            .map(|p| Circle::new(p, radius, colour.filled())),
                    )?;
                }
            }
            if let Some(name) = &s.name {
                legend_entry(&panel, entry, name, s.style, colour)?;
                entry += 1;
            }
        }
        Ok(())
    }

    /// Writes `DIR/STEM.svg` and `DIR/STEM.png` (the PNG only if the
    /// system has a font; returns whether it was written).
    pub fn save(&self, dir: &Path, stem: &str) -> Result<bool, ChartError> {
        let named = self.series.iter().any(|s| s.name.is_some());
        let size = (if named { 640 + LEGEND_WIDTH } else { 640 }, 440);
        let svg = self.svg(size)?;
        let write = |path: PathBuf, bytes: &[u8]| {
            std::fs::write(&path, bytes).map_err(|source| ChartError::Write { path, source })
        };
        write(dir.join(format!("{stem}.svg")), svg.as_bytes())?;
        match png(&svg) {
            Some(bytes) => {
                write(dir.join(format!("{stem}.png")), &bytes)?;
                Ok(true)
            }
            None => Ok(false),
        }
    }
}

/// Tick labels for an axis spanning `lo..hi`: as many decimals as a tenth
/// of the span needs, no more (`20`, not `20.0`; `0.25`, not
/// `0.2500`), trailing zeros removed.
pub(crate) fn tick_format(lo: f64, hi: f64) -> impl Fn(f64) -> String {
    let step = ((hi - lo).abs() / 10.0).max(1e-300);
    let decimals = (-step.log10().floor()).clamp(0.0, 12.0) as usize;
    move |v: f64| {
        let t = format!("{v:.decimals$}");
        let t = if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            t
        };
        if t == "-0" { "0".to_owned() } else { t }
    }
}

/// A circle of radius `r` about the origin as a closed line (plate rim).
pub fn circle(r: f64) -> Vec<(f64, f64)> {
    (0..=180)
        .map(|i| {
            let a = f64::from(i) * std::f64::consts::TAU / 180.0;
            (r * a.cos(), r * a.sin())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::tick_format;

    #[test]
    fn tick_labels_carry_only_the_decimals_the_spacing_needs() {
        let f = tick_format(0.0, 160.0);
        assert_eq!(
            (f(20.0), f(140.0), f(-0.0)),
            ("20".into(), "140".into(), "0".into())
        );
        let g = tick_format(0.0, 1.2);
        assert_eq!(
            (g(0.2), g(1.0), g(0.30000000000000004)),
            ("0.2".into(), "1".into(), "0.3".into())
        );
    }
}
