//! `toposafe rules skope`: SkopeRules global rules, two models per label (the bad outcome and the
//! good outcome as target class), each tuned with the paper's randomised search on the training
//! part and evaluated on the test part; or, with `--rules-bad/--rules-good`, given rule files
//! evaluated on the test part. Labels: +1 = the good outcome of `--label` (count == 0), always
//! with the correct mapping (SkopeRules in the paper used correct labels too).

use crate::exit::{bad_input, bad_input_msg};
use crate::output::write_atomic;
use anyhow::Result;
use rules::skope::{OobMode, SearchParams, SkopeParams, TableMetrics, Target, run_experiment};
use rules::{Rule, confusion_from_pm1};
use safety::{FeatureSet, LabelMapping, Outcome, Part, SplitData};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `toposafe rules skope`.
#[derive(clap::Args)]
pub struct Args {
    /// Runs table: toposafe's runs.csv or the paper's dataset.csv.
    #[arg(long, value_name = "FILE")]
    pub dataset: PathBuf,
    /// Folder with the paper's split files train.csv, test.csv, calib.csv.
    #[arg(long, value_name = "DIR", conflicts_with_all = ["seed", "stratify"])]
    pub split_dir: Option<PathBuf>,
    /// Seed of the random 40/10/50 train/test/calibration split (default 0).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Split each class separately in the 40/10/50 proportions.
    #[arg(long)]
    pub stratify: bool,
    /// Outcome; +1 = safe (no collision), efficient (no deadlock), compliant (neither).
    #[arg(long, value_enum)]
    pub label: super::regions::LabelArg,
    /// Rule inputs.
    #[arg(long, value_enum, default_value = "topological")]
    pub features: super::regions::FeaturesArg,
    /// `paper`: score each tree's rules on the PyPI skope-rules 1.0.1 "OOB" rows (n-1-i for every
    /// in-bag row i), as the paper's runs did. Default: true out-of-bag rows.
    #[arg(long, value_enum)]
    pub compat: Option<super::regions::CompatArg>,
    /// SkopeRules random_state (numpy MT19937 seed of the bagging); the paper's is 12.
    #[arg(long, default_value_t = 12)]
    pub random_state: u32,
    /// random_state of the hyper-parameter sampler; the paper's is 25.
    #[arg(long, default_value_t = 25)]
    pub search_seed: u32,
    /// Number of sampled configurations of the search (paper: 10).
    #[arg(long, default_value_t = 10)]
    pub n_iter: usize,
    /// Instead of fitting: rules for the bad outcome, one per line (`a <= 1 and b > 2`, interval
    /// `1 < a <= 2`, or skope-rules' `RULE k: IF ... THEN ...` lines). Needs --rules-good.
    #[arg(long, value_name = "FILE", requires = "rules_good")]
    pub rules_bad: Option<PathBuf>,
    /// Rules for the good outcome (see --rules-bad).
    #[arg(long, value_name = "FILE", requires = "rules_bad")]
    pub rules_good: Option<PathBuf>,
    /// Output folder: skope_rules.json and skope_metrics.csv.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

struct ModelOut {
    target: Target,
    json: serde_json::Value,
    metrics: TableMetrics,
}

pub fn run(args: Args) -> Result<()> {
    let label = Outcome::from(args.label);
    let set = FeatureSet::from(args.features);
    let paper = args.compat.is_some();
    if args.n_iter == 0 {
        return Err(bad_input_msg("--n-iter must be at least 1"));
    }
    let (_, data) = super::regions::load_split_data(
        &args.dataset,
        args.split_dir.as_deref(),
        args.seed,
        args.stratify,
        label,
        set,
        LabelMapping::Correct,
    )?;
    if data.test.is_empty() {
        return Err(bad_input_msg(format!(
            "{}: the test part is empty",
            args.dataset.display()
        )));
    }
    let names = &data.feature_names;

    let models: Vec<ModelOut> = match (&args.rules_bad, &args.rules_good) {
        (Some(bad), Some(good)) => vec![
            given_rules(bad, Target::BadOutcome, names, &data)?,
            given_rules(good, Target::GoodOutcome, names, &data)?,
        ],
        _ => {
            data.require_both_classes(Part::Train).map_err(bad_input)?;
            let params = SearchParams {
                base: SkopeParams {
                    seed: args.random_state,
                    oob: if paper {
                        OobMode::PaperMirror
                    } else {
                        OobMode::OutOfBag
                    },
                    ..SkopeParams::default()
                },
                n_iter: args.n_iter,
                search_seed: args.search_seed,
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
            .map_err(bad_input)?;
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
        "random_state": args.random_state,
        "search_seed": args.search_seed,
        "split": match &args.split_dir {
            Some(d) => json!({"origin": "files", "dir": d.display().to_string()}),
            None => json!({"origin": "random", "seed": args.seed.unwrap_or(0), "stratified": args.stratify}),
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
        writeln!(
            csv,
            "{name},{},{},{},{},{},{},{}",
            m.n_rules, m.acc, m.f1, m.tpr, m.fpr, m.fnr, m.tnr
        )?;
    }
    let json_bytes = serde_json::to_vec_pretty(&doc)?;
    write_atomic(&args.out.join("skope_rules.json"), &json_bytes)?;
    write_atomic(&args.out.join("skope_metrics.csv"), csv.as_bytes())?;
    Ok(())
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
    let text = std::fs::read_to_string(path)
        .map_err(|e| bad_input_msg(format!("{}: cannot read: {e}", path.display())))?;
    let mut rules = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let body = match l.strip_prefix("RULE ") {
            Some(rest) => rest.split_once(": ").map(|(_, b)| b).unwrap_or(rest),
            None => l,
        };
        let body = body.split(", COVERING").next().unwrap_or(body);
        let rule = Rule::parse(body, names)
            .map_err(|e| bad_input_msg(format!("{}:{}: {e}", path.display(), i + 1)))?;
        rules.push(rule);
    }
    if rules.is_empty() {
        return Err(bad_input_msg(format!(
            "{}: no rules in the file",
            path.display()
        )));
    }
    let set = rules::RuleSet::new(rules);
    let pred = set.evaluate(&data.test.x).map_err(bad_input)?;
    let test = confusion_from_pm1(&pred, &data.test.y, target.label()).map_err(bad_input)?;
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
