//! Runs seeds `[first, first + count)` of a paper config and prints their outcomes; for profiling
//! (`valgrind --tool=callgrind`, `perf record`).
//!
//! `cargo run --release -p navsim --example one_run -- [collision|deadlock] [first] [count] [0.2|0.7]`

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let cfg = match a.get(1).map(String::as_str) {
        Some("deadlock") => navsim::ExperimentConfig::paper_deadlock(),
        _ => navsim::ExperimentConfig::paper_collision(),
    };
    let first: u32 = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(2);
    let count: u32 = a.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let sem: navsim::Semantics = a
        .get(4)
        .map(|s| s.parse().expect("semantics"))
        .unwrap_or_default();
    for seed in first..first + count {
        let o = navsim::run(&cfg, seed, sem);
        println!(
            "seed {seed}: steps {} collisions {} deadlocks {}",
            o.steps,
            o.collisions.len(),
            o.deadlocks
        );
    }
}
