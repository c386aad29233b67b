//! Anchors: local rules for tabular data (Ribeiro et al. 2018), with anchor-exp 0.0.2.0 semantics
//! (a quantile discretiser: quartiles as anchor-exp or a finer grid, sampling from the training rows conditioned on the anchor, KL-LUCB,
//! beam search with sample sharing) and an own seeded RNG: every point has its own PCG stream of
//! (seed, point index), so results are bit-identical for any thread count.
//!
//! Labels: +1 = the good outcome (safe / efficient / compliant), −1 = the bad one.
//!
//! The paper's local-rule procedure is in [`border`] (border points of a region) and [`union`]
//! (de-duplicated anchors, their union and its metrics, the compliant rule).
//!
//! ```
//! use rules::anchors::union::{Thresholds, distinct_anchors, evaluate, union_of};
//! use rules::anchors::{AnchorConfig, AnchorExplainer};
//!
//! let names = vec!["x".to_string(), "noise".to_string()];
//! let train: Vec<f64> = (0..40).flat_map(|i| [i as f64 / 40.0, ((i * 7) % 10) as f64]).collect();
//! let model = |row: &[f64]| if row[0] >= 0.5 { 1i8 } else { -1 };
//! let explainer = AnchorExplainer::new(names, &train).unwrap();
//!
//! // Explain three points (point i uses the stream (seed 7, i)); the third is labelled -1.
//! let points = [0.9, 3.0, 0.6, 8.0, 0.2, 1.0];
//! let explained = explainer.explain_many(&points, &model, &AnchorConfig::paper(), 7).unwrap();
//! let explained: Vec<(usize, _)> = explained.into_iter().enumerate().collect();
//!
//! // The distinct +1 anchors, ORed, measured against the labels (positive = +1).
//! let anchors = distinct_anchors(&explained, Thresholds::Exact);
//! let union = union_of(&anchors);
//! assert_eq!(union.to_string(), "(x > 0.73125) or (x > 0.4875)");
//! let labels: Vec<i8> = train.chunks(2).map(|row| model(row)).collect();
//! let m = evaluate(&union, &train, 2, &labels).unwrap();
//! assert_eq!((m.confusion.tp, m.confusion.fp, m.confusion.tn, m.confusion.fn_), (20, 0, 20, 0));
//! assert_eq!((m.coverage, m.error_fpr, m.error_fdr), (1.0, 0.0, 0.0));
//! ```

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
mod validate;

pub use bounds::{beta, clopper_pearson_lower, kl_bernoulli, lower_bound, upper_bound};
pub use classifier::Classifier;
pub use config::AnchorConfig;
pub use discretizer::{Discretization, Discretizer, two_decimals};
pub use error::AnchorError;
pub use explainer::{AnchorExplainer, Explanation};
pub use validate::Validation;

pub mod border;
pub mod simplify;
pub mod union;
