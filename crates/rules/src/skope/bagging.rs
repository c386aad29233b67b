//! Bagging as scikit-learn 1.3's `BaggingClassifier` / `BaggingRegressor` draw it: one numpy
//! `RandomState(seed)` yields one seed per tree; each tree's column subset, row subset and splitter
//! state are derived from its own seed only, so trees can be fitted in any order or in parallel.

use super::numpy_rng::{MAX_INT, NumpyRandomState, RandR, sample_without_replacement};

/// What one bagged tree gets.
///
/// ```
/// use rules::skope::{BagSpec, draw_tree};
/// // Every row and every column, without replacement: sample_without_replacement(n, n) is the
/// // identity, so the tree sees the data as it is.
/// let spec = BagSpec {
///     n_rows: 6,
///     n_features: 2,
///     max_samples: 6,
///     max_features: 2,
///     bootstrap: false,
///     bootstrap_features: false,
/// };
/// let draw = draw_tree(&spec, 12);
/// assert_eq!(draw.features, [0, 1]);
/// assert_eq!(draw.samples, [0, 1, 2, 3, 4, 5]);
/// // tree_seed = RandomState(12).randint(2^31 - 1): numpy prints 662124363.
/// assert_eq!(draw.tree_seed, 662124363);
/// ```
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
    ///
    /// ```
    /// use rules::skope::TreeDraw;
    /// use rules::skope::numpy_rng::RandR;
    /// let draw = TreeDraw { features: vec![0], samples: vec![0, 1], tree_seed: 12 };
    /// let (mut a, mut b) = (draw.splitter_rng(), RandR::for_tree_seed(12));
    /// assert_eq!(a.rand_int(0, 1000), b.rand_int(0, 1000));
    /// ```
    pub fn splitter_rng(&self) -> RandR {
        RandR::for_tree_seed(self.tree_seed)
    }
}

/// Sizes and switches of one ensemble.
///
/// ```
/// use rules::skope::{BagSpec, draw_tree};
/// // 8 of 10 rows without replacement, 2 of 3 columns with replacement.
/// let spec = BagSpec {
///     n_rows: 10,
///     n_features: 3,
///     max_samples: 8,
///     max_features: 2,
///     bootstrap: false,
///     bootstrap_features: true,
/// };
/// let draw = draw_tree(&spec, 5);
/// assert_eq!((draw.samples.len(), draw.features.len()), (8, 2));
/// let mut rows = draw.samples.clone();
/// rows.sort_unstable();
/// rows.dedup();
/// assert_eq!(rows.len(), 8); // distinct rows
/// assert!(draw.features.iter().all(|&j| j < 3));
/// ```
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
///
/// ```
/// use rules::skope::ensemble_seeds;
/// // numpy: RandomState(12).randint(2**31 - 1, size=3) = [662124363, 1916507803, 1031005574].
/// assert_eq!(ensemble_seeds(12, 3), [662124363, 1916507803, 1031005574]);
/// assert_eq!(ensemble_seeds(12, 2), ensemble_seeds(12, 3)[..2]); // a prefix
/// ```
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
///
/// ```
/// use rules::skope::{BagSpec, draw_tree, ensemble_seeds};
/// let spec = BagSpec {
///     n_rows: 20,
///     n_features: 2,
///     max_samples: 16,
///     max_features: 2,
///     bootstrap: true,
///     bootstrap_features: false,
/// };
/// let seeds = ensemble_seeds(12, 2);
/// let draws: Vec<_> = seeds.iter().map(|&s| draw_tree(&spec, s)).collect();
/// // With replacement: 16 draws in 0..20; all columns, in order (the identity sample).
/// assert!(
///     draws
///         .iter()
///         .all(|d| d.samples.len() == 16 && d.samples.iter().all(|&i| i < 20))
/// );
/// assert!(draws.iter().all(|d| d.features == [0, 1]));
/// // A tree depends on its own seed only.
/// assert_eq!(draw_tree(&spec, seeds[1]), draws[1]);
/// ```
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
