//! Writing a reproduction's report into a folder (the CLI's staging folder): the saved results
//! and figure data, then the files of [`build`]'s report, `report.html` last, with the "report"
//! stage timed; and rebuilding the same files from the saved ones.

use super::{FigureSlot, build, unfinished};
use crate::error::Error;
use crate::output::OutputFile;
use crate::provenance::{Provenance, RunInfo, StageTiming};
use crate::reproduce_figures::figures as draw_figures;
use crate::results::{Results, Unfinished};
use pipeline::reproduce::figure_data::FigureData;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The saved results of a reproduction ([`Results::to_json`]), next to its report.
pub const RESULTS_JSON: &str = "results.json";
/// The saved data of its figures ([`FigureData::to_json`]).
pub const FIGURE_DATA_JSON: &str = "figure_data.json";
/// Its provenance.
pub const PROVENANCE_JSON: &str = "provenance.json";

/// The top-level entries of a complete reproduction folder (what `--force` may replace).
///
/// ```
/// assert!(report::reproduction::OWNED.contains(&"report.html"));
/// assert!(report::reproduction::OWNED.contains(&report::reproduction::RESULTS_JSON));
/// ```
pub const OWNED: [&str; 9] = [
    pipeline::outdir::REQUEST_FILE,
    "report.html",
    "report.md",
    PROVENANCE_JSON,
    RESULTS_JSON,
    FIGURE_DATA_JSON,
    "tables",
    "figures",
    "data",
];

/// The title of every reproduction report.
pub const TITLE: &str = "toposafe reproduce: Toscano-Duran et al. (XAI 2025), paper vs this run";

/// What [`write()`] did.
///
/// ```
/// let w = report::reproduction::Written { timings: vec![], unfinished: vec![] };
/// assert!(!w.failed() && w.failed_stages().is_empty());
/// ```
#[derive(Debug, Clone)]
pub struct Written {
    /// The stage timings with the "report" stage appended (its real wall time; the provenance
    /// records it as 0, since it is written before the report is done).
    pub timings: Vec<StageTiming>,
    /// The stages and figures that produced nothing (see [`unfinished`]); any failed one means
    /// the report is incomplete (its first line says so) and should not be published.
    pub unfinished: Vec<Unfinished>,
}

impl Written {
    /// True when a stage failed: the report is incomplete.
    ///
    /// ```
    /// use report::results::{Missing, Unfinished};
    /// let w = report::reproduction::Written {
    ///     timings: vec![],
    ///     unfinished: vec![Unfinished { stage: "SVM".into(), why: Missing::Failed("diverged".into()) }],
    /// };
    /// assert!(w.failed());
    /// ```
    pub fn failed(&self) -> bool {
        self.unfinished.iter().any(|u| u.why.is_failed())
    }

    /// The stages that failed, in report order.
    ///
    /// ```
    /// use report::results::{Missing, Unfinished};
    /// let w = report::reproduction::Written {
    ///     timings: vec![],
    ///     unfinished: vec![
    ///         Unfinished { stage: "anchors".into(), why: Missing::NotRun("no border point".into()) },
    ///         Unfinished { stage: "SVM".into(), why: Missing::Failed("diverged".into()) },
    ///     ],
    /// };
    /// assert_eq!(w.failed_stages(), ["SVM"]); // not-run-by-design stages are not failures
    /// ```
    pub fn failed_stages(&self) -> Vec<&str> {
        self.unfinished
            .iter()
            .filter(|u| u.why.is_failed())
            .map(|u| u.stage.as_str())
            .collect()
    }

    /// The end-of-run summary, one line each: the stage timings and the `total_s` line, then the
    /// stages not run by design and the failed ones, each with its reason.
    ///
    /// ```
    /// use report::results::{Missing, Unfinished};
    /// let w = report::reproduction::Written {
    ///     timings: vec![],
    ///     unfinished: vec![Unfinished {
    ///         stage: "compliant rule".into(),
    ///         why: Missing::NotRun("needs the anchors".into()),
    ///     }],
    /// };
    /// assert!(!w.failed() && w.failed_stages().is_empty());
    /// let lines = w.summary_lines(1.5);
    /// assert!(lines.contains(&"not run (by design): 1 stage(s), for want of data:".to_string()));
    /// assert!(lines.contains(&"  compliant rule: needs the anchors".to_string()));
    /// ```
    pub fn summary_lines(&self, total_s: f64) -> Vec<String> {
        let mut out = vec!["stage timings (wall, s):".to_string()];
        for t in &self.timings {
            out.push(format!(
                "  {:<34} {:>8.2}  {}",
                t.stage, t.seconds, t.status
            ));
        }
        out.push(format!("  {:<34} {:>8.2}", "total", total_s));
        let (failed, by_design): (Vec<_>, Vec<_>) =
            self.unfinished.iter().partition(|u| u.why.is_failed());
        for (list, head) in [
            (
                by_design,
                "not run (by design): {n} stage(s), for want of data:",
            ),
            (failed, "failed: {n} stage(s):"),
        ] {
            if !list.is_empty() {
                out.push(head.replace("{n}", &list.len().to_string()));
                out.extend(
                    list.iter()
                        .map(|u| format!("  {}: {}", u.stage, u.why.reason())),
                );
            }
        }
        out
    }
}

/// A reproduction's report as files, with what it did not produce. [`render`] has a full
/// example; a `Rendered` is plain data:
///
/// ```
/// use report::OutputFile;
/// use report::reproduction::Rendered;
/// let r = Rendered {
///     files: vec![OutputFile { path: "report.html".into(), bytes: b"<html>".to_vec() }],
///     unfinished: vec![],
/// };
/// assert_eq!(r.files.last().unwrap().path.to_str(), Some("report.html"));
/// ```
#[derive(Debug, Clone)]
pub struct Rendered {
    /// `results.json`, `figure_data.json`, `tables/*.csv`, `figures/*.png|svg`,
    /// `provenance.json`, `report.md` and, last, `report.html`.
    pub files: Vec<OutputFile>,
    /// See [`unfinished`].
    pub unfinished: Vec<Unfinished>,
}

/// Every file of the report of `results` with `figures` (drawn from `data`), `results` and
/// `data` saved as JSON first.
///
/// ```
/// use pipeline::reproduce::figure_data::FigureData;
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "nothing".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::NotRun("no experiment".into()),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec![],
/// };
/// let data = FigureData {
///     pair_plots: vec![],
///     example_runs: Stage::NotRun("no example run found in the datasets".into()),
///     middle_step: Stage::NotRun("no example run found in the datasets".into()),
///     regions: vec![],
///     rates: vec![],
/// };
/// let run = report::RunInfo::now("example".into(), serde_json::Value::Null, String::new(), 1);
/// let provenance = report::Provenance::toposafe(&run, vec![]);
/// let figures = report::reproduce_figures::figures(&data);
/// let r = report::reproduction::render(&results, &data, figures, provenance).unwrap();
/// assert_eq!(r.files[0].path.to_str(), Some("results.json"));
/// assert_eq!(r.files.last().unwrap().path.to_str(), Some("report.html"));
/// assert_eq!(r.unfinished.len(), 3);
/// ```
pub fn render(
    results: &Results,
    data: &FigureData,
    figures: Vec<FigureSlot>,
    provenance: Provenance,
) -> Result<Rendered, Error> {
    let missing = unfinished(results, &figures);
    let mut files = vec![
        OutputFile {
            path: PathBuf::from(RESULTS_JSON),
            bytes: results.to_json()?.into_bytes(),
        },
        OutputFile {
            path: PathBuf::from(FIGURE_DATA_JSON),
            bytes: data.to_json()?.into_bytes(),
        },
    ];
    files.extend(build(TITLE, results, figures, provenance).files()?);
    Ok(Rendered {
        files,
        unfinished: missing,
    })
}

/// Builds the report of `results` and `figures` (drawn from `data`; provenance: `run` and
/// `timings`, plus a "report" stage) and writes its files ([`render`]) into `dir`, each
/// atomically, `report.html` last.
///
/// ```
/// use pipeline::reproduce::figure_data::FigureData;
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "nothing".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::NotRun("no experiment".into()),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec![],
/// };
/// let data = FigureData {
///     pair_plots: vec![],
///     example_runs: Stage::NotRun("no example run found in the datasets".into()),
///     middle_step: Stage::NotRun("no example run found in the datasets".into()),
///     regions: vec![],
///     rates: vec![],
/// };
/// let run = report::RunInfo::now("example".into(), serde_json::Value::Null, String::new(), 1);
/// let dir = tempfile::tempdir().unwrap();
/// let figures = report::reproduce_figures::figures(&data);
/// let w = report::reproduction::write(dir.path(), &results, &data, figures, &run, vec![]).unwrap();
/// assert!(dir.path().join("report.html").is_file());
/// assert!(dir.path().join("results.json").is_file());
/// assert!(!w.failed());
/// assert_eq!(w.timings.last().unwrap().stage, "report");
/// ```
pub fn write(
    dir: &Path,
    results: &Results,
    data: &FigureData,
    figures: Vec<FigureSlot>,
    run: &RunInfo,
    mut timings: Vec<StageTiming>,
) -> Result<Written, Error> {
    timings.push(StageTiming {
        stage: "report".into(),
        seconds: 0.0,
        status: "ok".into(),
    });
    let provenance = Provenance::toposafe(run, timings.clone());
    let t_report = Instant::now();
    let rendered = render(results, data, figures, provenance)?;
    for f in &rendered.files {
        pipeline::output::write_atomic(&dir.join(&f.path), &f.bytes)?;
    }
    if let Some(last) = timings.last_mut() {
        last.seconds = t_report.elapsed().as_secs_f64();
    }
    Ok(Written {
        timings,
        unfinished: rendered.unfinished,
    })
}

/// The report of a reproduction rebuilt from the files it saved in `dir` ([`RESULTS_JSON`],
/// [`FIGURE_DATA_JSON`], [`PROVENANCE_JSON`]): the same files as [`write()`] wrote, byte for byte
/// (`crates/toposafe/tests/reproduce_rebuild.rs`). Write them where you like, e.g. with
/// `pipeline::outdir::write_result`.
///
/// ```
/// use pipeline::reproduce::figure_data::FigureData;
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "nothing".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::NotRun("no experiment".into()),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec!["a gap".into()],
/// };
/// let data = FigureData {
///     pair_plots: vec![],
///     example_runs: Stage::NotRun("no example run found in the datasets".into()),
///     middle_step: Stage::NotRun("no example run found in the datasets".into()),
///     regions: vec![],
///     rates: vec![],
/// };
/// let run = report::RunInfo::now("example".into(), serde_json::json!({"epsilon": 0.1}), String::new(), 1);
/// let dir = tempfile::tempdir().unwrap();
/// let figures = report::reproduce_figures::figures(&data);
/// report::reproduction::write(dir.path(), &results, &data, figures, &run, vec![]).unwrap();
/// let rebuilt = report::reproduction::rebuild(dir.path()).unwrap();
/// for f in &rebuilt.files {
///     assert_eq!(std::fs::read(dir.path().join(&f.path)).unwrap(), f.bytes, "{}", f.path.display());
/// }
/// ```
pub fn rebuild(dir: &Path) -> Result<Rendered, Error> {
    let read = |name: &str| -> Result<String, Error> {
        let path = dir.join(name);
        std::fs::read_to_string(&path).map_err(|e| Error::Saved {
            path: path.clone(),
            message: e.to_string(),
        })
    };
    let saved = |name: &str, e: pipeline::Error| Error::Saved {
        path: dir.join(name),
        message: e.to_string(),
    };
    let results = Results::from_json(&read(RESULTS_JSON)?).map_err(|e| saved(RESULTS_JSON, e))?;
    let data =
        FigureData::from_json(&read(FIGURE_DATA_JSON)?).map_err(|e| saved(FIGURE_DATA_JSON, e))?;
    let provenance: Provenance =
        serde_json::from_str(&read(PROVENANCE_JSON)?).map_err(|e| Error::Saved {
            path: dir.join(PROVENANCE_JSON),
            message: e.to_string(),
        })?;
    let figures = draw_figures(&data);
    render(&results, &data, figures, provenance)
}
