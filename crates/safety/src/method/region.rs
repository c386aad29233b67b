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
    pub fn name(self) -> &'static str {
        match self {
            Method::Classic => "classic",
            Method::Ps => "ps",
            Method::Cp => "cp",
        }
    }
}

/// A safety region S(rho) = {x : rho_bar(x) > rho} (strict: a tie is outside).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Region {
    /// How `rho` was chosen.
    pub method: Method,
    /// Threshold on the score rho_bar (0 for the classic region).
    pub rho: f64,
}

impl Region {
    /// True when score rho_bar(x) is inside the region (predicted +1).
    pub fn contains_score(&self, score: f64) -> bool {
        score > self.rho
    }

    /// True when x is inside the region of `model`.
    pub fn contains(&self, model: &impl ScoreModel, x: &[f64]) -> bool {
        self.contains_score(model.score(x))
    }
}

/// Calibration settings.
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
    pub fn correct(epsilon: f64, delta: f64) -> Self {
        RegionConfig {
            epsilon,
            ps_index: PsIndex::Binomial { delta },
            cp_rule: QuantileRule::OrderStatistic,
        }
    }

    /// The paper's rules (see [`crate::compat`]).
    pub fn paper(epsilon: f64) -> Self {
        RegionConfig {
            epsilon,
            ps_index: PsIndex::Paper,
            cp_rule: QuantileRule::NumpyLinear,
        }
    }
}

/// One region evaluated on the test part.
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
