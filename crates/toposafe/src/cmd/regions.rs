//! `toposafe regions`: fit (or load) the adjustable SVM, calibrate the probabilistic-scaling and
//! conformal safety regions, and evaluate classic / PS / CP on the test part.
//! Positive class everywhere: +1 = the good outcome of `--label`.

use anyhow::Result;
use pipeline::output::write_atomic;
use pipeline::regions::{ModelSource, RegionsRequest};
use safety::{FeatureSet, Outcome, SolverOptions, SvmParams};
use std::path::PathBuf;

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

#[derive(Clone, Copy, PartialEq, Eq, Debug, clap::ValueEnum)]
pub enum CompatArg {
    Paper,
}

impl CompatArg {
    /// The compat profile of an optional `--compat`.
    pub fn profile(arg: Option<CompatArg>) -> vocab::Compat {
        match arg {
            Some(CompatArg::Paper) => vocab::Compat::Paper,
            None => vocab::Compat::Correct,
        }
    }
}

pub fn run(args: Args) -> Result<()> {
    let model = match &args.model_from {
        Some(path) => ModelSource::File(path.clone()),
        None => ModelSource::Fit {
            params: match (args.c, args.gamma) {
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
            },
            options: SolverOptions {
                tol: args.tol,
                ..SolverOptions::default()
            },
        },
    };
    let req = RegionsRequest {
        dataset: args.dataset.clone(),
        split_dir: args.split_dir.clone(),
        seed: args.seed,
        stratify: args.stratify,
        label: args.label.into(),
        features: args.features.into(),
        epsilon: args.epsilon,
        delta: args.delta,
        compat: CompatArg::profile(args.compat),
        model,
    };
    let out = pipeline::regions::run(&req)?;
    for (name, bytes) in &out.files {
        write_atomic(&args.out.join(name), bytes)?;
    }
    Ok(())
}
