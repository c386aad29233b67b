//! `toposafe reproduce`: the paper end to end (simulation or the published datasets, features,
//! SkopeRules, SVM / PS / CP safety regions, Anchors), with a report: `DIR/report.html`
//! (self-contained), `DIR/report.md`, `DIR/tables/*.csv`, `DIR/figures/*.png|svg`,
//! `DIR/provenance.json`, `DIR/results.json`, `DIR/figure_data.json` (the saved results the report
//! can be rebuilt from) and, for simulated data, `DIR/data/<experiment>/runs.csv`.
//! The method is `pipeline::reproduce`, the report, its provenance and the staging folder's life
//! `report::reproduction::reproduce` (shared with the Python package); this file holds the flags,
//! the bars, the summary and the exit codes.
//!
//! Output is built in a hidden sibling folder `.<DIR>.staging` (see `pipeline::outdir`) and renamed
//! to DIR only when complete, so an interrupted run never leaves a complete-looking report; rerun,
//! it resumes (its simulations continue where they stopped). An existing non-empty DIR is refused
//! unless `--force`, which replaces only toposafe's own results. A failed stage (not one that is
//! not run by design) keeps the report, marked incomplete, unpublished in the staging folder: exit 1.

use crate::progress::StageBars;
use anyhow::Result;
use report::reproduction::{self, Options};
use std::path::PathBuf;

/// Arguments of `toposafe reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Runs per experiment (seeds 0..N-1). Default: the paper's 10,000. With --from-published,
    /// keeps only the published rows of runs 0..N-1 (a quick look; numbers then differ from the
    /// paper's).
    #[arg(long, value_name = "N")]
    pub runs: Option<u32>,
    /// Worker threads (default or 0: one per core). Results do not depend on it.
    #[arg(long, value_name = "K")]
    pub threads: Option<usize>,
    /// Output folder (refused if it exists and is not empty, unless --force).
    #[arg(long, value_name = "DIR", default_value = "reproduce-out")]
    pub out: PathBuf,
    /// Skip simulation: analyse the paper's published datasets and splits. Without DIR: the copy
    /// embedded in toposafe. DIR: a folder in the paper-data layout (`repo_csv/<experiment>/` and
    /// `svm_models/`) or a checkout of the paper's repository (`<experiment>/[simulationVictor/]`).
    #[arg(
        long,
        value_name = "DIR",
        num_args = 0..=1,
        help = "Skip simulation: analyse the paper's published datasets and splits. Without DIR: the copy embedded in toposafe. DIR: a folder in the paper-data layout (repo_csv/<experiment>/ and svm_models/) or a checkout of the paper's repository (<experiment>/[simulationVictor/])"
    )]
    pub from_published: Option<Option<PathBuf>>,
    /// `--compat paper`: the paper's label mapping, PS index, CP quantile, SkopeRules build, its
    /// exported SVMs (with --from-published) and the 3000-step behaviour baseline.
    #[command(flatten)]
    pub compat: super::args::CompatFlag,
    /// Replace an existing output folder.
    #[arg(long)]
    pub force: bool,
    /// Seed of the 40/10/50 train/test/calibration split of simulated data.
    #[arg(long, default_value_t = 0)]
    pub split_seed: u64,
}

/// Runs `toposafe reproduce`: exit 0 when the report was published (stages not run by design are
/// listed on stderr), an error (exit 1) when a stage failed, exit 2 on bad input.
pub fn run(args: Args) -> Result<()> {
    let opts = Options {
        compat: args.compat.profile(),
        runs: args.runs,
        threads: args.threads,
        out: args.out.clone(),
        from_published: args.from_published.clone(),
        force: args.force,
        split_seed: args.split_seed,
        command: std::env::args().collect::<Vec<_>>().join(" "),
    };
    let done = reproduction::reproduce(&opts, &StageBars::new())?;
    if done.already_complete {
        crate::progress::info(&format!(
            "reproduce: {} already holds this reproduction (same compat, runs, data and split seed; see its request.json): nothing to do",
            args.out.display()
        ));
        return Ok(());
    }
    for line in done.written.summary_lines(done.seconds) {
        crate::progress::info(&line);
    }
    if !done.published {
        eprintln!(
            "reproduce: the partial report (marked incomplete) is in {}; it was not published to {}",
            done.report_dir.join("report.html").display(),
            args.out.display()
        );
        let failed = done.written.failed_stages();
        anyhow::bail!("{} stage(s) failed: {}", failed.len(), failed.join(", "));
    }
    crate::progress::info(&format!(
        "report: {}",
        args.out.join("report.html").display()
    ));
    Ok(())
}
