//! `toposafe regions`: fit (or load) the adjustable SVM, calibrate the probabilistic-scaling and
//! conformal safety regions, and evaluate classic / PS / CP on the test part.
//! Positive class everywhere: +1 = the good outcome of `--label`.

use crate::exit::{bad_input, bad_input_msg};
use crate::output::write_atomic;
use anyhow::Result;
use safety::{
    Confusion, Dataset, FeatureSet, KernelModel, LabelMapping, Method, Outcome, Part, RegionConfig,
    RegionsResult, SolverOptions, Split, SplitData, SplitOrigin, SvmParams,
};
use serde_json::json;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `toposafe regions`.
#[derive(clap::Args)]
pub struct Args {
    /// Runs table: toposafe's runs.csv or the paper's dataset.csv.
    #[arg(long, value_name = "FILE")]
    pub dataset: PathBuf,
    /// Folder with the paper's split files train.csv, test.csv, calib.csv (and optionally
    /// split_run_indices.csv).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["seed", "stratify"])]
    pub split_dir: Option<PathBuf>,
    /// Seed of the random 40/10/50 train/test/calibration split (default 0).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Split each class separately in the 40/10/50 proportions.
    #[arg(long)]
    pub stratify: bool,
    /// Outcome to predict; +1 = safe (no collision), efficient (no deadlock), compliant (neither).
    #[arg(long, value_enum)]
    pub label: LabelArg,
    /// Model inputs.
    #[arg(long, value_enum, default_value = "topological")]
    pub features: FeaturesArg,
    /// Target rate of bad outcomes inside the region, 0 < eps < 1.
    #[arg(long, default_value_t = 0.1)]
    pub epsilon: f64,
    /// Confidence parameter of probabilistic scaling (guarantee holds with probability 1 - delta).
    #[arg(long, default_value_t = 1e-6)]
    pub delta: f64,
    /// Reproduce the paper's notebooks (label bug, PS index, numpy quantile); see docs/safety.md.
    #[arg(long, value_enum)]
    pub compat: Option<CompatArg>,
    /// Evaluate the paper's fitted SVM: an <exp>_svm_params.json with <exp>_train_alpha.csv beside it.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["sigma", "eta", "tau", "c", "gamma"])]
    pub model_from: Option<PathBuf>,
    /// Kernel width sigma (gamma = 1/(2 sigma^2)); paper default 0.5.
    #[arg(long, conflicts_with_all = ["c", "gamma"])]
    pub sigma: Option<f64>,
    /// The paper's eta (its "C"); C+ = eta (1 - tau), C- = eta tau; paper default 0.3.
    #[arg(long, conflicts_with_all = ["c", "gamma"])]
    pub eta: Option<f64>,
    /// Class weighting tau in (0, 1); paper default 0.5.
    #[arg(long, conflicts_with_all = ["c", "gamma"])]
    pub tau: Option<f64>,
    /// Plain libsvm/sklearn C (with --gamma).
    #[arg(long, requires = "gamma")]
    pub c: Option<f64>,
    /// Plain RBF gamma (with --c).
    #[arg(long, requires = "c")]
    pub gamma: Option<f64>,
    /// Class weight of +1 with --c (C+ = C w).
    #[arg(long, default_value_t = 1.0, requires = "c")]
    pub weight_pos: f64,
    /// Class weight of -1 with --c (C- = C w).
    #[arg(long, default_value_t = 1.0, requires = "c")]
    pub weight_neg: f64,
    /// SMO stopping tolerance (libsvm -e / sklearn tol).
    #[arg(long, default_value_t = 1e-3)]
    pub tol: f64,
    /// Output folder (model.json, regions.json, metrics.csv, metrics.md, predictions.csv).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

#[derive(Clone, Copy, clap::ValueEnum)]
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

impl From<LabelArg> for Outcome {
    fn from(arg: LabelArg) -> Outcome {
        match arg {
            LabelArg::Safe => Outcome::Safe,
            LabelArg::Efficient => Outcome::Efficient,
            LabelArg::Compliant => Outcome::Compliant,
        }
    }
}

impl From<FeaturesArg> for FeatureSet {
    fn from(arg: FeaturesArg) -> FeatureSet {
        match arg {
            FeaturesArg::Topological => FeatureSet::Topological,
            FeaturesArg::TopologicalExtended => FeatureSet::TopologicalExtended,
            FeaturesArg::Behavior => FeatureSet::Behavior,
        }
    }
}

/// `--name value` must lie in the open interval (0, 1).
pub(crate) fn check_open_unit(name: &str, value: f64) -> Result<()> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(bad_input_msg(format!(
            "--{name} {value}: expected 0 < {name} < 1"
        )))
    }
}

/// The dataset split the way every analysis command takes it: the paper's split files from
/// `split_dir`, else a seeded 40/10/50 split (`seed`, default 0), stratified by `label` if asked.
pub(crate) fn load_split_data(
    dataset: &Path,
    split_dir: Option<&Path>,
    seed: Option<u64>,
    stratify: bool,
    label: Outcome,
    set: FeatureSet,
    mapping: LabelMapping,
) -> Result<(Split, SplitData)> {
    let dataset = Dataset::load(dataset).map_err(bad_input)?;
    let split = match split_dir {
        Some(dir) => Split::from_dir(dir, &dataset).map_err(bad_input)?,
        None => {
            let all: Vec<usize> = (0..dataset.len()).collect();
            let y = if stratify {
                Some(dataset.labels(label, mapping, &all).map_err(bad_input)?)
            } else {
                None
            };
            Split::random(dataset.len(), seed.unwrap_or(0), y.as_deref()).map_err(bad_input)?
        }
    };
    let data = SplitData::new(&dataset, &split, set, label, mapping).map_err(bad_input)?;
    Ok((split, data))
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CompatArg {
    Paper,
}

pub fn run(args: Args) -> Result<()> {
    let label = Outcome::from(args.label);
    let set = FeatureSet::from(args.features);
    let paper = args.compat == Some(CompatArg::Paper);
    let mapping = if paper {
        LabelMapping::Paper
    } else {
        LabelMapping::Correct
    };
    check_open_unit("epsilon", args.epsilon)?;
    check_open_unit("delta", args.delta)?;
    let params = match (args.c, args.gamma) {
        (Some(c), Some(gamma)) => SvmParams::Plain {
            c,
            gamma,
            weight_pos: args.weight_pos,
            weight_neg: args.weight_neg,
        },
        _ => SvmParams::Adjustable {
            sigma: args.sigma.unwrap_or(0.5),
            eta: args.eta.unwrap_or(0.3),
            tau: args.tau.unwrap_or(0.5),
        },
    };
    params.validate().map_err(bad_input)?;
    let options = SolverOptions {
        tol: args.tol,
        ..SolverOptions::default()
    };

    let (split, data) = load_split_data(
        &args.dataset,
        args.split_dir.as_deref(),
        args.seed,
        args.stratify,
        label,
        set,
        mapping,
    )?;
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
                &params,
                &options,
            )
            .map_err(bad_input)?
        }
    };
    let config = if paper {
        RegionConfig::paper(args.epsilon)
    } else {
        RegionConfig::correct(args.epsilon, args.delta)
    };
    let result = safety::calibrate_and_evaluate(&model, &data, &config).map_err(bad_input)?;

    let model_json = serde_json::to_vec_pretty(&json!({
        "params": if args.model_from.is_some() { serde_json::Value::Null } else { json!(params) },
        "solver": if args.model_from.is_some() { serde_json::Value::Null } else { json!(options) },
        "from_file": args.model_from.as_ref().map(|p| p.display().to_string()),
        "model": model,
    }))?;
    let regions = regions_json(&args, &data, &split, &result, &model, paper)?;
    let metrics_csv = metrics_csv(&result);
    let metrics_md = metrics_md(&result, &data);
    let predictions = predictions_csv(&data, &result);
    write_atomic(&args.out.join("model.json"), &model_json)?;
    write_atomic(&args.out.join("regions.json"), &regions)?;
    write_atomic(&args.out.join("metrics.csv"), metrics_csv.as_bytes())?;
    write_atomic(&args.out.join("metrics.md"), metrics_md.as_bytes())?;
    write_atomic(&args.out.join("predictions.csv"), predictions.as_bytes())?;
    Ok(())
}

/// The model's inputs must be the requested feature set, in order (names may be paper or toposafe).
pub(crate) fn check_model_features(
    model: &KernelModel,
    data: &SplitData,
    path: &Path,
) -> Result<()> {
    let model_features: Vec<Option<safety::Feature>> = model
        .feature_names
        .iter()
        .map(|n| safety::Feature::from_column(n))
        .collect();
    let wanted: Vec<Option<safety::Feature>> = data.features.iter().map(|&f| Some(f)).collect();
    if model_features != wanted {
        return Err(bad_input_msg(format!(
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
    args: &Args,
    data: &SplitData,
    split: &Split,
    result: &RegionsResult,
    model: &KernelModel,
    paper: bool,
) -> Result<Vec<u8>> {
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
        "dataset": args.dataset.display().to_string(),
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
