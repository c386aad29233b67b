//! Results do not depend on the number of threads (each tree depends on its own seed only).

mod skope_common;
use rules::skope::{SearchParams, SearchSpace, search};
use skope_common::*;

#[test]
fn search_is_bit_identical_for_1_and_3_threads() {
    let (x, y) = paper_split("ExpTopologicalCollision", "train");
    let (x, y) = (&x[..1500], &y[..1500]);
    let names = names(&TOPO);
    let params = SearchParams {
        space: SearchSpace {
            n_estimators: vec![10, 30],
            ..SearchSpace::paper()
        },
        n_iter: 4,
        ..SearchParams::default()
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| search(x, y, &names, &params).unwrap())
    };
    let (a, b) = (run(1), run(3));
    assert_eq!(
        a.cv_mean_f1.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        b.cv_mean_f1.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_eq!(a.model, b.model);
    assert!(!a.model.rules.is_empty());
}
