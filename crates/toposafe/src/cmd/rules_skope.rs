//! `toposafe rules skope`: SkopeRules global rules, two models per label (the bad outcome and the
//! good outcome as target class), each tuned with the paper's randomised search on the training
//! part and evaluated on the test part; or, with `--rules-bad/--rules-good`, given rule files
//! evaluated on the test part. Labels: +1 = the good outcome of `--label` (count == 0), always
//! with the correct mapping (SkopeRules in the paper used correct labels too).

use super::args::{CompatFlag, DataArgs};
use anyhow::Result;
use pipeline::skope::SkopeRequest;
use std::path::PathBuf;

/// Arguments of `toposafe rules skope`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub data: DataArgs,
    /// `--compat paper`: score each tree's rules on the PyPI skope-rules 1.0.1 "OOB" rows (n-1-i
    /// for every in-bag row i), as the paper's runs did. Default: true out-of-bag rows.
    #[command(flatten)]
    pub compat: CompatFlag,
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
    /// Replace an earlier result in --out (only toposafe's own files).
    #[arg(long)]
    pub force: bool,
}

pub fn run(args: Args) -> Result<()> {
    let req = SkopeRequest {
        data: args.data.selection(),
        compat: args.compat.profile(),
        random_state: args.random_state,
        search_seed: args.search_seed,
        n_iter: args.n_iter,
        rules_bad: args.rules_bad.clone(),
        rules_good: args.rules_good.clone(),
    };
    crate::rerun::write(
        "rules skope",
        &args.out,
        args.force,
        &["skope_rules.json", "skope_metrics.csv"],
        || pipeline::skope::run(&req),
    )?;
    Ok(())
}
