//! Shared helpers of the SkopeRules tests: paper split loading, CSV writing for the Python peer.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root, from this crate's own manifest dir (not testkit's compiled-in one, which
/// is wrong when testkit was last built from another checkout sharing `target/`).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

/// `reference/<rel>`, the vendored reference data.
pub fn reference(rel: &str) -> PathBuf {
    testkit::reference(rel)
}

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
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let idx: Vec<usize> = features
        .iter()
        .map(|n| header.iter().position(|h| h == n).unwrap())
        .collect();
    let out = header.iter().position(|h| *h == "output").unwrap();
    let mut x = Vec::new();
    let mut y = Vec::new();
    for l in lines.filter(|l| !l.is_empty()) {
        let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
        x.push(idx.iter().map(|&i| v[i]).collect());
        y.push(v[out] > 0.0);
    }
    (x, y)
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

/// A fresh scratch folder under `target/test-tmp`.
pub fn tmp(tag: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::SeqCst);
    let dir = root()
        .join("target")
        .join("test-tmp")
        .join(format!("{tag}-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The xai venv's Python (created through testkit if it does not exist yet).
fn xai_python() -> PathBuf {
    let py = root().join("target/pyenv/xai/bin/python");
    if root().join("target/pyenv/xai/.ready").exists() && py.exists() {
        py
    } else {
        testkit::python("xai")
    }
}

/// Runs scripts/skope_ref.py with the xai venv and parses its JSON.
pub fn skope_ref(args: &[&str]) -> serde_json::Value {
    let out = Command::new(xai_python())
        .arg(root().join("scripts/skope_ref.py"))
        .args(args)
        .output()
        .expect("spawn python");
    assert!(
        out.status.success(),
        "skope_ref.py failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&String::from_utf8(out.stdout).unwrap()).unwrap()
}
