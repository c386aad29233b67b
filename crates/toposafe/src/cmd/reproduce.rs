//! `toposafe reproduce`: the paper end to end (simulation or the published datasets, features,
//! SkopeRules, SVM / PS / CP safety regions, Anchors), with a report: `DIR/report.html`
//! (self-contained), `DIR/report.md`, `DIR/tables/*.csv`, `DIR/figures/*.png|svg`,
//! `DIR/provenance.json` (and, for simulated data, `DIR/data/<experiment>/runs.csv`).
//! The method is `pipeline::reproduce`; this file holds the flags, the output folder and the bars.
//!
//! Output is built in a hidden sibling folder `.<DIR>.staging` (see `pipeline::outdir`) and renamed
//! to DIR only when complete, so an interrupted run never leaves a complete-looking report; rerun,
//! it resumes (its simulations continue where they stopped). An existing non-empty DIR is refused
//! unless `--force`, which replaces only toposafe's own results.

use crate::exit::bad_input_msg;
use crate::progress::StageBars;
use anyhow::{Context, Result};
use pipeline::outdir::Staging;
use pipeline::output::write_atomic;
use pipeline::published::{Published, Source};
use pipeline::reproduce::{Request, Stages};
use report::reproduction;
use report::{Provenance, StageTiming};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Top-level entries of a complete reproduction (what `--force` may replace).
const OWNED: [&str; 6] = [
    "report.html",
    "report.md",
    "provenance.json",
    "tables",
    "figures",
    "data",
];

/// Arguments of `toposafe reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Runs per experiment (seeds 0..N-1). Default: the paper's 10,000. With --from-published,
    /// keeps only the published rows of runs 0..N-1 (a quick look; numbers then differ from the
    /// paper's).
    #[arg(long, value_name = "N")]
    pub runs: Option<u32>,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long, value_name = "K")]
    pub threads: Option<usize>,
    /// Output folder (refused if it exists and is not empty, unless --force).
    #[arg(long, value_name = "DIR", default_value = "reproduce-out")]
    pub out: PathBuf,
    /// Skip simulation: analyse the paper's published datasets and splits. Without DIR: the copy
    /// embedded in toposafe. DIR: a folder in the paper-data layout (repo_csv/<experiment>/ and
    /// svm_models/) or a checkout of the paper's repository (<experiment>/[simulationVictor/]).
    #[arg(long, value_name = "DIR", num_args = 0..=1)]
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

pub fn run(args: Args) -> Result<()> {
    let t_start = Instant::now();
    let started_unix = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let compat = args.compat.profile();
    let runs = args.runs.unwrap_or(10_000);
    if runs < 20 {
        return Err(bad_input_msg(format!(
            "--runs {runs}: expected at least 20 (a 40/10/50 split needs both classes in every part)"
        )));
    }
    if args.threads == Some(0) {
        return Err(bad_input_msg("--threads 0: expected at least 1"));
    }
    pipeline::limits::check_threads(args.threads.unwrap_or(1))?;
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let published = args
        .from_published
        .as_ref()
        .map(|d| {
            Published::resolve(&match d {
                Some(dir) => Source::Dir(dir.clone()),
                None => Source::Embedded,
            })
        })
        .transpose()?;
    pipeline::outdir::check_replaceable(&args.out, args.force, &OWNED)?;
    let fingerprint = format!(
        "toposafe {} reproduce: runs {runs}, compat {}, from_published {:?}, split_seed {}",
        env!("CARGO_PKG_VERSION"),
        args.compat.profile().name(),
        published.as_ref().map(|p| p.origin.clone()),
        args.split_seed
    );
    let staging = Staging::open(&args.out, &fingerprint)?;
    if staging.resumed {
        eprintln!(
            "reproduce: resuming the interrupted run in {}",
            staging.dir().display()
        );
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("starting the thread pool")?;
    let result = pool.install(|| {
        build(
            &args,
            published.as_ref(),
            compat,
            runs,
            threads,
            staging.dir(),
            t_start,
            started_unix,
        )
    });
    match result {
        Ok((timings, unfinished)) => {
            eprintln!("stage timings (wall, s):");
            for t in &timings {
                eprintln!("  {:<34} {:>8.2}  {}", t.stage, t.seconds, t.status);
            }
            eprintln!("  {:<34} {:>8.2}", "total", t_start.elapsed().as_secs_f64());
            let (failed, by_design): (Vec<_>, Vec<_>) =
                unfinished.iter().partition(|u| u.why.is_failed());
            if !by_design.is_empty() {
                eprintln!(
                    "not run (by design): {} stage(s), for want of data:",
                    by_design.len()
                );
                for u in &by_design {
                    eprintln!("  {}: {}", u.stage, u.why.reason());
                }
            }
            if !failed.is_empty() {
                eprintln!("failed: {} stage(s):", failed.len());
                for u in &failed {
                    eprintln!("  {}: {}", u.stage, u.why.reason());
                }
                let partial = staging.dir().join("report.html");
                eprintln!(
                    "reproduce: the partial report (marked incomplete) is in {}; it was not published to {}",
                    partial.display(),
                    args.out.display()
                );
                anyhow::bail!(
                    "{} stage(s) failed: {}",
                    failed.len(),
                    failed
                        .iter()
                        .map(|u| u.stage.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
            staging.publish()?;
            eprintln!("report: {}", args.out.join("report.html").display());
            Ok(())
        }
        Err(e) => {
            eprintln!(
                "reproduce: stopped; its partial work stays in {} (rerun the same command to resume)",
                staging.dir().display()
            );
            Err(e)
        }
    }
}

/// Refuses a non-empty output folder unless `force`.
#[allow(clippy::too_many_arguments)]
fn build(
    args: &Args,
    published: Option<&Published>,
    compat: vocab::Compat,
    runs: u32,
    threads: usize,
    staging: &Path,
    t_start: Instant,
    started_unix: u64,
) -> Result<(Vec<StageTiming>, Vec<pipeline::results::Unfinished>)> {
    let bars = StageBars::new();
    let mut st = Stages::new(&bars);
    let req = Request {
        compat,
        runs,
        subset: args.runs.is_some(),
        published,
        split_seed: args.split_seed,
        staging,
    };
    let analysis = pipeline::reproduce::analyse(&req, &mut st)?;

    // 5. Figures.
    let figures = st.run("figures", 9, |pb| {
        Ok(report::reproduce_figures::figures(
            &analysis.prepared,
            &analysis.fitted,
            &analysis.anchors,
            pb,
        ))
    })?;
    let results = analysis.results;
    let unfinished = reproduction::unfinished(&results, &figures);

    // 6. The report (written last; report.html is the last file).
    let mut timings: Vec<StageTiming> = st.timings.clone();
    timings.push(StageTiming {
        stage: "report".into(),
        seconds: 0.0,
        status: "ok".into(),
    });
    let provenance = Provenance {
        tool: "toposafe".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        git_commit: git_commit(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        config: req.config_json(),
        seeds: req.seeds_note(),
        threads,
        started_unix,
        stages: timings.clone(),
        wall_time_s: t_start.elapsed().as_secs_f64(),
    };
    let t_report = Instant::now();
    let report = reproduction::build(
        "toposafe reproduce: Toscano-Duran et al. (XAI 2025), paper vs this run",
        &results,
        figures,
        provenance,
    );
    for f in report.files().context("rendering the report")? {
        write_atomic(&staging.join(&f.path), &f.bytes)?;
    }
    if let Some(last) = timings.last_mut() {
        last.seconds = t_report.elapsed().as_secs_f64();
    }
    Ok((timings, unfinished))
}

fn git_commit() -> String {
    let try_dir = |dir: &Path| -> Option<String> {
        let out = std::process::Command::new("git")
            .arg("-C")
            .arg(dir)
            .args(["rev-parse", "HEAD"])
            .output()
            .ok()?;
        out.status
            .success()
            .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
            .filter(|s| !s.is_empty())
    };
    try_dir(Path::new(env!("CARGO_MANIFEST_DIR")))
        .or_else(|| try_dir(Path::new(".")))
        .unwrap_or_else(|| "unknown".into())
}
