//! Parity of the pair plot's KDE with `scipy.stats.gaussian_kde` (Scott's factor), the peer the
//! paper's seaborn pair plots use, on 300 synthetic values and a 50-point grid.

mod common;

use report::plots::kde::{gaussian_kde_scott, linspace};
use std::process::Command;

#[test]
fn kde_matches_scipy_gaussian_kde() {
    let mut r = common::Lcg::new(11);
    let data: Vec<f64> = (0..300).map(|_| 2.68 + 0.02 * r.normal()).collect();
    let grid = linspace(2.58, 2.78, 50);
    let ours = gaussian_kde_scott(&data, &grid).unwrap();

    let join = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:?}"))
            .collect::<Vec<_>>()
            .join(",")
    };
    let script = format!(
        "import numpy as np\nfrom scipy.stats import gaussian_kde\n\
         d = np.array([{}])\ng = np.array([{}])\n\
         print(' '.join(repr(float(v)) for v in gaussian_kde(d)(g)))",
        join(&data),
        join(&grid)
    );
    let out = testkit::run_ok(Command::new(testkit::python("peers")).arg("-c").arg(script));
    let scipy: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .map(|s| s.parse().unwrap())
        .collect();
    assert_eq!(scipy.len(), ours.len());
    for (i, (a, b)) in ours.iter().zip(&scipy).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1.0),
            "grid point {i}: ours {a}, scipy {b}"
        );
    }
}
