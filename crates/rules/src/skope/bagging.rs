//! Bagging as scikit-learn 1.3's `BaggingClassifier` / `BaggingRegressor` draw it: one numpy
//! `RandomState(seed)` yields one seed per tree; each tree's column subset, row subset and splitter
//! state are derived from its own seed only, so trees can be fitted in any order or in parallel.

use super::numpy_rng::{MAX_INT, NumpyRandomState, RandR, sample_without_replacement};

/// What one bagged tree gets.
#[derive(Debug, Clone, PartialEq)]
pub struct TreeDraw {
    /// Columns the tree sees, in its own column order.
    pub features: Vec<usize>,
    /// Drawn row indices (with repetitions if bootstrap).
    pub samples: Vec<usize>,
    /// `random_state` given to the tree.
    pub tree_seed: u32,
}

impl TreeDraw {
    /// The tree splitter's generator (`rand_r` seeded from `tree_seed`).
    pub fn splitter_rng(&self) -> RandR {
        RandR::for_tree_seed(self.tree_seed)
    }
}

/// Sizes and switches of one ensemble.
#[derive(Debug, Clone, Copy)]
pub struct BagSpec {
    /// Rows of the training data.
    pub n_rows: usize,
    /// Columns of the training data.
    pub n_features: usize,
    /// Rows drawn per tree (already resolved from a fraction).
    pub max_samples: usize,
    /// Columns drawn per tree (already resolved from a fraction).
    pub max_features: usize,
    /// Draw rows with replacement.
    pub bootstrap: bool,
    /// Draw columns with replacement.
    pub bootstrap_features: bool,
}

/// The per-tree seeds of an ensemble of `n_estimators` trees (`randint(MAX_INT, size=n)`): the
/// first k seeds do not depend on n, so a smaller ensemble is a prefix of a larger one.
pub fn ensemble_seeds(seed: u32, n_estimators: usize) -> Vec<u32> {
    let mut rs = NumpyRandomState::new(seed);
    (0..n_estimators).map(|_| rs.randint(0, MAX_INT)).collect()
}

fn indices(rs: &mut NumpyRandomState, bootstrap: bool, n_pop: usize, n: usize) -> Vec<usize> {
    if bootstrap {
        (0..n)
            .map(|_| rs.randint(0, n_pop as u32) as usize)
            .collect()
    } else {
        sample_without_replacement(rs, n_pop, n)
    }
}

/// The draw of the tree whose ensemble seed is `seed` (an entry of [`ensemble_seeds`]).
pub fn draw_tree(spec: &BagSpec, seed: u32) -> TreeDraw {
    let tree_seed = NumpyRandomState::new(seed).randint(0, MAX_INT);
    let mut rs = NumpyRandomState::new(seed);
    let features = indices(
        &mut rs,
        spec.bootstrap_features,
        spec.n_features,
        spec.max_features,
    );
    let samples = indices(&mut rs, spec.bootstrap, spec.n_rows, spec.max_samples);
    TreeDraw {
        features,
        samples,
        tree_seed,
    }
}
