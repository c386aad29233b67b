//! Result types of the compliant analysis (default mode): regions for "no collision and no
//! deadlock" with a stated guarantee, the box rule, and the calibrated box. Positive = +1 =
//! compliant; counts are on the test part of the deadlock configuration's runs.

use super::{Counts, MethodDef, Stage};
use safety::Method;
use serde::{Deserialize, Serialize};

/// How a compliant region was built.
///
/// ```
/// use pipeline::results::Construction;
/// assert_eq!(Construction::Intersection.name(), "safe ∩ efficient regions, each at ε/2");
/// assert_eq!(serde_json::to_string(&Construction::BalancedSvm).unwrap(), "\"balanced_svm\"");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Construction {
    /// A safe region and an efficient region, fitted and calibrated on the same runs at ε/2
    /// each; P(not compliant, x in S) <= ε by the union bound (PS: confidence 1 - 2δ).
    Intersection,
    /// One SVM trained on the compliant label with class costs set for its imbalance
    /// (τ = the training share of compliant runs, so C₊ n₊ = C₋ n₋), calibrated at ε.
    BalancedSvm,
    /// One SVM trained on the compliant label with the paper's costs (η 0.3, τ 0.5), at ε.
    PaperCostSvm,
}

impl Construction {
    /// Readable name.
    ///
    /// ```
    /// assert_eq!(pipeline::results::Construction::PaperCostSvm.name(), "compliant SVM, paper's costs (τ 0.5)");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Construction::Intersection => "safe ∩ efficient regions, each at ε/2",
            Construction::BalancedSvm => "compliant SVM, balanced costs",
            Construction::PaperCostSvm => "compliant SVM, paper's costs (τ 0.5)",
        }
    }
}

/// One compliant region on the test part.
///
/// ```
/// use pipeline::results::{CompliantRegion, Construction, Counts};
/// let r = CompliantRegion {
///     construction: Construction::Intersection,
///     method: safety::Method::Ps,
///     counts: Counts { tp: 30, fp: 5, tn: 60, fn_: 5 },
///     kept: true,
/// };
/// assert_eq!(r.violation_rate(), 0.05); // FP / n
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompliantRegion {
    /// How it was built.
    pub construction: Construction,
    /// PS or CP calibration.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// On the test part, positive = compliant.
    pub counts: Counts,
    /// The construction the report keeps (the others are the measured alternatives).
    pub kept: bool,
}

impl CompliantRegion {
    /// P̂(not compliant and x in S) on test: FP / n.
    ///
    /// See [`CompliantRegion`] for an example.
    pub fn violation_rate(&self) -> f64 {
        violation_rate(&self.counts)
    }
}

/// FP / n: the measured joint rate of bad outcomes inside a region or box (NaN for no row).
///
/// ```
/// use pipeline::results::{Counts, violation_rate};
/// assert_eq!(violation_rate(&Counts { tp: 3, fp: 1, tn: 4, fn_: 2 }), 0.1);
/// ```
pub fn violation_rate(c: &Counts) -> f64 {
    c.fp as f64 / (c.tp + c.fp + c.tn + c.fn_) as f64
}

/// A box rule on test: `lo < feature <= hi` for each bounded feature (open sides are ±inf).
///
/// ```
/// use pipeline::results::{BoxRule, Counts};
/// let b = BoxRule {
///     features: vec!["meanEntropy".into(), "medianEntropy".into()],
///     lo: vec![2.6, f64::NEG_INFINITY],
///     hi: vec![2.75, 2.74],
///     closed: false,
///     counts: Counts { tp: 26, fp: 9, tn: 56, fn_: 9 },
/// };
/// assert_eq!(b.display(), "2.60000 < meanEntropy <= 2.75000 AND medianEntropy <= 2.74000");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BoxRule {
    /// Feature names, one per bound pair.
    pub features: Vec<String>,
    /// Lower bounds, feature units.
    #[serde(with = "crate::exact")]
    pub lo: Vec<f64>,
    /// Upper bounds, feature units.
    #[serde(with = "crate::exact")]
    pub hi: Vec<f64>,
    /// Both bounds inclusive (`lo <= x <= hi`, the paper's form) instead of `lo < x <= hi`.
    pub closed: bool,
    /// On the test part, positive = compliant.
    pub counts: Counts,
}

impl BoxRule {
    /// The rule, 5 decimals (2 for the paper's closed boxes), open sides left out.
    ///
    /// See [`BoxRule`] for an example.
    pub fn display(&self) -> String {
        let d = if self.closed { 2 } else { 5 };
        let lo_op = if self.closed { "<=" } else { "<" };
        self.features
            .iter()
            .zip(self.lo.iter().zip(&self.hi))
            .filter_map(
                |(name, (&lo, &hi))| match (lo.is_finite(), hi.is_finite()) {
                    (true, true) => Some(format!("{lo:.d$} {lo_op} {name} <= {hi:.d$}")),
                    (true, false) => Some(format!(
                        "{name} {} {lo:.d$}",
                        if self.closed { ">=" } else { ">" }
                    )),
                    (false, true) => Some(format!("{name} <= {hi:.d$}")),
                    (false, false) => None,
                },
            )
            .collect::<Vec<_>>()
            .join(" AND ")
    }
}

/// The box grown or shrunk by t units, t set on the calibration part.
///
/// ```
/// use pipeline::results::{BoxRule, CalibratedBox, Counts};
/// let b = CalibratedBox {
///     method: safety::Method::Cp,
///     t: -0.25,
///     unit: vec![0.04, 0.04],
///     rule: BoxRule {
///         features: vec!["m".into()],
///         lo: vec![1.0],
///         hi: vec![2.0],
///         closed: false,
///         counts: Counts { tp: 1, fp: 0, tn: 1, fn_: 0 },
///     },
///     bound: 0.12,
/// };
/// assert_eq!(b.rule.counts.fp, 0);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibratedBox {
    /// PS or CP.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// Growth in units (negative: shrunk), = -ρ_ε of the box's score.
    #[serde(with = "crate::exact")]
    pub t: f64,
    /// The unit per feature (training standard deviation), feature units.
    #[serde(with = "crate::exact")]
    pub unit: Vec<f64>,
    /// The calibrated box (open: lo < x < hi) with its test counts.
    pub rule: BoxRule,
    /// ε + 2.33 sqrt(ε(1-ε)/n_test): the measured violation rate may exceed ε by sampling error
    /// up to this (one-sided 99 %).
    #[serde(with = "crate::exact")]
    pub bound: f64,
}

/// The compliant analysis of one run (default mode).
///
/// ```
/// use pipeline::results::{CompliantAnalysis, Stage};
/// let a = CompliantAnalysis {
///     epsilon: 0.1,
///     delta: 1e-6,
///     distribution: "the deadlock configuration's runs".into(),
///     regions: Stage::NotRun("one class".into()),
///     box_rule: Stage::NotRun("one class".into()),
///     paper_rule: None,
///     calibrated: Stage::NotRun("no box".into()),
/// };
/// assert!(a.regions.as_done().is_none());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompliantAnalysis {
    /// ε of every guarantee.
    #[serde(with = "crate::exact")]
    pub epsilon: f64,
    /// δ of PS.
    #[serde(with = "crate::exact")]
    pub delta: f64,
    /// On which runs the guarantees hold.
    pub distribution: String,
    /// Every construction, PS and CP.
    pub regions: Stage<Vec<CompliantRegion>>,
    /// The box fitted on the training part (joint rate <= ε there), on test.
    pub box_rule: Stage<BoxRule>,
    /// The paper's PS compliant rule evaluated on the same test part, when the features exist.
    pub paper_rule: Option<BoxRule>,
    /// The box's nested family calibrated by PS and CP.
    pub calibrated: Stage<Vec<CalibratedBox>>,
}
