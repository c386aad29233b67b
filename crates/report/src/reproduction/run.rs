//! `reproduce` from its options to a published folder: the checks, the staging folder (resumed
//! when interrupted), the analysis on a pool of the requested threads, the figures and the
//! report, then the publication. The CLI's `reproduce` and the Python package's
//! `toposafe.reproduce` are both this function; they differ only in their progress hook and in
//! how they tell the user.

use super::{OWNED, Written, write};
use crate::error::Error;
use crate::provenance::RunInfo;
use pipeline::Progress;
use pipeline::outdir::Staging;
use pipeline::published::Published;
use pipeline::reproduce::{Request, Stages};
use std::path::PathBuf;
use vocab::Compat;

/// The options of a reproduction (the CLI's flags).
#[derive(Debug, Clone)]
pub struct Options {
    /// The compatibility profile (`Compat::Correct` by default, `Compat::Paper` for the paper's
    /// numbers).
    pub compat: Compat,
    /// Runs per experiment (seeds 0..N-1); `None` = the paper's 10,000. With published data,
    /// keeps only the rows of runs 0..N-1.
    pub runs: Option<u32>,
    /// Worker threads; `None` = one per CPU. Results do not depend on it.
    pub threads: Option<usize>,
    /// The output folder (refused if it exists and is not empty, unless `force`).
    pub out: PathBuf,
    /// `None`: simulate. `Some(None)`: the published data embedded in toposafe. `Some(Some(dir))`:
    /// the published data in `dir`.
    pub from_published: Option<Option<PathBuf>>,
    /// Replace an existing output folder (only a reproduction's own entries).
    pub force: bool,
    /// Seed of the 40/10/50 train/test/calibration split of simulated data.
    pub split_seed: u64,
    /// The command as the user typed it (recorded in the provenance).
    pub command: String,
}

/// What [`reproduce`] did.
#[derive(Debug)]
pub struct Reproduced {
    /// The stages' timings and what did not finish.
    pub written: Written,
    /// True when an interrupted run in the staging folder was resumed.
    pub resumed: bool,
    /// Where the report is: `out` when published, the staging folder when a stage failed (the
    /// report is then marked incomplete and `out` is untouched).
    pub report_dir: PathBuf,
    /// True when the folder was published to `out`.
    pub published: bool,
    /// Wall time from the start, seconds.
    pub seconds: f64,
    /// True when `out` already held this reproduction, complete (its request.json: the same
    /// compat, runs, data and split seed): nothing was done.
    pub already_complete: bool,
}

/// Runs a reproduction. Bad options (runs, threads, a published folder, an `out` that cannot be
/// replaced) are [`pipeline::Error::BadInput`] before anything is written; an error during the
/// analysis leaves the partial work in the staging folder (said through `progress.note`) for the
/// same call to resume; a failed stage gives `published == false`.
///
/// ```no_run
/// use report::reproduction::{Options, reproduce};
/// let opts = Options {
///     compat: vocab::Compat::Correct,
///     runs: None,
///     threads: None,
///     out: "results".into(),
///     from_published: Some(None),
///     force: false,
///     split_seed: 0,
///     command: "example".into(),
/// };
/// let done = reproduce(&opts, &pipeline::Silent).unwrap();
/// assert!(done.published && done.report_dir.join("report.html").is_file());
/// ```
pub fn reproduce(opts: &Options, progress: &dyn Progress) -> Result<Reproduced, Error> {
    let p = Error::Pipeline;
    let runs = opts.runs.unwrap_or(10_000);
    pipeline::reproduce::check_runs(runs).map_err(p)?;
    let threads = pipeline::limits::resolve_threads(opts.threads).map_err(p)?;
    let published = Published::from_flag(opts.from_published.as_ref()).map_err(p)?;
    let fingerprint =
        pipeline::reproduce::fingerprint(opts.compat, runs, published.as_ref(), opts.split_seed);
    // The rerun rule: the same request into its complete result is a no-op.
    let mut request = pipeline::outdir::Request::new("reproduce", vec![fingerprint.clone()]);
    if let Some(Some(dir)) = &opts.from_published {
        request = request.input(dir).map_err(p)?;
    }
    let prior = pipeline::outdir::rerun_state(&opts.out, opts.force, &request).map_err(p)?;
    if prior == pipeline::outdir::Prior::Complete {
        return Ok(Reproduced {
            written: Written {
                timings: Vec::new(),
                unfinished: Vec::new(),
            },
            resumed: false,
            report_dir: opts.out.clone(),
            published: true,
            seconds: 0.0,
            already_complete: true,
        });
    }
    pipeline::outdir::check_replaceable(&opts.out, opts.force, &OWNED).map_err(p)?;
    let staging = Staging::open(&opts.out, &fingerprint).map_err(p)?;
    let resumed = staging.resumed;
    if resumed {
        progress.note(&format!(
            "reproduce: resuming the interrupted run in {}",
            staging.dir().display()
        ));
    }
    let req = Request {
        compat: opts.compat,
        runs,
        subset: opts.runs.is_some(),
        published: published.as_ref(),
        split_seed: opts.split_seed,
        staging: staging.dir(),
    };
    let run = RunInfo::now(
        opts.command.clone(),
        req.config_json(),
        req.seeds_note(),
        threads,
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| {
            p(pipeline::Error::Internal(format!(
                "starting the thread pool: {e}"
            )))
        })?;
    let written = match pool.install(|| analyse_and_write(&req, &run, progress)) {
        Ok(w) => w,
        Err(e) => {
            progress.note(&format!(
                "reproduce: stopped; its partial work stays in {} (rerun the same command to resume)",
                staging.dir().display()
            ));
            return Err(e);
        }
    };
    let seconds = run.started.elapsed().as_secs_f64();
    if written.failed() {
        return Ok(Reproduced {
            written,
            resumed,
            report_dir: staging.dir().to_path_buf(),
            published: false,
            seconds,
            already_complete: false,
        });
    }
    let files: Vec<String> = OWNED
        .iter()
        .filter(|f| **f != pipeline::outdir::REQUEST_FILE && staging.dir().join(f).exists())
        .map(|f| f.to_string())
        .collect();
    let json = pipeline::outdir::request_json(&request, &files).map_err(p)?;
    pipeline::output::write_atomic(
        &staging.dir().join(pipeline::outdir::REQUEST_FILE),
        json.as_bytes(),
    )
    .map_err(p)?;
    staging.publish().map_err(p)?;
    Ok(Reproduced {
        written,
        resumed,
        report_dir: opts.out.clone(),
        published: true,
        seconds,
        already_complete: false,
    })
}

/// The analysis, the figures and the report written into the staging folder, each stage
/// reported to `progress`.
fn analyse_and_write(
    req: &Request,
    run: &RunInfo,
    progress: &dyn Progress,
) -> Result<Written, Error> {
    let mut st = Stages::new(progress);
    let analysis = pipeline::reproduce::analyse(req, &mut st).map_err(Error::Pipeline)?;
    let (data, figures) = st
        .run("figures", 9, |pb| {
            let data = pipeline::reproduce::figure_data::figure_data(&analysis, pb);
            let figures = crate::reproduce_figures::figures(&data);
            Ok((data, figures))
        })
        .map_err(Error::Pipeline)?;
    let timings = st.timings.clone();
    write(req.staging, &analysis.results, &data, figures, run, timings)
}
