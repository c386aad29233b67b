//! `toposafe rules anchors`: explain the border points of a safety region with Anchors, de-duplicate
//! their anchors, and evaluate the union on the test part (against the region's labels and the
//! ground truth). Positive class everywhere: +1 = the good outcome of `--label`.
//! With `--label compliant --safe-anchors A --efficient-anchors B` it also builds the paper's
//! compliant rule (lower bounds of the safe anchors, upper bounds of the efficient ones) and
//! evaluates it next to the compliant region. Formats: docs/rules-anchors.md.

use super::args::{CompatFlag, DataArgs};
use anyhow::Result;
use pipeline::anchors::AnchorsRequest;
use std::path::PathBuf;

/// Arguments of `toposafe rules anchors`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub data: DataArgs,
    /// Seed of the anchor sampling (default: --seed, else 0).
    #[arg(long, value_name = "S")]
    pub anchor_seed: Option<u64>,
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
    /// Candidate cuts per feature: quartiles, deciles or a number of equal-mass bins N (default
    /// 20 bins up to 6 features, else deciles; quartiles with --compat paper).
    #[arg(long, value_name = "quartiles|deciles|N", value_parser = parse_grid)]
    pub grid: Option<pipeline::Discretization>,
    /// `--compat paper`: the paper's settings (labels, regions, threshold 0.5, greedy search,
    /// 2-decimal unions).
    #[command(flatten)]
    pub compat: CompatFlag,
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
    /// Replace an earlier result in --out (only toposafe's own files).
    #[arg(long)]
    pub force: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum RegionArg {
    Ps,
    Cp,
}

fn parse_grid(text: &str) -> Result<pipeline::Discretization, String> {
    pipeline::Discretization::parse(text).map_err(|e| e.to_string())
}

pub fn run(args: Args) -> Result<()> {
    let req = AnchorsRequest {
        data: args.data.selection(),
        anchor_seed: args.anchor_seed,
        region: match args.region {
            RegionArg::Ps => pipeline::Method::Ps,
            RegionArg::Cp => pipeline::Method::Cp,
        },
        epsilon: args.epsilon,
        delta: args.delta,
        border: args.border,
        threshold: args.threshold,
        beam_size: args.beam_size,
        grid: args.grid,
        compat: args.compat.profile(),
        model_from: args.model_from.clone(),
        safe_anchors: args.safe_anchors.clone(),
        efficient_anchors: args.efficient_anchors.clone(),
    };
    crate::rerun::write(
        "rules anchors",
        &args.out,
        args.force,
        &["anchors.json", "union_metrics.csv"],
        || pipeline::anchors::run(&req),
    )?;
    Ok(())
}
