//! `toposafe regions`: fit (or load) the adjustable SVM, calibrate the probabilistic-scaling and
//! conformal safety regions, and evaluate classic / PS / CP on the test part.
//! Positive class everywhere: +1 = the good outcome of `--label`.

use super::args::{CompatFlag, DataArgs};
use anyhow::Result;
use pipeline::regions::{ModelSource, RegionsRequest};
use pipeline::{SolverOptions, SvmParams};
use std::path::PathBuf;

/// The files a regions result holds (what `--force` may replace).
const OWNED: [&str; 5] = [
    "model.json",
    "regions.json",
    "metrics.csv",
    "metrics.md",
    "predictions.csv",
];

/// Arguments of `toposafe regions`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub data: DataArgs,
    /// Target rate of bad outcomes inside the region, 0 < eps < 1.
    #[arg(long, default_value_t = 0.1)]
    pub epsilon: f64,
    /// Confidence parameter of probabilistic scaling (guarantee holds with probability 1 - delta).
    #[arg(long, default_value_t = 1e-6)]
    pub delta: f64,
    #[command(flatten)]
    pub compat: CompatFlag,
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
    /// Output folder (model.json, regions.json, metrics.csv, metrics.md, predictions.csv);
    /// refused if not empty, unless --force.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Replace an earlier result in --out (only toposafe's own files; the new one is published
    /// whole, once complete).
    #[arg(long)]
    pub force: bool,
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
        data: args.data.selection(),
        epsilon: args.epsilon,
        delta: args.delta,
        compat: args.compat.profile(),
        model,
    };
    crate::rerun::write("regions", &args.out, args.force, &OWNED, || {
        let out = pipeline::regions::run(&req)?;
        for w in &out.warnings {
            eprintln!("warning: {w}");
        }
        Ok(out.files)
    })?;
    Ok(())
}
