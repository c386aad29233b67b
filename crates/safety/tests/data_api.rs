//! Loading the paper's datasets and splits. Expected class sizes are the published numbers of
//! docs/paper-pipeline.md §4.1 and §4.3 (counted from the paper's notebooks).

use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Part, Split, SplitData};
use std::path::PathBuf;

fn exp(name: &str) -> PathBuf {
    testkit::reference(&format!("paper-data/repo_csv/{name}"))
}

fn sizes(d: &SplitData) -> [(usize, usize); 3] {
    [&d.train, &d.test, &d.calib].map(|p| (p.n_positive(), p.len() - p.n_positive()))
}

#[test]
fn paper_splits_give_the_notebooks_class_sizes() {
    // spec §4.3 "Resulting SVM class sizes (+1 / -1)" with the paper's count-1 label bug.
    let cases = [
        (
            "ExpTopologicalCollision",
            Outcome::Safe,
            FeatureSet::Topological,
            [(2340, 1660), (604, 396), (2885, 2115)],
        ),
        (
            "ExpTopologicalDeadlock",
            Outcome::Efficient,
            FeatureSet::Topological,
            [(1684, 2316), (438, 562), (2127, 2873)],
        ),
        (
            "ExpBehaviorCollision",
            Outcome::Safe,
            FeatureSet::Behavior,
            [(2152, 1848), (546, 454), (2754, 2246)],
        ),
    ];
    for (name, label, set, expected) in cases {
        let data = SplitData::from_paper_dir(&exp(name), set, label, LabelMapping::Paper).unwrap();
        assert_eq!(sizes(&data), expected, "{name}");
    }
}

#[test]
fn correct_labels_count_every_event() {
    // spec §4.1: 4443 collision runs of 10 000; deadlock dataset: 5757 deadlock runs, 3310 compliant.
    let ds = Dataset::load(&exp("ExpTopologicalCollision").join("dataset.csv")).unwrap();
    let all: Vec<usize> = (0..ds.len()).collect();
    let y = ds
        .labels(Outcome::Safe, LabelMapping::Correct, &all)
        .unwrap();
    assert_eq!(y.iter().filter(|&&v| v < 0).count(), 4443);
    let ds = Dataset::load(&exp("ExpTopologicalDeadlock").join("dataset.csv")).unwrap();
    let y = ds
        .labels(Outcome::Efficient, LabelMapping::Correct, &all)
        .unwrap();
    assert_eq!(y.iter().filter(|&&v| v < 0).count(), 5757);
    let y = ds
        .labels(Outcome::Compliant, LabelMapping::Paper, &all)
        .unwrap();
    assert_eq!(y.iter().filter(|&&v| v > 0).count(), 3310);
}

#[test]
fn matching_by_parameters_equals_the_run_index_map() {
    // Copy the split files without split_run_indices.csv: rows must be matched by (sigma, eta, tau)
    // to the same runs as the exported map says.
    let src = exp("ExpTopologicalDeadlock");
    let dir = testkit::temp_dir("split-match");
    for part in Part::ALL {
        std::fs::copy(src.join(part.file_name()), dir.join(part.file_name())).unwrap();
    }
    let ds = Dataset::load(&src.join("dataset.csv")).unwrap();
    let with_map = Split::from_dir(&src, &ds).unwrap();
    let by_params = Split::from_dir(&dir, &ds).unwrap();
    for part in Part::ALL {
        assert_eq!(with_map.rows(part), by_params.rows(part), "{part:?}");
    }
    assert_eq!(with_map.train.len(), 4000);
    assert_eq!(with_map.test.len(), 1000);
    assert_eq!(with_map.calib.len(), 5000);
}

#[test]
fn random_split_is_seeded_and_proportional() {
    let a = Split::random(1000, 7, None).unwrap();
    let b = Split::random(1000, 7, None).unwrap();
    let c = Split::random(1000, 8, None).unwrap();
    assert_eq!(
        (a.train.len(), a.test.len(), a.calib.len()),
        (400, 100, 500)
    );
    assert_eq!(a.train, b.train);
    assert_ne!(a.train, c.train);
    let mut all: Vec<usize> = a
        .train
        .iter()
        .chain(&a.test)
        .chain(&a.calib)
        .copied()
        .collect();
    all.sort_unstable();
    assert_eq!(all, (0..1000).collect::<Vec<_>>());
    // Stratified: 300 of class -1 -> 120 / 30 / 150 of them per part.
    let y: Vec<i8> = (0..1000).map(|i| if i % 10 < 3 { -1 } else { 1 }).collect();
    let s = Split::random(1000, 7, Some(&y)).unwrap();
    let neg = |rows: &[usize]| rows.iter().filter(|&&r| y[r] < 0).count();
    assert_eq!((neg(&s.train), neg(&s.test), neg(&s.calib)), (120, 30, 150));
}

#[test]
fn compliant_split_of_the_victosdur77_experiment_matches_by_parameters() {
    // The [V] SafeNavigation folder has no split_run_indices.csv: rows are matched by (sigma, eta,
    // tau) to the deadlock dataset. Spec §9, row "[V] SafeNav": TP + FN = 264 + 60 = 324 compliant
    // and FP + TN = 114 + 562 = 676 non-compliant test runs.
    let dir = exp("ExpTopologicalSafeNavigation_victosdur77_only");
    let ds = Dataset::load(&dir.join("dataset.csv")).unwrap();
    let split = Split::from_dir(&dir, &ds).unwrap();
    let data = SplitData::new(
        &ds,
        &split,
        FeatureSet::Topological,
        Outcome::Compliant,
        LabelMapping::Paper,
    )
    .unwrap();
    assert_eq!(data.test.n_positive(), 324);
    assert_eq!(data.test.len(), 1000);
    let again = SplitData::from_paper_dir(
        &dir,
        FeatureSet::Topological,
        Outcome::Compliant,
        LabelMapping::Paper,
    )
    .unwrap();
    assert_eq!(again.test.rows, data.test.rows);
}
