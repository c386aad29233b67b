//! One step's point cloud, its H0 barcode and its persistence diagram (the paper's Fig. 3).

use super::style::{BAD, PALETTE, padded_range, text, tick_decimals};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::prelude::*;

struct CloudPlot<'a> {
    title: String,
    points: &'a [[f64; 2]],
    deaths: Vec<f64>,
    cap: f64,
}

/// `points` in m (world frame); `finite_deaths` are the H0 death values (birth 0) in m; the one
/// infinite bar is drawn capped at `infinite_cap` (the cloud's diameter, as the paper does);
/// `entropy` is the persistent entropy shown in the title.
///
/// Errors if there are no points or the cap is not positive and finite.
///
/// ```
/// use report::plots::cloud_barcode;
///
/// let points = [[0.0, 0.0], [1.0, 0.0], [0.0, 2.0]];
/// let fig = cloud_barcode("cloud", "Step 0", "Three robots.", &points, &[1.0, 2.0], 3.0, 0.6).unwrap();
/// assert_eq!((fig.width, fig.height), (1500, 560));
/// assert!(fig.png.starts_with(b"\x89PNG") && fig.svg.contains("<svg"));
/// assert!(cloud_barcode("cloud", "Step 0", "", &points, &[1.0], 0.0, 0.6).is_err());
/// assert!(cloud_barcode("cloud", "Step 0", "", &[], &[], 1.0, 0.0).is_err());
/// ```
pub fn cloud_barcode(
    id: &str,
    title: &str,
    caption: &str,
    points: &[[f64; 2]],
    finite_deaths: &[f64],
    infinite_cap: f64,
    entropy: f64,
) -> Result<Figure, Error> {
    if points.is_empty() || !infinite_cap.is_finite() || infinite_cap <= 0.0 {
        return Err(Error::data(
            format!("barcode plot {id}"),
            "needs points and a positive finite cap",
        ));
    }
    let mut deaths = finite_deaths.to_vec();
    deaths.sort_by(f64::total_cmp);
    let plot = CloudPlot {
        title: format!("{title} — persistent entropy {entropy:.4}"),
        points,
        deaths,
        cap: infinite_cap,
    };
    render(id, title, caption, (1500, 560), &plot)
}

impl Plot for CloudPlot<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (top, body) = root.split_vertically(50);
        top.draw(&Text::new(self.title.clone(), (20, 12), text(22.0)))
            .msg()?;
        let panels = body.split_evenly((1, 3));

        // Point cloud, equal aspect.
        let xr = padded_range(self.points.iter().map(|p| &p[0])).unwrap_or((-2.0, 2.0));
        let yr = padded_range(self.points.iter().map(|p| &p[1])).unwrap_or((-2.0, 2.0));
        let half = ((xr.1 - xr.0).max(yr.1 - yr.0)) / 2.0;
        let (cx, cy) = ((xr.0 + xr.1) / 2.0, (yr.0 + yr.1) / 2.0);
        let mut c = ChartBuilder::on(&panels[0])
            .caption("robot positions", text(17.0))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(cx - half..cx + half, cy - half..cy + half)
            .msg()?;
        c.configure_mesh()
            .light_line_style(RGBColor(240, 240, 240))
            .label_style(text(13.0))
            .axis_desc_style(text(15.0))
            .x_desc("x (m)")
            .y_desc("y (m)")
            .draw()
            .msg()?;
        c.draw_series(
            self.points
                .iter()
                .map(|p| Circle::new((p[0], p[1]), 5, PALETTE[0].filled())),
        )
        .msg()?;

        // Barcode: one horizontal bar per H0 class, sorted by death; the infinite bar last.
        let n = self.deaths.len() + 1;
        let xmax = self.cap * 1.08;
        let dec = tick_decimals(xmax);
        let mut b = ChartBuilder::on(&panels[1])
            .caption("H0 barcode", text(17.0))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(45)
            .build_cartesian_2d(0.0..xmax, 0.0..n as f64)
            .msg()?;
        b.configure_mesh()
            .disable_y_mesh()
            .light_line_style(RGBColor(240, 240, 240))
            .label_style(text(13.0))
            .axis_desc_style(text(15.0))
            .x_desc("filtration value (m)")
            .y_desc("bar")
            .y_labels(0)
            .x_label_formatter(&|v| format!("{v:.dec$}"))
            .draw()
            .msg()?;
        b.draw_series(self.deaths.iter().enumerate().map(|(i, d)| {
            Rectangle::new(
                [(0.0, i as f64 + 0.2), (*d, i as f64 + 0.8)],
                PALETTE[0].filled(),
            )
        }))
        .msg()?
        .label("finite bar")
        .legend(|(x, y)| Rectangle::new([(x, y - 4), (x + 16, y + 4)], PALETTE[0].filled()));
        let last = (n - 1) as f64;
        b.draw_series(std::iter::once(Rectangle::new(
            [(0.0, last + 0.2), (self.cap, last + 0.8)],
            BAD.filled(),
        )))
        .msg()?
        .label("infinite bar, capped at the diameter")
        .legend(|(x, y)| Rectangle::new([(x, y - 4), (x + 16, y + 4)], BAD.filled()));
        b.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(text(13.0))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .msg()?;

        // Persistence diagram (birth, death); every H0 birth is 0.
        let mut d = ChartBuilder::on(&panels[2])
            .caption("persistence diagram (H0)", text(17.0))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(-0.02 * xmax..xmax, 0.0..xmax)
            .msg()?;
        d.configure_mesh()
            .light_line_style(RGBColor(240, 240, 240))
            .label_style(text(13.0))
            .axis_desc_style(text(15.0))
            .x_desc("birth (m)")
            .y_desc("death (m)")
            .x_label_formatter(&|v| format!("{v:.dec$}"))
            .y_label_formatter(&|v| format!("{v:.dec$}"))
            .draw()
            .msg()?;
        d.draw_series(LineSeries::new(
            vec![(0.0, 0.0), (xmax, xmax)],
            RGBColor(150, 150, 150).stroke_width(1),
        ))
        .msg()?;
        d.draw_series(
            self.deaths
                .iter()
                .map(|y| Circle::new((0.0, *y), 5, PALETTE[0].filled())),
        )
        .msg()?
        .label("finite class")
        .legend(|(x, y)| Circle::new((x + 8, y), 5, PALETTE[0].filled()));
        d.draw_series(std::iter::once(TriangleMarker::new(
            (0.0, self.cap),
            8,
            BAD.filled(),
        )))
        .msg()?
        .label("infinite class (capped)")
        .legend(|(x, y)| TriangleMarker::new((x + 8, y), 6, BAD.filled()));
        d.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(text(13.0))
            .position(SeriesLabelPosition::LowerRight)
            .draw()
            .msg()?;
        Ok(())
    }
}
