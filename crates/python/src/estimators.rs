//! The estimators' native halves: the RBF-SVM (`KernelModel`), region calibration, SkopeRules,
//! rules (`Rule`) and the Anchors explainer, through `pipeline::estimators`. The package's
//! scikit-learn-shaped classes (`toposafe.AdjustableSVM`, `SafetyRegion`, `SkopeRules`,
//! `AnchorsExplainer`) hold these and convert DataFrames; the method is all in the pipeline.

use crate::errors;
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods};
use pipeline::estimators::{self as est, ScoreModel};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Rows of a C-contiguous (n, features) float64 array.
fn rows(x: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<Vec<f64>>> {
    let w = x.shape()[1];
    let flat = x
        .as_slice()
        .map_err(|_| errors::value("X must be a C-contiguous float64 array"))?;
    if w == 0 {
        return Ok(vec![Vec::new(); x.shape()[0]]);
    }
    Ok(flat.chunks_exact(w).map(<[f64]>::to_vec).collect())
}

fn labels(y: &PyReadonlyArray1<'_, i8>) -> PyResult<Vec<i8>> {
    Ok(y.as_array().iter().copied().collect())
}

fn compat(name: &str) -> PyResult<vocab::Compat> {
    match name {
        "correct" => Ok(vocab::Compat::Correct),
        "paper" => Ok(vocab::Compat::Paper),
        other => Err(errors::value(format!(
            "compat {other:?}; expected None (the correct method) or \"paper\""
        ))),
    }
}

/// A fitted RBF-SVM: score(x) = b + scale * sum_i coef_i exp(-gamma |x - sv_i|^2), larger = more
/// confidently +1 (the good outcome).
#[pyclass(module = "toposafe._native", frozen)]
pub struct KernelModel(pub est::KernelModel);

#[pymethods]
impl KernelModel {
    /// Fits on X (n, features) and y (+1 / -1). `params`: sigma, eta, tau (the adjustable SVM) or
    /// c, gamma, weight_pos, weight_neg (plain libsvm).
    #[staticmethod]
    #[pyo3(signature = (x, y, names, sigma, eta, tau, c, gamma, weight_pos, weight_neg, tol, cache_mb))]
    #[allow(clippy::too_many_arguments)]
    fn fit(
        py: Python<'_>,
        x: PyReadonlyArray2<'_, f64>,
        y: PyReadonlyArray1<'_, i8>,
        names: Vec<String>,
        sigma: f64,
        eta: f64,
        tau: f64,
        c: Option<f64>,
        gamma: Option<f64>,
        weight_pos: f64,
        weight_neg: f64,
        tol: f64,
        cache_mb: f64,
    ) -> PyResult<Self> {
        let params = match (c, gamma) {
            (Some(c), Some(gamma)) => pipeline::SvmParams::Plain {
                c,
                gamma,
                weight_pos,
                weight_neg,
            },
            (None, None) => pipeline::SvmParams::Adjustable { sigma, eta, tau },
            _ => return Err(errors::value("C and gamma go together (the plain SVM)")),
        };
        let options = pipeline::SolverOptions {
            tol,
            cache_mb,
            ..Default::default()
        };
        let (x, y) = (rows(&x)?, labels(&y)?);
        let model = crate::bridge::run(py, 1, None, |_| {
            est::fit_svm(&x, &y, &names, &params, &options).map_err(errors::pipeline)
        })?;
        Ok(KernelModel(model))
    }

    /// The paper's exported SVM: an `<exp>_svm_params.json` with `<exp>_train_alpha.csv` beside it.
    #[staticmethod]
    fn load_paper(path: std::path::PathBuf) -> PyResult<Self> {
        est::load_paper_model(&path)
            .map(KernelModel)
            .map_err(errors::pipeline)
    }

    /// The model as JSON (toposafe's model.json).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.0).map_err(|e| errors::value(e.to_string()))
    }

    /// A model from [`KernelModel::to_json`]'s JSON (or a `toposafe regions` model.json).
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        let m: est::KernelModel =
            serde_json::from_str(text).map_err(|e| errors::value(format!("model JSON: {e}")))?;
        m.validate()
            .map_err(|e| errors::pipeline(pipeline::Error::bad_input(e)))?;
        Ok(KernelModel(m))
    }

    /// Scores of the rows of X (n, features), in parallel.
    fn decision_function<'py>(
        &self,
        py: Python<'py>,
        x: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let want = self.0.feature_names.len();
        if x.shape()[1] != want {
            return Err(errors::value(format!(
                "X has {} columns; the model was fitted on {want} ({})",
                x.shape()[1],
                self.0.feature_names.join(", ")
            )));
        }
        let x = rows(&x)?;
        let scores = crate::bridge::run(py, 0, None, |_| Ok(self.0.scores(&x)))?;
        Ok(PyArray1::from_vec(py, scores))
    }

    /// Feature names, in column order.
    #[getter]
    fn feature_names(&self) -> Vec<String> {
        self.0.feature_names.clone()
    }

    /// Number of support vectors.
    #[getter]
    fn n_support(&self) -> usize {
        self.0.support.len()
    }
}

/// Calibrates a region of `method` ("classic", "ps" or "cp") on calibration scores and labels.
#[pyfunction]
pub fn calibrate<'py>(
    py: Python<'py>,
    scores: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, i8>,
    method: &str,
    compat_name: &str,
    epsilon: f64,
    delta: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let method = match method {
        "classic" => pipeline::Method::Classic,
        "ps" => pipeline::Method::Ps,
        "cp" => pipeline::Method::Cp,
        other => {
            return Err(errors::value(format!(
                "method {other:?}; expected \"ps\" (probabilistic scaling), \"cp\" (conformal prediction) or \"classic\""
            )));
        }
    };
    let scores: Vec<f64> = scores.as_array().iter().copied().collect();
    let c = est::calibrate(
        &scores,
        &labels(&y)?,
        method,
        compat(compat_name)?,
        epsilon,
        delta,
    )
    .map_err(errors::pipeline)?;
    let d = PyDict::new(py);
    d.set_item("method", c.method.name())?;
    d.set_item("rho", c.rho)?;
    d.set_item("epsilon", c.epsilon)?;
    d.set_item("delta", c.delta)?;
    d.set_item("n_calib", c.n_calib)?;
    Ok(d)
}

/// A conjunction of conditions `feature <= t` / `feature > t` over named columns.
#[pyclass(module = "toposafe._native", frozen)]
pub struct Rule {
    rule: est::Rule,
    names: Vec<String>,
}

#[pymethods]
impl Rule {
    /// Parses `text` in the paper's form (`x <= 1.5 and y > 2`) over columns `names`.
    #[staticmethod]
    fn parse(text: &str, names: Vec<String>) -> PyResult<Self> {
        let rule = est::Rule::parse(text, &names)
            .map_err(|e| errors::pipeline(pipeline::Error::bad_input(e)))?;
        Ok(Rule { rule, names })
    }

    /// The rule in the paper's form, thresholds at full precision (or `decimals`).
    #[pyo3(signature = (decimals=None))]
    fn text(&self, decimals: Option<usize>) -> String {
        self.rule.display_with(decimals)
    }

    fn __str__(&self) -> String {
        self.rule.to_string()
    }

    fn __repr__(&self) -> String {
        format!("Rule({:?})", self.rule.to_string())
    }

    /// The columns the rule is written over, in the order `evaluate` expects them.
    #[getter]
    fn feature_names(&self) -> Vec<String> {
        self.names.clone()
    }

    /// Number of conditions (0: the empty rule, true everywhere).
    fn __len__(&self) -> usize {
        self.rule.len()
    }

    /// True for the rows of X (n, len(feature_names)) the rule covers.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        x: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let x = rows(&x)?;
        let covered = self
            .rule
            .evaluate(x.as_slice())
            .map_err(|e| errors::pipeline(pipeline::Error::bad_input(e)))?;
        Ok(PyArray1::from_vec(py, covered))
    }
}

/// A fitted SkopeRules model: its rules (best first) scope the rows whose target flag was true.
#[pyclass(module = "toposafe._native", frozen)]
pub struct SkopeModel(est::SkopeRules);

#[pymethods]
impl SkopeModel {
    /// Fits on X and the target flags (the class the rules describe).
    #[staticmethod]
    #[pyo3(signature = (x, target, names, precision_min, recall_min, n_estimators, max_samples, max_depth, max_depth_duplication, max_features, min_samples_split, bootstrap, random_state, compat_name))]
    #[allow(clippy::too_many_arguments)]
    fn fit(
        py: Python<'_>,
        x: PyReadonlyArray2<'_, f64>,
        target: PyReadonlyArray1<'_, bool>,
        names: Vec<String>,
        precision_min: f64,
        recall_min: f64,
        n_estimators: usize,
        max_samples: f64,
        max_depth: Vec<Option<usize>>,
        max_depth_duplication: Option<usize>,
        max_features: f64,
        min_samples_split: usize,
        bootstrap: bool,
        random_state: u32,
        compat_name: &str,
    ) -> PyResult<Self> {
        let params = est::SkopeParams {
            precision_min,
            recall_min,
            n_estimators,
            max_samples: est::MaxSamples::Fraction(max_samples),
            max_depths: max_depth,
            max_depth_duplication,
            max_features,
            min_samples_split,
            bootstrap,
            seed: random_state,
            oob: pipeline::skope::oob_mode(compat(compat_name)?),
            ..est::SkopeParams::default()
        };
        let x = rows(&x)?;
        let target: Vec<bool> = target.as_array().iter().copied().collect();
        let model = crate::bridge::run(py, 1, None, |_| {
            est::skope_fit(&x, &target, &names, &params).map_err(errors::pipeline)
        })?;
        Ok(SkopeModel(model))
    }

    /// The kept rules, best first: (Rule, precision, recall, support) with the out-of-bag
    /// precision and recall averaged over the trees that produced the rule.
    fn rules(&self) -> Vec<(Rule, f64, f64, usize)> {
        self.0
            .rules
            .iter()
            .map(|r| {
                (
                    Rule {
                        rule: r.rule.clone(),
                        names: self.0.feature_names.clone(),
                    },
                    r.precision,
                    r.recall,
                    r.support,
                )
            })
            .collect()
    }

    /// skope-rules' score of each row of X: the sum of the precisions of the rules covering it.
    fn decision_function<'py>(
        &self,
        py: Python<'py>,
        x: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let x = rows(&x)?;
        let scores = self
            .0
            .decision_function(x.as_slice())
            .map_err(|e| errors::pipeline(pipeline::Error::bad_input(e)))?;
        Ok(PyArray1::from_vec(py, scores))
    }
}

/// Anchors over training rows: explains a region's label of single points.
#[pyclass(module = "toposafe._native", frozen)]
pub struct Explainer {
    explainer: est::AnchorExplainer,
    config: est::AnchorConfig,
}

#[pymethods]
impl Explainer {
    /// Built on the training rows X (n, features) named `names`; `threshold`, `beam_size` and
    /// `grid` ("quartiles", "deciles" or a number of quantiles) default as `toposafe rules anchors`.
    #[new]
    #[pyo3(signature = (x, names, threshold, beam_size, grid, compat_name))]
    fn new(
        x: PyReadonlyArray2<'_, f64>,
        names: Vec<String>,
        threshold: Option<f64>,
        beam_size: Option<usize>,
        grid: Option<&str>,
        compat_name: &str,
    ) -> PyResult<Self> {
        let bad = |e| errors::pipeline(pipeline::Error::bad_input(e));
        let grid = grid
            .map(pipeline::Discretization::parse)
            .transpose()
            .map_err(bad)?;
        let mut settings = pipeline::border_anchors::AnchorSettings::new(
            compat(compat_name)?,
            threshold,
            beam_size,
            grid,
        )
        .map_err(bad)?;
        settings.for_features(names.len());
        let flat = x
            .as_slice()
            .map_err(|_| errors::value("X must be a C-contiguous float64 array"))?;
        let explainer = est::AnchorExplainer::new(names, flat).map_err(bad)?;
        Ok(Explainer {
            explainer,
            config: settings.config,
        })
    }

    /// The anchor of `point` under the region {score > rho} of `model`: a dict with the rule, the
    /// label (+1 inside), precision, coverage, and the validity check on fresh samples.
    #[pyo3(signature = (model, rho, point, seed, index))]
    fn explain<'py>(
        &self,
        py: Python<'py>,
        model: &KernelModel,
        rho: f64,
        point: PyReadonlyArray1<'py, f64>,
        seed: u64,
        index: u64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let point: Vec<f64> = point.as_array().iter().copied().collect();
        let e = crate::bridge::run(py, 1, None, |_| {
            est::explain_region(
                &self.explainer,
                &model.0,
                rho,
                &point,
                &self.config,
                seed,
                index,
            )
            .map_err(errors::pipeline)
        })?;
        let d = PyDict::new(py);
        d.set_item(
            "rule",
            Rule {
                rule: e.rule.clone(),
                names: self.explainer.feature_names().to_vec(),
            },
        )?;
        d.set_item("label", e.label)?;
        d.set_item("precision", e.precision)?;
        d.set_item("coverage", e.coverage)?;
        d.set_item("valid", e.valid)?;
        if let Some(v) = &e.validation {
            d.set_item("validation_samples", v.samples)?;
            d.set_item("validation_precision", v.precision)?;
            d.set_item("validation_lower_bound", v.lower_bound)?;
            d.set_item("validation_confidence", v.confidence)?;
        }
        d.set_item("text", e.display())?;
        Ok(d)
    }
}

/// One part of a split: (X, y, run ids).
type Part<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyArray1<i8>>,
    Bound<'py, PyArray1<u64>>,
);

/// The feature names and the named parts of a split.
type Loaded<'py> = (Vec<String>, Vec<(&'static str, Part<'py>)>);

/// The train / test / calibration parts of a runs table, as `toposafe regions` loads them
/// (`--dataset`, `--split-dir` or `--seed` / `--stratify`, `--label`, `--features`).
#[pyfunction]
#[pyo3(signature = (dataset, split_dir, seed, stratify, label, features))]
pub fn load_split<'py>(
    py: Python<'py>,
    dataset: std::path::PathBuf,
    split_dir: Option<std::path::PathBuf>,
    seed: Option<u64>,
    stratify: bool,
    label: &str,
    features: &str,
) -> PyResult<Loaded<'py>> {
    let label = vocab::Outcome::from_name(label).ok_or_else(|| {
        errors::value(format!(
            "label {label:?}; expected \"safe\", \"efficient\" or \"compliant\""
        ))
    })?;
    let features = vocab::FeatureSet::from_name(features).ok_or_else(|| {
        errors::value(format!(
            "features {features:?}; expected \"topological\", \"topological-extended\" or \"behavior\""
        ))
    })?;
    let selection = pipeline::data::DataSelection {
        dataset,
        split_dir,
        seed,
        stratify,
        label,
        features,
    };
    let (_, data) = selection
        .load(vocab::LabelMapping::Correct)
        .map_err(errors::pipeline)?;
    let w = data.feature_names.len();
    let mut parts = Vec::new();
    for (name, part) in [
        ("train", &data.train),
        ("test", &data.test),
        ("calib", &data.calib),
    ] {
        let flat: Vec<f64> = part.x.concat();
        let x = PyArray1::from_vec(py, flat)
            .reshape([part.x.len(), w])?
            .into_any();
        let y = PyArray1::from_vec(py, part.y.clone());
        let ids = PyArray1::from_vec(py, part.run_ids.clone());
        parts.push((name, (x, y, ids)));
    }
    Ok((data.feature_names, parts))
}

/// The confusion counts of labels `y` (+1 = positive) against `inside` (the positive
/// prediction), as `toposafe regions` counts its metrics.csv.
#[pyfunction]
pub fn confusion<'py>(
    py: Python<'py>,
    y: PyReadonlyArray1<'py, i8>,
    inside: PyReadonlyArray1<'py, bool>,
) -> PyResult<Bound<'py, PyDict>> {
    let (y, inside) = (labels(&y)?, inside.as_array().to_vec());
    if y.len() != inside.len() {
        return Err(errors::value(format!(
            "{} labels for {} predictions",
            y.len(),
            inside.len()
        )));
    }
    let c = vocab::Confusion::from_predictions(&y, &inside);
    let d = PyDict::new(py);
    for (k, v) in [("TP", c.tp), ("FP", c.fp), ("TN", c.tn), ("FN", c.fn_)] {
        d.set_item(k, v)?;
    }
    Ok(d)
}
