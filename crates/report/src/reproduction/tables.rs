//! The reproduction's Tables 1-3 (SkopeRules, safety regions, anchors) against the paper.

use super::*;
use crate::compare::{ComparisonTable, Measured};
use crate::document::Section;
use crate::paper::{self, RATE_NAMES};
use crate::results::{self as res, Features, Method, Results, Stage, Target};
use crate::table::Table;

pub(super) fn table1(results: &Results) -> Section {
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
    c.note("Paper: Table 1 (tab:comparisonSkrules); its LaTeX averages the two models' metrics, and its behaviour TNR uses 0.7532 where the notebook counts give 0.7573 (docs/paper-pipeline.md §15).");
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
    k.note("Paper: the SkopeRules notebooks' confusion matrices, as recorded in docs/paper-pipeline.md §5.4 (Table 1 is computed from them).");
    s.table(k.finish());
    s
}

pub(super) fn exp_key(exp: &str) -> (Target, Features) {
    match exp {
        "behaviour" => (Target::Safe, B),
        "deadlock" => (Target::Efficient, T),
        _ => (Target::Safe, T),
    }
}

pub(super) fn region_of(
    results: &Results,
    target: Target,
    f: Features,
    method: Method,
) -> Result<&crate::results::RegionResult, String> {
    match results.experiment(target, f).map(|e| &e.regions) {
        Some(Stage::Done(r)) => r
            .method(method)
            .ok_or_else(|| format!("no {} region", method.label())),
        Some(st) => Err(stage_reason(st)),
        None => Err(missing(results, target, f)),
    }
}

pub(super) fn table2(results: &Results) -> Section {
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
        if row.method != Method::Classic {
            let m = match &ours {
                Ok(r) => Measured::Value(r.rho),
                Err(e) => Measured::NotRun(e.clone()),
            };
            c.row(
                &[row.features, row.method.label(), "ρ_ε"],
                Some(row.rho),
                m,
                2,
            );
        }
        for (k, (name, p)) in RATE_NAMES.iter().zip(row.rates.values()).enumerate() {
            let m = match &ours {
                Ok(r) => Measured::Value(res::rates_pct(&r.counts)[k]),
                Err(e) => Measured::NotRun(e.clone()),
            };
            c.row(&[row.features, row.method.label(), name], Some(p), m, 1);
        }
    }
    c.note("Paper: Table 2 (tab:safetyregionsComparison) for PS and CP; the classic rows are the text before Table 2 (\"78.2% accuracy, ...\"). ρ_ε is printed with 2 decimals.");
    s.table(c.finish());
    s.table(region_counts(results));
    s
}

pub(super) fn region_counts(results: &Results) -> Table {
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
        k.row(&[exp, method.label(), "ρ_ε"], Some(rho), get(0), 6);
        for (i, (name, p)) in ["TP", "FP", "TN", "FN"]
            .iter()
            .zip([tp, fp, tn, fn_])
            .enumerate()
        {
            k.row(&[exp, method.label(), name], Some(p as f64), get(i + 1), 0);
        }
    }
    k.note("Paper: the SVM notebooks' outputs as recorded in docs/paper-pipeline.md §9 (the paper's Table 2 and in-text percentages are computed from these counts). With --from-published --compat paper and the exported SVMs the differences must all be 0.");
    k.finish()
}

/// Every Anchors result that carries the default mode's validity check, with its experiment (none
/// under `--compat paper`).
pub(super) fn validated_anchors(
    results: &Results,
) -> Vec<(
    &crate::results::Experiment,
    &crate::results::AnchorsResult,
    &crate::results::AnchorsValidity,
)> {
    let mut out = Vec::new();
    for e in &results.experiments {
        if let Stage::Done(list) = &e.anchors {
            for a in list {
                if let Some(v) = &a.validity {
                    out.push((e, a, v));
                }
            }
        }
    }
    out
}

pub(super) fn anchors_of(
    results: &Results,
    target: Target,
    f: Features,
    method: Method,
) -> Result<&crate::results::AnchorsResult, String> {
    match results.experiment(target, f).map(|e| &e.anchors) {
        Some(Stage::Done(list)) => list
            .iter()
            .find(|a| a.method == method)
            .ok_or_else(|| format!("no {} anchors", method.label())),
        Some(st) => Err(stage_reason(st)),
        None => Err(missing(results, target, f)),
    }
}

pub(super) fn anchor_rows(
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
                &[row.features, row.method.label(), name],
                Some(p),
                m,
                if i == 0 { 0 } else { 1 },
            );
        }
    }
}

pub(super) fn table3(results: &Results) -> Section {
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
