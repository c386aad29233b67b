//! Model inputs: the behaviour parameters and the per-run statistics of the persistent-entropy series.

/// One input column. Each has toposafe's runs-table name and, where the paper's CSVs have it, the
/// paper's name. Units: `SafetyMargin` in m, `Eta` and `Tau` in s, entropies in nats.
///
/// ```
/// use vocab::Feature;
/// assert_eq!(Feature::from_column("stdsEntropy"), Some(Feature::StdEntropy));
/// assert_eq!(Feature::StdEntropy.toposafe_name(), "std_entropy");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Feature {
    /// HL's safety margin σ (m).
    SafetyMargin,
    /// HL's η (s): the time to reach the desired speed.
    Eta,
    /// HL's τ (s): the relaxation time of the speed controller.
    Tau,
    /// Mean of the per-step persistent entropy series (nats).
    MeanEntropy,
    /// Median of the series (nats).
    MedianEntropy,
    /// Population standard deviation of the series (nats).
    StdEntropy,
    /// Interquartile range p75 − p25 of the series (nats).
    IqrEntropy,
    /// max − min of the series (nats).
    RangeEntropy,
    /// 10th percentile (nats).
    P10Entropy,
    /// 25th percentile (nats).
    P25Entropy,
    /// 75th percentile (nats).
    P75Entropy,
    /// 90th percentile (nats).
    P90Entropy,
    /// Excess kurtosis (Fisher, biased; scipy's default).
    KurtosisEntropy,
    /// Skewness (biased; scipy's default).
    SkewnessEntropy,
    /// Lag-1 autocorrelation (statsmodels' `acf`).
    Acf1Entropy,
}

impl Feature {
    /// Every feature, in runs-table column order.
    pub const ALL: [Feature; 15] = [
        Feature::SafetyMargin,
        Feature::Eta,
        Feature::Tau,
        Feature::MeanEntropy,
        Feature::MedianEntropy,
        Feature::StdEntropy,
        Feature::IqrEntropy,
        Feature::RangeEntropy,
        Feature::P10Entropy,
        Feature::P25Entropy,
        Feature::P75Entropy,
        Feature::P90Entropy,
        Feature::KurtosisEntropy,
        Feature::SkewnessEntropy,
        Feature::Acf1Entropy,
    ];

    /// Column name in toposafe's runs table (`runs.csv`).
    ///
    /// ```
    /// use vocab::{Feature, schema::RUNS_COLUMNS};
    /// assert_eq!(Feature::SafetyMargin.toposafe_name(), "safety_margin");
    /// // Every feature is a column of the runs table.
    /// assert!(Feature::ALL.iter().all(|f| RUNS_COLUMNS.contains(&f.toposafe_name())));
    /// ```
    pub fn toposafe_name(self) -> &'static str {
        match self {
            Feature::SafetyMargin => "safety_margin",
            Feature::Eta => "eta",
            Feature::Tau => "tau",
            Feature::MeanEntropy => "mean_entropy",
            Feature::MedianEntropy => "median_entropy",
            Feature::StdEntropy => "std_entropy",
            Feature::IqrEntropy => "iqr_entropy",
            Feature::RangeEntropy => "range_entropy",
            Feature::P10Entropy => "p10_entropy",
            Feature::P25Entropy => "p25_entropy",
            Feature::P75Entropy => "p75_entropy",
            Feature::P90Entropy => "p90_entropy",
            Feature::KurtosisEntropy => "kurtosis_entropy",
            Feature::SkewnessEntropy => "skewness_entropy",
            Feature::Acf1Entropy => "acf1_entropy",
        }
    }

    /// Column name in the paper's `dataset.csv` and split files, if the paper has this column.
    ///
    /// ```
    /// use vocab::Feature;
    /// assert_eq!(Feature::StdEntropy.paper_name(), Some("stdsEntropy"));
    /// assert_eq!(Feature::RangeEntropy.paper_name(), None); // toposafe's extension
    /// // The paper has the 3 behaviour parameters and 4 entropy statistics.
    /// assert_eq!(Feature::ALL.iter().filter(|f| f.paper_name().is_some()).count(), 7);
    /// ```
    pub fn paper_name(self) -> Option<&'static str> {
        Some(match self {
            Feature::SafetyMargin => "SafetyMargin",
            Feature::Eta => "Eta",
            Feature::Tau => "Tau",
            Feature::MeanEntropy => "meanEntropy",
            Feature::MedianEntropy => "medianEntropy",
            Feature::StdEntropy => "stdsEntropy",
            Feature::IqrEntropy => "iqrsEntropy",
            _ => return None,
        })
    }

    /// The feature whose toposafe or paper column name is `name`.
    ///
    /// ```
    /// use vocab::Feature;
    /// assert_eq!(Feature::from_column("iqr_entropy"), Some(Feature::IqrEntropy));
    /// assert_eq!(Feature::from_column("iqrsEntropy"), Some(Feature::IqrEntropy));
    /// assert_eq!(Feature::from_column("collisions"), None); // an outcome count, not a feature
    /// assert!(Feature::ALL.iter().all(|&f| Feature::from_column(f.toposafe_name()) == Some(f)));
    /// ```
    pub fn from_column(name: &str) -> Option<Feature> {
        Feature::ALL
            .into_iter()
            .find(|f| f.toposafe_name() == name || f.paper_name() == Some(name))
    }
}

/// Which columns a model uses.
///
/// ```
/// use vocab::{Feature, FeatureSet};
/// assert_eq!(FeatureSet::Behavior.features(), &[Feature::SafetyMargin, Feature::Eta, Feature::Tau]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FeatureSet {
    /// The paper's 4 entropy statistics: mean, median, population std, IQR.
    Topological,
    /// The 4 statistics plus toposafe's extended ones (range, p10, p25, p75, p90, kurtosis, skewness,
    /// lag-1 autocorrelation).
    TopologicalExtended,
    /// The behaviour parameters (sigma = safety margin, eta, tau): the paper's baseline.
    Behavior,
}

impl FeatureSet {
    /// The features of this set, in model input order.
    ///
    /// ```
    /// use vocab::Feature::*;
    /// use vocab::FeatureSet;
    /// assert_eq!(
    ///     FeatureSet::Topological.features(),
    ///     &[MeanEntropy, MedianEntropy, StdEntropy, IqrEntropy]
    /// );
    /// // The extended set: the 4 statistics and 8 more, all 15 features but the 3 behaviour ones.
    /// assert_eq!(FeatureSet::TopologicalExtended.features().len(), 12);
    /// assert_eq!(
    ///     FeatureSet::TopologicalExtended.features()[..4],
    ///     FeatureSet::Topological.features()[..]
    /// );
    /// ```
    pub fn features(self) -> &'static [Feature] {
        match self {
            FeatureSet::Topological => &Feature::ALL[3..7],
            FeatureSet::TopologicalExtended => &Feature::ALL[3..],
            FeatureSet::Behavior => &Feature::ALL[..3],
        }
    }

    /// The CLI name (`topological`, `topological-extended`, `behavior`).
    ///
    /// ```
    /// use vocab::FeatureSet;
    /// assert_eq!(FeatureSet::TopologicalExtended.name(), "topological-extended");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            FeatureSet::Topological => "topological",
            FeatureSet::TopologicalExtended => "topological-extended",
            FeatureSet::Behavior => "behavior",
        }
    }
}

impl FeatureSet {
    /// The set whose CLI name is `name`.
    ///
    /// ```
    /// use vocab::FeatureSet;
    /// assert_eq!(FeatureSet::from_name("behavior"), Some(FeatureSet::Behavior));
    /// assert_eq!(FeatureSet::from_name("behaviour"), None); // exact CLI names only
    /// for s in [FeatureSet::Topological, FeatureSet::TopologicalExtended, FeatureSet::Behavior] {
    ///     assert_eq!(FeatureSet::from_name(s.name()), Some(s));
    /// }
    /// ```
    pub fn from_name(name: &str) -> Option<FeatureSet> {
        [
            FeatureSet::Topological,
            FeatureSet::TopologicalExtended,
            FeatureSet::Behavior,
        ]
        .into_iter()
        .find(|s| s.name() == name)
    }
}
