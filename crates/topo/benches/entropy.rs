//! Persistent entropy per 20-point cloud (the paper's per-step work).
//!
//! Clouds: read from `$TOPO_BENCH_CLOUDS` (CSV `cloud,x,y`, as written by
//! `scripts/bench_entropy.py`, so gudhi is timed on the same clouds), else 1000 seeded uniform
//! 20-point clouds in [-2, 2]^2 rounded to f32 like robot positions. Each iteration computes one
//! cloud's entropy, cycling through the set.

use criterion::{Criterion, criterion_group};
use std::hint::black_box;
use topo::{EntropyOptions, EntropyWorkspace, h0_barcode, persistent_entropy};

fn seeded_clouds() -> Vec<Vec<[f64; 2]>> {
    let mut state = 0x5EED_u64;
    let mut unit = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1000)
        .map(|_| {
            (0..20)
                .map(|_| {
                    [
                        (4.0 * unit() - 2.0) as f32 as f64,
                        (4.0 * unit() - 2.0) as f32 as f64,
                    ]
                })
                .collect()
        })
        .collect()
}

fn clouds() -> Vec<Vec<[f64; 2]>> {
    let Ok(path) = std::env::var("TOPO_BENCH_CLOUDS") else {
        return seeded_clouds();
    };
    let text = std::fs::read_to_string(&path).expect("read TOPO_BENCH_CLOUDS");
    let mut names: Vec<String> = Vec::new();
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    for line in text.lines().skip(1) {
        let mut f = line.split(',');
        let (name, x, y) = (f.next().unwrap(), f.next().unwrap(), f.next().unwrap());
        if names.last().map(String::as_str) != Some(name) {
            names.push(name.to_string());
            out.push(Vec::new());
        }
        out.last_mut()
            .unwrap()
            .push([x.parse().unwrap(), y.parse().unwrap()]);
    }
    out
}

fn bench(c: &mut Criterion) {
    let clouds = clouds();
    let paper = EntropyOptions::paper();
    let mut g = c.benchmark_group("entropy_20pt");
    let mut i = 0;
    let mut ws = EntropyWorkspace::new();
    g.bench_function("workspace_paper", |b| {
        b.iter(|| {
            i = (i + 1) % clouds.len();
            ws.persistent_entropy(black_box(&clouds[i]), &paper)
        })
    });
    g.bench_function("persistent_entropy_paper", |b| {
        b.iter(|| {
            i = (i + 1) % clouds.len();
            persistent_entropy(black_box(&clouds[i]), &paper)
        })
    });
    g.bench_function("h0_barcode", |b| {
        b.iter(|| {
            i = (i + 1) % clouds.len();
            h0_barcode(black_box(&clouds[i]))
        })
    });
    g.finish();
}

fn plain_loop(iterations: usize) {
    let clouds = clouds();
    let paper = EntropyOptions::paper();
    let mut sum = 0.0;
    for i in 0..iterations {
        sum += persistent_entropy(black_box(&clouds[i % clouds.len()]), &paper);
    }
    println!("checksum {sum}");
}

criterion_group!(benches, bench);

fn main() {
    if let Some(n) = std::env::var("TOPO_BENCH_LOOP")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        plain_loop(n);
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
