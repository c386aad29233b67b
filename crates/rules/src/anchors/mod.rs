//! Anchors: local rules for tabular data (Ribeiro et al. 2018), with anchor-exp 0.0.2.0 semantics
//! (quartile discretiser, sampling from the training rows conditioned on the anchor, KL-LUCB,
//! beam search with sample sharing) and an own seeded RNG: every point has its own PCG stream of
//! (seed, point index), so results are bit-identical for any thread count.
//!
//! Labels: +1 = the good outcome (safe / efficient / compliant), −1 = the bad one.
//!
//! The paper's local-rule procedure is in [`border`] (border points of a region) and [`union`]
//! (de-duplicated anchors, their union and its metrics, the compliant rule).

mod beam;
mod bounds;
mod cache;
mod classifier;
mod config;
mod discretizer;
mod error;
mod explainer;
mod predicates;
mod rng;
mod sampler;

pub use bounds::{beta, kl_bernoulli, lower_bound, upper_bound};
pub use classifier::Classifier;
pub use config::AnchorConfig;
pub use discretizer::two_decimals;
pub use error::AnchorError;
pub use explainer::{AnchorExplainer, Explanation};

pub mod border;
pub mod union;
