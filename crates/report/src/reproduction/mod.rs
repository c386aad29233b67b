//! The reproduction report: the paper's Tables 1-3 and in-text numbers side by side with this
//! run's ([`crate::results::Results`]), the rules found, the figures and the provenance.
//! [`build`] assembles it, [`write()`] writes it with the saved results into a folder, [`rebuild`]
//! makes the same files again from those saved results.

use crate::document::{Report, Section};
use crate::figure::Figure;
use crate::provenance::Provenance;
use crate::results::{Features, Results, Stage, Target, Unfinished};

mod compliant;
mod run;
mod sections;
mod summary;
mod tables;
mod write;
pub use run::{Options, Reproduced, reproduce};
use sections::*;
use tables::*;
pub use write::{
    FIGURE_DATA_JSON, OWNED, PROVENANCE_JSON, RESULTS_JSON, Rendered, TITLE, Written, rebuild,
    render, write,
};

/// A figure slot: its title and the figure, or why it was not drawn (not run by design, e.g. no
/// SVM for want of calibration points, or failed, e.g. a drawing error).
///
/// ```
/// use report::reproduction::FigureSlot;
/// use report::results::Stage;
/// let slot = FigureSlot { title: "SVM region".into(), figure: Stage::NotRun("no calibration point".into()) };
/// assert!(slot.figure.missing().is_some_and(|why| !why.is_failed()));
/// ```
pub struct FigureSlot {
    /// The figure's title, also shown when it was not drawn.
    pub title: String,
    /// The figure, or why there is none.
    pub figure: Stage<Figure>,
}

const T: Features = Features::Topological;
const B: Features = Features::Behaviour;

/// The section whose table a figure illustrates (by its title), if any.
fn section_of(title: &str) -> Option<&'static str> {
    let target = title.rsplit("target ").next()?;
    if title.starts_with("Safety regions, target ") {
        return match target {
            "safe" => Some("table2"),
            "efficient" => Some("deadlock"),
            "compliant" => Some("compliant"),
            _ => None,
        };
    }
    if title.starts_with("Entropy statistics by class, target ") {
        return match target {
            "safe" => Some("table1"),
            "efficient" => Some("deadlock"),
            "compliant" => Some("compliant"),
            _ => None,
        };
    }
    None
}

/// Every stage and figure that produced nothing (not run by design, or failed), in report order:
/// [`Results::unfinished`], then the figures, named `figure "<title>"`.
///
/// ```
/// use report::reproduction::{FigureSlot, unfinished};
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "test".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::Done(vec![]),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec![],
/// };
/// let slot = FigureSlot { title: "pair plot".into(), figure: Stage::Failed("drawing failed".into()) };
/// let u = unfinished(&results, &[slot]);
/// assert_eq!(u[0].stage, "figure \"pair plot\"");
/// assert!(u[0].why.is_failed());
/// ```
pub fn unfinished(results: &Results, figures: &[FigureSlot]) -> Vec<Unfinished> {
    let mut out = results.unfinished();
    for slot in figures {
        if let Some(why) = slot.figure.missing() {
            out.push(Unfinished {
                stage: format!("figure \"{}\"", slot.title),
                why,
            });
        }
    }
    out
}

/// The line that opens an incomplete report (one with a failed stage), or `None`.
fn incomplete_note(unfinished: &[Unfinished]) -> Option<String> {
    let failed: Vec<&str> = unfinished
        .iter()
        .filter(|u| u.why.is_failed())
        .map(|u| u.stage.as_str())
        .collect();
    (!failed.is_empty()).then(|| {
        format!(
            "INCOMPLETE REPORT: {} stage(s) failed ({}); their cells read \"not run: …\" with the \
             error. This is the partial report of a failed run, left unpublished in the staging \
             folder.",
            failed.len(),
            failed.join("; ")
        )
    })
}

/// Assembles the report. When a stage failed (see [`unfinished`]) its first line says it is
/// incomplete.
///
/// ```
/// use report::reproduction::{FigureSlot, TITLE, build};
/// use report::results::{Results, Stage};
/// let results = Results {
///     source: "test".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::Failed("failed: evaluating the compliant rule".into()),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec![],
/// };
/// let run = report::RunInfo::now("test".into(), serde_json::Value::Null, String::new(), 1);
/// let report = build(TITLE, &results, vec![], report::Provenance::toposafe(&run, vec![]));
/// assert!(report.summary[0].starts_with("INCOMPLETE REPORT: 1 stage(s) failed (compliant rule)"));
/// assert!(report.to_markdown().unwrap().contains("not run: failed: evaluating the compliant rule"));
/// ```
pub fn build(
    title: &str,
    results: &Results,
    figures: Vec<FigureSlot>,
    provenance: Provenance,
) -> Report {
    let incomplete = incomplete_note(&unfinished(results, &figures));
    let mut summary = vec![
        format!(
            "Data: {}. Mode: {}. Percentages are in %, on the test part (1000 rows at the paper's scale) unless stated; \
             +1 (positive) = the good outcome (safe / efficient / compliant) except in SkopeRules \
             per-model rows, where positive = the model's target class.",
            results.source,
            if results.compat_paper {
                "--compat paper (the paper's label mapping, PS index, CP quantile, SkopeRules build)"
            } else {
                "default (correct labels and rules)"
            }
        ),
        "Columns: paper = the number printed in the paper (or its notebook output where the \
         paper prints none, cited in the table notes); this run = computed now; difference = \
         this run − paper. \"not run: …\" means the stage did not produce a value, and why."
            .to_string(),
    ];
    for (i, line) in summary::findings(results).into_iter().enumerate() {
        summary.insert(i, line);
    }
    if let Some(note) = incomplete {
        summary.insert(0, note);
    }
    let mut sections = vec![
        table1(results),
        table2(results),
        table3(results),
        deadlock(results),
        compliant(results),
        rules_found(results),
    ];
    let mut figs = Section::new("figures", "Other figures");
    for slot in figures {
        // A figure sits next to the table it illustrates; the data overviews go last.
        let home = section_of(&slot.title)
            .and_then(|id| sections.iter_mut().find(|s| s.id == id))
            .unwrap_or(&mut figs);
        match slot.figure {
            Stage::Done(f) => {
                home.figure(f);
            }
            Stage::NotRun(reason) | Stage::Failed(reason) => {
                home.not_run(slot.title, reason);
            }
        }
    }
    sections.push(figs);
    let mut gaps = Section::new("gaps", "Known gaps and where they come from");
    for g in &results.gaps {
        gaps.paragraph(g.clone());
    }
    sections.push(gaps);
    Report {
        title: title.to_string(),
        summary,
        sections,
        provenance,
    }
}

fn stage_reason<T>(s: &Stage<T>) -> String {
    s.reason().to_string()
}

fn missing(results: &Results, target: Target, features: Features) -> String {
    let _ = results;
    format!(
        "no {} / {} experiment in this run",
        target.name(),
        features.name()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::*;
    use crate::table::Table;

    fn provenance() -> Provenance {
        Provenance {
            tool: "toposafe".into(),
            version: "0".into(),
            git_commit: "unknown".into(),
            command: "test".into(),
            config: serde_json::Value::Null,
            seeds: String::new(),
            threads: 1,
            started_unix: 0,
            stages: vec![],
            wall_time_s: 0.0,
        }
    }

    fn cell(t: &Table, keys: &[&str], col: &str) -> String {
        let j = t.columns.iter().position(|c| c == col).unwrap();
        let row = t
            .rows
            .iter()
            .find(|r| keys.iter().enumerate().all(|(i, k)| r[i].display() == *k))
            .unwrap_or_else(|| panic!("no row {keys:?}"));
        row[j].display()
    }

    // The paper's counts (spec §9, topological collision PS: 449/47/349/155) fed in as "this run"
    // must give difference 0 in the counts table and Table 2's printed 79.8 % accuracy.
    #[test]
    fn region_results_land_in_table2_and_counts() {
        let regions = RegionsResult {
            model: "test".into(),
            regions: vec![RegionResult {
                method: Method::Ps,
                rho: 0.423407,
                counts: Counts {
                    tp: 449,
                    fp: 47,
                    tn: 349,
                    fn_: 155,
                },
            }],
        };
        let results = Results {
            source: "test".into(),
            compat_paper: true,
            experiments: vec![Experiment {
                target: Target::Safe,
                features: Features::Topological,
                data: "test".into(),
                skope: Stage::NotRun("rules crate not wired".into()),
                regions: Stage::Done(regions),
                anchors: Stage::NotRun("no anchors".into()),
            }],
            compliant_rules: Stage::NotRun("no anchors".into()),
            compliant: Stage::NotRun("not analysed".into()),
            gaps: vec!["a gap".into()],
        };
        let report = build(
            "t",
            &results,
            vec![FigureSlot {
                title: "pair plot".into(),
                figure: Stage::NotRun("no data".into()),
            }],
            provenance(),
        );
        let tables: Vec<&Table> = report.tables().collect();
        let t2 = tables
            .iter()
            .find(|t| t.id == "table2_safety_regions")
            .unwrap();
        assert_eq!(cell(t2, &["topological", "PS", "ACC"], "this run"), "79.8");
        assert_eq!(cell(t2, &["topological", "PS", "ACC"], "difference"), "0.0");
        // Footnotes in order of first appearance: behaviour rows (no experiment), the topological
        // classic row (no classic region), the topological CP row.
        assert_eq!(
            cell(t2, &["topological", "CP", "ACC"], "this run"),
            "not run [3]"
        );
        assert_eq!(
            cell(t2, &["behaviour parameters", "PS", "ACC"], "this run"),
            "not run [1]"
        );
        assert!(t2.notes.contains(&"[3] not run: no CP region".to_string()));
        let no_exp = "[1] not run: no safe / behaviour parameters experiment in this run";
        assert!(t2.notes.contains(&no_exp.to_string()));
        let counts = tables.iter().find(|t| t.id == "region_counts").unwrap();
        assert_eq!(cell(counts, &["collision", "PS", "TP"], "difference"), "0");
        let t1 = tables
            .iter()
            .find(|t| t.id == "table1_skope_rules")
            .unwrap();
        assert_eq!(cell(t1, &["topological", "ACC"], "this run"), "not run [2]");
        assert!(
            t1.notes
                .contains(&"[2] not run: rules crate not wired".to_string())
        );
        let html = report.to_html().unwrap();
        assert!(html.contains("<b>pair plot</b>: not run: no data"));
        assert!(report.files().is_ok(), "table ids are unique");
    }
}
