//! Pair plot of features by class with per-class Gaussian KDE curves on the diagonal
//! (the paper's Fig. 6).

use super::kde::{gaussian_kde_scott, linspace};
use super::style::{BAD, GOOD, padded_range, text, thin, tick_decimals};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Input of [`pair_plot`]: named feature columns (equal lengths) and the class of each row.
///
/// ```
/// use report::plots::{PairPlot, pair_plot};
///
/// let (a, b) = ([0.1, 0.4, 0.2, 0.9, 0.8, 0.7], [1.0, 2.0, 1.5, 3.0, 2.5, 3.5]);
/// let input = PairPlot {
///     features: vec![("a (m)", &a[..]), ("b (s)", &b[..])],
///     good: &[true, true, true, false, false, false],
///     good_label: "safe",
///     bad_label: "collision",
///     max_points_per_class: 100,
/// };
/// let fig = pair_plot("pair", "Pairs", "Two features.", &input).unwrap();
/// // 240 px per feature and panel row/column, plus margins.
/// assert_eq!((fig.width, fig.height), (240 * 2 + 80, 240 * 2 + 110));
/// assert!(fig.png.starts_with(b"\x89PNG") && fig.svg.contains("<svg"));
/// ```
pub struct PairPlot<'a> {
    /// (axis name with unit, one value per row); NaN and infinite values are left out.
    pub features: Vec<(&'a str, &'a [f64])>,
    /// `true` = +1 (the good outcome).
    pub good: &'a [bool],
    /// Legend name of the +1 class (e.g. "no collision").
    pub good_label: &'a str,
    /// Legend name of the −1 class.
    pub bad_label: &'a str,
    /// Scatter panels draw at most this many points per class (every k-th row); KDEs use all rows.
    pub max_points_per_class: usize,
}

/// A KDE curve: (x, density) pairs.
type Curve = Vec<(f64, f64)>;

struct Prepared {
    names: Vec<String>,
    cols: Vec<Vec<f64>>,
    ranges: Vec<(f64, f64)>,
    /// Per feature, per class (good, bad): KDE on the feature's grid, if defined.
    kde: Vec<[Option<Curve>; 2]>,
    shown: [Vec<usize>; 2],
    labels: [String; 2],
}

const KDE_GRID: usize = 160;

/// Draws the pair plot. Errors if the columns differ in length or a column has no finite value.
///
/// ```
/// use report::plots::{PairPlot, pair_plot};
///
/// let (a, short) = ([0.1, 0.4, 0.9], [1.0, 2.0]);
/// let mut input = PairPlot {
///     features: vec![("a", &a[..])],
///     good: &[true, false, true],
///     good_label: "safe",
///     bad_label: "collision",
///     max_points_per_class: 10,
/// };
/// assert!(pair_plot("p", "P", "", &input).is_ok());
/// // A column of another length is an error.
/// input.features.push(("short", &short[..]));
/// assert!(pair_plot("p", "P", "", &input).is_err());
/// ```
pub fn pair_plot(id: &str, title: &str, caption: &str, input: &PairPlot) -> Result<Figure, Error> {
    let n = input.good.len();
    let what = format!("pair plot {id}");
    if input.features.is_empty() || n == 0 {
        return Err(Error::data(what, "no features or no rows"));
    }
    let mut ranges = Vec::new();
    let mut kde = Vec::new();
    for (name, col) in &input.features {
        if col.len() != n {
            return Err(Error::data(
                what,
                format!("feature {name} has {} rows, labels have {n}", col.len()),
            ));
        }
        let r = padded_range(col.iter()).ok_or_else(|| {
            Error::data(what.clone(), format!("feature {name} has no finite value"))
        })?;
        let grid = linspace(r.0, r.1, KDE_GRID);
        let per_class = |want: bool| {
            let vals: Vec<f64> = col
                .iter()
                .zip(input.good)
                .filter(|(v, g)| **g == want && v.is_finite())
                .map(|(v, _)| *v)
                .collect();
            gaussian_kde_scott(&vals, &grid).map(|d| grid.iter().copied().zip(d).collect())
        };
        kde.push([per_class(true), per_class(false)]);
        ranges.push(r);
    }
    let class_rows =
        |want: bool| -> Vec<usize> { (0..n).filter(|&i| input.good[i] == want).collect() };
    let (good_rows, bad_rows) = (class_rows(true), class_rows(false));
    let pick = |rows: &[usize]| -> Vec<usize> {
        thin(rows.len(), input.max_points_per_class)
            .into_iter()
            .map(|k| rows[k])
            .collect()
    };
    let prepared = Prepared {
        names: input.features.iter().map(|(n, _)| n.to_string()).collect(),
        cols: input.features.iter().map(|(_, c)| c.to_vec()).collect(),
        ranges,
        kde,
        shown: [pick(&good_rows), pick(&bad_rows)],
        labels: [
            format!("{} (n = {})", input.good_label, good_rows.len()),
            format!("{} (n = {})", input.bad_label, bad_rows.len()),
        ],
    };
    let k = prepared.names.len() as u32;
    let size = (240 * k + 80, 240 * k + 110);
    render(
        id,
        title,
        caption,
        size,
        &Titled(title.to_string(), prepared),
    )
}

struct Titled(String, Prepared);

impl Plot for Titled {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let p = &self.1;
        let (top, body) = root.split_vertically(70);
        top.draw(&Text::new(self.0.clone(), (20, 10), text(22.0)))
            .msg()?;
        for (c, (label, color)) in p.labels.iter().zip([GOOD, BAD]).enumerate() {
            let x = 30 + 330 * c as i32;
            top.draw(&Circle::new((x, 52), 6, color.filled())).msg()?;
            top.draw(&Text::new(label.clone(), (x + 12, 43), text(16.0)))
                .msg()?;
        }
        let k = p.names.len();
        let panels = body.split_evenly((k, k));
        for (idx, area) in panels.iter().enumerate() {
            let (row, col) = (idx / k, idx % k);
            draw_panel(p, area, row, col, k)?;
        }
        Ok(())
    }
}

fn draw_panel<DB: DrawingBackend>(
    p: &Prepared,
    area: &DrawingArea<DB, Shift>,
    row: usize,
    col: usize,
    k: usize,
) -> Result<(), String> {
    let (bottom, left) = (row + 1 == k, col == 0);
    let xr = p.ranges[col];
    let xdec = tick_decimals(xr.1 - xr.0);
    // Diagonal panels show the KDE of the column (density axis from 0), the others a scatter.
    let diagonal = row == col;
    let (y0, y1, ydec, ylabels, ydesc) = if diagonal {
        let ymax = p.kde[col]
            .iter()
            .flatten()
            .flat_map(|c| c.iter().map(|(_, d)| *d))
            .fold(0.0f64, f64::max)
            .max(1e-12)
            * 1.08;
        (0.0, ymax, tick_decimals(ymax), 3, "density")
    } else {
        let yr = p.ranges[row];
        (
            yr.0,
            yr.1,
            tick_decimals(yr.1 - yr.0),
            4,
            p.names[row].as_str(),
        )
    };
    let mut chart = ChartBuilder::on(area)
        .margin(6)
        .x_label_area_size(if bottom { 42 } else { 20 })
        .y_label_area_size(if left { 62 } else { 44 })
        .build_cartesian_2d(xr.0..xr.1, y0..y1)
        .msg()?;
    let xf = |v: &f64| format!("{v:.xdec$}");
    let yf = |v: &f64| format!("{v:.ydec$}");
    let mut mesh = chart.configure_mesh();
    mesh.disable_mesh()
        .x_labels(4)
        .y_labels(ylabels)
        .label_style(text(13.0))
        .axis_desc_style(text(14.0))
        .x_label_formatter(&xf)
        .y_label_formatter(&yf);
    if bottom {
        mesh.x_desc(p.names[col].as_str());
    }
    if left {
        mesh.y_desc(ydesc);
    }
    mesh.draw().msg()?;
    if diagonal {
        for (curve, color) in p.kde[col].iter().zip([GOOD, BAD]) {
            if let Some(curve) = curve {
                chart
                    .draw_series(LineSeries::new(
                        curve.iter().copied(),
                        color.stroke_width(2),
                    ))
                    .msg()?;
            }
        }
        let inset = if left { 72 } else { 54 };
        area.draw(&Text::new(p.names[col].clone(), (inset, 10), text(13.0)))
            .msg()?;
        return Ok(());
    }
    let (xs, ys) = (&p.cols[col], &p.cols[row]);
    for (rows, color) in p.shown.iter().zip([GOOD, BAD]).rev() {
        chart
            .draw_series(
                rows.iter()
                    .filter(|&&i| xs[i].is_finite() && ys[i].is_finite())
                    .map(|&i| Circle::new((xs[i], ys[i]), 2, color.mix(0.35).filled())),
            )
            .msg()?;
    }
    Ok(())
}
