//! The reproduction report: the paper's Tables 1-3 and in-text numbers side by side with this
//! run's ([`crate::results::Results`]), the rules found, the figures and the provenance.

use crate::compare::{ComparisonTable, Measured};
use crate::document::{Report, Section};
use crate::figure::Figure;
use crate::paper::{self, RATE_NAMES};
use crate::provenance::Provenance;
use crate::results::{self as res, Counts, Features, Results, Stage, Target};
use crate::table::{Cell, Table};

/// A figure slot: its title and the figure, or why it was not drawn.
pub struct FigureSlot {
    pub title: String,
    pub figure: Stage<Figure>,
}

const T: Features = Features::Topological;
const B: Features = Features::Behaviour;

/// Assembles the report.
pub fn build(
    title: &str,
    results: &Results,
    figures: Vec<FigureSlot>,
    provenance: Provenance,
) -> Report {
    let summary = vec![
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
    let mut sections = vec![
        table1(results),
        table2(results),
        table3(results),
        deadlock(results),
        compliant(results),
        rules_found(results),
    ];
    let mut figs = Section::new("figures", "Figures");
    for slot in figures {
        match slot.figure {
            Stage::Done(f) => {
                figs.figure(f);
            }
            Stage::NotRun(reason) => {
                figs.not_run(slot.title, reason);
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

fn table1(results: &Results) -> Section {
    let mut s = Section::new("table1", "Table 1 — SkopeRules, collision target");
    let mut c = ComparisonTable::new(
        "table1_skope_rules",
        "Table 1: SkopeRules on test (mean of the collision and no-collision models)",
        &["features", "metric"],
    );
    for row in paper::TABLE1 {
        let f = if row.features == "topological" { T } else { B };
        let e = results.experiment(Target::Safe, f);
        let skope = e.map(|e| &e.skope);
        let ours_rules = match skope {
            Some(Stage::Done(r)) => Measured::Value(r.n_rules() as f64),
            Some(st) => Measured::NotRun(stage_reason(st)),
            None => Measured::NotRun(missing(results, Target::Safe, f)),
        };
        c.row(
            &[row.features, "# of rules"],
            Some(row.rules as f64),
            ours_rules,
            0,
        );
        let ours = match skope {
            Some(Stage::Done(r)) => r.mean_rates_pct().ok_or("no model".to_string()),
            Some(st) => Err(stage_reason(st)),
            None => Err(missing(results, Target::Safe, f)),
        };
        for (k, (name, p)) in RATE_NAMES.iter().zip(row.rates.values()).enumerate() {
            let m = match &ours {
                Ok(v) => Measured::Value(v[k]),
                Err(r) => Measured::NotRun(r.clone()),
            };
            c.row(&[row.features, name], Some(p), m, 1);
        }
    }
    c.note("Paper: Table 1 (tab:comparisonSkrules); its LaTeX averages the two models' metrics, and its behaviour TNR uses 0.7532 where the notebook counts give 0.7573 (specs/paper-pipeline.md §15).");
    s.table(c.finish());

    let mut k = ComparisonTable::new(
        "table1_skope_counts",
        "SkopeRules per model: confusion counts on test (positive = the model's target class)",
        &["experiment", "model", "count"],
    );
    for (exp, model, rules, tp, fp, tn, fn_) in paper::SKOPE_COUNTS {
        let (target, f) = exp_key(exp);
        let found = results
            .experiment(target, f)
            .map(|e| &e.skope)
            .map(|st| match st {
                Stage::Done(r) => r
                    .models
                    .iter()
                    .find(|m| m.target_class == model)
                    .map(|m| (m.rules.len(), m.counts))
                    .ok_or_else(|| format!("no `{model}` model")),
                other => Err(stage_reason(other)),
            })
            .unwrap_or_else(|| Err(missing(results, target, f)));
        let get = |i: usize| match &found {
            Ok((n, c)) => Measured::Value([*n as u64, c.tp, c.fp, c.tn, c.fn_][i] as f64),
            Err(r) => Measured::NotRun(r.clone()),
        };
        for (i, (name, p)) in ["rules", "TP", "FP", "TN", "FN"]
            .iter()
            .zip([rules as u32, tp, fp, tn, fn_])
            .enumerate()
        {
            k.row(&[exp, model, name], Some(p as f64), get(i), 0);
        }
    }
    k.note("Paper: the SkopeRules notebooks' confusion matrices, as recorded in specs/paper-pipeline.md §5.4 (Table 1 is computed from them).");
    s.table(k.finish());
    s
}

fn exp_key(exp: &str) -> (Target, Features) {
    match exp {
        "behaviour" => (Target::Safe, B),
        "deadlock" => (Target::Efficient, T),
        _ => (Target::Safe, T),
    }
}

fn region_of<'a>(
    results: &'a Results,
    target: Target,
    f: Features,
    method: &str,
) -> Result<&'a crate::results::RegionResult, String> {
    match results.experiment(target, f).map(|e| &e.regions) {
        Some(Stage::Done(r)) => r
            .method(method)
            .ok_or_else(|| format!("no {method} region")),
        Some(st) => Err(stage_reason(st)),
        None => Err(missing(results, target, f)),
    }
}

fn table2(results: &Results) -> Section {
    let mut s = Section::new(
        "table2",
        "Table 2 — safety regions at ε = 0.1, collision target",
    );
    let mut c = ComparisonTable::new(
        "table2_safety_regions",
        "Table 2 and the classic SVM of the text: SVM / PS / CP regions on test",
        &["features", "method", "metric"],
    );
    for row in paper::CLASSIC_SVM.iter().chain(paper::TABLE2.iter()) {
        let f = if row.features == "topological" { T } else { B };
        let ours = region_of(results, Target::Safe, f, row.method);
        if row.method != "classic" {
            let m = match &ours {
                Ok(r) => Measured::Value(r.rho),
                Err(e) => Measured::NotRun(e.clone()),
            };
            c.row(&[row.features, row.method, "ρ_ε"], Some(row.rho), m, 2);
        }
        for (k, (name, p)) in RATE_NAMES.iter().zip(row.rates.values()).enumerate() {
            let m = match &ours {
                Ok(r) => Measured::Value(res::rates_pct(&r.counts)[k]),
                Err(e) => Measured::NotRun(e.clone()),
            };
            c.row(&[row.features, row.method, name], Some(p), m, 1);
        }
    }
    c.note("Paper: Table 2 (tab:safetyregionsComparison) for PS and CP; the classic rows are the text before Table 2 (\"78.2% accuracy, ...\"). ρ_ε is printed with 2 decimals.");
    s.table(c.finish());
    s.table(region_counts(results));
    s
}

fn region_counts(results: &Results) -> Table {
    let mut k = ComparisonTable::new(
        "region_counts",
        "SVM / PS / CP confusion counts on test (positive = +1), all experiments",
        &["experiment", "method", "count"],
    );
    for (exp, method, rho, tp, fp, tn, fn_) in paper::REGION_COUNTS {
        let (target, f) = exp_key(exp);
        let ours = region_of(results, target, f, method);
        let get = |i: usize| match &ours {
            Ok(r) => Measured::Value(
                [
                    r.rho,
                    r.counts.tp as f64,
                    r.counts.fp as f64,
                    r.counts.tn as f64,
                    r.counts.fn_ as f64,
                ][i],
            ),
            Err(e) => Measured::NotRun(e.clone()),
        };
        k.row(&[exp, method, "ρ_ε"], Some(rho), get(0), 6);
        for (i, (name, p)) in ["TP", "FP", "TN", "FN"]
            .iter()
            .zip([tp, fp, tn, fn_])
            .enumerate()
        {
            k.row(&[exp, method, name], Some(p as f64), get(i + 1), 0);
        }
    }
    k.note("Paper: the SVM notebooks' outputs as recorded in specs/paper-pipeline.md §9 (the paper's Table 2 and in-text percentages are computed from these counts). With --from-published --compat paper and the exported SVMs the differences must all be 0.");
    k.finish()
}

fn anchors_of<'a>(
    results: &'a Results,
    target: Target,
    f: Features,
    method: &str,
) -> Result<&'a crate::results::AnchorsResult, String> {
    match results.experiment(target, f).map(|e| &e.anchors) {
        Some(Stage::Done(list)) => list
            .iter()
            .find(|a| a.method.eq_ignore_ascii_case(method))
            .ok_or_else(|| format!("no {method} anchors")),
        Some(st) => Err(stage_reason(st)),
        None => Err(missing(results, target, f)),
    }
}

fn anchor_rows(
    c: &mut ComparisonTable,
    results: &Results,
    target: Target,
    rows: &[paper::AnchorRow],
) {
    for row in rows {
        let f = if row.features == "topological" { T } else { B };
        let ours = anchors_of(results, target, f, row.method);
        let vals = ours.as_ref().map(|a| {
            [
                a.anchors.len() as f64,
                100.0 * res::covering(&a.vs_method),
                100.0 * res::error_fdr(&a.vs_method),
                100.0 * res::covering(&a.vs_truth),
                100.0 * res::error_fdr(&a.vs_truth),
            ]
        });
        let names = [
            "# of anchors",
            "coverage (method labels)",
            "error (method labels)",
            "coverage (ground truth)",
            "error (ground truth)",
        ];
        let paper_vals = [
            row.anchors as f64,
            row.method_coverage,
            row.method_error,
            row.truth_coverage,
            row.truth_error,
        ];
        for (i, (name, p)) in names.iter().zip(paper_vals).enumerate() {
            let m = match &vals {
                Ok(v) => Measured::Value(v[i]),
                Err(e) => Measured::NotRun(e.to_string()),
            };
            c.row(
                &[row.features, row.method, name],
                Some(p),
                m,
                if i == 0 { 0 } else { 1 },
            );
        }
    }
}

fn table3(results: &Results) -> Section {
    let mut s = Section::new(
        "table3",
        "Table 3 — anchors of the border points, collision target",
    );
    let mut c = ComparisonTable::new(
        "table3_anchors",
        "Table 3: union of the border points' anchors (covering = TP/(TP+FN), error = FP/(FP+TP))",
        &["features", "method", "metric"],
    );
    anchor_rows(&mut c, results, Target::Safe, &paper::TABLE3);
    c.note("Paper: Table 3 (tab:anchorsComparison). The paper's collision-PS \"method labels\" are in fact CP labels (its *_ps.csv were overwritten, spec §13 item 3); this run uses the PS region's own labels, so that cell differs by construction.");
    s.table(c.finish());
    s
}

fn deadlock(results: &Results) -> Section {
    let mut s = Section::new(
        "deadlock",
        "Deadlocks (efficient target): the paper's in-text numbers",
    );
    let e = results.experiment(Target::Efficient, T);
    let mut c = ComparisonTable::new(
        "deadlock_results",
        "Deadlock experiment: SkopeRules, SVM / PS / CP and anchors on test",
        &["stage", "metric"],
    );
    let skope = e.map(|e| &e.skope);
    let (rules, rates) = match skope {
        Some(Stage::Done(r)) => (
            Ok(r.n_rules() as f64),
            r.mean_rates_pct().ok_or("no model".to_string()),
        ),
        Some(st) => (Err(stage_reason(st)), Err(stage_reason(st))),
        None => {
            let m = missing(results, Target::Efficient, T);
            (Err(m.clone()), Err(m))
        }
    };
    let meas = |r: &Result<f64, String>| match r {
        Ok(v) => Measured::Value(*v),
        Err(e) => Measured::NotRun(e.clone()),
    };
    c.row(
        &["SkopeRules", "# of rules"],
        Some(paper::DEADLOCK_SKOPE_RULES as f64),
        meas(&rules),
        0,
    );
    for (name, p) in paper::DEADLOCK_SKOPE {
        let k = RATE_NAMES.iter().position(|n| *n == name).unwrap_or(0);
        let v = rates.as_ref().map(|r| r[k]).map_err(|e| e.clone());
        c.row(&["SkopeRules", name], Some(p), meas(&v), 1);
    }
    for (method, rho, acc, f1, tpr, tnr) in paper::DEADLOCK_REGIONS {
        let ours = region_of(results, Target::Efficient, T, method);
        let stage = format!("SVM {method}");
        if method != "classic" {
            let v = ours.as_ref().map(|r| r.rho).map_err(|e| e.clone());
            c.row(&[&stage, "ρ_ε"], Some(rho), meas(&v), 2);
        }
        for (name, p, k) in [
            ("ACC", acc, 0),
            ("F1", f1, 1),
            ("TPR", tpr, 2),
            ("TNR", tnr, 5),
        ] {
            let v = ours
                .as_ref()
                .map(|r| res::rates_pct(&r.counts)[k])
                .map_err(|e| e.clone());
            c.row(&[&stage, name], Some(p), meas(&v), 1);
        }
    }
    let mut a = ComparisonTable::new(
        "deadlock_anchors",
        "Deadlock anchors: union of the border points' anchors",
        &["features", "method", "metric"],
    );
    anchor_rows(&mut a, results, Target::Efficient, &paper::DEADLOCK_ANCHORS);
    c.note("Paper: §5.3 text after Table 3 (\"18 rules, 88.6% accuracy ...\", \"ρ_ε equal to -0.12 ...\"). The SkopeRules figures are the mean of the deadlock and no-deadlock models, as in Table 1.");
    a.note("Paper: the two bullet points after the deadlock regions (\"91% coverage and 21% error ...\"). The paper's CP union ORs the atoms of a conjunctive anchor (spec §13 item 4); this run evaluates anchors as found.");
    s.table(c.finish());
    s.table(a.finish());
    s
}

fn counts_table(id: &str, title: &str) -> Table {
    Table::new(
        id,
        title,
        &[
            "stage", "method", "TP", "FP", "TN", "FN", "ACC", "F1", "TPR", "FPR", "FNR", "TNR",
        ],
    )
}

fn push_counts(t: &mut Table, stage: &str, method: &str, c: &Counts) {
    let mut row = vec![
        Cell::text(stage),
        Cell::text(method),
        Cell::Int(c.tp as i64),
        Cell::Int(c.fp as i64),
        Cell::Int(c.tn as i64),
        Cell::Int(c.fn_ as i64),
    ];
    row.extend(res::rates_pct(c).iter().map(|v| Cell::num(*v, 1)));
    let _ = t.push(row);
}

fn compliant(results: &Results) -> Section {
    let mut s = Section::new(
        "compliant",
        "Compliant target (no collision and no deadlock): ours; the paper gives only the rule",
    );
    let mut rules = Table::new(
        "compliant_rule",
        "The compliant rule: the paper's and this run's, with this run's metrics (ground truth, test)",
        &[
            "method",
            "paper's rule",
            "this run's rule",
            "coverage",
            "error (FP/(FP+TP))",
            "ACC",
        ],
    );
    for (method, paper_rule) in paper::COMPLIANT_RULES {
        let ours = match &results.compliant_rules {
            Stage::Done(list) => list
                .iter()
                .find(|r| r.method.eq_ignore_ascii_case(method))
                .ok_or_else(|| format!("no {method} rule")),
            Stage::NotRun(r) => Err(r.clone()),
        };
        let row = match ours {
            Ok(r) => vec![
                Cell::text(method),
                Cell::text(paper_rule),
                Cell::text(r.rule.clone()),
                Cell::num(100.0 * res::covering(&r.vs_truth), 1),
                Cell::num(100.0 * res::error_fdr(&r.vs_truth), 1),
                Cell::num(100.0 * res::accuracy(&r.vs_truth), 1),
            ],
            Err(e) => vec![
                Cell::text(method),
                Cell::text(paper_rule),
                Cell::NotRun(e.clone()),
                Cell::Empty,
                Cell::Empty,
                Cell::Empty,
            ],
        };
        let _ = rules.push(row);
    }
    rules.note("Paper: the last paragraph of §5.3. The paper reports no metric for these rules; the metrics here are ours (on the compliant test part).");
    s.table(rules);
    match results.experiment(Target::Compliant, T) {
        None => {
            s.not_run(
                "compliant experiment",
                missing(results, Target::Compliant, T),
            );
        }
        Some(e) => {
            let mut t = counts_table(
                "compliant_results",
                "Compliant experiment, ours (not in the paper): SkopeRules models, SVM / PS / CP, anchors vs ground truth",
            );
            match &e.skope {
                Stage::Done(r) => {
                    for m in &r.models {
                        push_counts(
                            &mut t,
                            "SkopeRules",
                            &format!("{} ({} rules)", m.target_class, m.rules.len()),
                            &m.counts,
                        );
                    }
                }
                Stage::NotRun(r) => {
                    s.not_run("compliant SkopeRules", r.clone());
                }
            }
            match &e.regions {
                Stage::Done(r) => {
                    for reg in &r.regions {
                        push_counts(
                            &mut t,
                            "SVM",
                            &format!("{} (ρ_ε = {:.4})", reg.method, reg.rho),
                            &reg.counts,
                        );
                    }
                }
                Stage::NotRun(r) => {
                    s.not_run("compliant SVM / PS / CP", r.clone());
                }
            }
            match &e.anchors {
                Stage::Done(list) => {
                    for a in list {
                        push_counts(&mut t, "anchors' union", &a.method, &a.vs_truth);
                    }
                }
                Stage::NotRun(r) => {
                    s.not_run("compliant anchors", r.clone());
                }
            }
            t.note(format!("Ours: {}. Positive = compliant (+1) except SkopeRules rows (positive = the model's target class).", e.data));
            s.table(t);
        }
    }
    s
}

fn rules_found(results: &Results) -> Section {
    let mut s = Section::new("rules", "The rules found");
    for e in &results.experiments {
        let what = format!("{} / {}", e.target.name(), e.features.name());
        match &e.skope {
            Stage::Done(r) => {
                for m in &r.models {
                    s.rules(
                        format!(
                            "SkopeRules, {what}, target class `{}` ({}): {} rules",
                            m.target_class,
                            m.params,
                            m.rules.len()
                        ),
                        m.rules.clone(),
                    );
                }
            }
            Stage::NotRun(r) => {
                s.not_run(format!("SkopeRules, {what}"), r.clone());
            }
        }
        match &e.anchors {
            Stage::Done(list) => {
                for a in list {
                    let mut lines: Vec<String> = a
                        .anchors
                        .iter()
                        .map(|(rule, n)| format!("{rule}    ({n}×)"))
                        .collect();
                    lines.push(format!("union: {}", a.union));
                    s.rules(
                        format!("Anchors, {what}, {} region: {} border points, {} distinct anchors with output +1", a.method, a.border_points, a.anchors.len()),
                        lines,
                    );
                }
            }
            Stage::NotRun(r) => {
                s.not_run(format!("Anchors, {what}"), r.clone());
            }
        }
    }
    let mut found = Table::new(
        "anchors_found",
        "Distinct anchors (output +1) of the border points, this run",
        &[
            "target",
            "features",
            "method",
            "border points",
            "anchor",
            "points with this anchor",
        ],
    );
    for e in &results.experiments {
        if let Stage::Done(list) = &e.anchors {
            for a in list {
                for (rule, n) in &a.anchors {
                    let _ = found.push(vec![
                        Cell::text(e.target.name()),
                        Cell::text(e.features.name()),
                        Cell::text(a.method.clone()),
                        Cell::Int(a.border_points as i64),
                        Cell::text(rule.clone()),
                        Cell::Int(*n as i64),
                    ]);
                }
            }
        }
    }
    s.table(found);
    let mut printed = Table::new(
        "paper_anchors",
        "The anchors the paper prints",
        &["experiment", "method", "anchors"],
    );
    for (exp, method, text) in paper::ANCHORS_PRINTED {
        let _ = printed.push(vec![Cell::text(exp), Cell::text(method), Cell::text(text)]);
    }
    printed.note("Paper: §5.3 text after Table 3 and after the deadlock regions.");
    s.table(printed);
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::*;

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
                method: "PS".into(),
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
