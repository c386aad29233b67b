//! A rendered figure (PNG bytes + SVG text) and the helper that draws one plot into both.

use crate::error::Error;
use crate::font;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A figure rendered as PNG and SVG from the same drawing code.
///
/// Every function in [`crate::plots`] returns one:
///
/// ```
/// use report::plots::{Series, entropy_series};
///
/// let series = [Series { label: "run 0".into(), values: vec![0.5, 0.7] }];
/// let fig = entropy_series("pe", "Entropy", "Two steps.", "PE (nats)", &series).unwrap();
/// assert_eq!((fig.id.as_str(), fig.title.as_str()), ("pe", "Entropy"));
/// assert!(fig.png.starts_with(b"\x89PNG"));
/// assert!(fig.svg.contains("<svg"));
/// ```
#[derive(Debug, Clone)]
pub struct Figure {
    /// File stem: `figures/<id>.png` and `figures/<id>.svg`.
    pub id: String,
    /// Short title (alt text, and the start of the caption).
    pub title: String,
    /// One or two sentences saying what is drawn and how (shown under the figure).
    pub caption: String,
    /// Width of the PNG in pixels (the SVG has the same user units).
    pub width: u32,
    /// Height of the PNG in pixels.
    pub height: u32,
    /// The PNG file (8-bit RGB, white background).
    pub png: Vec<u8>,
    /// The SVG file, drawn by the same code as the PNG.
    pub svg: String,
}

/// Drawing code that works on any plotters backend.
pub(crate) trait Plot {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// Converts a plotters error to the crate's message type.
pub(crate) trait OrMsg<T> {
    fn msg(self) -> Result<T, String>;
}

impl<T, E: std::fmt::Display> OrMsg<T> for Result<T, E> {
    fn msg(self) -> Result<T, String> {
        self.map_err(|e| e.to_string())
    }
}

/// Draws `plot` into a `width`×`height` PNG and SVG.
pub(crate) fn render(
    id: &str,
    title: &str,
    caption: &str,
    (width, height): (u32, u32),
    plot: &impl Plot,
) -> Result<Figure, Error> {
    let plot_err = |message: String| Error::Plot {
        figure: id.to_string(),
        message,
    };
    font::ensure_registered().map_err(plot_err)?;

    let mut rgb = vec![0u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        root.fill(&WHITE).msg().map_err(plot_err)?;
        plot.draw(&root).map_err(plot_err)?;
        root.present().msg().map_err(plot_err)?;
    }
    let png = encode_png(&rgb, width, height).map_err(|message| Error::Png {
        figure: id.to_string(),
        message,
    })?;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).msg().map_err(plot_err)?;
        plot.draw(&root).map_err(plot_err)?;
        root.present().msg().map_err(plot_err)?;
    }
    Ok(Figure {
        id: id.to_string(),
        title: title.to_string(),
        caption: caption.to_string(),
        width,
        height,
        png,
        svg,
    })
}

fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Default);
        let mut w = enc.write_header().msg()?;
        w.write_image_data(rgb).msg()?;
        w.finish().msg()?;
    }
    Ok(out)
}
