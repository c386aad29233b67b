//! Shared colours, fonts and axis helpers for every plot.

use crate::font::FAMILY;
use plotters::style::{FontDesc, RGBColor, TextStyle};

/// The good outcome (+1: safe / efficient / compliant).
pub const GOOD: RGBColor = RGBColor(44, 160, 44);
/// The bad outcome (−1: collision / deadlock / either).
pub const BAD: RGBColor = RGBColor(214, 39, 40);
/// A palette for lines, boundaries and rectangles: tab10 without its green and red, which mean
/// the two classes.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

pub fn font(size: f64) -> FontDesc<'static> {
    FontDesc::new(
        plotters::style::FontFamily::Name(FAMILY),
        size,
        plotters::style::FontStyle::Normal,
    )
}

pub fn text(size: f64) -> TextStyle<'static> {
    TextStyle::from(font(size))
}

/// (min, max) of the finite values, padded by 5 % of the span (or ±0.5 for a constant).
pub fn padded_range<'a>(values: impl IntoIterator<Item = &'a f64>) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &v in values {
        if v.is_finite() {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if lo > hi {
        return None;
    }
    let span = hi - lo;
    if span == 0.0 {
        return Some((lo - 0.5, hi + 0.5));
    }
    Some((lo - 0.05 * span, hi + 0.05 * span))
}

/// Every `k`-th index so that at most `max` of `n` indices remain (deterministic thinning).
pub fn thin(n: usize, max: usize) -> Vec<usize> {
    if n <= max || max == 0 {
        return (0..n).collect();
    }
    let step = n.div_ceil(max);
    (0..n).step_by(step).collect()
}

/// Number of decimals that make ticks of an axis spanning `span` readable (2 significant digits of the span).
pub(crate) fn tick_decimals(span: f64) -> usize {
    if span.is_nan() || span <= 0.0 || !span.is_finite() {
        return 2;
    }
    let d = 1.0 - span.log10().floor();
    d.clamp(0.0, 6.0) as usize
}

/// Draws the legend of `chart` as the line plots do: a white box (opacity `opacity`) with a black
/// border and 14 px labels at `position`.
pub fn legend<'a, DB, CT>(
    chart: &mut plotters::chart::ChartContext<'a, DB, CT>,
    position: plotters::chart::SeriesLabelPosition,
    opacity: f64,
) -> Result<(), String>
where
    DB: plotters::backend::DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate,
{
    use plotters::style::{BLACK, Color, WHITE};
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(opacity))
        .border_style(BLACK)
        .label_font(text(14.0))
        .position(position)
        .draw()
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    // By hand: span 0.1 → floor(log10) = -1 → 2 decimals; span 4 → 0 → 1; span 500 → 2 → 0.
    #[test]
    fn tick_decimals_by_span() {
        assert_eq!(super::tick_decimals(0.1), 2);
        assert_eq!(super::tick_decimals(4.0), 1);
        assert_eq!(super::tick_decimals(500.0), 0);
    }
}
