//! SkopeRules hyper-parameters (skope-rules 1.0.1 names and defaults).

/// How each tree's rules are scored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OobMode {
    /// On the tree's true out-of-bag rows (what the algorithm intends; skope-rules master).
    #[default]
    OutOfBag,
    /// The PyPI 1.0.1 build with scikit-learn ≥ 0.20: rows n−1−i for every in-bag row i
    /// (`~indices` on an index array). This is what produced the paper's numbers. Also skips
    /// trees that see a single feature, as that build does.
    PaperMirror,
}

/// Rows drawn per tree.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaxSamples {
    /// `floor(fraction · n)`, fraction in (0, 1].
    Fraction(f64),
    /// That many rows (capped at n).
    Count(usize),
}

/// Hyper-parameters; `Default` gives skope-rules' defaults with `random_state = 12` (the paper's).
#[derive(Debug, Clone, PartialEq)]
pub struct SkopeParams {
    /// Keep a rule only if its (averaged-per-tree) OOB precision ≥ this.
    pub precision_min: f64,
    /// … and its OOB recall ≥ this.
    pub recall_min: f64,
    /// Trees per bagging ensemble (one classification and one regression ensemble per depth).
    pub n_estimators: usize,
    /// Rows drawn per tree.
    pub max_samples: MaxSamples,
    /// Fraction of the columns each tree sees.
    pub max_samples_features: f64,
    /// Draw each tree's rows with replacement.
    pub bootstrap: bool,
    /// Draw each tree's columns with replacement.
    pub bootstrap_features: bool,
    /// One pair of ensembles per entry; None = unlimited depth.
    pub max_depths: Vec<Option<usize>>,
    /// Depth of the rule clustering used for de-duplication; None = no de-duplication.
    pub max_depth_duplication: Option<usize>,
    /// Fraction of the features examined per split inside a tree.
    pub max_features: f64,
    /// A node with fewer rows is not split (≥ 2).
    pub min_samples_split: usize,
    /// `random_state` of both bagging ensembles (numpy MT19937 seed).
    pub seed: u32,
    /// Which rows score each tree's rules.
    pub oob: OobMode,
}

impl Default for SkopeParams {
    fn default() -> Self {
        SkopeParams {
            precision_min: 0.5,
            recall_min: 0.01,
            n_estimators: 10,
            max_samples: MaxSamples::Fraction(0.8),
            max_samples_features: 1.0,
            bootstrap: false,
            bootstrap_features: false,
            max_depths: vec![Some(3)],
            max_depth_duplication: None,
            max_features: 1.0,
            min_samples_split: 2,
            seed: 12,
            oob: OobMode::OutOfBag,
        }
    }
}
