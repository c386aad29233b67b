//! Safety regions S(rho) = {x : rho_bar(x) > rho} and the classic / PS / CP pipeline that calibrates
//! them on the calibration part and evaluates them on the test part.

use super::conformal::{CpCalibration, QuantileRule, conformal};
use super::exchangeability::{EXCHANGEABILITY_LEVEL, ExchangeabilityCheck, check_exchangeability};
use super::metrics::Confusion;
use super::model::ScoreModel;
use super::scaling::{PsCalibration, PsIndex, probabilistic_scaling};
use crate::data::{Part, PartData, SplitData};
use crate::error::{Error, Result};
use serde::Serialize;

/// How a region's threshold was chosen.
///
/// ```
/// use safety::Method;
/// let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
/// assert_eq!(names, ["classic", "ps", "cp"]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// rho = 0: the plain SVM decision.
    Classic,
    /// Probabilistic scaling.
    Ps,
    /// Conformal prediction.
    Cp,
}

impl Method {
    /// The three methods, in the order of [`RegionsResult::evaluations`].
    pub const ALL: [Method; 3] = [Method::Classic, Method::Ps, Method::Cp];

    /// `classic`, `ps`, `cp`.
    ///
    /// ```
    /// assert_eq!(safety::Method::Cp.name(), "cp");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Method::Classic => "classic",
            Method::Ps => "ps",
            Method::Cp => "cp",
        }
    }

    /// The name reports print: "classic", "PS" or "CP".
    ///
    /// ```
    /// assert_eq!(safety::Method::Ps.label(), "PS");
    /// assert_eq!(safety::Method::Classic.label(), "classic");
    /// ```
    pub fn label(self) -> &'static str {
        match self {
            Method::Classic => "classic",
            Method::Ps => "PS",
            Method::Cp => "CP",
        }
    }
}

/// A safety region S(rho) = {x : rho_bar(x) > rho} (strict: a tie is outside).
///
/// ```
/// use safety::{Method, Region};
/// let region = Region {
///     method: Method::Ps,
///     rho: 0.3,
/// };
/// assert!(region.contains_score(0.4));
/// assert!(!region.contains_score(0.3)); // strict: a tie is outside
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Region {
    /// How `rho` was chosen.
    pub method: Method,
    /// Threshold on the score rho_bar (0 for the classic region).
    pub rho: f64,
}

impl Region {
    /// True when score rho_bar(x) is inside the region (predicted +1).
    ///
    /// ```
    /// use safety::{Method, Region};
    /// let classic = Region {
    ///     method: Method::Classic,
    ///     rho: 0.0,
    /// };
    /// assert_eq!(
    ///     [-0.1, 0.0, 0.1].map(|s| classic.contains_score(s)),
    ///     [false, false, true]
    /// );
    /// ```
    pub fn contains_score(&self, score: f64) -> bool {
        score > self.rho
    }

    /// True when x is inside the region of `model`.
    ///
    /// ```
    /// use safety::{Method, Region, ScoreModel};
    /// struct Shifted; // rho_bar(x) = x[0] - 0.5
    /// impl ScoreModel for Shifted {
    ///     fn score(&self, x: &[f64]) -> f64 {
    ///         x[0] - 0.5
    ///     }
    /// }
    /// let region = Region {
    ///     method: Method::Cp,
    ///     rho: 0.25,
    /// };
    /// assert!(region.contains(&Shifted, &[1.0])); // 0.5 > 0.25
    /// assert!(!region.contains(&Shifted, &[0.6])); // 0.1 <= 0.25
    /// ```
    pub fn contains(&self, model: &impl ScoreModel, x: &[f64]) -> bool {
        self.contains_score(model.score(x))
    }
}

/// Calibration settings.
///
/// ```
/// use safety::{PsIndex, QuantileRule, RegionConfig};
/// let config = RegionConfig {
///     epsilon: 0.05,
///     ps_index: PsIndex::Binomial { delta: 0.01 },
///     cp_rule: QuantileRule::OrderStatistic,
/// };
/// assert_eq!(config, RegionConfig::correct(0.05, 0.01));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RegionConfig {
    /// Target rate eps of bad outcomes inside the region, 0 < eps < 1.
    pub epsilon: f64,
    /// Which calibration point's score becomes the PS threshold.
    pub ps_index: PsIndex,
    /// Which quantile of the non-conformity scores becomes the CP threshold.
    pub cp_rule: QuantileRule,
}

impl RegionConfig {
    /// The correct rules: binomial PS index with confidence 1 - delta, exact CP order statistic.
    ///
    /// ```
    /// use safety::{PsIndex, QuantileRule, RegionConfig};
    /// let config = RegionConfig::correct(0.1, 0.05);
    /// assert_eq!(config.ps_index, PsIndex::Binomial { delta: 0.05 });
    /// assert_eq!(config.cp_rule, QuantileRule::OrderStatistic);
    /// ```
    pub fn correct(epsilon: f64, delta: f64) -> Self {
        RegionConfig {
            epsilon,
            ps_index: PsIndex::Binomial { delta },
            cp_rule: QuantileRule::OrderStatistic,
        }
    }

    /// The paper's rules (see [`crate::compat`]).
    ///
    /// ```
    /// use safety::{PsIndex, QuantileRule, RegionConfig};
    /// let config = RegionConfig::paper(0.1);
    /// assert_eq!(
    ///     (config.epsilon, config.ps_index, config.cp_rule),
    ///     (0.1, PsIndex::Paper, QuantileRule::NumpyLinear)
    /// );
    /// ```
    pub fn paper(epsilon: f64) -> Self {
        RegionConfig {
            epsilon,
            ps_index: PsIndex::Paper,
            cp_rule: QuantileRule::NumpyLinear,
        }
    }
}

/// One region evaluated on the test part.
///
/// ```
/// # use safety::{Outcome, PartData, ScoreModel, SplitData};
/// # struct Identity; // rho_bar(x) = x[0]
/// # impl ScoreModel for Identity {
/// #     fn score(&self, x: &[f64]) -> f64 {
/// #         x[0]
/// #     }
/// # }
/// # let part = |x: Vec<f64>, y: Vec<i8>| PartData {
/// #     rows: (0..x.len()).collect(),
/// #     run_ids: (0..x.len() as u64).collect(),
/// #     x: x.into_iter().map(|v| vec![v]).collect(),
/// #     y,
/// # };
/// # let calib_x: Vec<f64> = (0..20).map(|i| (i as f64 - 10.0) / 10.0).collect();
/// # let calib_y: Vec<i8> = (0..20)
/// #     .map(|i| if [1, 5, 8, 13].contains(&i) { -1 } else { 1 })
/// #     .collect();
/// # let data = SplitData {
/// #     features: vec![safety::Feature::SafetyMargin],
/// #     feature_names: vec!["safety_margin".into()],
/// #     label: Outcome::Safe,
/// #     train: part(calib_x.clone(), calib_y.clone()),
/// #     test: part(
/// #         vec![-0.5, 0.0, 0.2, 0.4, 0.7, 0.9],
/// #         vec![-1, 1, -1, 1, -1, 1],
/// #     ),
/// #     calib: part(calib_x, calib_y),
/// # };
/// use safety::{Method, RegionConfig, calibrate_and_evaluate};
/// // The data of `RegionsResult`'s example: the classic region S(0) on test scores
/// // -0.5 (-1), 0.0 (+1), 0.2 (-1), 0.4 (+1), 0.7 (-1), 0.9 (+1).
/// let result =
///     calibrate_and_evaluate(&Identity, &data, &RegionConfig::correct(0.2, 0.05)).unwrap();
/// let classic = result.evaluation(Method::Classic);
/// assert_eq!(classic.in_region, [false, false, true, true, true, true]); // 0.0 is a tie: outside
/// let c = classic.confusion;
/// assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 2, 1, 1));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// The region evaluated.
    pub region: Region,
    /// Per test row: inside the region (predicted +1)?
    pub in_region: Vec<bool>,
    /// Positive = +1 = good outcome.
    pub confusion: Confusion,
}

/// Calibrated regions and their test evaluation.
///
/// ```
/// use safety::{
///     Method, Outcome, PartData, RegionConfig, ScoreModel, SplitData, calibrate_and_evaluate,
/// };
/// struct Identity; // rho_bar(x) = x[0]
/// impl ScoreModel for Identity {
///     fn score(&self, x: &[f64]) -> f64 {
///         x[0]
///     }
/// }
/// let part = |x: Vec<f64>, y: Vec<i8>| PartData {
///     rows: (0..x.len()).collect(),
///     run_ids: (0..x.len() as u64).collect(),
///     x: x.into_iter().map(|v| vec![v]).collect(),
///     y,
/// };
/// // 20 calibration scores -1.0, -0.9, ..., 0.9; the bad ones (-1) are -0.9, -0.5, -0.2 and 0.3.
/// let calib_x: Vec<f64> = (0..20).map(|i| (i as f64 - 10.0) / 10.0).collect();
/// let calib_y: Vec<i8> = (0..20)
///     .map(|i| if [1, 5, 8, 13].contains(&i) { -1 } else { 1 })
///     .collect();
/// let data = SplitData {
///     features: vec![safety::Feature::SafetyMargin],
///     feature_names: vec!["safety_margin".into()],
///     label: Outcome::Safe,
///     train: part(calib_x.clone(), calib_y.clone()), // same class rates: no warning
///     test: part(
///         vec![-0.5, 0.0, 0.2, 0.4, 0.7, 0.9],
///         vec![-1, 1, -1, 1, -1, 1],
///     ),
///     calib: part(calib_x, calib_y),
/// };
/// let result =
///     calibrate_and_evaluate(&Identity, &data, &RegionConfig::correct(0.2, 0.05)).unwrap();
/// // PS: BinomialCDF(0; 20, 0.2) = 0.8^20 = 0.0115 <= 0.05 < CDF(1) = 0.0692, so r = 1 and
/// // rho_eps is the largest bad score, 0.3.
/// assert_eq!((result.ps.r, result.ps.rho_eps), (1, 0.3));
/// // CP: k = ceil(21 * 0.8) = 17; the 17th smallest of s = -y rho_bar is 0.6 (the +1 point at
/// // -0.6).
/// assert_eq!((result.cp.k, result.cp.rho_eps), (17, 0.6));
/// // On the test scores: PS keeps 0.4, 0.7, 0.9 (one -1), CP keeps 0.7, 0.9 (one -1).
/// let ps = result.evaluation(Method::Ps).confusion;
/// assert_eq!((ps.tp, ps.fp, ps.tn, ps.fn_), (2, 1, 2, 1));
/// let cp = result.evaluation(Method::Cp).confusion;
/// assert_eq!((cp.tp, cp.fp, cp.tn, cp.fn_), (1, 1, 2, 2));
/// assert_eq!(result.test_scores, [-0.5, 0.0, 0.2, 0.4, 0.7, 0.9]);
/// assert!(result.exchangeability.warnings.is_empty());
/// ```
#[derive(Debug, Clone)]
pub struct RegionsResult {
    /// The probabilistic-scaling calibration.
    pub ps: PsCalibration,
    /// The conformal calibration.
    pub cp: CpCalibration,
    /// rho_bar on the calibration rows (in `SplitData::calib` order).
    pub calib_scores: Vec<f64>,
    /// rho_bar on the test rows (in `SplitData::test` order).
    pub test_scores: Vec<f64>,
    /// Classic, PS, CP, in that order.
    pub evaluations: Vec<Evaluation>,
    /// Class rates of the training and calibration parts compared at [`EXCHANGEABILITY_LEVEL`],
    /// with warnings when the PS / CP guarantees are in doubt (for the caller to report).
    pub exchangeability: ExchangeabilityCheck,
}

impl RegionsResult {
    /// The evaluation of `method`.
    ///
    /// ```
    /// # use safety::{Outcome, PartData, ScoreModel, SplitData};
    /// # struct Identity;
    /// # impl ScoreModel for Identity {
    /// #     fn score(&self, x: &[f64]) -> f64 {
    /// #         x[0]
    /// #     }
    /// # }
    /// # let part = |x: Vec<f64>, y: Vec<i8>| PartData {
    /// #     rows: (0..x.len()).collect(),
    /// #     run_ids: (0..x.len() as u64).collect(),
    /// #     x: x.into_iter().map(|v| vec![v]).collect(),
    /// #     y,
    /// # };
    /// # let calib_x: Vec<f64> = (0..20).map(|i| (i as f64 - 10.0) / 10.0).collect();
    /// # let calib_y: Vec<i8> = (0..20)
    /// #     .map(|i| if [1, 5, 8, 13].contains(&i) { -1 } else { 1 })
    /// #     .collect();
    /// # let data = SplitData {
    /// #     features: vec![safety::Feature::SafetyMargin],
    /// #     feature_names: vec!["safety_margin".into()],
    /// #     label: Outcome::Safe,
    /// #     train: part(calib_x.clone(), calib_y.clone()),
    /// #     test: part(
    /// #         vec![-0.5, 0.0, 0.2, 0.4, 0.7, 0.9],
    /// #         vec![-1, 1, -1, 1, -1, 1],
    /// #     ),
    /// #     calib: part(calib_x, calib_y),
    /// # };
    /// use safety::{Method, RegionConfig, calibrate_and_evaluate};
    /// // The data of `RegionsResult`'s example.
    /// let result =
    ///     calibrate_and_evaluate(&Identity, &data, &RegionConfig::correct(0.2, 0.05)).unwrap();
    /// for method in Method::ALL {
    ///     assert_eq!(result.evaluation(method).region.method, method);
    /// }
    /// assert_eq!(result.evaluation(Method::Cp).region.rho, result.cp.rho_eps);
    /// ```
    pub fn evaluation(&self, method: Method) -> &Evaluation {
        &self.evaluations[method as usize]
    }
}

/// Scores calibration and test rows, calibrates PS and CP, and evaluates the three regions on the
/// test part. Also compares the class rates of the training and calibration parts
/// ([`RegionsResult::exchangeability`]). Errors: calibration errors of PS / CP, and a NaN or
/// infinite score ([`Error::NonFiniteScore`], naming part, row and run).
///
/// ```
/// use safety::{
///     Dataset, FeatureSet, LabelMapping, Method, Outcome, RegionConfig, SolverOptions, Split,
///     SplitData, SvmParams, calibrate_and_evaluate, fit_svm,
/// };
/// // 400 runs; a run collides (-1) when its safety margin is small, with a few exceptions.
/// let mut runs = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..400 {
///     let margin = (i * 37 % 400) as f64 / 400.0;
///     let collided = (margin < 0.3) != (i % 23 == 0);
///     runs += &format!("{i},{margin},{},0.5,{}\n", (i % 5) as f64 / 5.0, u8::from(collided));
/// }
/// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
/// let split = Split::random(dataset.len(), 42, None).unwrap();
/// let data =
///     SplitData::new(&dataset, &split, FeatureSet::Behavior, Outcome::Safe, LabelMapping::Correct)
///         .unwrap();
/// let model = fit_svm(
///     &data.train.x,
///     &data.train.y,
///     &data.feature_names,
///     &SvmParams::PAPER,
///     &SolverOptions::default(),
/// )
/// .unwrap();
/// let result = calibrate_and_evaluate(&model, &data, &RegionConfig::correct(0.1, 0.05)).unwrap();
/// // PS targets P(collision and inside the region) <= 10 %.
/// let ps = result.evaluation(Method::Ps);
/// assert_eq!(ps.region.rho, result.ps.rho_eps);
/// let c = ps.confusion;
/// assert_eq!(c.tp + c.fp + c.tn + c.fn_, data.test.len() as u64);
/// assert!(result.exchangeability.warnings.is_empty());
/// ```
pub fn calibrate_and_evaluate<M: ScoreModel + Sync>(
    model: &M,
    data: &SplitData,
    config: &RegionConfig,
) -> Result<RegionsResult> {
    let exchangeability =
        check_exchangeability(&data.train.y, &data.calib.y, EXCHANGEABILITY_LEVEL)?;
    let calib_scores = model.scores(&data.calib.x);
    require_finite(&calib_scores, &data.calib, Part::Calib)?;
    let ps = probabilistic_scaling(
        &calib_scores,
        &data.calib.y,
        config.epsilon,
        config.ps_index,
    )?;
    let cp = conformal(&calib_scores, &data.calib.y, config.epsilon, config.cp_rule)?;
    let test_scores = model.scores(&data.test.x);
    require_finite(&test_scores, &data.test, Part::Test)?;
    let evaluations = [
        (Method::Classic, 0.0),
        (Method::Ps, ps.rho_eps),
        (Method::Cp, cp.rho_eps),
    ]
    .into_iter()
    .map(|(method, rho)| {
        let region = Region { method, rho };
        let in_region: Vec<bool> = test_scores
            .iter()
            .map(|&s| region.contains_score(s))
            .collect();
        let confusion = Confusion::from_predictions(&data.test.y, &in_region);
        Evaluation {
            region,
            in_region,
            confusion,
        }
    })
    .collect();
    Ok(RegionsResult {
        ps,
        cp,
        calib_scores,
        test_scores,
        evaluations,
        exchangeability,
    })
}

fn require_finite(scores: &[f64], data: &PartData, part: Part) -> Result<()> {
    match scores.iter().position(|s| !s.is_finite()) {
        None => Ok(()),
        Some(row) => Err(Error::NonFiniteScore {
            part: part.name().into(),
            row,
            run: data.run_ids.get(row).copied(),
            value: scores[row],
        }),
    }
}
