//! Score models: rho_bar(x), the adjustable classifier's score. Larger = more confidently the good
//! outcome (+1); a region is S(rho) = {x : rho_bar(x) > rho}.

use crate::data::paper_model::{PaperSvm, read_paper_svm, read_paper_svm_from_readers};
use crate::error::{Error, Result, fmt_num};
use serde::{Deserialize, Serialize};
use std::io::Read;
use std::path::Path;

/// Anything that scores a feature vector. +1 (good outcome) is on the positive side.
///
/// ```
/// use safety::ScoreModel;
/// /// rho_bar(x) = x[0] - 0.5: +1 (good) when the first feature exceeds 0.5.
/// struct Shifted;
/// impl ScoreModel for Shifted {
///     fn score(&self, x: &[f64]) -> f64 {
///         x[0] - 0.5
///     }
/// }
/// assert_eq!(Shifted.score(&[0.75]), 0.25);
/// assert_eq!(Shifted.scores(&[vec![1.0], vec![0.0]]), [0.5, -0.5]); // input order
/// ```
pub trait ScoreModel {
    /// rho_bar(x) for one feature vector (in the model's feature order, one value per feature).
    fn score(&self, x: &[f64]) -> f64;

    /// Scores of many points (parallel; result order = input order, bit-identical for any thread
    /// count).
    fn scores(&self, xs: &[Vec<f64>]) -> Vec<f64>
    where
        Self: Sync,
    {
        use rayon::prelude::*;
        xs.par_iter().map(|x| self.score(x)).collect()
    }
}

/// An RBF kernel expansion: rho_bar(x) = b + scale * sum_i coef_i exp(-gamma |x - sv_i|^2).
/// For a libsvm fit, scale = 1 and coef_i = y_i a_i; for the paper's exported model, scale = eta
/// and coef_i = y_i alpha_i (spec §6.3).
///
/// ```
/// use safety::{KernelModel, ScoreModel};
/// // One support vector at 0 with coefficient 1: rho_bar(x) = -0.5 + exp(-x^2).
/// let model = KernelModel {
///     source: "hand".into(),
///     feature_names: vec!["margin".into()],
///     gamma: 1.0,
///     b: -0.5,
///     scale: 1.0,
///     support: vec![vec![0.0]],
///     coef: vec![1.0],
/// };
/// assert_eq!(model.score(&[0.0]), 0.5); // -0.5 + exp(0)
/// assert_eq!(model.score(&[1.0]), -0.5 + (-1.0f64).exp()); // -0.13: outside S(0)
/// ```
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct KernelModel {
    /// Where the model came from (`libsvm` or `paper-osqp`).
    pub source: String,
    /// Input feature names, in order.
    pub feature_names: Vec<String>,
    /// RBF width, in inverse squared feature units: K(x, x') = exp(-gamma |x - x'|^2);
    /// gamma = 1 / (2 sigma^2).
    pub gamma: f64,
    /// Offset b.
    pub b: f64,
    /// Multiplier of the kernel sum.
    pub scale: f64,
    /// Support vectors, in `feature_names` order and the features' units.
    pub support: Vec<Vec<f64>>,
    /// Signed dual coefficients, one per support vector (positive pulls toward +1).
    pub coef: Vec<f64>,
}

impl ScoreModel for KernelModel {
    fn score(&self, x: &[f64]) -> f64 {
        let mut sum = 0.0;
        for (sv, &c) in self.support.iter().zip(&self.coef) {
            let d2: f64 = sv.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            sum += c * (-self.gamma * d2).exp();
        }
        self.b + self.scale * sum
    }
}

impl KernelModel {
    /// Checks that rho_bar(x) is finite for every finite x: gamma finite and > 0 (so gamma |x - sv|^2
    /// is never 0 * inf), b, scale, coefficients and support vectors finite, one coefficient per
    /// support vector, one value per feature name in each support vector, and
    /// |b| + |scale| sum_i |coef_i| finite (each kernel value lies in [0, 1], so that bounds |rho_bar|).
    ///
    /// ```
    /// use safety::KernelModel;
    /// let model = KernelModel {
    ///     source: "hand".into(),
    ///     feature_names: vec!["margin".into()],
    ///     gamma: 1.0,
    ///     b: -0.5,
    ///     scale: 1.0,
    ///     support: vec![vec![0.0]],
    ///     coef: vec![1.0],
    /// };
    /// assert!(model.validate().is_ok());
    /// let flat = KernelModel {
    ///     gamma: 0.0,
    ///     ..model.clone()
    /// };
    /// assert_eq!(
    ///     flat.validate().unwrap_err().to_string(),
    ///     "gamma = 0: expected a finite number > 0"
    /// );
    /// let short = KernelModel {
    ///     coef: vec![],
    ///     ..model
    /// };
    /// assert_eq!(
    ///     short.validate().unwrap_err().to_string(),
    ///     "coef = 0 coefficients: expected one per support vector (1)"
    /// );
    /// ```
    pub fn validate(&self) -> Result<()> {
        let invalid = |name: String, value: String, expected: &str| {
            Err(Error::Parameter {
                name,
                value,
                expected: expected.to_string(),
            })
        };
        if !(self.gamma.is_finite() && self.gamma > 0.0) {
            return invalid(
                "gamma".into(),
                fmt_num(self.gamma),
                "expected a finite number > 0",
            );
        }
        for (name, v) in [("b", self.b), ("scale", self.scale)] {
            if !v.is_finite() {
                return invalid(name.into(), fmt_num(v), "expected a finite number");
            }
        }
        if self.coef.len() != self.support.len() {
            return invalid(
                "coef".into(),
                format!("{} coefficients", self.coef.len()),
                &format!("expected one per support vector ({})", self.support.len()),
            );
        }
        let d = self.feature_names.len();
        for (i, (sv, c)) in self.support.iter().zip(&self.coef).enumerate() {
            if sv.len() != d {
                return invalid(
                    format!("support vector {i}"),
                    format!("{} values", sv.len()),
                    &format!("expected one per feature name ({d})"),
                );
            }
            if let Some(v) = sv.iter().chain([c]).find(|v| !v.is_finite()) {
                return invalid(
                    format!("support vector {i} or its coefficient"),
                    fmt_num(*v),
                    "expected finite numbers",
                );
            }
        }
        let bound =
            self.b.abs() + self.scale.abs() * self.coef.iter().map(|c| c.abs()).sum::<f64>();
        if !bound.is_finite() {
            return invalid(
                "coef".into(),
                format!("|b| + |scale| sum |coef_i| = {}", fmt_num(bound)),
                "expected a finite bound, else rho_bar can overflow",
            );
        }
        Ok(())
    }

    /// The paper's exported SVM as a kernel expansion: gamma = 1/(2 sigma^2), scale = eta,
    /// coef_i = alpha_i y_i.
    ///
    /// ```
    /// use safety::KernelModel;
    /// use safety::paper_model::PaperSvm;
    /// let svm = PaperSvm {
    ///     sigma: 0.5,
    ///     eta: 0.3,
    ///     b: 0.1,
    ///     features: vec!["Eta".into()],
    ///     x: vec![vec![0.2], vec![0.8]],
    ///     y: vec![1, -1],
    ///     alpha: vec![0.2, 0.4],
    /// };
    /// let model = KernelModel::from_paper(svm);
    /// // gamma = 1 / (2 * 0.5^2) = 2; coef = alpha_i y_i.
    /// assert_eq!((model.gamma, model.scale, model.b), (2.0, 0.3, 0.1));
    /// assert_eq!(model.coef, [0.2, -0.4]);
    /// assert_eq!(model.source, "paper-osqp");
    /// ```
    pub fn from_paper(svm: PaperSvm) -> KernelModel {
        let coef = svm
            .alpha
            .iter()
            .zip(&svm.y)
            .map(|(&a, &y)| a * f64::from(y))
            .collect();
        KernelModel {
            source: "paper-osqp".into(),
            feature_names: svm.features,
            gamma: 1.0 / (2.0 * svm.sigma * svm.sigma),
            b: svm.b,
            scale: svm.eta,
            support: svm.x,
            coef,
        }
    }
}

/// Loads the paper's exported model from `<exp>_svm_params.json` and the `<exp>_train_alpha.csv`
/// beside it ([`read_paper_svm`] lists the checks). The kernel uses the exported sigma
/// (gamma = 1/(2 sigma^2)). See [`load_paper_model_from_readers`] for an example.
///
/// ```
/// use safety::{ScoreModel, load_paper_model};
/// let dir = std::env::temp_dir().join(format!(
///     "safety-doc-load-paper-model-{}",
///     std::process::id()
/// ));
/// std::fs::create_dir_all(&dir).unwrap();
/// let params = dir.join("m_svm_params.json");
/// std::fs::write(
///     &params,
///     r#"{"sigma": 0.5, "eta": 0.3, "b": -0.05, "n_train": 2, "features": ["Eta"]}"#,
/// )
/// .unwrap();
/// std::fs::write(
///     dir.join("m_train_alpha.csv"),
///     "Eta,y,alpha\n0.1,-1,0.5\n0.9,1,0.5\n",
/// )
/// .unwrap();
/// let model = load_paper_model(&params).unwrap();
/// // rho_bar(0.9) = b + eta (-0.5 exp(-2 * 0.8^2) + 0.5 exp(0))
/// //              = -0.05 + 0.3 (0.5 - 0.5 e^-1.28) = 0.058.
/// let expected = -0.05 + 0.3 * (0.5 - 0.5 * (-1.28f64).exp());
/// assert!((model.score(&[0.9]) - expected).abs() < 1e-12);
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn load_paper_model(params_path: &Path) -> Result<KernelModel> {
    read_paper_svm(params_path).map(KernelModel::from_paper)
}

/// [`load_paper_model`] from readers (the JSON and the alpha CSV); the names stand for the two files
/// in messages. The same checks apply: the alpha file must hold exactly the `n_train` rows and the
/// `features` the JSON declares.
///
/// ```
/// use safety::{ScoreModel, load_paper_model_from_readers};
/// let params = r#"{"kernel": "gaussian", "sigma": 0.5, "eta": 0.3, "b": -0.05, "n_train": 2,
///                  "features": ["SafetyMargin", "Eta", "Tau"]}"#;
/// let alpha = "SafetyMargin,Eta,Tau,y,alpha\n0.1,0.5,0.5,-1,0.5\n0.9,0.5,0.5,1,0.5\n";
/// let load = |alpha: &str| {
///     load_paper_model_from_readers("m_svm_params.json", params.as_bytes(), "m_alpha.csv", alpha.as_bytes())
/// };
/// let model = load(alpha).unwrap();
/// // rho_bar(x) = b + eta sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)): +1 near the safe run.
/// assert!(model.score(&[0.9, 0.5, 0.5]) > 0.0 && model.score(&[0.1, 0.5, 0.5]) < 0.0);
/// let truncated = "SafetyMargin,Eta,Tau,y,alpha\n0.1,0.5,0.5,-1,0.5\n";
/// assert_eq!(
///     load(truncated).unwrap_err().to_string(),
///     "m_alpha.csv: 1 data rows, but m_svm_params.json declares n_train = 2"
/// );
/// ```
pub fn load_paper_model_from_readers(
    params_name: impl AsRef<Path>,
    params: impl Read,
    alpha_name: impl AsRef<Path>,
    alpha: impl Read,
) -> Result<KernelModel> {
    read_paper_svm_from_readers(params_name, params, alpha_name, alpha).map(KernelModel::from_paper)
}
