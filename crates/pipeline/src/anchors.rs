//! The Anchors stage: explain the border points of a safety region with Anchors, de-duplicate
//! their anchors, and evaluate the union on the test part (against the region's labels and the
//! ground truth). Positive class everywhere: +1 = the good outcome of the label.
//! With the compliant label and two earlier anchors files it also builds the paper's compliant
//! rule (lower bounds of the safe anchors, upper bounds of the efficient ones) and evaluates it
//! next to the compliant region. Formats: docs/rules-anchors.md.

use crate::border_anchors::{
    AnchorSettings, BorderAnchors, RegionBorder, explain_border, region_border,
};
use crate::data::DataSelection;
use crate::error::{Error, Result};
use crate::regions::{ModelSource, model_for, region_config};
use rules::anchors::union::{UnionMetrics, compliant_rule, evaluate};
use rules::anchors::{AnchorExplainer, Discretization};
use rules::{Condition, Op, Rule, RuleSet};
use safety::{Method, Outcome, SolverOptions, SvmParams};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use vocab::Compat;

mod json;
use json::conditions_json;

/// What `toposafe rules anchors` computes (its flags, parsed).
///
/// ```
/// use pipeline::anchors::{AnchorsRequest, run};
/// use pipeline::data::DataSelection;
///
/// let data = DataSelection {
///     dataset: "runs.csv".into(),
///     split_dir: None,
///     seed: None,
///     stratify: false,
///     label: vocab::Outcome::Safe,
///     features: vocab::FeatureSet::Behavior,
/// };
/// let mut req = AnchorsRequest {
///     data,
///     anchor_seed: None,
///     region: safety::Method::Ps,
///     epsilon: 0.1,
///     delta: 1e-6,
///     border: -1.0,
///     threshold: None,
///     beam_size: None,
///     grid: None,
///     compat: vocab::Compat::Correct,
///     model_from: None,
///     safe_anchors: None,
///     efficient_anchors: None,
/// };
/// // Checked before any file is read: the border band is in score units and positive...
/// assert_eq!(run(&req).unwrap_err().to_string(), "--border -1: expected a positive number (score units)");
/// // ...and combining safe and efficient anchors is for the compliant label only.
/// req.border = 0.5;
/// req.safe_anchors = Some("safe/anchors.json".into());
/// assert!(run(&req).unwrap_err().to_string().contains("--label compliant only"));
/// ```
#[derive(Clone, Debug)]
pub struct AnchorsRequest {
    /// The data (its seed is also the anchors' default seed).
    pub data: DataSelection,
    /// Seed of the anchor sampling (default: `seed`, else 0).
    pub anchor_seed: Option<u64>,
    /// Which region to explain: [`Method::Ps`] or [`Method::Cp`].
    pub region: Method,
    /// Target rate of bad outcomes inside the region.
    pub epsilon: f64,
    /// Confidence parameter of probabilistic scaling.
    pub delta: f64,
    /// Border band: explain test points inside the region with 0 < score − ρ_ε < border.
    pub border: f64,
    /// Anchor precision threshold (default 0.95; 0.5 under the paper).
    pub threshold: Option<f64>,
    /// Beam width (default 4; 1 under the paper).
    pub beam_size: Option<usize>,
    /// Candidate cuts per feature (default 20 bins up to 6 features, else deciles; quartiles under the paper).
    pub grid: Option<Discretization>,
    /// Correct method or the paper's.
    pub compat: Compat,
    /// The paper's exported SVM instead of a refit.
    pub model_from: Option<PathBuf>,
    /// With the compliant label: anchors.json of a safe run.
    pub safe_anchors: Option<PathBuf>,
    /// With the compliant label: anchors.json of an efficient run.
    pub efficient_anchors: Option<PathBuf>,
}

/// Runs the Anchors stage of `req` and renders `anchors.json` and `union_metrics.csv`.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 300 runs: a collision whenever the safety margin is below 0.2 m.
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..300 {
///     let sigma = 0.5 * i as f64 / 300.0;
///     let collisions = u32::from(sigma < 0.2);
///     csv += &format!("{i},{sigma},{},{},{collisions}\n", 0.3 + 0.05 * (i % 9) as f64, 0.2 + 0.1 * (i % 5) as f64);
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let data = pipeline::data::DataSelection {
///     dataset,
///     split_dir: None,
///     seed: Some(0),
///     stratify: true,
///     label: vocab::Outcome::Safe,
///     features: vocab::FeatureSet::Behavior,
/// };
/// let req = pipeline::anchors::AnchorsRequest {
///     data,
///     anchor_seed: None,
///     region: safety::Method::Ps,
///     epsilon: 0.1,
///     delta: 1e-6,
///     border: 0.5,
///     threshold: None,
///     beam_size: None,
///     grid: None,
///     compat: vocab::Compat::Correct,
///     model_from: None,
///     safe_anchors: None,
///     efficient_anchors: None,
/// };
/// let files = pipeline::anchors::run(&req).unwrap();
/// let names: Vec<&str> = files.iter().map(|(name, _)| *name).collect();
/// assert_eq!(names, ["anchors.json", "union_metrics.csv"]);
/// ```
pub fn run(req: &AnchorsRequest) -> Result<Vec<(&'static str, Vec<u8>)>> {
    let args = req;
    let label = req.data.label;
    let paper = req.compat.is_paper();
    let mapping = req.compat.svm_labels(label);
    crate::data::check_open_unit("epsilon", args.epsilon)?;
    crate::data::check_open_unit("delta", args.delta)?;
    if !(args.border > 0.0 && args.border.is_finite()) {
        return Err(Error::BadInput(format!(
            "--border {}: expected a positive number (score units)",
            args.border
        )));
    }
    if args.safe_anchors.is_some() && args.data.label != Outcome::Compliant {
        return Err(Error::BadInput(
            "--safe-anchors/--efficient-anchors combine rules for --label compliant only".into(),
        ));
    }
    let mut settings =
        AnchorSettings::new(req.compat, args.threshold, args.beam_size, args.grid)
            .map_err(|e| Error::BadInput(format!("--threshold/--beam-size/--grid: {e}")))?;
    let anchor_seed = args.anchor_seed.or(args.data.seed).unwrap_or(0);

    let (_, data) = args.data.load(mapping)?;
    if data.train.is_empty() || data.test.is_empty() || data.calib.is_empty() {
        return Err(Error::BadInput(format!(
            "{}: the split has an empty part (train {}, test {}, calibration {} rows)",
            args.data.dataset.display(),
            data.train.len(),
            data.test.len(),
            data.calib.len()
        )));
    }
    let combine = match (&args.safe_anchors, &args.efficient_anchors) {
        (Some(s), Some(e)) => Some((
            read_anchor_rules(s, &data.feature_names)?,
            read_anchor_rules(e, &data.feature_names)?,
        )),
        _ => None,
    };
    let source = match &args.model_from {
        Some(path) => ModelSource::File(path.clone()),
        None => ModelSource::Fit {
            params: SvmParams::PAPER,
            options: SolverOptions::default(),
        },
    };
    let model = model_for(&source, &data)?;
    let region_config = region_config(req.compat, args.epsilon, args.delta);
    let regions =
        safety::calibrate_and_evaluate(&model, &data, &region_config).map_err(Error::bad_input)?;
    let rho = match args.region {
        Method::Ps => regions.ps.rho_eps,
        Method::Cp => regions.cp.rho_eps,
        Method::Classic => {
            return Err(Error::BadInput(
                "anchors explain a PS or CP region, not the classic one".into(),
            ));
        }
    };
    let RegionBorder {
        classifier,
        labels: region_labels,
        margins,
        border,
    } = region_border(
        &model,
        rho,
        paper,
        &data.train.x,
        &regions.test_scores,
        args.border,
    )
    .map_err(Error::bad_input)?;

    let nf = data.feature_names.len();
    let train: Vec<f64> = data.train.x.iter().flatten().copied().collect();
    let test: Vec<f64> = data.test.x.iter().flatten().copied().collect();
    let explainer =
        AnchorExplainer::new(data.feature_names.clone(), &train).map_err(Error::bad_input)?;
    settings.for_features(nf);
    explainer
        .discretizer(settings.config.discretization)
        .map_err(|e| Error::BadInput(format!("--grid: {e}")))?;
    let found = explain_border(
        &explainer,
        &data.test.x,
        &border,
        &classifier,
        &settings,
        &train,
        anchor_seed,
    )
    .map_err(Error::bad_input)?;
    if found.union.set.is_empty() {
        return Err(Error::BadInput(no_union_message(&found, &settings)));
    }
    let union = &found.union.set;
    let on_region = evaluate(union, &test, nf, &region_labels).map_err(Error::bad_input)?;
    let on_truth = evaluate(union, &test, nf, &data.test.y).map_err(Error::bad_input)?;
    let mut rows = vec![("region", on_region), ("ground_truth", on_truth)];
    if found.union.simplified.is_some() {
        // The union of every valid distinct anchor, before simplification.
        let full = RuleSet::new(found.union.anchors.iter().map(|a| a.rule.clone()).collect());
        rows.push((
            "full_union:region",
            evaluate(&full, &test, nf, &region_labels).map_err(Error::bad_input)?,
        ));
        rows.push((
            "full_union:ground_truth",
            evaluate(&full, &test, nf, &data.test.y).map_err(Error::bad_input)?,
        ));
    }
    let mut combined_json = serde_json::Value::Null;
    if let Some((safe, efficient)) = &combine {
        let rule = compliant_rule(safe, efficient);
        let set = RuleSet::new(vec![rule.clone()]);
        let c_region = evaluate(&set, &test, nf, &region_labels).map_err(Error::bad_input)?;
        let c_truth = evaluate(&set, &test, nf, &data.test.y).map_err(Error::bad_input)?;
        let in_region: Vec<bool> = region_labels.iter().map(|&l| l == 1).collect();
        let svm = UnionMetrics::from_confusion(
            rules::confusion_from_flags(
                &in_region,
                &data.test.y.iter().map(|&y| y == 1).collect::<Vec<_>>(),
            )
            .map_err(Error::bad_input)?,
        );
        rows.push(("compliant_rule:region", c_region));
        rows.push(("compliant_rule:ground_truth", c_truth));
        rows.push(("region_itself:ground_truth", svm));
        combined_json = json!({
            "rule": rule.display_interval(if paper { Some(2) } else { None }),
            "conditions": conditions_json(&rule),
            "safe_anchors": args.safe_anchors.as_ref().map(|p| p.display().to_string()),
            "efficient_anchors": args.efficient_anchors.as_ref().map(|p| p.display().to_string()),
        });
    }

    let doc = json::document(
        args,
        &data,
        &found,
        &margins,
        rho,
        &settings,
        anchor_seed,
        combined_json,
    )?;
    let csv = union_csv(&rows);
    Ok(vec![
        ("anchors.json", serde_json::to_vec_pretty(&doc)?),
        ("union_metrics.csv", csv.into_bytes()),
    ])
}

/// The anchors (`anchors[].conditions`) of an earlier run's anchors.json, mapped onto `names`.
fn read_anchor_rules(path: &Path, names: &[String]) -> Result<Vec<Rule>> {
    let at = |msg: String| Error::BadInput(format!("{}: {msg}", path.display()));
    let text = crate::inputs::read_text(path, crate::inputs::InputKind::Binary)?;
    let doc: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| at(format!("not JSON: {e}")))?;
    let anchors = doc["anchors"]
        .as_array()
        .ok_or_else(|| at("key `anchors`: expected a list of anchors".into()))?;
    if anchors.is_empty() {
        return Err(at(
            "key `anchors` is empty: there are no rules to combine".into()
        ));
    }
    let mut out = Vec::new();
    for (i, a) in anchors.iter().enumerate() {
        let conds = a["conditions"]
            .as_array()
            .ok_or_else(|| at(format!("key `anchors[{i}].conditions`: expected a list")))?;
        let mut cs = Vec::new();
        for (k, c) in conds.iter().enumerate() {
            let key = format!("anchors[{i}].conditions[{k}]");
            let name = c["feature"]
                .as_str()
                .ok_or_else(|| at(format!("key `{key}.feature`: expected a feature name")))?;
            let feature = names.iter().position(|n| n == name).ok_or_else(|| {
                at(format!(
                    "key `{key}.feature`: unknown feature `{name}` (this data has {})",
                    names.join(", ")
                ))
            })?;
            let op = match c["op"].as_str() {
                Some("<=") => Op::Le,
                Some(">") => Op::Gt,
                _ => return Err(at(format!("key `{key}.op`: expected \"<=\" or \">\""))),
            };
            let threshold = c["threshold"]
                .as_f64()
                .filter(|t| t.is_finite())
                .ok_or_else(|| at(format!("key `{key}.threshold`: expected a finite number")))?;
            cs.push(Condition::new(feature, name, op, threshold));
        }
        out.push(Rule::new(cs));
    }
    Ok(out)
}

const HEADER: &str = "labels,TP,FP,TN,FN,coverage,precision,error_fpr,error_fdr";

fn union_csv(rows: &[(&str, UnionMetrics)]) -> String {
    let mut s = format!("{HEADER}\n");
    for (name, m) in rows {
        let c = m.confusion;
        writeln!(
            s,
            "{name},{},{},{},{},{},{},{},{}",
            c.tp, c.fp, c.tn, c.fn_, m.coverage, m.precision, m.error_fpr, m.error_fdr
        )
        .unwrap();
    }
    s
}

/// The one-line reason (with a suggestion) why a run has no union to evaluate.
fn no_union_message(found: &BorderAnchors, settings: &AnchorSettings) -> String {
    let n = found.explained.len();
    if settings.policy.valid_only && !found.union.invalid_points.is_empty() {
        let c = &settings.config;
        format!(
            "none of the {n} border points got a valid anchor: {} found only anchors whose precision on {} fresh samples has a {:.0} % lower bound below the threshold {} (grid: {}); try a lower --threshold or a finer --grid",
            found.union.invalid_points.len(),
            c.validation_samples,
            100.0 * c.validation_confidence,
            c.threshold,
            c.discretization,
        )
    } else {
        format!(
            "none of the {n} border points got a non-empty anchor for the +1 class; there is no union to evaluate (try a larger --border)"
        )
    }
}
