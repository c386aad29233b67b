//! The design surrogate's calibration on held-out runs, for `scripts/surrogate_calibration.py`,
//! which fits scikit-learn's classifiers (SVC with Platt scaling, Gaussian process,
//! gradient boosting) on the same runs in the same invocation and prints every model's scores.
//!
//! usage: surrogate_calibration TRAIN_RUNS_CSV TEST_RUNS_CSV SIGMA_MAX
//!   runs.csv files of `toposafe simulate` (parameters sampled over the config's box; sigma in
//!   [0, SIGMA_MAX], eta and tau in [0, 1]); the target is compliant (no collision, no deadlock).
//! Prints `toposafe_kernel,<log loss>,<brier>,<seconds>` and the chosen bandwidths.

use pipeline::design::Surrogate;
use std::time::Instant;

fn read(path: &str, sigma_max: f64) -> (Vec<Vec<f64>>, Vec<bool>) {
    let mut r = csv::Reader::from_path(path).expect("runs.csv");
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for rec in r.records() {
        let rec = rec.expect("row");
        let f = |i: usize| rec[i].parse::<f64>().expect("number");
        x.push(vec![f(1) / sigma_max, f(2), f(3)]);
        y.push(f(5) == 0.0 && f(6) == 0.0);
    }
    (x, y)
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    assert_eq!(
        a.len(),
        4,
        "usage: surrogate_calibration TRAIN TEST SIGMA_MAX"
    );
    let sigma_max: f64 = a[3].parse().expect("SIGMA_MAX");
    let (xt, yt) = read(&a[1], sigma_max);
    let (xv, yv) = read(&a[2], sigma_max);
    let t = Instant::now();
    let s = Surrogate::fit(&xt, &yt);
    let secs = t.elapsed().as_secs_f64();
    let (mut ll, mut brier) = (0.0, 0.0);
    for (x, y) in xv.iter().zip(&yv) {
        let p = s.at(x).p.clamp(1e-15, 1.0 - 1e-15);
        let t = if *y { 1.0 } else { 0.0 };
        ll -= t * p.ln() + (1.0 - t) * (1.0 - p).ln();
        brier += (p - t) * (p - t);
    }
    let n = yv.len() as f64;
    println!("toposafe_kernel,{:.4},{:.4},{secs:.2}", ll / n, brier / n);
    println!("# bandwidths {:?}", s.bandwidths);
}
