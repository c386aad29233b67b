//! One 2000-step, 20-agent paper run (navground takes ~0.30 s on one thread here).

use criterion::{Criterion, criterion_group, criterion_main};
use navsim::{ExperimentConfig, Semantics, run};

fn bench(c: &mut Criterion) {
    let col = ExperimentConfig::paper_collision();
    let dead = ExperimentConfig::paper_deadlock();
    let mut g = c.benchmark_group("run");
    g.sample_size(10);
    g.bench_function("collision_seed2_v022", |b| {
        b.iter(|| run(&col, 2, Semantics::V022))
    });
    g.bench_function("deadlock_seed2_v022", |b| {
        b.iter(|| run(&dead, 2, Semantics::V022))
    });
    g.bench_function("collision_seed2_v070", |b| {
        b.iter(|| run(&col, 2, Semantics::V070))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
