//! The report's figures. Each function takes plain data and returns a [`crate::Figure`]
//! (PNG + SVG). Colours: green = +1 (the good outcome), red = −1.

mod barcode;
pub mod contour;
pub mod kde;
mod monitor;
mod pairplot;
mod rates;
mod regions;
mod series;
mod style;

pub use barcode::cloud_barcode;
pub use monitor::{Labelled, lead_time_histogram, miss_vs_false_alarms};
pub use pairplot::{PairPlot, pair_plot};
pub use rates::{BinRate, Outcome, binned_rates, rates_vs_params};
pub use regions::{Boundary, Rect, RegionPlane, region_plane};
pub use series::{Series, entropy_series};
