//! Anchors against the real anchor-exp 0.0.2.0 (scripts/anchors_ref.py in the `xai` venv) on a
//! small synthetic problem where the search has a unique answer (no ties within the KL-LUCB
//! tolerance), so both implementations must print the same anchor despite different RNGs.

use rules::anchors::{AnchorConfig, AnchorExplainer};
use std::fmt::Write as _;

/// 401 rows; columns a, b, c are fixed permutations of 0..=400 (quartile cuts 100, 200, 300).
fn grid_train() -> Vec<f64> {
    (0..401u64)
        .flat_map(|i| [(i * 7) % 401, (i * 13 + 5) % 401, (i * 29 + 11) % 401].map(|v| v as f64))
        .collect()
}

fn boxed(x: &[f64]) -> i8 {
    if x[0] > 200.0 && x[1] <= 300.0 { 1 } else { -1 }
}

fn write_csv(path: &std::path::Path, rows: &[f64]) {
    let mut s = String::from("a,b,c\n");
    for r in rows.chunks(3) {
        writeln!(s, "{},{},{}", r[0], r[1], r[2]).unwrap();
    }
    std::fs::write(path, s).unwrap();
}

// Points chosen so that the answer is unique by hand: inside the box with a, b in (200, 300]
// the first-round precisions are a > 200: 0.75, next best 0.5 (gap > ε = 0.15), and then only
// b <= 300 reaches precision 1 → {a > 200, b <= 300}; outside with a in (100, 200] and b in
// (200, 300], a <= 200 alone has precision 1 for the −1 class, every other predicate ≤ 0.75.
#[test]
fn same_anchors_as_anchor_exp() {
    let dir = testkit::temp_dir("anchors-peer");
    let train = grid_train();
    let points = [
        250.0, 250.0, 17.0, 220.0, 280.0, 390.0, 299.0, 201.0, 200.0, 150.0, 250.0, 3.0, 101.0,
        299.0, 333.0,
    ];
    write_csv(&dir.join("train.csv"), &train);
    write_csv(&dir.join("points.csv"), &points);
    let out = testkit::run_python(
        "xai",
        "scripts/anchors_ref.py",
        &[
            "--train",
            dir.join("train.csv").to_str().unwrap(),
            "--points",
            dir.join("points.csv").to_str().unwrap(),
            "--model",
            "box",
            "--threshold",
            "0.95",
            "--seed",
            "1",
            "--repeats",
            "2",
        ],
    );
    let names = ["a", "b", "c"].iter().map(|s| s.to_string()).collect();
    let ex = AnchorExplainer::new(names, &train).unwrap();
    for beam in [1, 4] {
        // anchor-exp's search: quartiles, no validity check, threshold 0.95 as passed above.
        let cfg = AnchorConfig {
            beam_size: beam,
            threshold: 0.95,
            ..AnchorConfig::paper()
        };
        let ours = ex.explain_many(&points, &boxed, &cfg, 0).unwrap();
        for line in out.lines() {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            let i = v["point"].as_u64().unwrap() as usize;
            let mut theirs: Vec<String> = v["names"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| s.as_str().unwrap().to_string())
                .collect();
            let mut mine = ours[i].names.clone();
            theirs.sort();
            mine.sort();
            assert_eq!(mine, theirs, "point {i}, beam {beam}");
            assert_eq!(ours[i].label as i64, v["label"].as_i64().unwrap());
        }
    }
}
