//! The reproduction's deadlock, compliant and rules-found sections.

use super::*;
use crate::compare::{ComparisonTable, Measured};
use crate::document::Section;
use crate::paper::{self, RATE_NAMES};
use crate::results::{self as res, Counts, Method, Results, Stage, Target};
use crate::table::{Cell, Table};

pub(super) fn deadlock(results: &Results) -> Section {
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
        let stage = format!("SVM {}", method.label());
        if method != Method::Classic {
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

pub(super) fn counts_table(id: &str, title: &str) -> Table {
    Table::new(
        id,
        title,
        &[
            "stage", "method", "TP", "FP", "TN", "FN", "ACC", "F1", "TPR", "FPR", "FNR", "TNR",
        ],
    )
}

pub(super) fn push_counts(t: &mut Table, stage: &str, method: &str, c: &Counts) {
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

pub(super) fn compliant(results: &Results) -> Section {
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
                .find(|r| r.method == method)
                .ok_or_else(|| format!("no {} rule", method.label())),
            other => Err(other.reason().to_string()),
        };
        let row = match ours {
            Ok(r) => vec![
                Cell::text(method.label()),
                Cell::text(paper_rule),
                Cell::text(r.rule.clone()),
                Cell::num(100.0 * res::covering(&r.vs_truth), 1),
                Cell::num(100.0 * res::error_fdr(&r.vs_truth), 1),
                Cell::num(100.0 * res::accuracy(&r.vs_truth), 1),
            ],
            Err(e) => vec![
                Cell::text(method.label()),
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
    if !results.compat_paper {
        rules.note("This run's rule (default mode): the box on meanEntropy and medianEntropy fitted on the deadlock runs' training part, grown or shrunk by the PS / CP calibration (table compliant_box); the paper's rule combines anchors of the collision runs with anchors of the deadlock runs, which gives no guarantee on either.");
    }
    s.table(rules);
    if let Stage::Done(a) = &results.compliant {
        super::compliant::analysis_tables(&mut s, a);
    }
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
                other => {
                    s.not_run("compliant SkopeRules", other.reason().to_string());
                }
            }
            match &e.regions {
                Stage::Done(r) => {
                    for reg in &r.regions {
                        push_counts(
                            &mut t,
                            "SVM",
                            &format!("{} (ρ_ε = {:.4})", reg.method.label(), reg.rho),
                            &reg.counts,
                        );
                    }
                }
                other => {
                    s.not_run("compliant SVM / PS / CP", other.reason().to_string());
                }
            }
            match &e.anchors {
                Stage::Done(list) => {
                    for a in list {
                        push_counts(&mut t, "anchors' union", a.method.label(), &a.vs_truth);
                    }
                }
                other => {
                    s.not_run("compliant anchors", other.reason().to_string());
                }
            }
            t.note(format!("Ours: {}. Positive = compliant (+1) except SkopeRules rows (positive = the model's target class).", e.data));
            s.table(t);
        }
    }
    s
}

pub(super) fn rules_found(results: &Results) -> Section {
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
            other => {
                s.not_run(format!("SkopeRules, {what}"), other.reason().to_string());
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
                        format!(
                            "Anchors, {what}, {} region: {} border points, {} {} with output +1",
                            a.method.label(),
                            a.border_points,
                            a.anchors.len(),
                            if a.validity.is_some() {
                                "valid anchors in the simplified union"
                            } else {
                                "distinct anchors"
                            }
                        ),
                        lines,
                    );
                }
            }
            other => {
                s.not_run(format!("Anchors, {what}"), other.reason().to_string());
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
                        Cell::text(a.method.label()),
                        Cell::Int(a.border_points as i64),
                        Cell::text(rule.clone()),
                        Cell::Int(*n as i64),
                    ]);
                }
            }
        }
    }
    s.table(found);
    if let Some(t) = validity_table(results) {
        s.table(t);
    }
    let mut printed = Table::new(
        "paper_anchors",
        "The anchors the paper prints",
        &["experiment", "method", "anchors"],
    );
    for (exp, method, text) in paper::ANCHORS_PRINTED {
        let _ = printed.push(vec![
            Cell::text(exp),
            Cell::text(method.label()),
            Cell::text(text),
        ]);
    }
    printed.note("Paper: §5.3 text after Table 3 and after the deadlock regions.");
    s.table(printed);
    s
}

/// The default mode's validity check and union simplification, one row per explained region, and
/// the anchors left out of the unions with the reason (None under `--compat paper`: no check).
fn validity_table(results: &Results) -> Option<Table> {
    let mut t = Table::new(
        "anchors_validity",
        "Anchors: validity on fresh samples and the simplified union, this run",
        &[
            "target",
            "features",
            "method",
            "grid",
            "border points",
            "valid anchors",
            "no valid anchor",
            "distinct valid",
            "in the union",
            "left out",
            "full union coverage (ground truth)",
            "full union error (ground truth)",
        ],
    );
    let mut notes = Vec::new();
    let mut threshold = None;
    for (e, a, v) in validated_anchors(results) {
        threshold = Some((v.threshold, v.validation_samples));
        let _ = t.push(vec![
            Cell::text(e.target.name()),
            Cell::text(e.features.name()),
            Cell::text(a.method.label()),
            Cell::text(v.grid.clone()),
            Cell::Int(a.border_points as i64),
            Cell::Int(v.valid_points as i64),
            Cell::Int(v.no_valid_anchor as i64),
            Cell::Int(v.distinct_valid as i64),
            Cell::Int(a.anchors.len() as i64),
            Cell::Int(v.dropped.len() as i64),
            Cell::Num {
                value: 100.0 * res::covering(&v.full_union_vs_truth),
                decimals: 1,
            },
            Cell::Num {
                value: 100.0 * res::error_fdr(&v.full_union_vs_truth),
                decimals: 1,
            },
        ]);
        for (rule, n, why) in &v.dropped {
            notes.push(format!(
                "{} {} {}: {rule} ({n} points) left out: {why}.",
                e.target.name(),
                e.features.name(),
                a.method.label()
            ));
        }
    }
    let (threshold, samples) = threshold?;
    t.note(format!(
        "An anchor is valid when the one-sided Clopper-Pearson lower bound of its precision on {samples} fresh samples of its own D(z|A) reaches {threshold} (95 % confidence, split over the candidates a point checks); a border point without a valid anchor is counted, never explained by a weaker one. The union keeps at most 5 anchors: contained anchors are dropped, then the fewest of the rest that cover the training rows the full union covers are kept (when more than 5 are needed, the 5 that cover the most). See docs/rules-anchors.md."
    ));
    for n in notes {
        t.note(n);
    }
    Some(t)
}
