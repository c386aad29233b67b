//! Safety regions in a 2-D feature plane: boundaries {score = level} of each method over the
//! test points, with anchors' rectangles.

use super::contour::level_segments;
use super::style::{BAD, GOOD, PALETTE, padded_range, text, thin, tick_decimals};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One region boundary: S_ε = {x : score(x) > level}, drawn where the grid crosses `level`.
///
/// ```
/// use report::plots::Boundary;
///
/// let b = Boundary { label: "CP, ε = 0.1".into(), level: 0.5 };
/// assert_eq!(b.level, 0.5);
/// ```
pub struct Boundary {
    /// Legend name (e.g. "CP, ε = 0.1").
    pub label: String,
    /// The score level ρ_ε, in the score's unit.
    pub level: f64,
}

/// An anchor's box in the plane; `None` = unbounded on that side (drawn to the plot edge).
///
/// ```
/// use report::plots::Rect;
///
/// // x ≤ 0.5, y unbounded below, y > 1.
/// let r = Rect { label: "x ≤ 0.5 ∧ y > 1".into(), x: (None, Some(0.5)), y: (Some(1.0), None) };
/// assert!(r.x.0.is_none() && r.y.1.is_none());
/// ```
pub struct Rect {
    /// Legend name (e.g. the anchor's rule).
    pub label: String,
    /// (lower, upper) bound on the x feature, in its unit.
    pub x: (Option<f64>, Option<f64>),
    /// (lower, upper) bound on the y feature, in its unit.
    pub y: (Option<f64>, Option<f64>),
}

/// Input of [`region_plane`].
///
/// See [`region_plane`] for a full example; the score grid is stored row by row:
///
/// ```
/// use report::plots::RegionPlane;
///
/// let (gx, gy) = ([0.0, 1.0, 2.0], [0.0, 1.0]);
/// // score = x + 10·y, so the value at (grid_x[2], grid_y[1]) is 12.
/// let score: Vec<f64> = gy.iter().flat_map(|y| gx.iter().map(move |x| x + 10.0 * y)).collect();
/// let input = RegionPlane {
///     x_name: "x", y_name: "y", grid_x: &gx, grid_y: &gy, score: &score,
///     boundaries: vec![], points: &[], point_name: "test point", rects: vec![], max_points: 0,
/// };
/// assert_eq!(input.score[1 * input.grid_x.len() + 2], 12.0);
/// ```
pub struct RegionPlane<'a> {
    /// x axis label (feature name and unit).
    pub x_name: &'a str,
    /// y axis label.
    pub y_name: &'a str,
    /// Grid abscissae (at least 2); `score[j * grid_x.len() + i]` = score at `(grid_x[i], grid_y[j])`.
    pub grid_x: &'a [f64],
    /// Grid ordinates (at least 2).
    pub grid_y: &'a [f64],
    /// Score on the grid, row by row (`grid_x.len() * grid_y.len()` values; NaN = unknown).
    pub score: &'a [f64],
    /// Level sets of `score` to draw.
    pub boundaries: Vec<Boundary>,
    /// Test points (x, y, good?).
    pub points: &'a [(f64, f64, bool)],
    /// Boxes to draw (anchors restricted to this plane).
    pub rects: Vec<Rect>,
    /// At most this many test points are drawn (every k-th).
    pub max_points: usize,
    /// What the legend calls a point (e.g. "test point": "test point, +1").
    pub point_name: &'a str,
}

/// Line segments ((x0, y0), (x1, y1)) of one boundary.
type Segments = Vec<((f64, f64), (f64, f64))>;

struct Prepared<'a> {
    title: &'a str,
    input: &'a RegionPlane<'a>,
    xr: (f64, f64),
    yr: (f64, f64),
    segments: Vec<Segments>,
    shown: Vec<usize>,
}

/// Draws the plane. Errors unless both grids have at least 2 values and `score` has
/// `grid_x.len() * grid_y.len()` values.
///
/// ```
/// use report::plots::{Boundary, Rect, RegionPlane, region_plane};
///
/// let (gx, gy) = ([0.0, 1.0, 2.0], [0.0, 1.0, 2.0]);
/// let score: Vec<f64> = gy.iter().flat_map(|y| gx.iter().map(move |x| x + y)).collect();
/// let mut input = RegionPlane {
///     x_name: "x (m)",
///     y_name: "y (m)",
///     grid_x: &gx,
///     grid_y: &gy,
///     score: &score,
///     boundaries: vec![Boundary { label: "x + y = 2".into(), level: 2.0 }],
///     points: &[(0.5, 0.5, true), (1.5, 1.8, false)],
///     rects: vec![Rect { label: "box".into(), x: (None, Some(1.0)), y: (None, Some(1.0)) }],
///     max_points: 10,
///     point_name: "test point",
/// };
/// let fig = region_plane("plane", "Regions", "One boundary.", &input).unwrap();
/// assert_eq!((fig.width, fig.height), (1000, 860));
/// assert!(fig.png.starts_with(b"\x89PNG") && fig.svg.contains("<svg"));
/// // 9 grid points need 9 scores.
/// input.score = &score[..8];
/// assert!(region_plane("plane", "Regions", "", &input).is_err());
/// ```
pub fn region_plane(
    id: &str,
    title: &str,
    caption: &str,
    input: &RegionPlane,
) -> Result<Figure, Error> {
    let (nx, ny) = (input.grid_x.len(), input.grid_y.len());
    if nx < 2 || ny < 2 || input.score.len() != nx * ny {
        return Err(Error::data(
            format!("region plot {id}"),
            format!(
                "score grid has {} values for a {nx}×{ny} grid",
                input.score.len()
            ),
        ));
    }
    let xr = padded_range(input.grid_x.iter()).unwrap_or((0.0, 1.0));
    let yr = padded_range(input.grid_y.iter()).unwrap_or((0.0, 1.0));
    let segments = input
        .boundaries
        .iter()
        .map(|b| level_segments(input.grid_x, input.grid_y, input.score, b.level))
        .collect();
    let prepared = Prepared {
        title,
        input,
        xr,
        yr,
        segments,
        shown: thin(input.points.len(), input.max_points),
    };
    render(id, title, caption, (1000, 860), &prepared)
}

impl Plot for Prepared<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (xr, yr) = (self.xr, self.yr);
        let (xdec, ydec) = (tick_decimals(xr.1 - xr.0), tick_decimals(yr.1 - yr.0));
        let mut chart = ChartBuilder::on(root)
            .caption(self.title, text(21.0))
            .margin(14)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .msg()?;
        chart
            .configure_mesh()
            .light_line_style(RGBColor(242, 242, 242))
            .bold_line_style(RGBColor(220, 220, 220))
            .label_style(text(14.0))
            .axis_desc_style(text(16.0))
            .x_desc(self.input.x_name)
            .y_desc(self.input.y_name)
            .x_label_formatter(&|v| format!("{v:.xdec$}"))
            .y_label_formatter(&|v| format!("{v:.ydec$}"))
            .draw()
            .msg()?;
        let pts = self.input.points;
        for (want, color, label) in [(false, BAD, "−1"), (true, GOOD, "+1")] {
            chart
                .draw_series(
                    self.shown
                        .iter()
                        .map(|&i| pts[i])
                        .filter(|p| p.2 == want && p.0.is_finite() && p.1.is_finite())
                        .filter(|p| p.0 >= xr.0 && p.0 <= xr.1 && p.1 >= yr.0 && p.1 <= yr.1)
                        .map(|p| Circle::new((p.0, p.1), 3, color.mix(0.45).filled())),
                )
                .msg()?
                .label(format!("{}, {label}", self.input.point_name))
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
        }
        for (k, r) in self.input.rects.iter().enumerate() {
            let color = PALETTE[(self.input.boundaries.len() + k) % PALETTE.len()];
            let x0 = r.x.0.unwrap_or(xr.0).max(xr.0);
            let x1 = r.x.1.unwrap_or(xr.1).min(xr.1);
            let y0 = r.y.0.unwrap_or(yr.0).max(yr.0);
            let y1 = r.y.1.unwrap_or(yr.1).min(yr.1);
            if x0 >= x1 || y0 >= y1 {
                continue;
            }
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    color.mix(0.08).filled(),
                )))
                .msg()?;
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, y0), (x1, y1)],
                    color.stroke_width(2),
                )))
                .msg()?
                .label(r.label.clone())
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 20, y + 5)], color.stroke_width(2))
                });
        }
        for (k, (b, segs)) in self.input.boundaries.iter().zip(&self.segments).enumerate() {
            let color = PALETTE[k % PALETTE.len()];
            chart
                .draw_series(
                    segs.iter()
                        .map(|(a, c)| PathElement::new(vec![*a, *c], color.stroke_width(3))),
                )
                .msg()?
                .label(format!("{} (score = {:.4})", b.label, b.level))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                });
        }
        super::style::legend(&mut chart, SeriesLabelPosition::UpperLeft, 0.88)
    }
}
