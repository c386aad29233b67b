//! Latency of the online monitor per step (20 robots) and replay throughput.
//!
//!     cargo run --release -p pipeline --example bench_monitor [MODEL_DIR] [RUNS]
//!
//! With MODEL_DIR (from `toposafe monitor fit`) its model is used, else one is fitted on 200 + 200
//! collision runs. One fresh 2000-step run's positions are pushed step by step through
//! `monitor::Online` 20 times; the per-step times (entropy + incremental statistics, and at
//! checkpoints the features and the SVM score) give p50 / p99 / max. Then RUNS fresh runs
//! (default 1000) are simulated and replayed through `monitor::evaluate`, replay alone timed.

use pipeline::monitor::{
    ExperimentFit, MonitorModel, Online, evaluate, fit_experiment, simulate_monitored,
};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = match args.get(1) {
        Some(dir) => MonitorModel::load(std::path::Path::new(dir)).expect("model"),
        None => fit_experiment(
            &ExperimentFit {
                source: pipeline::runs::ConfigSource::Preset(pipeline::runs::Preset::Collision),
                steps: None,
                semantics: None,
                label: vocab::Outcome::Safe,
                train: 200,
                calib: 200,
                every_s: 10.0,
                window_steps: 100,
                epsilon: 0.1,
                delta: 0.05,
            },
            &pipeline::Silent,
        )
        .expect("fit"),
    };
    let runs: u32 = args.get(2).map_or(1000, |s| s.parse().expect("RUNS"));
    let cfg = navsim::ExperimentConfig::paper_collision();
    let sem = navsim::Semantics::default();
    let seed = model.calib_seeds.1 + runs;
    let (_, _, pos) = pipeline::runs::simulate_series(&cfg, seed, sem, true).expect("run");
    let pos = pos.expect("positions");
    let steps: Vec<Vec<[f64; 2]>> = (0..pos.steps())
        .map(|k| {
            pos.step(k)
                .iter()
                .map(|p| [p[0] as f64, p[1] as f64])
                .collect()
        })
        .collect();
    let mut times = Vec::with_capacity(steps.len() * 20);
    for _ in 0..20 {
        let mut online = Online::new(&model, None).expect("online");
        for s in &steps {
            let t = Instant::now();
            let r = online.push_step(s).expect("step");
            times.push(t.elapsed().as_secs_f64());
            std::hint::black_box(r);
        }
    }
    times.sort_by(f64::total_cmp);
    let q = |p: f64| times[((times.len() - 1) as f64 * p) as usize] * 1e6;
    println!(
        "per step ({} agents, {} support vectors, checkpoint every {} s): p50 {:.2} us, p99 {:.2} us, max {:.2} us over {} steps",
        steps[0].len(),
        model.svm.support.len(),
        model.every_s,
        q(0.5),
        q(0.99),
        times[times.len() - 1] * 1e6,
        times.len()
    );
    let first = model.calib_seeds.1;
    let fresh = simulate_monitored(
        &cfg,
        sem,
        first..first + runs,
        vocab::Outcome::Safe,
        &pipeline::Silent,
    )
    .expect("runs");
    let t = Instant::now();
    let e = evaluate(&model, &fresh, &[0.1]);
    let s = t.elapsed().as_secs_f64();
    println!(
        "replay of {runs} recorded runs ({} threads): {s:.3} s, {:.0} runs/s; miss rate {:.3} at eps 0.1",
        rayon::current_num_threads(),
        runs as f64 / s,
        e[0].miss_rate
    );
    println!(
        "load average {}",
        std::fs::read_to_string("/proc/loadavg")
            .unwrap_or_default()
            .trim()
    );
}
