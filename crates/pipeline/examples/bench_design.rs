//! The efficiency comparison of `toposafe design` (issue: "against the obvious alternative"):
//! for each design seed, the adaptive search with budget N against a uniform random sweep of the
//! sampled box (the same box search on its runs, the same verification) with budgets N, 2N, 3N;
//! the verified box volume (the box's volume over the sampled box's when its verification passed,
//! 0 when not) against the simulations used. Real simulations of a preset, in this process.
//!
//! usage: bench_design PRESET TARGET EPSILON SEEDS N [VERIFY [MULTIPLES]]
//!   PRESET collision | deadlock; TARGET safe | efficient | compliant; MULTIPLES the uniform
//!   sweeps' budgets as multiples of N (default 1,2,3)
//! Prints one line per design, then the medians over the seeds per strategy and budget.
//! `FIRST_SEED=k` starts the design seeds at k (default 0).

use pipeline::design::{DesignOptions, SimulatorOracle, Strategy, Target, design};
use pipeline::runs::{ConfigSource, Overrides, Preset, load_experiment};
use std::time::Instant;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    assert!(
        (6..=8).contains(&a.len()),
        "usage: bench_design PRESET TARGET EPSILON SEEDS N [VERIFY [MULTIPLES]]"
    );
    let preset = match a[1].as_str() {
        "collision" => Preset::Collision,
        "deadlock" => Preset::Deadlock,
        other => panic!("preset {other}: collision or deadlock"),
    };
    let label = vocab::Outcome::from_name(&a[2]).expect("target: safe, efficient or compliant");
    let epsilon: f64 = a[3].parse().expect("EPSILON");
    let seeds: u64 = a[4].parse().expect("SEEDS");
    let n: usize = a[5].parse().expect("N");
    let verify: usize = a.get(6).map_or(400, |v| v.parse().expect("VERIFY"));
    let e = load_experiment(&ConfigSource::Preset(preset), Overrides::default()).unwrap();
    let oracle = SimulatorOracle::new(
        e.config.clone(),
        pipeline::Semantics::default(),
        Target::Outcome(label),
    )
    .unwrap();
    let multiples: Vec<usize> = a
        .get(7)
        .map_or("1,2,3", |m| m.as_str())
        .split(',')
        .map(|m| m.parse().expect("MULTIPLES: e.g. 1,3"))
        .collect();
    let mut plans = vec![(Strategy::Adaptive, n)];
    plans.extend(multiples.iter().map(|m| (Strategy::Uniform, m * n)));
    let mut volumes = vec![Vec::new(); plans.len()];
    let mut passed = vec![0; plans.len()];
    println!(
        "seed,strategy,budget,verify,simulations,found,volume,verified_volume,rate,lower_bound,seconds"
    );
    let first: u64 = std::env::var("FIRST_SEED").map_or(0, |s| s.parse().expect("FIRST_SEED"));
    for seed in first..first + seeds {
        for (p, &(strategy, budget)) in plans.iter().enumerate() {
            let opts = DesignOptions {
                epsilon,
                budget,
                round: n / 3,
                verify,
                seed,
                strategy,
                ..DesignOptions::default()
            };
            let t = Instant::now();
            let d = design(&oracle, &opts, &pipeline::Silent).unwrap();
            let vv = if d.found { d.chosen.volume } else { 0.0 };
            volumes[p].push(vv);
            passed[p] += d.found as usize;
            println!(
                "{seed},{strategy:?},{budget},{verify},{},{},{:.5},{vv:.5},{:.4},{:.4},{:.1}",
                budget + verify,
                d.found,
                d.chosen.volume,
                d.verification.rate,
                d.verification.lower_bound,
                t.elapsed().as_secs_f64()
            );
        }
    }
    println!(
        "\nstrategy,search_runs,verify,designs,found,median_verified_volume,mean_verified_volume"
    );
    for (p, &(strategy, budget)) in plans.iter().enumerate() {
        let mean = volumes[p].iter().sum::<f64>() / volumes[p].len() as f64;
        println!(
            "{strategy:?},{budget},{verify},{seeds},{},{:.5},{mean:.5}",
            passed[p],
            median(&mut volumes[p])
        );
    }
}
