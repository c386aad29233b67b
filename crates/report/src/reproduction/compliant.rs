//! The compliant analysis tables (default mode): the regions with their guarantee and the box
//! rules (fitted, the paper's on the same test part, calibrated by PS and CP).

use crate::document::Section;
use crate::results::{self as res, BoxRule, CompliantAnalysis, Counts, Stage};
use crate::table::{Cell, Table};

/// The column names of [`count_cells`] followed by those of [`rate_cells`].
const COUNT_RATE_COLUMNS: [&str; 7] = [
    "TP",
    "FP",
    "TN",
    "FN",
    "coverage",
    "error (FP/(FP+TP))",
    "violation (FP/n)",
];

fn rate_cells(c: &Counts) -> [Cell; 3] {
    [
        Cell::num(100.0 * res::covering(c), 1),
        Cell::num(100.0 * res::error_fdr(c), 1),
        Cell::num(100.0 * res::violation_rate(c), 1),
    ]
}

fn count_cells(c: &Counts) -> [Cell; 4] {
    [c.tp, c.fp, c.tn, c.fn_].map(|v| Cell::Int(v as i64))
}

/// Adds the compliant-regions and compliant-box tables of `a` to `s`.
pub(super) fn analysis_tables(s: &mut Section, a: &CompliantAnalysis) {
    let eps = a.epsilon;
    let mut t = Table::new(
        "compliant_regions",
        format!(
            "Compliant regions with a guarantee: P(not compliant and x in S) <= ε = {eps}, on test"
        ),
        &[
            &["construction", "method", "guarantee", "kept"][..],
            &COUNT_RATE_COLUMNS,
        ]
        .concat(),
    );
    match &a.regions {
        Stage::Done(list) => {
            for r in list {
                let guarantee = match (r.construction, r.method) {
                    (res::Construction::Intersection, res::Method::Ps) => format!(
                        "<= {eps} with confidence 1 − 2δ (δ = {}), union bound of ε/2 + ε/2",
                        a.delta
                    ),
                    (res::Construction::Intersection, _) => {
                        format!("<= {eps} on average over calibration sets (ε/2 + ε/2)")
                    }
                    (_, res::Method::Ps) => {
                        format!("<= {eps} with confidence 1 − δ (δ = {})", a.delta)
                    }
                    _ => format!("<= {eps} on average over calibration sets"),
                };
                let mut row = vec![
                    Cell::text(r.construction.name()),
                    Cell::text(r.method.label()),
                    Cell::text(guarantee),
                    Cell::text(if r.kept {
                        "yes"
                    } else {
                        "measured alternative"
                    }),
                ];
                row.extend(count_cells(&r.counts));
                row.extend(rate_cells(&r.counts));
                let _ = t.push(row);
            }
        }
        other => {
            s.not_run("compliant regions", other.reason().to_string());
        }
    }
    t.note(format!(
        "The guarantees hold on {}. Coverage = TP/(TP+FN) of the compliant runs; the violation \
         rate FP/n is what ε bounds.",
        a.distribution
    ));
    s.table(t);

    let mut b = Table::new(
        "compliant_box",
        "Compliant box rules on test: fitted on the training part, the paper's rule, and the box calibrated by PS and CP",
        &[
            &["rule", "how"][..],
            &COUNT_RATE_COLUMNS,
            &["violation bound"],
        ]
        .concat(),
    );
    let mut push = |rule: &BoxRule, how: String, bound: Cell| {
        let mut row = vec![Cell::text(rule.display()), Cell::text(how)];
        row.extend(count_cells(&rule.counts));
        row.extend(rate_cells(&rule.counts));
        row.push(bound);
        let _ = b.push(row);
    };
    match &a.box_rule {
        Stage::Done(r) => push(
            r,
            format!(
                "box on the training part with the most compliant runs, at most ε = {eps} of the training runs bad inside (no guarantee on test)"
            ),
            Cell::Empty,
        ),
        other => {
            s.not_run("compliant box rule", other.reason().to_string());
        }
    }
    if let Some(p) = &a.paper_rule {
        push(
            p,
            "the paper's PS rule (§5.3), evaluated on this test part".into(),
            Cell::Empty,
        );
    }
    match &a.calibrated {
        Stage::Done(list) => {
            for c in list {
                push(
                    &c.rule,
                    format!(
                        "the box grown by t = {:.4} training standard deviations, t set by {} on the calibration part",
                        c.t,
                        c.method.label()
                    ),
                    Cell::num(100.0 * c.bound, 1),
                );
            }
        }
        other => {
            s.not_run("calibrated compliant box", other.reason().to_string());
        }
    }
    b.note(format!(
        "Percentages. Violation bound = ε + 2.33·sqrt(ε(1−ε)/n_test): the calibrated boxes' \
         guarantee P(not compliant and x in box) <= ε allows a measured rate up to this on a test \
         part of n_test runs (one-sided 99 %). Fitted on {}.",
        a.distribution
    ));
    s.table(b);
}
