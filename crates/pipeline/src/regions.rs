//! The safety-region stage: fit (or load) the adjustable SVM, calibrate the probabilistic-scaling
//! and conformal regions, evaluate classic / PS / CP on the test part, and render the result files
//! (`model.json`, `regions.json`, `metrics.csv`, `metrics.md`, `predictions.csv`).
//! Positive class everywhere: +1 = the good outcome of the label (inside the region).

use crate::data::DataSelection;
use crate::data::check_open_unit;
use crate::error::{Error, Result};
use safety::{
    Confusion, KernelModel, Method, Part, RegionConfig, RegionsResult, SolverOptions, Split,
    SplitData, SplitOrigin, SvmParams,
};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use vocab::Compat;

/// What `toposafe regions` computes (its flags, parsed).
///
/// ```
/// use pipeline::data::DataSelection;
/// use pipeline::regions::{ModelSource, RegionsRequest, run};
/// use safety::{SolverOptions, SvmParams};
///
/// let req = RegionsRequest {
///     data: DataSelection {
///         dataset: "runs.csv".into(),
///         split_dir: None,
///         seed: None,
///         stratify: false,
///         label: vocab::Outcome::Safe,
///         features: vocab::FeatureSet::Behavior,
///     },
///     epsilon: 1.5,
///     delta: 1e-6,
///     compat: vocab::Compat::Correct,
///     model: ModelSource::Fit { params: SvmParams::PAPER, options: SolverOptions::default() },
/// };
/// // Values are checked before any file is read.
/// assert_eq!(run(&req).unwrap_err().to_string(), "--epsilon 1.5: expected 0 < epsilon < 1");
/// ```
#[derive(Clone, Debug)]
pub struct RegionsRequest {
    /// The data.
    pub data: DataSelection,
    /// Target rate of bad outcomes inside the region, 0 < eps < 1.
    pub epsilon: f64,
    /// Confidence parameter of probabilistic scaling.
    pub delta: f64,
    /// Correct method or the paper's.
    pub compat: Compat,
    /// Where the SVM comes from.
    pub model: ModelSource,
}

/// Where a region's SVM comes from.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::regions::{ModelSource, model_for};
/// use safety::{SolverOptions, SvmParams};
/// use vocab::{FeatureSet, LabelMapping, Outcome};
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 20 runs; runs 0..6 collide (-1, the bad outcome), the other 14 are safe (+1).
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     csv += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let (_, data) = pipeline::data::load_split_data(
///     &dataset, None, None, true, Outcome::Safe, FeatureSet::Behavior, LabelMapping::Correct,
/// )
/// .unwrap();
/// // Fitted: sigma 0.5 gives gamma = 1 / (2 * 0.5^2) = 2.
/// let fit = ModelSource::Fit { params: SvmParams::PAPER, options: SolverOptions::default() };
/// let model = model_for(&fit, &data).unwrap();
/// assert_eq!((model.source.as_str(), model.gamma), ("libsvm", 2.0));
/// // The paper's topological SVM does not take behaviour features.
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let file = ModelSource::File(published.models().join("ExpTopologicalCollision_svm_params.json"));
/// assert!(model_for(&file, &data).unwrap_err().to_string().contains("differ from the requested feature set"));
/// ```
#[derive(Clone, Debug)]
pub enum ModelSource {
    /// The paper's exported SVM (`<exp>_svm_params.json` + `<exp>_train_alpha.csv`).
    File(PathBuf),
    /// Fitted on the training part with libsvm.
    Fit {
        /// Hyper-parameters.
        params: SvmParams,
        /// Solver settings.
        options: SolverOptions,
    },
}

/// The regions stage's result and its files, rendered.
///
/// ```
/// use pipeline::data::DataSelection;
/// use pipeline::regions::{ModelSource, RegionsRequest, run};
/// use safety::{SolverOptions, SvmParams};
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 300 runs: a collision whenever the safety margin is below 0.2 m, or for every 7th run.
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..300 {
///     let sigma = 0.5 * i as f64 / 300.0;
///     let collisions = u32::from(sigma < 0.2 || i % 7 == 0);
///     csv += &format!("{i},{sigma},{},{},{collisions}\n", 0.3 + 0.05 * (i % 9) as f64, 0.2 + 0.1 * (i % 5) as f64);
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let req = RegionsRequest {
///     data: DataSelection {
///         dataset,
///         split_dir: None,
///         seed: Some(0),
///         stratify: false,
///         label: vocab::Outcome::Safe,
///         features: vocab::FeatureSet::Behavior,
///     },
///     epsilon: 0.1,
///     delta: 1e-6,
///     compat: vocab::Compat::Correct,
///     model: ModelSource::Fit { params: SvmParams::PAPER, options: SolverOptions::default() },
/// };
/// let out = run(&req).unwrap();
/// let names: Vec<&str> = out.files.iter().map(|(n, _)| *n).collect();
/// assert_eq!(names, ["model.json", "regions.json", "metrics.csv", "metrics.md", "predictions.csv"]);
/// let text = |name: &str| String::from_utf8(out.files.iter().find(|f| f.0 == name).unwrap().1.clone()).unwrap();
/// // One prediction per test run: floor(300 * 10 %) = 30, after the header.
/// assert_eq!(text("predictions.csv").lines().count(), 31);
/// assert_eq!(out.result.test_scores.len(), 30);
/// // A header and the three methods.
/// assert_eq!(text("metrics.csv").lines().count(), 4);
/// let regions: serde_json::Value = serde_json::from_str(&text("regions.json")).unwrap();
/// assert_eq!(regions["positive_class"], "+1 = safe (no collision)");
/// ```
#[derive(Debug, Clone)]
pub struct RegionsOutput {
    /// The model used.
    pub model: KernelModel,
    /// Calibrated regions and their test evaluation.
    pub result: RegionsResult,
    /// The result files: (name, bytes), in writing order.
    pub files: Vec<(&'static str, Vec<u8>)>,
    /// Why the region's guarantee may not hold (the training and calibration parts' class rates
    /// differ beyond sampling error, or the calibration part has no bad outcome), readable; also
    /// in `regions.json`.
    pub warnings: Vec<String>,
}

/// The SVM of `source` for `data`: loaded (its features checked against `data`'s) or fitted on
/// the training part (which must hold both classes).
///
/// ```
/// use pipeline::regions::{ModelSource, model_for};
/// use safety::{SolverOptions, SvmParams};
/// use vocab::{FeatureSet, LabelMapping, Outcome};
///
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 20 runs, none collides: the training part holds only +1 (safe) runs.
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     csv += &format!("{i},{},0.5,0.5,0\n", i as f64 / 20.0);
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let (_, data) = pipeline::data::load_split_data(
///     &dataset, None, None, false, Outcome::Safe, FeatureSet::Behavior, LabelMapping::Correct,
/// )
/// .unwrap();
/// let fit = ModelSource::Fit { params: SvmParams::PAPER, options: SolverOptions::default() };
/// let e = model_for(&fit, &data).unwrap_err();
/// assert!(e.is_bad_input() && e.to_string().contains("single class"), "{e}");
/// ```
pub fn model_for(source: &ModelSource, data: &SplitData) -> Result<KernelModel> {
    match source {
        ModelSource::File(path) => {
            let model = safety::load_paper_model(path).map_err(Error::bad_input)?;
            check_model_features(&model, data, path)?;
            Ok(model)
        }
        ModelSource::Fit { params, options } => {
            data.require_both_classes(Part::Train)
                .map_err(Error::bad_input)?;
            safety::fit_svm(
                &data.train.x,
                &data.train.y,
                &data.feature_names,
                params,
                options,
            )
            .map_err(Error::bad_input)
        }
    }
}

/// The region rules of `compat`: the paper's PS index and numpy CP quantile, or the correct
/// binomial index (confidence 1 − `delta`) and exact order statistic.
///
/// ```
/// use pipeline::regions::region_config;
/// use safety::{PsIndex, QuantileRule};
/// use vocab::Compat;
///
/// let paper = region_config(Compat::Paper, 0.1, 1e-6);
/// assert_eq!((paper.epsilon, paper.ps_index, paper.cp_rule), (0.1, PsIndex::Paper, QuantileRule::NumpyLinear));
/// let correct = region_config(Compat::Correct, 0.1, 1e-6);
/// assert_eq!(correct.ps_index, PsIndex::Binomial { delta: 1e-6 });
/// assert_eq!(correct.cp_rule, QuantileRule::OrderStatistic);
/// ```
pub fn region_config(compat: Compat, epsilon: f64, delta: f64) -> RegionConfig {
    if compat.is_paper() {
        RegionConfig::paper(epsilon)
    } else {
        RegionConfig::correct(epsilon, delta)
    }
}

/// Runs the regions stage of `req` and renders its files.
///
/// ```
/// use pipeline::data::DataSelection;
/// use pipeline::regions::*;
/// let published = pipeline::published::Published::resolve(&pipeline::published::Source::Embedded).unwrap();
/// let folder = published.folder("ExpTopologicalCollision");
/// let req = RegionsRequest {
///     data: DataSelection {
///         dataset: folder.join("dataset.csv"),
///         split_dir: Some(folder.to_path_buf()),
///         seed: None,
///         stratify: false,
///         label: vocab::Outcome::Safe,
///         features: vocab::FeatureSet::Topological,
///     },
///     epsilon: 0.1,
///     delta: 1e-6,
///     compat: vocab::Compat::Paper,
///     model: ModelSource::File(published.models().join("ExpTopologicalCollision_svm_params.json")),
/// };
/// let out = run(&req).unwrap();
/// // The paper's PS threshold for the topological collision experiment (its notebook: 0.42341).
/// assert!((out.result.ps.rho_eps - 0.42341).abs() < 5e-6);
/// ```
pub fn run(req: &RegionsRequest) -> Result<RegionsOutput> {
    let mapping = req.compat.svm_labels(req.data.label);
    check_open_unit("epsilon", req.epsilon)?;
    check_open_unit("delta", req.delta)?;
    if let ModelSource::Fit { params, .. } = &req.model {
        params.validate().map_err(Error::bad_input)?;
    }
    let (split, data) = req.data.load(mapping)?;
    let model = model_for(&req.model, &data)?;
    let config = region_config(req.compat, req.epsilon, req.delta);
    let result =
        safety::calibrate_and_evaluate(&model, &data, &config).map_err(Error::bad_input)?;
    let (params, options, from_file) = match &req.model {
        ModelSource::File(p) => (
            serde_json::Value::Null,
            serde_json::Value::Null,
            Some(p.display().to_string()),
        ),
        ModelSource::Fit { params, options } => (json!(params), json!(options), None),
    };
    let model_json = serde_json::to_vec_pretty(&json!({
        "params": params,
        "solver": options,
        "from_file": from_file,
        "model": model,
    }))?;
    let warnings: Vec<String> = result
        .exchangeability
        .warnings
        .iter()
        .map(|w| w.to_string())
        .collect();
    let regions = regions_json(req, &data, &split, &result, &model, &warnings)?;
    let metrics_csv = metrics_csv(&result);
    let metrics_md = metrics_md(&result, &data);
    let predictions = predictions_csv(&data, &result);
    Ok(RegionsOutput {
        warnings,
        files: vec![
            ("model.json", model_json),
            ("regions.json", regions),
            ("metrics.csv", metrics_csv.into_bytes()),
            ("metrics.md", metrics_md.into_bytes()),
            ("predictions.csv", predictions.into_bytes()),
        ],
        model,
        result,
    })
}

/// Checks that the model's inputs are the requested feature set, in order (names may be paper or toposafe).
///
/// ```
/// use pipeline::regions::check_model_features;
/// use safety::KernelModel;
/// use std::path::Path;
/// use vocab::{FeatureSet, LabelMapping, Outcome};
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 20 runs; runs 0..6 collide (-1, the bad outcome), the other 14 are safe (+1).
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     csv += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let (_, data) = pipeline::data::load_split_data(
///     &dataset, None, None, true, Outcome::Safe, FeatureSet::Behavior, LabelMapping::Correct,
/// )
/// .unwrap();
/// let model = |names: [&str; 3]| KernelModel {
///     source: "hand".into(),
///     feature_names: names.map(String::from).to_vec(),
///     gamma: 2.0,
///     b: 0.0,
///     scale: 1.0,
///     support: vec![vec![0.0; 3]],
///     coef: vec![1.0],
/// };
/// let path = Path::new("m_svm_params.json");
/// // The paper's column names are the same features.
/// assert!(check_model_features(&model(["SafetyMargin", "Eta", "Tau"]), &data, path).is_ok());
/// // The order matters.
/// let e = check_model_features(&model(["eta", "safety_margin", "tau"]), &data, path).unwrap_err();
/// assert_eq!(
///     e.to_string(),
///     "m_svm_params.json: model features [eta, safety_margin, tau] differ from the requested feature set [safety_margin, eta, tau]"
/// );
/// ```
pub fn check_model_features(model: &KernelModel, data: &SplitData, path: &Path) -> Result<()> {
    let model_features: Vec<Option<safety::Feature>> = model
        .feature_names
        .iter()
        .map(|n| safety::Feature::from_column(n))
        .collect();
    let wanted: Vec<Option<safety::Feature>> = data.features.iter().map(|&f| Some(f)).collect();
    if model_features != wanted {
        return Err(Error::BadInput(format!(
            "{}: model features [{}] differ from the requested feature set [{}]",
            path.display(),
            model.feature_names.join(", "),
            data.feature_names.join(", ")
        )));
    }
    Ok(())
}

fn rates_json(c: &Confusion) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for (k, v) in [("TP", c.tp), ("FP", c.fp), ("TN", c.tn), ("FN", c.fn_)] {
        m.insert(k.into(), json!(v));
    }
    for (k, v) in safety::metrics::rates(c) {
        m.insert(k.into(), json!(v));
    }
    m.insert(
        "joint_bad_in_region".into(),
        json!(safety::metrics::joint_bad_in_region(c)),
    );
    m.insert(
        "bad_given_region".into(),
        json!(safety::metrics::bad_given_region(c)),
    );
    serde_json::Value::Object(m)
}

fn regions_json(
    args: &RegionsRequest,
    data: &SplitData,
    split: &Split,
    result: &RegionsResult,
    model: &KernelModel,
    warnings: &[String],
) -> Result<Vec<u8>> {
    let paper = args.compat.is_paper();
    let split_json = match &split.origin {
        SplitOrigin::Random { seed, stratified } => {
            json!({"origin": "random", "seed": seed, "stratified": stratified})
        }
        SplitOrigin::Files { dir } => json!({"origin": "files", "dir": dir.display().to_string()}),
    };
    let mut test = serde_json::Map::new();
    for m in Method::ALL {
        let e = result.evaluation(m);
        let mut v = rates_json(&e.confusion);
        v["rho_eps"] = json!(e.region.rho);
        test.insert(m.name().into(), v);
    }
    let ps = &result.ps;
    let cp = &result.cp;
    let doc = json!({
        "dataset": args.data.dataset.display().to_string(),
        "label": data.label.name(),
        "positive_class": format!("+1 = {} (no {})", data.label.name(), data.label.bad_outcome()),
        "features": data.feature_names,
        "compat": if paper { "paper" } else { "none" },
        "epsilon": args.epsilon,
        "split": split_json,
        "model": {"source": model.source, "n_support": model.support.len(), "b": model.b, "gamma": model.gamma},
        "ps": {
            "rho_eps": ps.rho_eps,
            "delta": ps.delta,
            "r": ps.r,
            "rank": ps.rank,
            "index_rule": if paper { "paper: r = ceil(eps n_c / 2), 0-based" } else { "largest r with BinomialCDF(r-1; n_c, eps) <= delta" },
            "n_calib": ps.n_calib,
            "n_bad": ps.n_bad,
        },
        "cp": {
            "rho_eps": cp.rho_eps,
            "s_eps": cp.s_eps,
            "k": cp.k,
            "level": cp.level,
            "quantile": if paper { "numpy_linear" } else { "order_statistic" },
        },
        "n_train": data.train.len(),
        "n_calib": data.calib.len(),
        "n_test": data.test.len(),
        "exchangeability": result.exchangeability,
        "warnings": warnings,
        "test": test,
    });
    Ok(serde_json::to_vec_pretty(&doc)?)
}

const HEADER: &str = "method,TP,FP,TN,FN,ACC,F1,PPV,NPV,TPR,TNR,FPR,FNR";

fn metrics_csv(result: &RegionsResult) -> String {
    let mut s = format!("{HEADER}\n");
    for m in Method::ALL {
        let c = result.evaluation(m).confusion;
        write!(s, "{},{},{},{},{}", m.name(), c.tp, c.fp, c.tn, c.fn_).unwrap();
        for (_, v) in safety::metrics::rates(&c) {
            write!(s, ",{v}").unwrap();
        }
        s.push('\n');
    }
    s
}

fn metrics_md(result: &RegionsResult, data: &SplitData) -> String {
    let mut s = format!(
        "Test set ({} rows), positive class +1 = {} (no {}).\n\n| method | rho_eps | {} |\n|---|---|{}\n",
        data.test.len(),
        data.label.name(),
        data.label.bad_outcome(),
        HEADER.split(',').skip(1).collect::<Vec<_>>().join(" | "),
        "---|".repeat(12)
    );
    for m in Method::ALL {
        let e = result.evaluation(m);
        let c = e.confusion;
        write!(
            s,
            "| {} | {:.5} | {} | {} | {} | {}",
            m.name(),
            e.region.rho,
            c.tp,
            c.fp,
            c.tn,
            c.fn_
        )
        .unwrap();
        for (_, v) in safety::metrics::rates(&c) {
            write!(s, " | {v:.4}").unwrap();
        }
        s.push_str(" |\n");
    }
    s
}

fn predictions_csv(data: &SplitData, result: &RegionsResult) -> String {
    let mut s = String::from("run,label,score,classic,ps,cp\n");
    let sign = |b: bool| if b { 1 } else { -1 };
    for i in 0..data.test.len() {
        writeln!(
            s,
            "{},{},{},{},{},{}",
            data.test.run_ids[i],
            data.test.y[i],
            result.test_scores[i],
            sign(result.evaluation(Method::Classic).in_region[i]),
            sign(result.evaluation(Method::Ps).in_region[i]),
            sign(result.evaluation(Method::Cp).in_region[i]),
        )
        .unwrap();
    }
    s
}
