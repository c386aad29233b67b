//! The adjustable classifier: a C-SVM with an RBF kernel, trained by libsvm's SMO (libsvm-rs).
//!
//! The paper's parametrisation (spec §6.1) is (sigma, eta, tau): K(x, x') = exp(-|x - x'|^2 /
//! (2 sigma^2)), i.e. gamma = 1 / (2 sigma^2); per-class box bounds C_+ = eta (1 - tau) for y = +1 and
//! C_- = eta tau for y = -1. sigma 0.5, eta 0.3, tau 0.5 is sklearn's SVC(C=0.15, gamma=2).

use super::model::KernelModel;
use crate::error::{Error, Result, fmt_num};
use libsvm_rs::{KernelType, SvmNode, SvmParameterBuilder, SvmProblem, SvmType};
use serde::{Deserialize, Serialize};

/// SVM hyper-parameters.
///
/// ```
/// use safety::SvmParams;
/// // The paper's (sigma 0.5, eta 0.3, tau 0.5) is sklearn's SVC(C = 0.15, gamma = 2).
/// let plain = SvmParams::Plain {
///     c: 0.15,
///     gamma: 2.0,
///     weight_pos: 1.0,
///     weight_neg: 1.0,
/// };
/// let paper = SvmParams::PAPER;
/// assert_eq!(
///     (paper.gamma(), paper.c_pos(), paper.c_neg()),
///     (plain.gamma(), plain.c_pos(), plain.c_neg())
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SvmParams {
    /// The paper's scalable-SVM parameters.
    Adjustable {
        /// Kernel width, in feature units (> 0, with 1/(2 sigma^2) finite and > 0).
        sigma: f64,
        /// Overall box bound, the paper's "C" (> 0).
        eta: f64,
        /// Class weighting, 0 < tau < 1: larger tau penalises errors on -1 points more.
        tau: f64,
    },
    /// libsvm/sklearn parameters.
    Plain {
        /// Box bound C (> 0).
        c: f64,
        /// RBF gamma, in inverse squared feature units (> 0).
        gamma: f64,
        /// Weight of class +1: C_+ = c weight_pos.
        weight_pos: f64,
        /// Weight of class -1: C_- = c weight_neg.
        weight_neg: f64,
    },
}

impl SvmParams {
    /// The paper's defaults: sigma 0.5, eta 0.3, tau 0.5.
    pub const PAPER: SvmParams = SvmParams::Adjustable {
        sigma: 0.5,
        eta: 0.3,
        tau: 0.5,
    };

    /// RBF gamma (1/m^2 in feature units).
    ///
    /// ```
    /// use safety::SvmParams;
    /// assert_eq!(SvmParams::PAPER.gamma(), 2.0); // 1 / (2 * 0.5^2)
    /// assert_eq!(
    ///     SvmParams::Adjustable {
    ///         sigma: 1.0,
    ///         eta: 0.3,
    ///         tau: 0.5
    ///     }
    ///     .gamma(),
    ///     0.5
    /// );
    /// ```
    pub fn gamma(&self) -> f64 {
        match *self {
            SvmParams::Adjustable { sigma, .. } => 1.0 / (2.0 * sigma * sigma),
            SvmParams::Plain { gamma, .. } => gamma,
        }
    }

    /// Box bound of the +1 (good outcome) class.
    ///
    /// ```
    /// use safety::SvmParams;
    /// assert_eq!(
    ///     SvmParams::Adjustable {
    ///         sigma: 0.5,
    ///         eta: 1.0,
    ///         tau: 0.25
    ///     }
    ///     .c_pos(),
    ///     0.75
    /// ); // eta (1 - tau)
    /// assert_eq!(
    ///     SvmParams::Plain {
    ///         c: 2.0,
    ///         gamma: 1.0,
    ///         weight_pos: 0.5,
    ///         weight_neg: 3.0
    ///     }
    ///     .c_pos(),
    ///     1.0
    /// );
    /// ```
    pub fn c_pos(&self) -> f64 {
        match *self {
            SvmParams::Adjustable { eta, tau, .. } => eta * (1.0 - tau),
            SvmParams::Plain { c, weight_pos, .. } => c * weight_pos,
        }
    }

    /// Box bound of the -1 class.
    ///
    /// ```
    /// use safety::SvmParams;
    /// assert_eq!(
    ///     SvmParams::Adjustable {
    ///         sigma: 0.5,
    ///         eta: 1.0,
    ///         tau: 0.25
    ///     }
    ///     .c_neg(),
    ///     0.25
    /// ); // eta tau
    /// assert_eq!(
    ///     SvmParams::Plain {
    ///         c: 2.0,
    ///         gamma: 1.0,
    ///         weight_pos: 0.5,
    ///         weight_neg: 3.0
    ///     }
    ///     .c_neg(),
    ///     6.0
    /// );
    /// ```
    pub fn c_neg(&self) -> f64 {
        match *self {
            SvmParams::Adjustable { eta, tau, .. } => eta * tau,
            SvmParams::Plain { c, weight_neg, .. } => c * weight_neg,
        }
    }

    /// Checks ranges: sigma, eta, C, gamma, weights > 0 and finite; tau in (0, 1); the derived gamma
    /// and box bounds C_+, C_- finite and > 0 (so an extreme sigma or eta is rejected here rather
    /// than giving libsvm an infinite gamma or a zero bound).
    ///
    /// ```
    /// use safety::SvmParams;
    /// assert!(SvmParams::PAPER.validate().is_ok());
    /// let tiny = SvmParams::Adjustable { sigma: 1e-200, eta: 0.3, tau: 0.5 };
    /// assert!(tiny.validate().unwrap_err().to_string().starts_with("sigma = 1e-200: gamma"));
    /// ```
    pub fn validate(&self) -> Result<()> {
        let positive = |name: &str, v: f64| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::Parameter {
                    name: name.into(),
                    value: fmt_num(v),
                    expected: "expected a finite number > 0".into(),
                })
            }
        };
        let usable = |v: f64| v.is_finite() && v > 0.0;
        match *self {
            SvmParams::Adjustable { sigma, eta, tau } => {
                positive("sigma", sigma)?;
                let gamma = self.gamma();
                if !usable(gamma) {
                    return Err(Error::Parameter {
                        name: "sigma".into(),
                        value: fmt_num(sigma),
                        expected: format!(
                            "gamma = 1/(2 sigma^2) = {} is not a finite number > 0; expected \
                             about {SIGMA_RANGE}",
                            fmt_num(gamma)
                        ),
                    });
                }
                positive("eta", eta)?;
                if !(tau > 0.0 && tau < 1.0) {
                    return Err(Error::Parameter {
                        name: "tau".into(),
                        value: fmt_num(tau),
                        expected: "expected 0 < tau < 1".into(),
                    });
                }
                if !(usable(self.c_pos()) && usable(self.c_neg())) {
                    return Err(Error::Parameter {
                        name: "eta".into(),
                        value: fmt_num(eta),
                        expected: format!(
                            "the box bounds C_+ = eta (1 - tau) = {} and C_- = eta tau = {} must \
                             be finite numbers > 0",
                            fmt_num(self.c_pos()),
                            fmt_num(self.c_neg())
                        ),
                    });
                }
            }
            SvmParams::Plain {
                c,
                gamma,
                weight_pos,
                weight_neg,
            } => {
                positive("C", c)?;
                positive("gamma", gamma)?;
                positive("weight of class +1", weight_pos)?;
                positive("weight of class -1", weight_neg)?;
                if !(usable(self.c_pos()) && usable(self.c_neg())) {
                    return Err(Error::Parameter {
                        name: "C".into(),
                        value: fmt_num(c),
                        expected: format!(
                            "the box bounds C_+ = C weight_pos = {} and C_- = C weight_neg = {} \
                             must be finite numbers > 0",
                            fmt_num(self.c_pos()),
                            fmt_num(self.c_neg())
                        ),
                    });
                }
            }
        }
        Ok(())
    }
}

/// Solver settings (libsvm's).
///
/// ```
/// use safety::{ScoreModel, SolverOptions, SvmParams, fit_svm};
/// let defaults = SolverOptions::default();
/// assert_eq!(
///     (defaults.tol, defaults.cache_mb, defaults.shrinking),
///     (1e-3, 200.0, true)
/// );
/// // A tighter tolerance on two separated clusters (+1 at 1, -1 at 0).
/// let x = vec![vec![0.0], vec![0.1], vec![0.9], vec![1.0]];
/// let y = [-1, -1, 1, 1];
/// let options = SolverOptions {
///     tol: 1e-6,
///     ..SolverOptions::default()
/// };
/// let model = fit_svm(&x, &y, &["x".to_string()], &SvmParams::PAPER, &options).unwrap();
/// assert!(model.score(&[1.0]) > 0.0 && model.score(&[0.0]) < 0.0);
/// assert!(
///     fit_svm(
///         &x,
///         &y,
///         &["x".to_string()],
///         &SvmParams::PAPER,
///         &SolverOptions {
///             tol: 0.0,
///             ..options
///         }
///     )
///     .is_err()
/// );
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SolverOptions {
    /// Stopping tolerance of SMO (libsvm `-e`, sklearn `tol`; default 1e-3).
    pub tol: f64,
    /// Kernel cache in MB (sklearn's default 200).
    pub cache_mb: f64,
    /// libsvm's shrinking heuristic (default on, as in sklearn).
    pub shrinking: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            tol: 1e-3,
            cache_mb: 200.0,
            shrinking: true,
        }
    }
}

/// Fits the SVM on `x` (rows in `feature_names` order) and ±1 labels `y` (+1 = good outcome).
/// The result's score is positive on the +1 side whatever libsvm's internal label order.
///
/// Errors: parameters out of range ([`SvmParams::validate`], `tol`, `cache_mb`), fewer than two
/// classes, a row without one value per feature name, a training row with |x|^2 above
/// f64::MAX / 4 ([`Error::FeatureRange`]; libsvm's kernel would overflow to NaN), and a solution
/// that fails [`KernelModel::validate`].
///
/// ```
/// use safety::{ScoreModel, SolverOptions, SvmParams, fit_svm};
/// // Good outcome (+1) when the first feature is large.
/// let x: Vec<Vec<f64>> = (0..40).map(|i| vec![i as f64 / 40.0, (i % 7) as f64 / 7.0]).collect();
/// let y: Vec<i8> = x.iter().map(|r| if r[0] > 0.5 { 1 } else { -1 }).collect();
/// let names = ["margin".to_string(), "noise".to_string()];
/// let model = fit_svm(&x, &y, &names, &SvmParams::PAPER, &SolverOptions::default()).unwrap();
/// assert!(model.score(&[0.95, 0.5]) > 0.0 && model.score(&[0.05, 0.5]) < 0.0);
/// ```
pub fn fit_svm(
    x: &[Vec<f64>],
    y: &[i8],
    feature_names: &[String],
    params: &SvmParams,
    options: &SolverOptions,
) -> Result<KernelModel> {
    params.validate()?;
    for (name, v) in [("tol", options.tol), ("cache_mb", options.cache_mb)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::Parameter {
                name: name.into(),
                value: fmt_num(v),
                expected: "expected a finite number > 0".into(),
            });
        }
    }
    let n_pos = y.iter().filter(|&&v| v > 0).count();
    if x.is_empty() || x.len() != y.len() || n_pos == 0 || n_pos == y.len() {
        return Err(Error::Parameter {
            name: "training labels".into(),
            value: format!("{} rows, {n_pos} of class +1", y.len()),
            expected: "expected rows of both classes".into(),
        });
    }
    check_training_rows(x, feature_names)?;
    libsvm_rs::set_quiet(true);
    let problem = SvmProblem {
        labels: y.iter().map(|&v| f64::from(v)).collect(),
        instances: x.iter().map(|row| to_nodes(row)).collect(),
    };
    let equal = params.c_pos() == params.c_neg();
    let mut builder = SvmParameterBuilder::new()
        .svm_type(SvmType::CSvc)
        .kernel_type(KernelType::Rbf)
        .gamma(params.gamma())
        .eps(options.tol)
        .cache_size(options.cache_mb)
        .shrinking(options.shrinking)
        .c(if equal { params.c_pos() } else { 1.0 });
    if !equal {
        builder = builder.weight(1, params.c_pos()).weight(-1, params.c_neg());
    }
    let param = builder.build().map_err(|e| Error::Parameter {
        name: "SVM parameters".into(),
        value: format!("{params:?}"),
        expected: e.to_string(),
    })?;
    let model = libsvm_rs::train::svm_train(&problem, &param);
    // libsvm's decision value is positive for model.label[0]; make +1 the positive side.
    let sign = if model.label.first() == Some(&1) {
        1.0
    } else {
        -1.0
    };
    let d = feature_names.len().max(x[0].len());
    let support = model
        .sv
        .iter()
        .map(|nodes| {
            let mut v = vec![0.0; d];
            for n in nodes {
                v[(n.index - 1) as usize] = n.value;
            }
            v
        })
        .collect();
    let model = KernelModel {
        source: "libsvm".into(),
        feature_names: feature_names.to_vec(),
        gamma: params.gamma(),
        b: -sign * model.rho[0],
        scale: 1.0,
        support,
        coef: model.sv_coef[0].iter().map(|c| sign * c).collect(),
    };
    model.validate()?;
    Ok(model)
}

/// The approximate sigma range for which gamma = 1/(2 sigma^2) is a finite number > 0.
const SIGMA_RANGE: &str = "5.3e-155 < sigma < 9.5e153";

/// libsvm computes |x_i - x_j|^2 as |x_i|^2 + |x_j|^2 - 2 x_i.x_j: finite when every |x|^2 is at
/// most a quarter of f64::MAX.
const MAX_SQUARED_NORM: f64 = f64::MAX / 4.0;

/// Every row has one value per feature, all finite, with a squared norm libsvm's kernel can use.
fn check_training_rows(x: &[Vec<f64>], feature_names: &[String]) -> Result<()> {
    let d = feature_names.len();
    for (i, row) in x.iter().enumerate() {
        if row.len() != d {
            return Err(Error::Parameter {
                name: format!("training row {i}"),
                value: format!("{} values", row.len()),
                expected: format!("expected one value per feature name ({d})"),
            });
        }
        let norm2: f64 = row.iter().map(|v| v * v).sum();
        if norm2.is_nan() || norm2 > MAX_SQUARED_NORM {
            let j = (0..d)
                .max_by(|&a, &b| row[a].abs().total_cmp(&row[b].abs()))
                .expect("a row with a non-finite norm has values");
            return Err(Error::FeatureRange {
                part: "training".into(),
                row: i,
                column: feature_names[j].clone(),
                value: row[j],
                expected: format!(
                    "the RBF kernel needs |x|^2 <= {MAX_SQUARED_NORM:.1e} for every training \
                     row, i.e. |value| below about {:.1e} / sqrt({d}); rescale the features",
                    MAX_SQUARED_NORM.sqrt()
                ),
            });
        }
    }
    Ok(())
}

fn to_nodes(row: &[f64]) -> Vec<SvmNode> {
    row.iter()
        .enumerate()
        .map(|(j, &value)| SvmNode {
            index: j as i32 + 1,
            value,
        })
        .collect()
}
