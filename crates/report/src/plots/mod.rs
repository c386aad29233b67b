//! The report's figures. Each function takes plain data and returns a [`crate::Figure`]
//! (PNG + SVG). Colours: green = +1 (the good outcome), red = −1.

mod barcode;
pub mod contour;
pub mod kde;
mod pairplot;
mod rates;
mod regions;
mod series;
mod style;

pub use barcode::cloud_barcode;
pub use pairplot::{PairPlot, pair_plot};
pub use rates::{BinRate, Outcome, binned_rates, rates_vs_params};
pub use regions::{Boundary, Rect, RegionPlane, region_plane};
pub use series::{Series, entropy_series};

/// Number of decimals that make ticks of an axis spanning `span` readable (2 significant digits of the span).
pub(crate) fn tick_decimals(span: f64) -> usize {
    if span.is_nan() || span <= 0.0 || !span.is_finite() {
        return 2;
    }
    let d = 1.0 - span.log10().floor();
    d.clamp(0.0, 6.0) as usize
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
