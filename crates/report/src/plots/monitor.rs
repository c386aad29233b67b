//! The online monitor's evaluation figures: lead-time histograms (one outline per monitor) and
//! the miss rate against the false-alarm rate over an epsilon sweep (one curve per monitor).

use super::style::{PALETTE, text};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// One monitor's values: a legend label and its numbers (lead times in s, or (false-alarm
/// rate, miss rate) points in epsilon order).
#[derive(Debug, Clone, PartialEq)]
pub struct Labelled<T> {
    /// Legend text.
    pub label: String,
    /// The values.
    pub values: Vec<T>,
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Both figures' frame: the title, the ranges, light grid lines, the axis names and tick labels
/// with `decimals` (x, y).
fn axes<'a, DB: DrawingBackend + 'a>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
    (x_desc, y_desc): (&str, &str),
    (xd, yd): (usize, usize),
) -> Result<Chart<'a, DB>, String> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, text(22.0))
        .margin(14)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)
        .msg()?;
    chart
        .configure_mesh()
        .light_line_style(RGBColor(240, 240, 240))
        .label_style(text(14.0))
        .axis_desc_style(text(16.0))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| format!("{v:.xd$}"))
        .y_label_formatter(&|v| format!("{v:.yd$}"))
        .draw()
        .msg()?;
    Ok(chart)
}

struct Hist<'a> {
    title: &'a str,
    groups: &'a [Labelled<f64>],
    bin_s: f64,
    bins: usize,
    ymax: f64,
}

/// Histograms of lead times (s) per monitor, bins of `bin_s` s from 0, drawn as outlines so
/// they overlap legibly. Errors when no group has a finite lead time or `bin_s` is not positive.
///
/// ```
/// use report::plots::{Labelled, lead_time_histogram};
/// let g = [Labelled { label: "entropy".into(), values: vec![3.0, 12.0, 14.0] }];
/// let fig = lead_time_histogram("lead", "Lead times", "", &g, 10.0).unwrap();
/// assert!(fig.svg.contains("<svg") && fig.png.starts_with(b"\x89PNG"));
/// assert!(lead_time_histogram("lead", "Lead times", "", &[], 10.0).is_err());
/// ```
pub fn lead_time_histogram(
    id: &str,
    title: &str,
    caption: &str,
    groups: &[Labelled<f64>],
    bin_s: f64,
) -> Result<Figure, Error> {
    let max = groups
        .iter()
        .flat_map(|g| g.values.iter().copied())
        .filter(|v| v.is_finite())
        .reduce(f64::max)
        .ok_or_else(|| Error::data(format!("lead-time histogram {id}"), "no lead time"))?;
    if !(bin_s.is_finite() && bin_s > 0.0) {
        return Err(Error::data(
            format!("lead-time histogram {id}"),
            "bin width must be positive",
        ));
    }
    let bins = ((max / bin_s).floor() as usize + 1).min(1000);
    let ymax = groups
        .iter()
        .flat_map(|g| counts(&g.values, bin_s, bins))
        .fold(1.0f64, f64::max)
        * 1.08;
    render(
        id,
        title,
        caption,
        (1000, 560),
        &Hist {
            title,
            groups,
            bin_s,
            bins,
            ymax,
        },
    )
}

fn counts(values: &[f64], bin_s: f64, bins: usize) -> Vec<f64> {
    let mut c = vec![0.0; bins];
    for &v in values.iter().filter(|v| v.is_finite() && **v >= 0.0) {
        c[((v / bin_s).floor() as usize).min(bins - 1)] += 1.0;
    }
    c
}

impl Plot for Hist<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let xmax = self.bins as f64 * self.bin_s;
        let mut chart = axes(
            root,
            self.title,
            (0.0..xmax, 0.0..self.ymax),
            ("lead time: event time - first alarm (s)", "detected events"),
            (0, 0),
        )?;
        for (i, g) in self.groups.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let c = counts(&g.values, self.bin_s, self.bins);
            let mut pts = vec![(0.0, 0.0)];
            for (k, &n) in c.iter().enumerate() {
                pts.push((k as f64 * self.bin_s, n));
                pts.push(((k + 1) as f64 * self.bin_s, n));
            }
            pts.push((xmax, 0.0));
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                .msg()?
                .label(format!("{} ({} detected)", g.label, g.values.len()))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
        }
        super::style::legend(&mut chart, SeriesLabelPosition::UpperRight, 0.85)
    }
}

struct Tradeoff<'a> {
    title: &'a str,
    curves: &'a [Labelled<(f64, f64)>],
    ymax: f64,
}

/// Miss rate (y) against false-alarm rate (x), one curve per monitor through its epsilon
/// sweep (both rates in [0, 1]; lower left is better). Errors when no point is finite.
///
/// ```
/// use report::plots::{Labelled, miss_vs_false_alarms};
/// let c = [Labelled { label: "entropy".into(), values: vec![(0.9, 0.05), (0.5, 0.2)] }];
/// let fig = miss_vs_false_alarms("tradeoff", "Miss vs false alarms", "", &c).unwrap();
/// assert!(fig.svg.contains("<svg"));
/// assert!(miss_vs_false_alarms("t", "t", "", &[]).is_err());
/// ```
pub fn miss_vs_false_alarms(
    id: &str,
    title: &str,
    caption: &str,
    curves: &[Labelled<(f64, f64)>],
) -> Result<Figure, Error> {
    let ymax = curves
        .iter()
        .flat_map(|c| c.values.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .reduce(f64::max)
        .ok_or_else(|| Error::data(format!("tradeoff plot {id}"), "no point"))?;
    let ymax = (ymax * 1.15).clamp(0.05, 1.0);
    render(
        id,
        title,
        caption,
        (900, 600),
        &Tradeoff {
            title,
            curves,
            ymax,
        },
    )
}

impl Plot for Tradeoff<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let mut chart = axes(
            root,
            self.title,
            (0.0..1.0, 0.0..self.ymax),
            (
                "false-alarm rate (good runs that alarmed)",
                "miss rate (runs with an unwarned event)",
            ),
            (1, 2),
        )?;
        for (i, c) in self.curves.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = c
                .values
                .iter()
                .copied()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                .msg()?
                .label(c.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                });
            chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))
                .msg()?;
        }
        super::style::legend(&mut chart, SeriesLabelPosition::UpperRight, 0.85)
    }
}
