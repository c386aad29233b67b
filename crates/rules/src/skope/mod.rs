//! SkopeRules (skope-rules 1.0.1 semantics): bagged CART trees, rules from every root-to-leaf path,
//! out-of-bag precision/recall, precision/recall filtering, semantic de-duplication, F1 ranking and
//! OR prediction; plus the paper's randomised hyper-parameter search and two-model experiment.
//!
//! Randomness follows scikit-learn exactly (numpy MT19937 streams, see `numpy_rng`): the ensemble
//! seed gives one seed per tree index, and each tree depends on its own seed only, so results are
//! bit-identical for any thread count.

mod bagging;
mod bank;
pub mod cart;
mod dedup;
mod error;
mod experiment;
mod matrix;
mod model;
pub mod numpy_rng;
mod params;
mod scored;
mod search;

pub use bagging::{BagSpec, TreeDraw, draw_tree, ensemble_seeds};
pub use error::SkopeError;
pub use experiment::{ExperimentReport, ModelReport, TableMetrics, Target, run_experiment};
pub use model::SkopeRules;
pub use params::{MaxSamples, OobMode, SkopeParams};
pub use scored::ScoredRule;
pub use search::{Config, SearchParams, SearchResult, SearchSpace, kfold, sample_configs, search};
