//! Rule algebra: canonical form, display, parsing, evaluation and metrics.

use rules::{
    Condition, Confusion, FlatRows, Op, Rule, RuleError, RuleSet, confusion_from_flags,
    confusion_from_pm1, rule_metrics,
};

const NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];

fn c(f: usize, op: Op, t: f64) -> Condition {
    Condition::new(f, NAMES[f], op, t)
}

/// Hand-worked: redundant bounds collapse to the tightest, order is (feature, <= before >).
#[test]
fn canonical_form_keeps_tightest_bounds_sorted() {
    let r = Rule::new([
        c(1, Op::Le, 2.75),
        c(0, Op::Gt, 2.6),
        c(0, Op::Gt, 2.68),
        c(1, Op::Le, 2.8),
    ]);
    assert_eq!(
        r.to_string(),
        "meanEntropy > 2.68 and medianEntropy <= 2.75"
    );
    let same = Rule::new([c(0, Op::Gt, 2.68), c(1, Op::Le, 2.75)]);
    assert_eq!(r, same);
    let interval = Rule::new([c(0, Op::Le, 2.75), c(0, Op::Gt, 2.68)]);
    assert_eq!(
        interval.display_interval(None),
        "2.68 < meanEntropy <= 2.75"
    );
    assert_eq!(
        interval.to_string(),
        "meanEntropy <= 2.75 and meanEntropy > 2.68"
    );
    assert!(interval.is_satisfiable());
    assert!(!Rule::new([c(0, Op::Le, 2.0), c(0, Op::Gt, 2.0)]).is_satisfiable());
    assert_eq!(Rule::always().to_string(), "true");
}

/// Hand-worked: rounding for display, parsing round-trips (incl. skope-rules file syntax).
#[test]
fn parse_and_display_round_trip() {
    let r = Rule::parse(
        "IF meanEntropy <= 2.6607576608657837 and medianEntropy > 2.6 THEN output = 1",
        &NAMES,
    )
    .unwrap();
    assert_eq!(
        r.to_string(),
        "meanEntropy <= 2.6607576608657837 and medianEntropy > 2.6"
    );
    assert_eq!(
        r.display_with(Some(2)),
        "meanEntropy <= 2.66 and medianEntropy > 2.60"
    );
    let i = Rule::parse("2.68 < meanEntropy <= 2.75", &NAMES).unwrap();
    assert_eq!(i, Rule::new([c(0, Op::Gt, 2.68), c(0, Op::Le, 2.75)]));
    assert_eq!(Rule::parse(&i.display_interval(None), &NAMES).unwrap(), i);
    match Rule::parse("speed > 2", &NAMES) {
        Err(RuleError::UnknownFeature { name, .. }) => assert_eq!(name, "speed"),
        other => panic!("expected unknown feature, got {other:?}"),
    }
    assert!(matches!(
        Rule::parse("meanEntropy >= 2", &NAMES),
        Err(RuleError::BadTerm { .. })
    ));
    assert!(matches!(
        Rule::parse("meanEntropy > x", &NAMES),
        Err(RuleError::BadTerm { .. })
    ));
}

/// Hand-worked on a 4-row matrix: evaluation of rules, OR of rules, and both matrix layouts.
#[test]
fn evaluation_on_rows_and_flat() {
    let rows = vec![
        vec![1.0, 5.0, 0.0, 0.0],
        vec![2.0, 4.0, 0.0, 0.0],
        vec![3.0, 3.0, 0.0, 0.0],
        vec![f64::NAN, 2.0, 0.0, 0.0],
    ];
    let a = Rule::new([c(0, Op::Gt, 1.0), c(0, Op::Le, 2.0)]);
    let b = Rule::single(c(1, Op::Le, 3.0));
    assert_eq!(a.evaluate(&rows).unwrap(), [false, true, false, false]);
    assert_eq!(b.evaluate(&rows).unwrap(), [false, false, true, true]);
    let set = RuleSet::new(vec![a.clone(), b]);
    assert_eq!(set.evaluate(&rows).unwrap(), [false, true, true, true]);
    let flat: Vec<f64> = rows.concat();
    let fr = FlatRows::new(&flat, 4).unwrap();
    assert_eq!(set.evaluate(&fr).unwrap(), [false, true, true, true]);
    assert!(FlatRows::new(&flat, 3).is_err());
    let narrow = vec![vec![1.0]];
    assert!(matches!(
        set.evaluate(&narrow),
        Err(RuleError::FeatureOutOfRange {
            feature: 1,
            n_features: 1,
            ..
        })
    ));
    let ragged = vec![vec![1.0, 2.0], vec![1.0]];
    assert!(matches!(
        a.evaluate(&ragged),
        Err(RuleError::RaggedRows { row: 1, .. })
    ));
    assert!(
        RuleSet::default()
            .evaluate(&rows)
            .unwrap()
            .iter()
            .all(|&f| !f)
    );
}

/// The paper's own worked example (docs/xai-algorithms.md §3): TP 415, FP 39, TN 357, FN 189 gives
/// C = 0.687, FP/(FP+TP) = 0.0859 and E = FP/(FP+TN) = 39/396 = 0.0985.
#[test]
fn metrics_match_the_papers_worked_example() {
    let m = rule_metrics(&Confusion {
        tp: 415,
        fp: 39,
        tn: 357,
        fn_: 189,
    });
    assert!((m.coverage - 415.0 / 604.0).abs() < 1e-12);
    assert!((m.coverage - 0.687).abs() < 5e-4);
    assert!((m.error_fdr - 0.0859).abs() < 5e-5);
    assert!((m.error_fpr - 0.0985).abs() < 5e-5);
    assert!((m.relevance - (415.0 / 604.0) * (1.0 - 39.0 / 396.0)).abs() < 1e-12);
    assert!((m.precision - 415.0 / 454.0).abs() < 1e-12);
    let pred = [true, true, false, false, true];
    let labels = [1i8, -1, -1, 1, 1];
    let c1 = confusion_from_pm1(&pred, &labels, 1).unwrap();
    assert_eq!(
        c1,
        Confusion {
            tp: 2,
            fp: 1,
            tn: 1,
            fn_: 1
        }
    );
    let cneg = confusion_from_pm1(&pred, &labels, -1).unwrap();
    assert_eq!(
        cneg,
        Confusion {
            tp: 1,
            fp: 2,
            tn: 1,
            fn_: 1
        }
    );
    assert!(confusion_from_pm1(&pred, &[1.0, 0.0, 1.0, 1.0, 1.0], 1.0).is_err());
    assert!(confusion_from_pm1(&pred, &[1i8], 1).is_err());
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// The paper's SkopeRules rule files, OR-ed and evaluated on its test split, reproduce the notebook's
/// confusion matrices (docs/paper-pipeline.md §5.4): collision model TP 356, FP 96, TN 481, FN 67;
/// no-collision model TP 520, FP 88, TN 335, FN 57.
#[test]
fn paper_rule_files_reproduce_the_papers_confusions() {
    let dir = testkit::reference("paper-data/repo_csv/ExpTopologicalCollision");
    let (header, rows) = read_csv(&dir.join("test.csv"));
    let out = header.iter().position(|h| h == "output").unwrap();
    let collided: Vec<bool> = rows.iter().map(|r| r[out] > 0.0).collect();
    for (file, target, expected) in [
        (
            "skope_rules_collisions.csv",
            true,
            Confusion {
                tp: 356,
                fp: 96,
                tn: 481,
                fn_: 67,
            },
        ),
        (
            "skope_rules_noncollisions.csv",
            false,
            Confusion {
                tp: 520,
                fp: 88,
                tn: 335,
                fn_: 57,
            },
        ),
    ] {
        let text = std::fs::read_to_string(dir.join("skope").join(file)).unwrap();
        let set = RuleSet::new(
            text.lines()
                .filter(|l| !l.is_empty())
                .map(|l| {
                    let body = l.split_once(": ").unwrap().1;
                    Rule::parse(body, &header).unwrap()
                })
                .collect(),
        );
        let pred = set.evaluate(&rows).unwrap();
        let actual: Vec<bool> = collided.iter().map(|&c| c == target).collect();
        assert_eq!(
            confusion_from_flags(&pred, &actual).unwrap(),
            expected,
            "{file}"
        );
    }
}
