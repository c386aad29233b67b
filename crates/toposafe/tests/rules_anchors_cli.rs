//! `toposafe rules anchors` end to end on the paper's splits and exported SVMs.
//! Expected numbers: the paper's notebook outputs and anchors (docs/paper-pipeline.md §10.2-10.3),
//! and, where the paper's own files were wrong (collision PS labels were CP labels), the counts
//! recomputed independently in this file from the split CSVs.

mod common;
use common::{assert_bad_input, paper, read};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn toposafe(args: &[&str], threads: Option<&str>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_toposafe"));
    cmd.args(["rules", "anchors"]).args(args);
    if let Some(t) = threads {
        cmd.env("RAYON_NUM_THREADS", t);
    }
    cmd.output().expect("run toposafe")
}

/// `toposafe rules anchors --compat paper` on experiment `exp` with the paper's SVM.
fn paper_run(
    exp: &str,
    label: &str,
    region: &str,
    out: &Path,
    extra: &[&str],
    threads: Option<&str>,
) -> Output {
    let dataset = paper(&format!("repo_csv/{exp}/dataset.csv"));
    let split = paper(&format!("repo_csv/{exp}"));
    let model = paper(&format!("svm_models/{exp}_svm_params.json"));
    let mut args = vec![
        "--dataset",
        &dataset,
        "--split-dir",
        &split,
        "--label",
        label,
        "--features",
        "topological",
        "--region",
        region,
        "--compat",
        "paper",
        "--model-from",
        &model,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    toposafe(&args, threads)
}

fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// union_metrics.csv row `name` as (TP, FP, TN, FN).
fn counts(dir: &Path, name: &str) -> (u64, u64, u64, u64) {
    let text = read(&dir.join("union_metrics.csv"));
    assert_eq!(
        text.lines().next().unwrap(),
        "labels,TP,FP,TN,FN,coverage,precision,error_fpr,error_fdr"
    );
    let line = text
        .lines()
        .find(|l| l.split(',').next() == Some(name))
        .unwrap_or_else(|| panic!("no row {name} in\n{text}"));
    let v: Vec<u64> = line
        .split(',')
        .skip(1)
        .take(4)
        .map(|s| s.parse().unwrap())
        .collect();
    (v[0], v[1], v[2], v[3])
}

fn anchor_rules(dir: &Path) -> (u64, BTreeSet<String>) {
    let v: serde_json::Value = serde_json::from_str(&read(&dir.join("anchors.json"))).unwrap();
    let set = v["anchors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["rule"].as_str().unwrap().to_string())
        .collect();
    (v["explained"].as_u64().unwrap(), set)
}

/// The union written to `out`: `n` explained border points, exactly the anchor rules `want`, and
/// (TP, FP, TN, FN) against the true labels and against the region's own labels.
#[track_caller]
fn assert_union(
    out: &Path,
    n: u64,
    want: &[&str],
    ground_truth: (u64, u64, u64, u64),
    region: (u64, u64, u64, u64),
) {
    let (explained, rules) = anchor_rules(out);
    assert_eq!(explained, n);
    let want: BTreeSet<String> = want.iter().map(|s| s.to_string()).collect();
    assert_eq!(rules, want);
    assert_eq!(counts(out, "ground_truth"), ground_truth);
    assert_eq!(counts(out, "region"), region);
}

// Paper (§10.2-10.3): 22 border points, anchors meanEntropy > 2.68 and medianEntropy > 2.68;
// against the true labels the union gives TP 415, FP 39, TN 357, FN 189 (notebook output). Against
// the region's labels the notebook printed 454/0/425/121, but its `test_ps.csv` held CP labels
// (§13 item 3); with the PS region's own labels the counts are 454/0/504/42 (§10.3, recomputed).
// The same run with 1 and 2 threads must write identical files.
#[test]
fn collision_ps_paper() {
    let out = testkit::temp_dir("anchors-cli").join("out");
    ok(&paper_run(
        "ExpTopologicalCollision",
        "safe",
        "ps",
        &out,
        &[],
        Some("1"),
    ));
    assert_union(
        &out,
        22,
        &["meanEntropy > 2.68", "medianEntropy > 2.68"],
        (415, 39, 357, 189),
        (454, 0, 504, 42),
    );
    let again = testkit::temp_dir("anchors-cli").join("out");
    ok(&paper_run(
        "ExpTopologicalCollision",
        "safe",
        "ps",
        &again,
        &[],
        Some("2"),
    ));
    assert_eq!(
        read(&out.join("anchors.json")),
        read(&again.join("anchors.json"))
    );
    assert_eq!(
        read(&out.join("union_metrics.csv")),
        read(&again.join("union_metrics.csv"))
    );
}

// Paper (§10.3): deadlock PS union meanE <= 2.75 or medianE <= 2.75: true labels 398/108/454/40,
// PS labels 392/114/494/0 (notebook outputs).
#[test]
fn deadlock_ps_paper() {
    let out = testkit::temp_dir("anchors-cli").join("out");
    ok(&paper_run(
        "ExpTopologicalDeadlock",
        "efficient",
        "ps",
        &out,
        &[],
        None,
    ));
    assert_union(
        &out,
        11,
        &["meanEntropy <= 2.75", "medianEntropy <= 2.75"],
        (398, 108, 454, 40),
        (392, 114, 494, 0),
    );
}

/// Compliant (+1) flags of the deadlock experiment's test rows, from split_run_indices.csv and
/// the dataset's two count columns (no collision and no deadlock), and the test rows' features.
fn compliant_test_rows() -> Vec<(bool, f64, f64)> {
    let dataset = read(Path::new(&paper(
        "repo_csv/ExpTopologicalDeadlock/dataset.csv",
    )));
    let rows: Vec<Vec<f64>> = dataset
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let map = read(Path::new(&paper(
        "repo_csv/ExpTopologicalDeadlock/split_run_indices.csv",
    )));
    map.lines()
        .skip(1)
        .filter(|l| l.starts_with("test,"))
        .map(|l| {
            let run: usize = l.split(',').nth(2).unwrap().parse().unwrap();
            let r = &rows[run];
            (r[3] == 0.0 && r[4] == 0.0, r[5], r[6])
        })
        .collect()
}

// The compliant rule from the safe (collision PS) and efficient (deadlock PS) anchors is the
// paper's box 2.68 < meanE <= 2.75 and 2.68 < medianE <= 2.75; its counts against the compliant
// ground truth of the deadlock test part are recomputed here from the CSVs.
#[test]
fn compliant_rule_on_the_deadlock_data() {
    let tmp = testkit::temp_dir("anchors-cli");
    let safe = tmp.join("safe");
    let eff = tmp.join("eff");
    ok(&paper_run(
        "ExpTopologicalCollision",
        "safe",
        "ps",
        &safe,
        &[],
        None,
    ));
    ok(&paper_run(
        "ExpTopologicalDeadlock",
        "efficient",
        "ps",
        &eff,
        &[],
        None,
    ));
    let out = tmp.join("compliant");
    let dataset = paper("repo_csv/ExpTopologicalDeadlock/dataset.csv");
    let split = paper("repo_csv/ExpTopologicalDeadlock");
    let sa = safe.join("anchors.json");
    let ea = eff.join("anchors.json");
    let o = toposafe(
        &[
            "--dataset",
            &dataset,
            "--split-dir",
            &split,
            "--label",
            "compliant",
            "--region",
            "ps",
            "--compat",
            "paper",
            "--safe-anchors",
            sa.to_str().unwrap(),
            "--efficient-anchors",
            ea.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    ok(&o);
    let v: serde_json::Value = serde_json::from_str(&read(&out.join("anchors.json"))).unwrap();
    assert_eq!(
        v["compliant_rule"]["rule"].as_str().unwrap(),
        "2.68 < meanEntropy <= 2.75 and 2.68 < medianEntropy <= 2.75"
    );
    let mut want = (0, 0, 0, 0);
    for (pos, mean, median) in compliant_test_rows() {
        let fires = mean > 2.68 && mean <= 2.75 && median > 2.68 && median <= 2.75;
        match (fires, pos) {
            (true, true) => want.0 += 1,
            (true, false) => want.1 += 1,
            (false, false) => want.2 += 1,
            (false, true) => want.3 += 1,
        }
    }
    assert_eq!(counts(&out, "compliant_rule:ground_truth"), want);
    let (tp, fp, tn, fn_) = counts(&out, "region_itself:ground_truth");
    assert_eq!(tp + fp + tn + fn_, 1000);
}

// Bad input: no point near the border, rules naming a feature the data lacks, empty data.
#[test]
fn bad_input_exits_2_without_output() {
    let tmp = testkit::temp_dir("anchors-cli");
    let out = tmp.join("out");
    let o = paper_run(
        "ExpTopologicalCollision",
        "safe",
        "ps",
        &out,
        &["--border", "1e-12"],
        None,
    );
    assert_bad_input(
        &o,
        &["no point labelled +1 by the region lies within"],
        &out,
    );

    // Default mode: a grid or threshold that leaves nothing to explain names the reason and a fix.
    let dataset = paper("repo_csv/ExpTopologicalCollision/dataset.csv");
    let split = paper("repo_csv/ExpTopologicalCollision");
    let default_run = |extra: &[&str]| {
        let mut args = vec![
            "--dataset",
            &dataset,
            "--split-dir",
            &split,
            "--label",
            "safe",
        ];
        args.extend_from_slice(extra);
        args.extend_from_slice(&["--out", out.to_str().unwrap()]);
        toposafe(&args, None)
    };
    // Measured: at quartile resolution none of the 15 PS border points has an anchor whose
    // precision bound reaches 0.95 (docs/rules-anchors.md).
    let o = default_run(&["--grid", "quartiles"]);
    assert_bad_input(
        &o,
        &[
            "none of the 15 border points got a valid anchor",
            "a finer --grid",
        ],
        &out,
    );
    let o = default_run(&["--grid", "1"]);
    assert_bad_input(&o, &["one bin has no cut", "--grid deciles"], &out);
    // 4 features x 199 cuts = 796 predicates; at most 32 cuts per feature fit in 128.
    let o = default_run(&["--grid", "200"]);
    assert_bad_input(&o, &["796 candidate predicates", "e.g. --grid 33"], &out);
    let o = default_run(&["--threshold", "1.5"]);
    assert_bad_input(&o, &["`threshold` = 1.5"], &out);

    let bogus = tmp.join("bogus.json");
    std::fs::write(
        &bogus,
        r#"{"anchors": [{"conditions": [{"feature": "foo", "op": ">", "threshold": 1.0}]}]}"#,
    )
    .unwrap();
    let dataset = paper("repo_csv/ExpTopologicalDeadlock/dataset.csv");
    let split = paper("repo_csv/ExpTopologicalDeadlock");
    let b = bogus.to_str().unwrap();
    let o = toposafe(
        &[
            "--dataset",
            &dataset,
            "--split-dir",
            &split,
            "--label",
            "compliant",
            "--safe-anchors",
            b,
            "--efficient-anchors",
            b,
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert_bad_input(&o, &["unknown feature `foo`"], &out);

    let empty: PathBuf = tmp.join("empty.csv");
    std::fs::write(
        &empty,
        "seed,safety_margin,eta,tau,steps,collisions,deadlocks,mean_entropy,median_entropy,std_entropy,iqr_entropy\n",
    )
    .unwrap();
    let o = toposafe(
        &[
            "--dataset",
            empty.to_str().unwrap(),
            "--label",
            "safe",
            "--out",
            out.to_str().unwrap(),
        ],
        None,
    );
    assert_bad_input(&o, &[], &out);
}
