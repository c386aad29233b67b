//! The paper's SkopeRules experiment (search + refit, two models) with the PyPI build's mirrored
//! "OOB" rows reproduces the rule files the paper shipped (reference/paper-data/repo_csv/*/skope/)
//! and its test confusions (docs/paper-pipeline.md §5.4, notebook outputs).

mod skope_common;
use rules::Confusion;
use rules::skope::{OobMode, SearchParams, SkopeParams, run_experiment};
use skope_common::*;

fn file_rules(exp: &str, file: &str, names: &[String]) -> Vec<String> {
    let path = reference(&format!("paper-data/repo_csv/{exp}/skope/{file}"));
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.is_empty())
        .map(|l| rules::Rule::parse_skope_line(l, names).unwrap().to_string())
        .collect()
}

fn check(exp: &str, features: &[&str], files: [&str; 2], confusions: [[u64; 4]; 2]) {
    let names = names(features);
    let (x, bad) = paper_split_features(exp, "train", features);
    let (tx, tbad) = paper_split_features(exp, "test", features);
    let pm1 = |b: &[bool]| -> Vec<i8> { b.iter().map(|&v| if v { -1 } else { 1 }).collect() };
    let params = SearchParams {
        base: SkopeParams {
            oob: OobMode::PaperMirror,
            ..SkopeParams::default()
        },
        ..SearchParams::default()
    };
    let r = run_experiment(&x, &pm1(&bad), &tx, &pm1(&tbad), &names, &params).unwrap();
    for (k, m) in [&r.bad_outcome, &r.good_outcome].into_iter().enumerate() {
        let ours: Vec<String> = m
            .search
            .model
            .rules
            .iter()
            .map(|s| s.rule.to_string())
            .collect();
        assert_eq!(
            ours,
            file_rules(exp, files[k], &names),
            "{exp} {}",
            files[k]
        );
        let [tp, fp, tn, fn_] = confusions[k];
        assert_eq!(m.test, Confusion { tp, fp, tn, fn_ }, "{exp} {}", files[k]);
    }
}

#[test]
fn topological_collision() {
    check(
        "ExpTopologicalCollision",
        &TOPO,
        [
            "skope_rules_collisions.csv",
            "skope_rules_noncollisions.csv",
        ],
        [[356, 96, 481, 67], [520, 88, 335, 57]],
    );
}

#[test]
fn topological_deadlock() {
    check(
        "ExpTopologicalDeadlock",
        &TOPO,
        ["skope_rules_deadlocks.csv", "skope_rules_nondeadlocks.csv"],
        [[516, 65, 371, 48], [414, 93, 471, 22]],
    );
}

#[test]
fn behaviour_collision() {
    check(
        "ExpBehaviorCollision",
        &BEHAVIOR,
        [
            "skope_rules_collisions.csv",
            "skope_rules_noncollisions.csv",
        ],
        [[244, 28, 494, 234], [473, 116, 362, 49]],
    );
}
