//! The compliant analysis on the paper's published deadlock runs and split (default mode).
//! Reference: the paper's PS compliant rule (§5.3), `2.68 <= meanEntropy <= 2.75 AND 2.68 <=
//! medianEntropy <= 2.75`, on the published test part gives TP 260, FP 97, TN 564, FN 79
//! (coverage 0.767, error FP/(FP+TP) 0.272), counted with numpy on `dataset.csv` and
//! `split_run_indices.csv`.

use pipeline::published::{Published, Source};
use pipeline::reproduce::{compliant::compliant_analysis, data::load_published};
use pipeline::results::{Construction, Method, violation_rate};

#[test]
fn compliant_rule_beats_the_papers_and_calibrated_boxes_keep_their_bound() {
    let published = Published::resolve(&Source::Embedded).unwrap();
    let prepared = load_published(
        &published,
        vocab::Compat::Correct,
        10_000,
        false,
        &pipeline::Silent,
    )
    .unwrap();
    let p = prepared
        .iter()
        .find(|p| p.spec.target == vocab::Outcome::Compliant)
        .unwrap();
    let a = compliant_analysis(p);

    let paper = a.paper_rule.as_ref().unwrap().counts;
    assert_eq!(
        (paper.tp, paper.fp, paper.tn, paper.fn_),
        (260, 97, 564, 79)
    );
    let cov = |c: &vocab::Confusion| c.tp as f64 / (c.tp + c.fn_) as f64;
    let err = |c: &vocab::Confusion| c.fp as f64 / (c.fp + c.tp) as f64;

    // The box fitted on the training part: non-empty, and at least as good as the paper's rule on
    // both axes, strictly better on one.
    let ours = a.box_rule.as_done().unwrap().counts;
    assert!(ours.tp > 0);
    assert!(
        (cov(&ours) > cov(&paper) && err(&ours) <= err(&paper))
            || (err(&ours) < err(&paper) && cov(&ours) >= cov(&paper)),
        "ours: coverage {} error {}; paper: {} {}",
        cov(&ours),
        err(&ours),
        cov(&paper),
        err(&paper)
    );

    // The calibrated boxes: measured violation within the sampling allowance of ε.
    let n = p.data.test.len() as f64;
    let allowance = 0.1 + 2.33 * (0.1f64 * 0.9 / n).sqrt();
    let calibrated = a.calibrated.as_done().unwrap();
    assert_eq!(calibrated.len(), 2);
    for c in calibrated {
        assert!(c.rule.counts.tp > 0, "{:?} box is empty", c.method);
        assert!(violation_rate(&c.rule.counts) <= allowance);
        assert!((c.bound - allowance).abs() < 1e-12);
    }

    // The kept region (safe ∩ efficient at ε/2 each) keeps its guarantee on test and is not empty.
    let regions = a.regions.as_done().unwrap();
    for method in [Method::Ps, Method::Cp] {
        let r = regions
            .iter()
            .find(|r| r.kept && r.method == method)
            .unwrap();
        assert_eq!(r.construction, Construction::Intersection);
        assert!(r.counts.tp > 0 && r.violation_rate() <= allowance);
    }
}
