//! SkopeRules on the paper's topological collision training split (4000 rows, 4 features):
//! one fit with the paper's refit configuration, and the paper's full search for one target.
//! The same-run comparison with skope-rules is scripts/bench_skope.sh.

use criterion::{Criterion, criterion_group, criterion_main};
use rules::skope::{OobMode, SearchParams, SkopeParams, SkopeRules, search};
use std::path::Path;

fn paper_train() -> (Vec<Vec<f64>>, Vec<bool>, Vec<String>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../reference/paper-data/repo_csv/ExpTopologicalCollision/train.csv");
    let text = std::fs::read_to_string(path).expect("paper train.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let names = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];
    let idx: Vec<usize> = names
        .iter()
        .map(|n| header.iter().position(|h| h == n).unwrap())
        .collect();
    let out = header.iter().position(|h| *h == "output").unwrap();
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for l in lines.filter(|l| !l.is_empty()) {
        let v: Vec<f64> = l.split(',').map(|s| s.parse().unwrap()).collect();
        x.push(idx.iter().map(|&i| v[i]).collect());
        y.push(v[out] > 0.0);
    }
    (x, y, names.iter().map(|s| s.to_string()).collect())
}

fn bench(c: &mut Criterion) {
    let (x, y, names) = paper_train();
    let fit_params = SkopeParams {
        n_estimators: 100,
        max_depth_duplication: Some(5),
        oob: OobMode::PaperMirror,
        ..SkopeParams::default()
    };
    c.bench_function("skope_fit_100_trees_4000_rows", |b| {
        b.iter(|| SkopeRules::fit(&x, &y, &names, &fit_params).unwrap())
    });
    let search_params = SearchParams {
        base: SkopeParams {
            oob: OobMode::PaperMirror,
            ..SkopeParams::default()
        },
        ..SearchParams::default()
    };
    let mut g = c.benchmark_group("skope_search");
    g.sample_size(10);
    g.bench_function("paper_search_one_target_4000_rows", |b| {
        b.iter(|| search(&x, &y, &names, &search_params).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
