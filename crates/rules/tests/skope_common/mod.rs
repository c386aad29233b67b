//! Shared helpers of the rules crate's tests on the paper's data and the Python peers: paper split
//! and CSV column loading, CSV writing for the peer, skope_ref.py runs and its string floats.
#![allow(dead_code)]

use std::path::Path;

/// `reference/<rel>`, the vendored reference data.
pub use testkit::reference;

pub const TOPO: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];

pub const BEHAVIOR: [&str; 3] = ["SafetyMargin", "Eta", "Tau"];

/// (rows of the 4 topological features, bad-outcome flag = `output > 0`) of a paper split CSV.
pub fn paper_split(exp: &str, split: &str) -> (Vec<Vec<f64>>, Vec<bool>) {
    paper_split_features(exp, split, &TOPO)
}

/// As [`paper_split`] with the given feature columns.
pub fn paper_split_features(
    exp: &str,
    split: &str,
    features: &[&str],
) -> (Vec<Vec<f64>>, Vec<bool>) {
    let path = reference(&format!("paper-data/repo_csv/{exp}/{split}.csv"));
    let mut cols = features.to_vec();
    cols.push("output");
    read_columns(&path, &cols)
        .chunks_exact(cols.len())
        .map(|r| (r[..features.len()].to_vec(), r[features.len()] > 0.0))
        .unzip()
}

/// The named columns of a CSV with a header (plain numbers only), row-major: `cols.len()` values
/// per row, in the order of `cols`.
pub fn read_columns(path: &Path, cols: &[&str]) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx: Vec<usize> = cols
        .iter()
        .map(|c| header.iter().position(|h| h == c).unwrap())
        .collect();
    let mut out = Vec::new();
    for l in lines.filter(|l| !l.is_empty()) {
        let v: Vec<&str> = l.split(',').collect();
        out.extend(idx.iter().map(|&i| v[i].parse::<f64>().unwrap()));
    }
    out
}

pub fn names(n: &[&str]) -> Vec<String> {
    n.iter().map(|s| s.to_string()).collect()
}

/// Writes `names..., y` with f64 values in shortest round-trip form.
pub fn write_csv(path: &Path, names: &[String], x: &[Vec<f64>], y: &[bool]) {
    let mut s = names.join(",");
    s.push_str(",y\n");
    for (r, &t) in x.iter().zip(y) {
        for v in r {
            s.push_str(&format!("{v:?},"));
        }
        s.push_str(if t { "1\n" } else { "0\n" });
    }
    std::fs::write(path, s).unwrap();
}

/// Runs scripts/skope_ref.py with the xai venv and parses its JSON.
pub fn skope_ref(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&testkit::run_python("xai", "scripts/skope_ref.py", args)).unwrap()
}

/// A float skope_ref.py wrote as a string (Python's repr, so every bit survives the JSON reader).
pub fn float(v: &serde_json::Value) -> f64 {
    v.as_str().unwrap().parse().unwrap()
}

/// An array of [`float`]s.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(float).collect()
}
