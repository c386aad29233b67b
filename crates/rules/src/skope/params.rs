//! SkopeRules hyper-parameters (skope-rules 1.0.1 names and defaults).

/// How each tree's rules are scored.
///
/// ```
/// use rules::skope::{OobMode, SkopeParams, SkopeRules};
/// assert_eq!(SkopeParams::default().oob, OobMode::OutOfBag);
/// let names = vec!["x".to_string(), "noise".to_string()];
/// let rows: Vec<Vec<f64>> = (0..40)
///     .map(|i| vec![i as f64, ((i * 7) % 10) as f64])
///     .collect();
/// let y: Vec<bool> = rows.iter().map(|r| r[0] >= 20.0).collect();
/// // The paper's build scores each tree's rules on mirrored rows instead; the thresholds still
/// // hold.
/// let paper = SkopeParams {
///     oob: OobMode::PaperMirror,
///     ..SkopeParams::default()
/// };
/// let model = SkopeRules::fit(&rows, &y, &names, &paper).unwrap();
/// assert!(
///     model
///         .rules
///         .iter()
///         .all(|r| r.precision >= 0.5 && r.recall >= 0.01)
/// );
/// ```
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
///
/// ```
/// use rules::skope::{MaxSamples, SkopeError, SkopeParams, SkopeRules};
/// let names = vec!["x".to_string()];
/// let rows: Vec<Vec<f64>> = (0..20).map(|i| vec![i as f64]).collect();
/// let y: Vec<bool> = (0..20).map(|i| i >= 10).collect();
/// let counted = SkopeParams { max_samples: MaxSamples::Count(12), ..SkopeParams::default() };
/// assert!(SkopeRules::fit(&rows, &y, &names, &counted).is_ok());
/// let too_many = SkopeParams { max_samples: MaxSamples::Fraction(1.5), ..SkopeParams::default() };
/// assert_eq!(
///     SkopeRules::fit(&rows, &y, &names, &too_many).unwrap_err(),
///     SkopeError::Param("max_samples must be in (0, 1], got 1.5".into())
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MaxSamples {
    /// `floor(fraction · n)`, fraction in (0, 1].
    Fraction(f64),
    /// That many rows (capped at n).
    Count(usize),
}

/// Hyper-parameters; `Default` gives skope-rules' defaults with `random_state = 12` (the paper's).
///
/// ```
/// use rules::skope::{MaxSamples, OobMode, SkopeParams};
/// let p = SkopeParams::default();
/// assert_eq!(
///     (p.precision_min, p.recall_min, p.n_estimators, p.seed),
///     (0.5, 0.01, 10, 12)
/// );
/// assert_eq!(
///     (p.max_samples, p.max_depths, p.oob),
///     (MaxSamples::Fraction(0.8), vec![Some(3)], OobMode::OutOfBag)
/// );
/// ```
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
