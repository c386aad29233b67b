//! `toposafe rules anchors`: explain the border points of a safety region with Anchors, de-duplicate
//! their anchors, and evaluate the union on the test part (against the region's labels and the
//! ground truth). Positive class everywhere: +1 = the good outcome of `--label`.
//! With `--label compliant --safe-anchors A --efficient-anchors B` it also builds the paper's
//! compliant rule (lower bounds of the safe anchors, upper bounds of the efficient ones) and
//! evaluates it next to the compliant region. Formats: docs/rules-anchors.md.

use super::regions::{CompatArg, FeaturesArg, LabelArg};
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
    FeatureSet, KernelModel, LabelMapping, Outcome, Part, RegionConfig, SolverOptions, SplitData,
    SvmParams,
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
pub enum RegionArg {
    Ps,
    Cp,
}

/// The region's classifier: sign(rho_bar(x) - rho_eps), with exactly the labels of
/// `safety::KernelModel::score` (same operations in the same order, [`direct_score`]). A tie is 0
/// in paper mode (numpy's sign), -1 otherwise (the region is open).
///
/// Speed: when it is provably safe, the label comes from [`TaylorRbf`], a polynomial form of the
/// same kernel sum whose error bound is far below `GUARD`; only when that score lies within
/// `GUARD` of rho_eps is the direct sum computed. Labels are therefore those of the direct sum.
pub struct RegionClassifier {
    sv: Vec<f64>,
    coef: Vec<f64>,
    gamma: f64,
    b: f64,
    scale: f64,
    rho: f64,
    tie: i8,
    fast: Option<TaylorRbf>,
}

/// Distance from rho_eps below which the exact direct sum decides the label (score units); the
/// polynomial's proven error bound is at most `GUARD / 1000`.
const GUARD: f64 = 1e-8;

impl RegionClassifier {
    /// The classifier of region {x : rho_bar(x) > rho} of `model`; `box_rows` (normally the
    /// training rows) bound where the fast form is used; `paper` makes a tie 0 instead of -1.
    pub fn new(model: &KernelModel, rho: f64, paper: bool, box_rows: &[Vec<f64>]) -> Self {
        let sv: Vec<f64> = model.support.iter().flatten().copied().collect();
        let fast = TaylorRbf::build(model, box_rows, GUARD / 1000.0);
        RegionClassifier {
            sv,
            coef: model.coef.clone(),
            gamma: model.gamma,
            b: model.b,
            scale: model.scale,
            rho,
            tie: if paper { 0 } else { -1 },
            fast,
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

    fn direct_score(&self, x: &[f64]) -> f64 {
        let n = x.len();
        let mut sum = 0.0;
        for (sv, &c) in self.sv.chunks_exact(n).zip(&self.coef) {
            let d2: f64 = sv.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum();
            sum += c * (-self.gamma * d2).exp();
        }
        self.b + self.scale * sum
    }

    fn label(&self, x: &[f64], scratch: &mut Vec<f64>) -> i8 {
        if let Some(fast) = &self.fast
            && let Some(s) = fast.score(x, scratch)
            && (s - self.rho).abs() > GUARD
        {
            return if s > self.rho { 1 } else { -1 };
        }
        self.label_of_score(self.direct_score(x))
    }
}

impl Classifier for RegionClassifier {
    fn predict(&self, rows: &[f64], n_features: usize, out: &mut Vec<i8>) {
        out.clear();
        let mut scratch = Vec::new();
        out.extend(
            rows.chunks_exact(n_features)
                .map(|x| self.label(x, &mut scratch)),
        );
    }
}

/// The RBF expansion b + scale Σ_i c_i exp(-γ|x - s_i|²) rewritten around a centre μ (x' = x - μ,
/// s' = s - μ) as b + scale exp(-γ|x'|²) Σ_α C_α x'^α, the Taylor series of exp(2γ x'·s') truncated
/// at degree K (C_α = (2γ)^|α| / α! Σ_i c_i exp(-γ|s'|²) s'^α). Valid only for x inside the box it
/// was built for (the training rows' bounding box: every perturbation sample's values come from
/// training rows); there the truncation error is at most `tol` (checked when building).
struct TaylorRbf {
    centre: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    gamma: f64,
    b: f64,
    scale: f64,
    /// Monomials in generation order: (parent monomial, variable multiplied in).
    parents: Vec<(u32, u8)>,
    coef: Vec<f64>,
}

impl TaylorRbf {
    fn build(model: &KernelModel, box_rows: &[Vec<f64>], tol: f64) -> Option<TaylorRbf> {
        let d = model.feature_names.len();
        if d == 0 || box_rows.is_empty() || model.support.is_empty() {
            return None;
        }
        let mut lo = vec![f64::INFINITY; d];
        let mut hi = vec![f64::NEG_INFINITY; d];
        for r in box_rows {
            for j in 0..d {
                lo[j] = lo[j].min(r[j]);
                hi[j] = hi[j].max(r[j]);
            }
        }
        let centre: Vec<f64> = (0..d).map(|j| 0.5 * (lo[j] + hi[j])).collect();
        let half: Vec<f64> = (0..d).map(|j| 0.5 * (hi[j] - lo[j])).collect();
        let shifted: Vec<Vec<f64>> = model
            .support
            .iter()
            .map(|s| s.iter().zip(&centre).map(|(a, m)| a - m).collect())
            .collect();
        let smax: Vec<f64> = (0..d)
            .map(|j| shifted.iter().map(|s| s[j].abs()).fold(0.0, f64::max))
            .collect();
        let bound = 2.0 * model.gamma * (0..d).map(|j| half[j] * smax[j]).sum::<f64>();
        let weights: Vec<f64> = shifted
            .iter()
            .zip(&model.coef)
            .map(|(s, c)| c * (-model.gamma * s.iter().map(|v| v * v).sum::<f64>()).exp())
            .collect();
        let total: f64 = model.scale.abs() * weights.iter().map(|w| w.abs()).sum::<f64>();
        // Remainder of the exponential series after degree k: ≤ B^(k+1)/(k+1)! e^B.
        let mut k = 0usize;
        let mut term = bound;
        loop {
            if total * term * bound.exp() <= tol {
                break;
            }
            k += 1;
            term *= bound / (k + 1) as f64;
            if k > 16 {
                return None;
            }
        }
        // Monomials of degree ≤ k with variables in non-decreasing order.
        let mut parents: Vec<(u32, u8)> = vec![(0, 0)];
        let mut last: Vec<(u8, u32)> = vec![(0, 0)];
        let mut fact: Vec<f64> = vec![1.0];
        let mut degree_start = 0usize;
        for deg in 1..=k {
            let prev_end = parents.len();
            for m in degree_start..prev_end {
                let (lv, le) = last[m];
                let from = if deg == 1 { 0 } else { lv as usize };
                for j in from..d {
                    let e = if deg > 1 && j == lv as usize {
                        le + 1
                    } else {
                        1
                    };
                    parents.push((m as u32, j as u8));
                    last.push((j as u8, e));
                    fact.push(fact[m] * e as f64);
                }
            }
            degree_start = prev_end;
            if parents.len() > 20_000 {
                return None;
            }
        }
        let n = parents.len();
        let mut acc = vec![0.0; n];
        let mut val = vec![0.0; n];
        for (s, w) in shifted.iter().zip(&weights) {
            val[0] = 1.0;
            acc[0] += w;
            for m in 1..n {
                let (p, j) = parents[m];
                val[m] = val[p as usize] * s[j as usize];
                acc[m] += w * val[m];
            }
        }
        let two_gamma = 2.0 * model.gamma;
        let mut pow = vec![1.0; n];
        for m in 1..n {
            pow[m] = pow[parents[m].0 as usize] * two_gamma;
        }
        let coef = (0..n).map(|m| acc[m] * pow[m] / fact[m]).collect();
        Some(TaylorRbf {
            centre,
            lo,
            hi,
            gamma: model.gamma,
            b: model.b,
            scale: model.scale,
            parents,
            coef,
        })
    }

    /// The score, or None when `x` lies outside the box the bound was proven for.
    fn score(&self, x: &[f64], val: &mut Vec<f64>) -> Option<f64> {
        if x.iter()
            .enumerate()
            .any(|(j, &v)| !(v >= self.lo[j] && v <= self.hi[j]))
        {
            return None;
        }
        val.clear();
        val.push(1.0);
        let mut sum = self.coef[0];
        let mut norm = 0.0;
        let xs: Vec<f64> = x.iter().zip(&self.centre).map(|(a, m)| a - m).collect();
        for v in &xs {
            norm += v * v;
        }
        for m in 1..self.parents.len() {
            let (p, j) = self.parents[m];
            let v = val[p as usize] * xs[j as usize];
            val.push(v);
            sum += self.coef[m] * v;
        }
        Some(self.b + self.scale * (-self.gamma * norm).exp() * sum)
    }
}

pub fn run(args: Args) -> Result<()> {
    let label = Outcome::from(args.label);
    let set = FeatureSet::from(args.features);
    let paper = matches!(args.compat, Some(CompatArg::Paper));
    let mapping = if paper {
        LabelMapping::Paper
    } else {
        LabelMapping::Correct
    };
    super::regions::check_open_unit("epsilon", args.epsilon)?;
    super::regions::check_open_unit("delta", args.delta)?;
    if !(args.border > 0.0 && args.border.is_finite()) {
        return Err(bad_input_msg(format!(
            "--border {}: expected a positive number (score units)",
            args.border
        )));
    }
    if args.safe_anchors.is_some() && !matches!(args.label, LabelArg::Compliant) {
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

    let (_, data) = super::regions::load_split_data(
        &args.dataset,
        args.split_dir.as_deref(),
        args.seed,
        false,
        label,
        set,
        mapping,
    )?;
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
            super::regions::check_model_features(&model, &data, path)?;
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
    let classifier = RegionClassifier::new(&model, rho, paper, &data.train.x);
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
            rules::confusion_from_flags(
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
                "valid": a.valid,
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

#[cfg(test)]
mod tests {
    use super::*;

    // The polynomial form against the direct kernel sum on the paper's collision model (its
    // exported dual solution) at the 1000 test rows and at 2000 rows mixing training values per
    // feature (what perturbation samples look like): the difference stays below the guard's
    // proven bound and every label equals the direct sum's.
    #[test]
    fn taylor_form_matches_the_direct_sum() {
        let params =
            testkit::reference("paper-data/svm_models/ExpTopologicalCollision_svm_params.json");
        let model = safety::load_paper_model(&params).unwrap();
        let train = model.support.clone();
        let c = RegionClassifier::new(&model, 0.4234, true, &train);
        let fast = c.fast.as_ref().expect("the bound holds on this model");
        let mut scratch = Vec::new();
        let mut rows: Vec<Vec<f64>> = Vec::new();
        let test = std::fs::read_to_string(testkit::reference(
            "paper-data/repo_csv/ExpTopologicalCollision/test.csv",
        ))
        .unwrap();
        for line in test.lines().skip(1) {
            let v: Vec<f64> = line.split(',').map(|s| s.parse().unwrap()).collect();
            rows.push(v[3..7].to_vec());
        }
        for i in 0..2000usize {
            rows.push(
                (0..4)
                    .map(|j| train[(i * 7 + j * 1013) % train.len()][j])
                    .collect(),
            );
        }
        let mut checked = 0;
        for x in &rows {
            let direct = c.direct_score(x);
            if let Some(s) = fast.score(x, &mut scratch) {
                assert!((s - direct).abs() < GUARD / 100.0, "{s} vs {direct}");
                checked += 1;
            }
            assert_eq!(c.label(x, &mut scratch), c.label_of_score(direct));
        }
        assert!(checked >= 2000, "fast path used for {checked} rows");
    }
}
