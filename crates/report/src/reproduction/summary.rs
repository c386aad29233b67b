//! The report's opening lines: what was found, with the numbers of the tables below.

use crate::paper;
use crate::results::{self as res, Features, Method, Results, Stage, Target};

fn classic_acc(results: &Results, target: Target, features: Features) -> Option<f64> {
    match &results.experiment(target, features)?.regions {
        Stage::Done(r) => r
            .method(Method::Classic)
            .map(|m| 100.0 * res::accuracy(&m.counts)),
        _ => None,
    }
}

fn violation_line(results: &Results) -> Option<String> {
    let mut parts = Vec::new();
    for e in &results.experiments {
        let Stage::Done(r) = &e.regions else { continue };
        let v: Vec<String> = [Method::Ps, Method::Cp]
            .iter()
            .filter_map(|&m| r.method(m))
            .map(|m| {
                if m.counts.tp + m.counts.fp == 0 {
                    format!("{} empty", m.method.label())
                } else {
                    format!(
                        "{} {:.1} %",
                        m.method.label(),
                        100.0 * res::violation_rate(&m.counts)
                    )
                }
            })
            .collect();
        if !v.is_empty() {
            parts.push(format!(
                "{} / {}: {}",
                e.target.name(),
                e.features.name(),
                v.join(", ")
            ));
        }
    }
    (!parts.is_empty()).then(|| {
        format!(
            "Regions: each PS / CP region guarantees P(bad outcome and inside) ≤ ε = 0.1 on its \
             own runs; measured on test (FP/n): {}.",
            parts.join("; ")
        )
    })
}

fn compliant_line(results: &Results) -> Option<String> {
    if let Stage::Done(a) = &results.compliant {
        let b = a.box_rule.as_done()?;
        let c = &b.counts;
        let mut line = format!(
            "Compliant (no collision, no deadlock): the box rule {} (fitted on the deadlock runs' \
             training part) covers {:.1} % of the compliant test runs with error FP/(FP+TP) {:.1} %",
            b.display(),
            100.0 * res::covering(c),
            100.0 * res::error_fdr(c)
        );
        if let Some(p) = &a.paper_rule {
            line += &format!(
                " (the paper's rule on the same runs: {:.1} % and {:.1} %)",
                100.0 * res::covering(&p.counts),
                100.0 * res::error_fdr(&p.counts)
            );
        }
        if let Some(ps) = a
            .calibrated
            .as_done()
            .and_then(|l| l.iter().find(|c| c.method == Method::Ps))
        {
            line += &format!(
                "; calibrated by PS it guarantees a violation rate ≤ ε = {} on the deadlock \
                 configuration's runs (measured {:.1} %, sampling allowance {:.1} %), coverage {:.1} %",
                a.epsilon,
                100.0 * res::violation_rate(&ps.rule.counts),
                100.0 * ps.bound,
                100.0 * res::covering(&ps.rule.counts)
            );
        }
        return Some(line + ".");
    }
    let Stage::Done(list) = &results.compliant_rules else {
        return None;
    };
    let r = list.iter().find(|r| r.method == Method::Ps)?;
    Some(format!(
        "Compliant rule (the paper's construction from the PS anchors): {}: coverage {:.1} %, \
         error FP/(FP+TP) {:.1} % on the compliant test runs.",
        r.rule,
        100.0 * res::covering(&r.vs_truth),
        100.0 * res::error_fdr(&r.vs_truth)
    ))
}

/// The default mode's anchors: how many border points have a valid anchor, the unions' sizes and
/// their error on the ground truth (None under the paper's settings, which check nothing).
fn anchors_line(results: &Results) -> Option<String> {
    let (mut valid, mut border, mut sizes, mut errors) = (0, 0, Vec::new(), Vec::new());
    let mut check = None;
    for (_, a, v) in super::tables::validated_anchors(results) {
        valid += v.valid_points;
        border += v.valid_points + v.no_valid_anchor;
        sizes.push(a.anchors.len());
        errors.push(100.0 * res::error_fdr(&a.vs_truth));
        check = Some((v.threshold, v.validation_samples));
    }
    let (threshold, samples) = check?;
    let span = |lo: f64, hi: f64, d: usize| {
        if (hi - lo).abs() < 1e-12 {
            format!("{lo:.d$}")
        } else {
            format!("{lo:.d$}–{hi:.d$}")
        }
    };
    let (smin, smax) = (sizes.iter().min()?, sizes.iter().max()?);
    let emin = errors.iter().copied().fold(f64::INFINITY, f64::min);
    let emax = errors.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(format!(
        "Anchors: {valid} of {border} border points have a valid anchor (precision lower bound ≥ \
         {threshold} on {samples} fresh samples); the {} unions have {} anchors and an error \
         FP/(FP+TP) of {} % on the ground truth.",
        sizes.len(),
        span(*smin as f64, *smax as f64, 0),
        span(emin, emax, 1)
    ))
}

fn paper_difference_line(results: &Results) -> Option<String> {
    let mut worst: Option<(f64, String)> = None;
    for row in paper::TABLE2 {
        let features = if row.features == "topological" {
            Features::Topological
        } else {
            Features::Behaviour
        };
        let Some(e) = results.experiment(Target::Safe, features) else {
            continue;
        };
        let Stage::Done(r) = &e.regions else { continue };
        let Some(m) = r.method(row.method) else {
            continue;
        };
        let acc = 100.0 * res::accuracy(&m.counts);
        let d = acc - row.rates.acc;
        if worst.as_ref().is_none_or(|(w, _)| d.abs() > w.abs()) {
            worst = Some((
                d,
                format!(
                    "{} {} accuracy {acc:.1} % vs the paper's {:.1} %",
                    row.features,
                    row.method.label(),
                    row.rates.acc
                ),
            ));
        }
    }
    let (d, what) = worst?;
    Some(format!(
        "Differs from the paper: Table 2 accuracies are within {:.1} points (largest: {what}); {}",
        d.abs(),
        if results.compat_paper {
            "the compliant rule follows the paper's construction."
        } else {
            "the compliant rule and regions are built on the deadlock runs alone, and anchors that miss their precision threshold are not used (the paper's are)."
        }
    ))
}

/// At most seven lines of findings with their numbers, for the top of the report.
pub(super) fn findings(results: &Results) -> Vec<String> {
    let mut out = Vec::new();
    let topo = classic_acc(results, Target::Safe, Features::Topological);
    let behav = classic_acc(results, Target::Safe, Features::Behaviour);
    if let (Some(t), Some(b)) = (topo, behav) {
        let (better, worse, hi, lo) = if t >= b {
            ("topological features", "behaviour parameters", t, b)
        } else {
            ("behaviour parameters", "topological features", b, t)
        };
        out.push(format!(
            "Collisions: {better} separate them better than {worse}: classic SVM accuracy {hi:.1} % vs {lo:.1} % on test ({:+.1} points).",
            hi - lo
        ));
    }
    if let Some(d) = classic_acc(results, Target::Efficient, Features::Topological) {
        out.push(format!(
            "Deadlocks: topological features separate them with classic SVM accuracy {d:.1} % on test."
        ));
    }
    out.extend(violation_line(results));
    out.extend(anchors_line(results));
    out.extend(compliant_line(results));
    out.extend(paper_difference_line(results));
    out
}
