//! `topo`: persistent homology and persistent entropy of 2-D point clouds, and the statistics of an
//! entropy time series, with the exact floating-point conventions of the paper's Python pipeline
//! (gudhi 3.11 + numpy + scipy, see `docs/topology.md`).
//!
//! Units: coordinates and filtration values are in the input's length unit (metres for robot
//! positions); filtration value of an edge = its Euclidean length (not half of it).
//! Entropies use the natural logarithm (nats).
//!
//! - [`h0_barcode`]: H0 barcode of the Vietoris-Rips filtration (Euclidean MST edge lengths + one
//!   infinite bar).
//! - [`persistent_entropy`] / [`barcode_entropy`]: persistent entropy with the paper's options.
//! - [`series_stats`]: numpy/scipy/statsmodels statistics of an entropy series.
//! - [`numpy`]: numpy's summation, rounding and percentile rules, reproduced bit for bit.

mod barcode;
mod distance;
mod entropy;
mod mst;
pub use vocab::numpy;
mod rips;
mod stats;

pub use barcode::{Bar, Barcode};
pub use distance::{euclidean_distance, squared_distance};
pub use entropy::{
    EntropyOptions, EntropyWorkspace, InfiniteBar, barcode_entropy, entropy_of_lengths,
    persistent_entropy,
};
pub use rips::h0_barcode;
pub use stats::{SeriesStats, series_stats};
