//! Writing a reproduction's report into a folder (the CLI's staging folder): the files of
//! [`build`]'s report, `report.html` last, with the "report" stage timed.

use super::{FigureSlot, build, unfinished};
use crate::error::Error;
use crate::provenance::{Provenance, RunInfo, StageTiming};
use crate::results::{Results, Unfinished};
use std::path::Path;
use std::time::Instant;

/// The title of every reproduction report.
pub const TITLE: &str = "toposafe reproduce: Toscano-Duran et al. (XAI 2025), paper vs this run";

/// What [`write`] did.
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
    pub fn failed(&self) -> bool {
        self.unfinished.iter().any(|u| u.why.is_failed())
    }

    /// The stages that failed, in report order.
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

/// Builds the report of `results` and `figures` (provenance: `run` and `timings`, plus a
/// "report" stage) and writes its files into `dir`, each atomically, `report.html` last.
///
/// ```
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "nothing".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::NotRun("no experiment".into()),
///     gaps: vec![],
/// };
/// let run = report::RunInfo::now("example".into(), serde_json::Value::Null, String::new(), 1);
/// let dir = tempfile::tempdir().unwrap();
/// let w = report::reproduction::write(dir.path(), &results, vec![], &run, vec![]).unwrap();
/// assert!(dir.path().join("report.html").is_file());
/// assert!(!w.failed());
/// assert_eq!(w.timings.last().unwrap().stage, "report");
/// ```
pub fn write(
    dir: &Path,
    results: &Results,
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
    let missing = unfinished(results, &figures);
    let report = build(TITLE, results, figures, provenance);
    for f in report.files()? {
        pipeline::output::write_atomic(&dir.join(&f.path), &f.bytes)?;
    }
    if let Some(last) = timings.last_mut() {
        last.seconds = t_report.elapsed().as_secs_f64();
    }
    Ok(Written {
        timings,
        unfinished: missing,
    })
}
