//! Persistent-entropy time series of a few runs (one line per run).

use super::style::{PALETTE, padded_range, text, tick_decimals};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One line: a label (e.g. "run 12: collision (σ = 0.03)") and one value per recorded step.
///
/// ```
/// use report::plots::Series;
///
/// let s = Series { label: "run 12: collision".into(), values: vec![1.0, f64::NAN, 1.1] };
/// assert_eq!(s.values.iter().filter(|v| v.is_finite()).count(), 2);
/// ```
pub struct Series {
    /// Legend text.
    pub label: String,
    /// One value per step (NaN and infinite values are skipped).
    pub values: Vec<f64>,
}

struct SeriesPlot<'a> {
    title: &'a str,
    y_name: &'a str,
    series: &'a [Series],
    xmax: f64,
    yr: (f64, f64),
}

/// Draws the series against the step index (0 = state after the first update); `y_name` labels
/// the y axis (e.g. "persistent entropy (nats)"). Errors if no value is finite.
///
/// ```
/// use report::plots::{Series, entropy_series};
///
/// let series = [Series { label: "run 0".into(), values: vec![1.2, 1.25, 1.1, 1.3] }];
/// let fig = entropy_series("pe", "Entropy", "One run.", "PE (nats)", &series).unwrap();
/// assert_eq!((fig.width, fig.height), (1100, 560));
/// assert!(fig.png.starts_with(b"\x89PNG") && fig.svg.contains("<svg"));
/// assert!(entropy_series("pe", "Entropy", "", "PE", &[]).is_err());
/// ```
pub fn entropy_series(
    id: &str,
    title: &str,
    caption: &str,
    y_name: &str,
    series: &[Series],
) -> Result<Figure, Error> {
    let yr = padded_range(series.iter().flat_map(|s| s.values.iter()))
        .ok_or_else(|| Error::data(format!("series plot {id}"), "no finite value"))?;
    let xmax = series
        .iter()
        .map(|s| s.values.len())
        .max()
        .unwrap_or(1)
        .max(2) as f64
        - 1.0;
    let plot = SeriesPlot {
        title,
        y_name,
        series,
        xmax,
        yr,
    };
    render(id, title, caption, (1100, 560), &plot)
}

impl Plot for SeriesPlot<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let ydec = tick_decimals(self.yr.1 - self.yr.0);
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, text(22.0))
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..self.xmax, self.yr.0..self.yr.1)
            .msg()?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(215, 215, 215))
            .label_style(text(14.0))
            .axis_desc_style(text(16.0))
            .x_desc("step (0.1 s each)")
            .y_desc(self.y_name)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.ydec$}"))
            .draw()
            .msg()?;
        for (i, s) in self.series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(
                    s.values
                        .iter()
                        .enumerate()
                        .filter(|(_, v)| v.is_finite())
                        .map(|(k, v)| (k as f64, *v)),
                    color.stroke_width(1),
                ))
                .msg()?
                .label(s.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        super::style::legend(&mut chart, SeriesLabelPosition::UpperRight, 0.85)
    }
}
