//! `toposafe rules anchors`: explain the border points of a safety region with Anchors, de-duplicate
//! their anchors, and evaluate the union on the test part (against the region's labels and the
//! ground truth). Positive class everywhere: +1 = the good outcome of `--label`.
//! With `--label compliant --safe-anchors A --efficient-anchors B` it also builds the paper's
//! compliant rule (lower bounds of the safe anchors, upper bounds of the efficient ones) and
//! evaluates it next to the compliant region. Formats: docs/rules-anchors.md.

use crate::exit::{bad_input, bad_input_msg};
use crate::output::write_atomic;
use anyhow::Result;
use rules::anchors::border::border_points;
use rules::anchors::union::{
    DistinctAnchor, Thresholds, UnionMetrics, compliant_rule, distinct_anchors, evaluate, union_of,
};
use rules::anchors::{AnchorConfig, AnchorExplainer, Classifier, Explanation};
use rules::{Condition, Op, Rule, RuleSet};
use safety::{
    Dataset, FeatureSet, KernelModel, Label, LabelMapping, Part, RegionConfig, SolverOptions,
    Split, SplitData, SvmParams,
};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `toposafe rules anchors`.
#[derive(clap::Args)]
pub struct Args {
    /// Runs table: toposafe's runs.csv or the paper's dataset.csv.
    #[arg(long, value_name = "FILE")]
    pub dataset: PathBuf,
    /// Folder with the paper's split files train.csv, test.csv, calib.csv.
    #[arg(long, value_name = "DIR", conflicts_with = "seed")]
    pub split_dir: Option<PathBuf>,
    /// Seed of the random 40/10/50 train/test/calibration split (default 0) and of the anchors.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Seed of the anchor sampling (default: --seed, else 0).
    #[arg(long, value_name = "S")]
    pub anchor_seed: Option<u64>,
    /// Outcome; +1 = safe (no collision), efficient (no deadlock), compliant (neither).
    #[arg(long, value_enum)]
    pub label: LabelArg,
    /// Model inputs.
    #[arg(long, value_enum, default_value = "topological")]
    pub features: FeaturesArg,
    /// Which safety region to explain.
    #[arg(long, value_enum, default_value = "ps")]
    pub region: RegionArg,
    /// Target rate of bad outcomes inside the region, 0 < eps < 1.
    #[arg(long, default_value_t = 0.1)]
    pub epsilon: f64,
    /// Confidence parameter of probabilistic scaling (correct mode).
    #[arg(long, default_value_t = 1e-6)]
    pub delta: f64,
    /// Border band: explain test points inside the region with 0 < score - rho_eps < d.
    #[arg(long, default_value_t = 0.05)]
    pub border: f64,
    /// Anchor precision threshold (default 0.95; 0.5 with --compat paper).
    #[arg(long)]
    pub threshold: Option<f64>,
    /// Beam width of the anchor search (default 4; 1 with --compat paper).
    #[arg(long)]
    pub beam_size: Option<usize>,
    /// The paper's settings (labels, regions, threshold 0.5, greedy search, 2-decimal unions).
    #[arg(long, value_enum)]
    pub compat: Option<CompatArg>,
    /// Explain the paper's fitted SVM: an <exp>_svm_params.json with <exp>_train_alpha.csv beside it.
    #[arg(long, value_name = "FILE")]
    pub model_from: Option<PathBuf>,
    /// With --label compliant: anchors.json of a --label safe run (its lower bounds are used).
    #[arg(long, value_name = "FILE", requires = "efficient_anchors")]
    pub safe_anchors: Option<PathBuf>,
    /// With --label compliant: anchors.json of a --label efficient run (its upper bounds are used).
    #[arg(long, value_name = "FILE", requires = "safe_anchors")]
    pub efficient_anchors: Option<PathBuf>,
    /// Output folder (anchors.json, union_metrics.csv).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum LabelArg {
    Safe,
    Efficient,
    Compliant,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum FeaturesArg {
    Topological,
    TopologicalExtended,
    Behavior,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RegionArg {
    Ps,
    Cp,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CompatArg {
    Paper,
}

/// The region's classifier: sign(rho_bar(x) - rho_eps), rho_bar computed exactly as
/// `safety::KernelModel::score` (same operations in the same order), from a flat copy of the
/// support vectors. A tie is 0 in paper mode (numpy's sign), -1 otherwise (the region is open).
struct RegionClassifier {
    sv: Vec<f64>,
    coef: Vec<f64>,
    gamma: f64,
    b: f64,
    scale: f64,
    rho: f64,
    tie: i8,
}

impl RegionClassifier {
    fn new(model: &KernelModel, rho: f64, paper: bool) -> Self {
        RegionClassifier {
            sv: model.support.iter().flatten().copied().collect(),
            coef: model.coef.clone(),
            gamma: model.gamma,
            b: model.b,
            scale: model.scale,
            rho,
            tie: if paper { 0 } else { -1 },
        }
    }

    fn label_of_score(&self, s: f64) -> i8 {
        if s > self.rho {
            1
        } else if s < self.rho {
            -1
        } else {
            self.tie
        }
    }

    fn score(&self, x: &[f64]) -> f64 {
        let n = x.len();
        let mut sum = 0.0;
        for (sv, &c) in self.sv.chunks_exact(n).zip(&self.coef) {
            let d2: f64 = sv.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            sum += c * (-self.gamma * d2).exp();
        }
        self.b + self.scale * sum
    }
}

impl Classifier for RegionClassifier {
    fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>) {
        out.clear();
        out.extend(
            rows.chunks_exact(n_features)
                .map(|x| self.label_of_score(self.score(x))),
        );
    }
}

pub fn run(args: Args) -> Result<()> {
    let label = match args.label {
        LabelArg::Safe => Label::Safe,
        LabelArg::Efficient => Label::Efficient,
        LabelArg::Compliant => Label::Compliant,
    };
    let set = match args.features {
        FeaturesArg::Topological => FeatureSet::Topological,
        FeaturesArg::TopologicalExtended => FeatureSet::TopologicalExtended,
        FeaturesArg::Behavior => FeatureSet::Behavior,
    };
    let paper = args.compat == Some(CompatArg::Paper);
    let mapping = if paper {
        LabelMapping::Paper
    } else {
        LabelMapping::Correct
    };
    if !(args.epsilon > 0.0 && args.epsilon < 1.0) {
        return Err(bad_input_msg(format!(
            "--epsilon {}: expected 0 < epsilon < 1",
            args.epsilon
        )));
    }
    if !(args.delta > 0.0 && args.delta < 1.0) {
        return Err(bad_input_msg(format!(
            "--delta {}: expected 0 < delta < 1",
            args.delta
        )));
    }
    if !(args.border > 0.0 && args.border.is_finite()) {
        return Err(bad_input_msg(format!(
            "--border {}: expected a positive number (score units)",
            args.border
        )));
    }
    if args.safe_anchors.is_some() && args.label != LabelArg::Compliant {
        return Err(bad_input_msg(
            "--safe-anchors/--efficient-anchors combine rules for --label compliant only",
        ));
    }
    let mut config = if paper {
        AnchorConfig::paper()
    } else {
        AnchorConfig::default()
    };
    if let Some(t) = args.threshold {
        config.threshold = t;
    }
    if let Some(b) = args.beam_size {
        config.beam_size = b;
    }
    config
        .validate()
        .map_err(|e| bad_input_msg(format!("--threshold/--beam-size: {e}")))?;
    let anchor_seed = args.anchor_seed.or(args.seed).unwrap_or(0);

    let dataset = Dataset::load(&args.dataset).map_err(bad_input)?;
    if dataset.is_empty() {
        return Err(bad_input_msg(format!(
            "{}: no rows",
            args.dataset.display()
        )));
    }
    let split = match &args.split_dir {
        Some(dir) => Split::from_dir(dir, &dataset).map_err(bad_input)?,
        None => Split::random(dataset.len(), args.seed.unwrap_or(0), None).map_err(bad_input)?,
    };
    let data = SplitData::new(&dataset, &split, set, label, mapping).map_err(bad_input)?;
    if data.train.is_empty() || data.test.is_empty() || data.calib.is_empty() {
        return Err(bad_input_msg(format!(
            "{}: the split has an empty part (train {}, test {}, calibration {} rows)",
            args.dataset.display(),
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
    let model = match &args.model_from {
        Some(path) => {
            let model = safety::load_paper_model(path).map_err(bad_input)?;
            check_model_features(&model, &data, path)?;
            model
        }
        None => {
            data.require_both_classes(Part::Train).map_err(bad_input)?;
            safety::fit_svm(
                &data.train.x,
                &data.train.y,
                &data.feature_names,
                &SvmParams::PAPER,
                &SolverOptions::default(),
            )
            .map_err(bad_input)?
        }
    };
    let region_config = if paper {
        RegionConfig::paper(args.epsilon)
    } else {
        RegionConfig::correct(args.epsilon, args.delta)
    };
    let regions =
        safety::calibrate_and_evaluate(&model, &data, &region_config).map_err(bad_input)?;
    let rho = match args.region {
        RegionArg::Ps => regions.ps.rho_eps,
        RegionArg::Cp => regions.cp.rho_eps,
    };
    let classifier = RegionClassifier::new(&model, rho, paper);
    let margins: Vec<f64> = regions.test_scores.iter().map(|s| s - rho).collect();
    let region_labels: Vec<i8> = regions
        .test_scores
        .iter()
        .map(|&s| classifier.label_of_score(s))
        .collect();
    let border = border_points(&margins, &region_labels, args.border).map_err(bad_input)?;

    let nf = data.feature_names.len();
    let train: Vec<f64> = data.train.x.iter().flatten().copied().collect();
    let test: Vec<f64> = data.test.x.iter().flatten().copied().collect();
    let explainer = AnchorExplainer::new(data.feature_names.clone(), &train).map_err(bad_input)?;
    let points: Vec<f64> = border
        .iter()
        .flat_map(|&i| data.test.x[i].clone())
        .collect();
    let explanations = explainer
        .explain_many(&points, &classifier, &config, anchor_seed)
        .map_err(bad_input)?;
    let explained: Vec<(usize, Explanation)> = border.iter().copied().zip(explanations).collect();
    let thresholds = if paper {
        Thresholds::TwoDecimals
    } else {
        Thresholds::Exact
    };
    let anchors = distinct_anchors(&explained, thresholds);
    if anchors.is_empty() {
        return Err(bad_input_msg(format!(
            "none of the {} border points got a non-empty anchor for the +1 class; there is no union to evaluate",
            explained.len()
        )));
    }
    let union = union_of(&anchors);
    let on_region = evaluate(&union, &test, nf, &region_labels).map_err(bad_input)?;
    let on_truth = evaluate(&union, &test, nf, &data.test.y).map_err(bad_input)?;
    let mut rows = vec![("region", on_region), ("ground_truth", on_truth)];
    let mut combined_json = serde_json::Value::Null;
    if let Some((safe, efficient)) = &combine {
        let rule = compliant_rule(safe, efficient);
        let set = RuleSet::new(vec![rule.clone()]);
        let c_region = evaluate(&set, &test, nf, &region_labels).map_err(bad_input)?;
        let c_truth = evaluate(&set, &test, nf, &data.test.y).map_err(bad_input)?;
        let in_region: Vec<bool> = region_labels.iter().map(|&l| l == 1).collect();
        let svm = UnionMetrics::from_confusion(
            rules::Confusion::from_flags(
                &in_region,
                &data.test.y.iter().map(|&y| y == 1).collect::<Vec<_>>(),
            )
            .map_err(bad_input)?,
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

    let doc = anchors_json(
        &args,
        &data,
        &explained,
        &anchors,
        &union,
        &margins,
        rho,
        &config,
        anchor_seed,
        paper,
        combined_json,
    );
    let csv = union_csv(&rows);
    write_atomic(
        &args.out.join("anchors.json"),
        &serde_json::to_vec_pretty(&doc)?,
    )?;
    write_atomic(&args.out.join("union_metrics.csv"), csv.as_bytes())?;
    Ok(())
}

fn check_model_features(model: &KernelModel, data: &SplitData, path: &Path) -> Result<()> {
    let got: Vec<Option<safety::Feature>> = model
        .feature_names
        .iter()
        .map(|n| safety::Feature::from_column(n))
        .collect();
    let wanted: Vec<Option<safety::Feature>> = data.features.iter().map(|&f| Some(f)).collect();
    if got != wanted {
        return Err(bad_input_msg(format!(
            "{}: model features [{}] differ from the requested feature set [{}]",
            path.display(),
            model.feature_names.join(", "),
            data.feature_names.join(", ")
        )));
    }
    Ok(())
}

fn conditions_json(rule: &Rule) -> serde_json::Value {
    rule.conditions()
        .iter()
        .map(|c| json!({"feature": c.name, "op": c.op.symbol(), "threshold": c.threshold}))
        .collect()
}

/// The anchors (`anchors[].conditions`) of an earlier run's anchors.json, mapped onto `names`.
fn read_anchor_rules(path: &Path, names: &[String]) -> Result<Vec<Rule>> {
    let at = |msg: String| bad_input_msg(format!("{}: {msg}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| at(e.to_string()))?;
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

#[allow(clippy::too_many_arguments)]
fn anchors_json(
    args: &Args,
    data: &SplitData,
    explained: &[(usize, Explanation)],
    anchors: &[DistinctAnchor],
    union: &RuleSet,
    margins: &[f64],
    rho: f64,
    config: &AnchorConfig,
    seed: u64,
    paper: bool,
    compliant: serde_json::Value,
) -> serde_json::Value {
    let decimals = if paper { Some(2) } else { None };
    let points: Vec<serde_json::Value> = explained
        .iter()
        .map(|(i, e)| {
            json!({
                "test_row": i,
                "run": data.test.run_ids[*i],
                "margin": margins[*i],
                "label": e.label,
                "anchor": e.display(),
                "conditions": conditions_json(&e.rule),
                "precision": e.precision,
                "coverage": e.coverage,
                "valid": e.valid,
                "n_samples": e.n_samples,
            })
        })
        .collect();
    let distinct: Vec<serde_json::Value> = anchors
        .iter()
        .map(|a| {
            json!({
                "rule": a.rule.display_with(decimals),
                "display": a.display,
                "conditions": conditions_json(&a.rule),
                "count": a.count,
                "precision": a.precision,
                "coverage": a.coverage,
                "test_rows": a.points,
            })
        })
        .collect();
    let union_text = union
        .rules
        .iter()
        .map(|r| format!("({})", r.display_with(decimals)))
        .collect::<Vec<_>>()
        .join(" or ");
    json!({
        "dataset": args.dataset.display().to_string(),
        "label": data.label.name(),
        "positive_class": format!("+1 = {} (no {})", data.label.name(), data.label.bad_outcome()),
        "features": data.feature_names,
        "compat": if paper { "paper" } else { "none" },
        "region": {"method": match args.region { RegionArg::Ps => "ps", RegionArg::Cp => "cp" }, "rho_eps": rho, "epsilon": args.epsilon},
        "border": args.border,
        "anchor_config": config,
        "anchor_seed": seed,
        "union_thresholds": if paper { "two_decimals" } else { "exact" },
        "explained": explained.len(),
        "points": points,
        "anchors": distinct,
        "union": union_text,
        "compliant_rule": compliant,
    })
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
