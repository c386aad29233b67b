//! The SkopeRules stage: global rules, two models per label (the bad outcome and the good outcome
//! as target class), each tuned with the paper's randomised search on the training part and
//! evaluated on the test part; or given rule files evaluated on the test part. Labels: +1 = the
//! good outcome (count == 0), always with the correct mapping (the paper's SkopeRules used correct
//! labels too).

use crate::data::DataSelection;
use crate::error::{Error, Result};
use rules::skope::{OobMode, SearchParams, SkopeParams, TableMetrics, Target, run_experiment};
use rules::{Rule, confusion_from_pm1};
use safety::{LabelMapping, Outcome, Part, SplitData};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use vocab::Compat;

/// What `toposafe rules skope` computes (its flags, parsed).
///
/// ```
/// use pipeline::data::DataSelection;
/// use pipeline::skope::{SkopeRequest, run};
///
/// let req = SkopeRequest {
///     data: DataSelection {
///         dataset: "runs.csv".into(),
///         split_dir: None,
///         seed: None,
///         stratify: false,
///         label: vocab::Outcome::Safe,
///         features: vocab::FeatureSet::Behavior,
///     },
///     compat: vocab::Compat::Paper,
///     random_state: 12,
///     search_seed: 25,
///     n_iter: 0,
///     rules_bad: None,
///     rules_good: None,
/// };
/// // Checked before any file is read.
/// assert_eq!(run(&req).unwrap_err().to_string(), "--n-iter must be at least 1");
/// ```
#[derive(Clone, Debug)]
pub struct SkopeRequest {
    /// The data.
    pub data: DataSelection,
    /// Correct method or the paper's (its mirrored "OOB" rows).
    pub compat: Compat,
    /// SkopeRules random_state (numpy MT19937 seed of the bagging); the paper's is 12.
    pub random_state: u32,
    /// random_state of the hyper-parameter sampler; the paper's is 25.
    pub search_seed: u32,
    /// Sampled configurations of the search (paper: 10).
    pub n_iter: usize,
    /// Given rules for the bad outcome (with `rules_good`) instead of fitting.
    pub rules_bad: Option<PathBuf>,
    /// Given rules for the good outcome.
    pub rules_good: Option<PathBuf>,
}

/// SkopeRules' out-of-bag mode of `compat`: the PyPI 1.0.1 build's mirrored rows under the paper,
/// else the true out-of-bag rows.
///
/// ```
/// use rules::skope::OobMode;
///
/// assert_eq!(pipeline::skope::oob_mode(vocab::Compat::Paper), OobMode::PaperMirror);
/// assert_eq!(pipeline::skope::oob_mode(vocab::Compat::Correct), OobMode::OutOfBag);
/// ```
pub fn oob_mode(compat: Compat) -> OobMode {
    if compat.is_paper() {
        OobMode::PaperMirror
    } else {
        OobMode::OutOfBag
    }
}

struct ModelOut {
    target: Target,
    json: serde_json::Value,
    metrics: TableMetrics,
}

/// Runs the SkopeRules stage of `req` and renders `skope_rules.json` and `skope_metrics.csv`.
///
/// ```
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
/// let data = pipeline::data::DataSelection {
///     dataset,
///     split_dir: None,
///     seed: Some(0),
///     stratify: true,
///     label: vocab::Outcome::Safe,
///     features: vocab::FeatureSet::Behavior,
/// };
/// let req = pipeline::skope::SkopeRequest {
///     data,
///     compat: vocab::Compat::Correct,
///     random_state: 12,
///     search_seed: 25,
///     n_iter: 2,
///     rules_bad: None,
///     rules_good: None,
/// };
/// let files = pipeline::skope::run(&req).unwrap();
/// let names: Vec<&str> = files.iter().map(|(name, _)| *name).collect();
/// assert_eq!(names, ["skope_rules.json", "skope_metrics.csv"]);
/// ```
pub fn run(req: &SkopeRequest) -> Result<Vec<(&'static str, Vec<u8>)>> {
    let label = req.data.label;
    let paper = req.compat.is_paper();
    if req.n_iter == 0 {
        return Err(Error::BadInput("--n-iter must be at least 1".into()));
    }
    let (_, data) = req.data.load(LabelMapping::Correct)?;
    if data.test.is_empty() {
        return Err(Error::BadInput(format!(
            "{}: the test part is empty",
            req.data.dataset.display()
        )));
    }
    let names = &data.feature_names;

    let models: Vec<ModelOut> = match (&req.rules_bad, &req.rules_good) {
        (Some(bad), Some(good)) => vec![
            given_rules(bad, Target::BadOutcome, names, &data)?,
            given_rules(good, Target::GoodOutcome, names, &data)?,
        ],
        _ => {
            data.require_both_classes(Part::Train)
                .map_err(Error::bad_input)?;
            let params = SearchParams {
                base: SkopeParams {
                    seed: req.random_state,
                    oob: oob_mode(req.compat),
                    ..SkopeParams::default()
                },
                n_iter: req.n_iter,
                search_seed: req.search_seed,
                ..SearchParams::default()
            };
            let report = run_experiment(
                &data.train.x,
                &data.train.y,
                &data.test.x,
                &data.test.y,
                names,
                &params,
            )
            .map_err(Error::bad_input)?;
            [&report.bad_outcome, &report.good_outcome]
                .into_iter()
                .map(|m| {
                    let s = &m.search;
                    let best = s.configs[s.best];
                    ModelOut {
                        target: m.target,
                        metrics: m.metrics,
                        json: json!({
                            "model": m.target.name(),
                            "target_label": m.target.label(),
                            "target_class": class_name(label, m.target),
                            "best_params": best,
                            "search": s.configs.iter().zip(&s.cv_mean_f1).map(|(c, f)| json!({
                                "params": c,
                                "cv_mean_f1": if f.is_nan() { serde_json::Value::Null } else { json!(f) },
                            })).collect::<Vec<_>>(),
                            "rules": s.model.rules.iter().map(|r| json!({
                                "rule": r.rule.to_string(),
                                "interval": r.rule.display_interval(None),
                                "conditions": r.rule.conditions(),
                                "precision": r.precision,
                                "recall": r.recall,
                                "support": r.support,
                            })).collect::<Vec<_>>(),
                            "test_confusion": m.test,
                        }),
                    }
                })
                .collect()
        }
    };
    let average = TableMetrics::average(&models[0].metrics, &models[1].metrics);
    let doc = json!({
        "label": label.name(),
        "features": names,
        "compat": if paper { "paper" } else { "none" },
        "oob": if paper { "paper_mirror" } else { "out_of_bag" },
        "random_state": req.random_state,
        "search_seed": req.search_seed,
        "split": match &req.data.split_dir {
            Some(d) => json!({"origin": "files", "dir": d.display().to_string()}),
            None => json!({"origin": "random", "seed": req.data.seed.unwrap_or(0), "stratified": req.data.stratify}),
        },
        "n_train": data.train.len(),
        "n_test": data.test.len(),
        "models": models.iter().map(|m| &m.json).collect::<Vec<_>>(),
        "average": average,
    });
    let mut csv = String::from("model,n_rules,ACC,F1,TPR,FPR,FNR,TNR\n");
    for (name, m) in models
        .iter()
        .map(|m| (m.target.name(), &m.metrics))
        .chain(std::iter::once(("average", &average)))
    {
        let _ = writeln!(
            csv,
            "{name},{},{},{},{},{},{},{}",
            m.n_rules, m.acc, m.f1, m.tpr, m.fpr, m.fnr, m.tnr
        );
    }
    let json_bytes = serde_json::to_vec_pretty(&doc)?;
    Ok(vec![
        ("skope_rules.json", json_bytes),
        ("skope_metrics.csv", csv.into_bytes()),
    ])
}

fn class_name(label: Outcome, target: Target) -> String {
    match target {
        Target::BadOutcome => label.bad_outcome().to_string(),
        Target::GoodOutcome => label.name().to_string(),
    }
}

/// Reads a rule file (one rule per line; blank lines and `#` comments skipped) and evaluates its OR
/// on the test part with `target` as positive class.
fn given_rules(
    path: &Path,
    target: Target,
    names: &[String],
    data: &SplitData,
) -> Result<ModelOut> {
    let text = crate::inputs::read_text(path, crate::inputs::InputKind::Text)?;
    let mut rules = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let rule = Rule::parse_skope_line(l, names)
            .map_err(|e| Error::BadInput(format!("{}:{}: {e}", path.display(), i + 1)))?;
        rules.push(rule);
    }
    if rules.is_empty() {
        return Err(Error::BadInput(format!(
            "{}: no rules in the file",
            path.display()
        )));
    }
    let set = rules::RuleSet::new(rules);
    let pred = set.evaluate(&data.test.x).map_err(Error::bad_input)?;
    let test = confusion_from_pm1(&pred, &data.test.y, target.label()).map_err(Error::bad_input)?;
    let metrics = TableMetrics::from_confusion(set.len(), &test);
    Ok(ModelOut {
        target,
        metrics,
        json: json!({
            "model": target.name(),
            "target_label": target.label(),
            "target_class": class_name(data.label, target),
            "rules_from": path.display().to_string(),
            "rules": set.rules.iter().map(|r| json!({
                "rule": r.to_string(),
                "interval": r.display_interval(None),
                "conditions": r.conditions(),
            })).collect::<Vec<_>>(),
            "test_confusion": test,
        }),
    })
}
