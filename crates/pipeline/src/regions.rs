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
