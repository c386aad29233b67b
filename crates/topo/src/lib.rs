//! `topo`: persistent homology and persistent entropy of 2-D point clouds, and the statistics of an
//! entropy time series, with the exact floating-point conventions of the paper's Python pipeline
//! (gudhi 3.11 + numpy + scipy, see `docs/topology.md`).
//!
//! Units: coordinates and filtration values are in the input's length unit (metres for robot
//! positions); filtration value of an edge = its Euclidean length (not half of it).
//! Entropies use the natural logarithm (nats). A barcode without any positive bar length has
//! entropy 0 (the 0/0 of `p = l / L` with `L = 0` is defined away, not NaN). Clouds whose squared
//! distances would overflow or underflow f64 (coordinates like 1e160 or 1e-170) are computed
//! rescaled by a power of two, which leaves the entropy unchanged bit for bit; all other clouds
//! are computed exactly as the paper's pipeline does.
//!
//! - [`h0_barcode`]: H0 barcode of the Vietoris-Rips filtration (Euclidean MST edge lengths + one
//!   infinite bar).
//! - [`persistent_entropy`] / [`barcode_entropy`]: persistent entropy with the paper's options;
//!   [`EntropyWorkspace`] computes many of them without allocating.
//! - [`series_stats`]: numpy/scipy/statsmodels statistics of an entropy series.
//! - [`numpy`]: numpy's summation, rounding and percentile rules, reproduced bit for bit.
//!
//! ```
//! use topo::{EntropyOptions, h0_barcode, persistent_entropy, series_stats};
//!
//! // One recorded step: four robots at the corners of a 1 m square.
//! let step = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
//! let bc = h0_barcode(&step);
//! assert_eq!(bc.finite.len(), 3); // three MST edges of 1 m
//! assert_eq!(bc.diameter, 2f64.sqrt());
//!
//! // The entropy of each step of a run, then the statistics of that series.
//! let run = [step, [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0], [2.0, 2.0]]];
//! let series: Vec<f64> = run
//!     .iter()
//!     .map(|s| persistent_entropy(s, &EntropyOptions::paper()))
//!     .collect();
//! assert_eq!(series[0], series[1]); // scale-free: a 2 m square has the same entropy
//! assert_eq!(series_stats(&series).std, 0.0);
//! ```

#![warn(missing_docs)]

mod barcode;
mod distance;
mod entropy;
mod mst;
pub mod order;
mod rips;
mod scale;
mod stats;
pub mod stream;

pub use barcode::{Bar, Barcode, InfiniteBar};
pub use distance::{euclidean_distance, squared_distance};
pub use entropy::{
    EntropyOptions, EntropyWorkspace, barcode_entropy, entropy_of_lengths, persistent_entropy,
};
pub use rips::h0_barcode;
pub use stats::{SeriesStats, series_stats};
/// numpy's pairwise summation, `np.round` and linear percentiles (re-exported from `vocab`, where
/// the workspace keeps one copy of them).
pub use vocab::numpy;
