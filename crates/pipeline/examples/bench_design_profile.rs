//! The design-efficiency comparison of `bench_design` on a synthetic oracle, fast enough for many
//! seeds: P(compliant | σ, η, τ) = the deadlock config's measured compliance rate in bins of
//! 0.025 m of σ and 0.25 s of τ (2,000 uniform runs of `toposafe simulate --preset deadlock`,
//! seeds 0–1999, about 25 per bin); η does not matter. A run succeeds iff its 32-bit seed / 2^32
//! < P.
//!
//! usage: bench_design_profile EPSILON SEEDS N
//! Prints, per strategy and search budget (adaptive N; uniform N, 2N, 3N; 400 verification runs
//! each), the designs whose verification failed, the mean and the median verified volume.
//! `ONLY=0,3` runs some of the four (by position); `ROUND_DIV=k` makes rounds of N / k runs
//! (default 3); `GRID=g` searches boxes on g cells per parameter (default 16); `DIAG=1` prints each design's box, its predicted rate, its true average rate
//! (exact: the profile is constant on its bins) and its verification on stderr.

// The table holds measured rates; one of them (0.318) happens to be near 1/π.
#![allow(clippy::approx_constant)]

use pipeline::design::{DesignOptions, Dimension, Oracle, Strategy, design};

/// Compliant fraction per (σ bin of 0.025 m over [0, 0.5], τ bin of 0.25 s over [0, 1]).
const PROFILE: [[f64; 4]; 20] = [
    [0.138, 0.259, 0.0, 0.0],
    [0.889, 0.375, 0.2, 0.0],
    [0.97, 0.852, 0.615, 0.519],
    [0.963, 1.0, 0.875, 0.72],
    [0.96, 0.96, 0.917, 0.789],
    [0.879, 0.964, 0.958, 0.964],
    [0.818, 0.955, 0.818, 0.811],
    [0.567, 0.88, 0.815, 0.76],
    [0.458, 0.5, 0.65, 0.643],
    [0.25, 0.087, 0.318, 0.393],
    [0.034, 0.233, 0.087, 0.28],
    [0.0, 0.0, 0.033, 0.0],
    [0.0, 0.0, 0.0, 0.04],
    [0.0, 0.0, 0.0, 0.067],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.042],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
];

struct Profile(Vec<Dimension>);

impl Oracle for Profile {
    fn dimensions(&self) -> &[Dimension] {
        &self.0
    }
    fn target(&self, x: &[f64], seed: u32) -> pipeline::Result<bool> {
        let s = ((x[0] / 0.025) as usize).min(PROFILE.len() - 1);
        let t = ((x[2] / 0.25) as usize).min(3);
        Ok((seed as f64) / 4294967296.0 < PROFILE[s][t])
    }
    fn describe(&self) -> String {
        "the deadlock config's compliance profile".into()
    }
}

/// The true average of P over a normalised box (σ, η, τ), exactly: the profile is constant on
/// its bins.
fn true_rate(lo: &[f64], hi: &[f64]) -> f64 {
    let overlap = |a: f64, b: f64, c: f64, d: f64| (b.min(d) - a.max(c)).max(0.0);
    let (sn, tn) = (PROFILE.len() as f64, 4.0);
    let mut sum = 0.0;
    for (i, row) in PROFILE.iter().enumerate() {
        let ws = overlap(lo[0], hi[0], i as f64 / sn, (i + 1) as f64 / sn);
        for (j, p) in row.iter().enumerate() {
            let wt = overlap(lo[2], hi[2], j as f64 / tn, (j + 1) as f64 / tn);
            sum += ws * wt * p;
        }
    }
    sum / ((hi[0] - lo[0]) * (hi[2] - lo[2]))
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    assert_eq!(a.len(), 4, "usage: bench_design_profile EPSILON SEEDS N");
    let epsilon: f64 = a[1].parse().expect("EPSILON");
    let seeds: u64 = a[2].parse().expect("SEEDS");
    let n: usize = a[3].parse().expect("N");
    let dim = |name: &str, to: f64| Dimension {
        name: name.into(),
        unit: "".into(),
        from: 0.0,
        to,
    };
    let o = Profile(vec![
        dim("safety_margin", 0.5),
        dim("eta", 1.0),
        dim("tau", 1.0),
    ]);
    println!(
        "strategy,search_runs,verify,designs,failed_or_none,mean_verified_volume,median_verified_volume"
    );
    let all = [
        (Strategy::Adaptive, n),
        (Strategy::Uniform, n),
        (Strategy::Uniform, 2 * n),
        (Strategy::Uniform, 3 * n),
    ];
    // ONLY=0,3 runs a subset of the four (by position).
    let only: Vec<usize> = std::env::var("ONLY")
        .map(|s| s.split(',').map(|x| x.parse().expect("ONLY")).collect())
        .unwrap_or_else(|_| (0..all.len()).collect());
    for (strategy, budget) in only.into_iter().map(|i| all[i]) {
        let mut v: Vec<f64> = (0..seeds)
            .map(|seed| {
                let opts = DesignOptions {
                    epsilon,
                    budget,
                    round: n / std::env::var("ROUND_DIV").map_or(3, |s| s.parse().expect("ROUND_DIV")),
                    verify: 400,
                    seed,
                    strategy,
                    grid: std::env::var("GRID").map_or(16, |s| s.parse().expect("GRID")),
                    ..DesignOptions::default()
                };
                let d = design(&o, &opts, &pipeline::Silent).unwrap();
                if std::env::var_os("DIAG").is_some() {
                    eprintln!(
                        "{strategy:?} {budget} seed {seed}: vol {:.4} predicted {:.4} true {:.4} verified {}/{} found {}",
                        d.chosen.volume,
                        d.chosen.predicted_rate,
                        true_rate(&d.chosen.unit.lo, &d.chosen.unit.hi),
                        d.verification.successes,
                        d.verification.runs,
                        d.found
                    );
                }
                if d.found { d.chosen.volume } else { 0.0 }
            })
            .collect();
        v.sort_by(f64::total_cmp);
        let m = v.len();
        let median = if m % 2 == 1 {
            v[m / 2]
        } else {
            0.5 * (v[m / 2 - 1] + v[m / 2])
        };
        println!(
            "{strategy:?},{budget},400,{seeds},{},{:.4},{median:.4}",
            v.iter().filter(|x| **x == 0.0).count(),
            v.iter().sum::<f64>() / m as f64
        );
    }
}
