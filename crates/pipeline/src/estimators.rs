//! The method's estimators on in-memory rows, for front ends shaped like scikit-learn (the
//! Python package): fit the adjustable RBF-SVM, calibrate a safety region on scores, fit
//! SkopeRules, explain a region's decision with Anchors. Each is the function the file-based
//! commands call (`regions`, `rules skope`, `rules anchors`); errors are bad input naming the
//! parameter or row.
//!
//! Conventions: labels are ±1 with +1 = the good outcome (safe / efficient / compliant); a
//! model's score is larger for more confidently +1; a region is {x : score(x) > rho}.

use crate::error::{Error, Result};
use safety::{Method, RegionConfig};
use vocab::Compat;

pub use rules::anchors::{AnchorConfig, AnchorExplainer, Explanation};
pub use rules::skope::{MaxSamples, OobMode, SkopeParams, SkopeRules};
pub use rules::{FlatRows, Rule, RuleSet};
pub use safety::{KernelModel, ScoreModel};

/// Fits the RBF-SVM on rows `x` (one `Vec` per row, columns named `names`) and labels `y`
/// (±1), as `toposafe regions` does.
///
/// ```
/// use pipeline::estimators::{ScoreModel, fit_svm};
/// let x: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64 / 40.0]).collect();
/// let y: Vec<i8> = x.iter().map(|r| if r[0] > 0.5 { 1 } else { -1 }).collect();
/// let m = fit_svm(&x, &y, &["margin".into()], &pipeline::SvmParams::PAPER, &Default::default()).unwrap();
/// assert!(m.score(&[0.9]) > 0.0 && m.score(&[0.1]) < 0.0);
/// ```
pub fn fit_svm(
    x: &[Vec<f64>],
    y: &[i8],
    names: &[String],
    params: &safety::SvmParams,
    options: &safety::SolverOptions,
) -> Result<KernelModel> {
    check_labels(y)?;
    safety::fit_svm(x, y, names, params, options).map_err(Error::bad_input)
}

/// The paper's exported SVM: an `<exp>_svm_params.json` with `<exp>_train_alpha.csv` beside it.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let e = pipeline::estimators::load_paper_model(&dir.path().join("x_svm_params.json")).unwrap_err();
/// assert!(e.is_bad_input());
/// ```
pub fn load_paper_model(path: &std::path::Path) -> Result<KernelModel> {
    safety::load_paper_model(path).map_err(Error::bad_input)
}

/// A calibrated region: its method and threshold rho (the region is {x : score(x) > rho}), and
/// what the guarantee rests on.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The method (classic: rho = 0, no guarantee).
    pub method: Method,
    /// The threshold.
    pub rho: f64,
    /// Target rate of bad outcomes inside the region.
    pub epsilon: f64,
    /// PS only: the guarantee holds with probability at least 1 - delta (None under the paper's
    /// index, which has none).
    pub delta: Option<f64>,
    /// Calibration points.
    pub n_calib: usize,
}

/// Calibrates a region of `method` on the calibration part's scores and labels (±1), with the
/// rules of `compat` (see [`crate::regions::region_config`]): probabilistic scaling at
/// confidence 1 - `delta`, or conformal prediction.
///
/// ```
/// use pipeline::estimators::calibrate;
/// use pipeline::Method;
/// // 100 calibration points: scores 0..99, the 10 lowest bad.
/// let scores: Vec<f64> = (0..100).map(f64::from).collect();
/// let y: Vec<i8> = (0..100).map(|i| if i < 10 { -1 } else { 1 }).collect();
/// let cp = calibrate(&scores, &y, Method::Cp, vocab::Compat::Correct, 0.1, 1e-6).unwrap();
/// // By hand: the non-conformity scores -y s are -99..-10 (good) and 0..9 (bad); CP takes the
/// // ceil(101 * 0.9) = 91st smallest, 0. The region {s > 0} keeps the bad points scored 1..9
/// // inside: 9 of 100, within epsilon.
/// assert_eq!(cp.rho, 0.0);
/// let classic = calibrate(&scores, &y, Method::Classic, vocab::Compat::Correct, 0.1, 1e-6).unwrap();
/// assert_eq!(classic.rho, 0.0);
/// ```
pub fn calibrate(
    scores: &[f64],
    y: &[i8],
    method: Method,
    compat: Compat,
    epsilon: f64,
    delta: f64,
) -> Result<Calibration> {
    check_labels(y)?;
    if scores.len() != y.len() {
        return Err(Error::BadInput(format!(
            "{} scores for {} labels; expected one score per label",
            scores.len(),
            y.len()
        )));
    }
    let config: RegionConfig = crate::regions::region_config(compat, epsilon, delta);
    let (rho, delta) = match method {
        Method::Classic => (0.0, None),
        Method::Ps => {
            let ps = safety::probabilistic_scaling(scores, y, epsilon, config.ps_index)
                .map_err(Error::bad_input)?;
            (ps.rho_eps, ps.delta)
        }
        Method::Cp => {
            let cp =
                safety::conformal(scores, y, epsilon, config.cp_rule).map_err(Error::bad_input)?;
            (cp.rho_eps, None)
        }
    };
    Ok(Calibration {
        method,
        rho,
        epsilon,
        delta,
        n_calib: y.len(),
    })
}

/// Fits SkopeRules on rows `x` with `target` flagging the class the rules scope (e.g. `y == -1`
/// for rules of the bad outcome), as `toposafe rules skope` does for each of its targets.
///
/// ```
/// use pipeline::estimators::{SkopeParams, skope_fit};
/// let x: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64]).collect();
/// let target: Vec<bool> = (0..40).map(|i| i >= 30).collect();
/// let model = skope_fit(&x, &target, &["x".into()], &SkopeParams::default()).unwrap();
/// assert!(model.rules.iter().all(|r| r.precision >= 0.5));
/// ```
pub fn skope_fit(
    x: &[Vec<f64>],
    target: &[bool],
    names: &[String],
    params: &SkopeParams,
) -> Result<SkopeRules> {
    SkopeRules::fit(x, target, names, params).map_err(Error::bad_input)
}

/// Explains why the region {x : `model`(x) > `rho`} labels `point` as it does, with an anchor
/// (anchor-exp's algorithm, `config`'s grid and thresholds) over the training rows the explainer
/// was built on. `seed` and `index` name the RNG stream (the same pair gives the same anchor).
///
/// ```
/// use pipeline::estimators::{AnchorConfig, AnchorExplainer, explain_region, fit_svm};
/// let x: Vec<Vec<f64>> = (0..200).map(|i| vec![(i % 20) as f64 / 20.0, (i / 20) as f64 / 10.0]).collect();
/// let y: Vec<i8> = x.iter().map(|r| if r[0] > 0.5 { 1 } else { -1 }).collect();
/// let names = vec!["a".to_string(), "b".to_string()];
/// let m = fit_svm(&x, &y, &names, &pipeline::SvmParams::PAPER, &Default::default()).unwrap();
/// let flat: Vec<f64> = x.concat();
/// let ex = AnchorExplainer::new(names, &flat).unwrap();
/// let e = explain_region(&ex, &m, 0.0, &[0.9, 0.5], &AnchorConfig::default(), 0, 0).unwrap();
/// assert_eq!(e.label, 1);
/// ```
pub fn explain_region(
    explainer: &AnchorExplainer,
    model: &KernelModel,
    rho: f64,
    point: &[f64],
    config: &AnchorConfig,
    seed: u64,
    index: u64,
) -> Result<Explanation> {
    let classify = |row: &[f64]| -> i8 { if model.score(row) > rho { 1 } else { -1 } };
    explainer
        .explain(point, &classify, config, seed, index)
        .map_err(Error::bad_input)
}

fn check_labels(y: &[i8]) -> Result<()> {
    if let Some(i) = y.iter().position(|&v| v != 1 && v != -1) {
        return Err(Error::BadInput(format!(
            "label {i} is {}; expected +1 (the good outcome) or -1",
            y[i]
        )));
    }
    Ok(())
}
