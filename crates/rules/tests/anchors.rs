//! Anchors on synthetic problems whose answer is known by construction, determinism, and bad input.

use rules::anchors::{AnchorConfig, AnchorError, AnchorExplainer, Discretization, Explanation};
use rules::{Op, Rule};

/// A tiny LCG for test data (not the code under test's RNG).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn shuffle(&mut self, v: &mut [f64]) {
        for i in (1..v.len()).rev() {
            let j = self.below(i + 1);
            v.swap(i, j);
        }
    }
}

/// 401 rows, 3 features, each column an independent permutation of 0, 1, ..., 400. By hand: the
/// quartile cuts of 0..=400 are exactly 100, 200, 300 (numpy virtual index 400·p/100).
fn grid_train(seed: u64) -> Vec<f64> {
    let mut rng = Lcg(seed);
    let cols: Vec<Vec<f64>> = (0..3)
        .map(|_| {
            let mut c: Vec<f64> = (0..=400).map(|v| v as f64).collect();
            rng.shuffle(&mut c);
            c
        })
        .collect();
    (0..401)
        .flat_map(|i| cols.iter().map(move |c| c[i]))
        .collect()
}

fn names() -> Vec<String> {
    ["a", "b", "c"].iter().map(|s| s.to_string()).collect()
}

/// +1 inside the box a > 200 and b <= 300, −1 elsewhere.
fn boxed(x: &[f64]) -> i8 {
    if x[0] > 200.0 && x[1] <= 300.0 { 1 } else { -1 }
}

fn cond(f: usize, name: &str, op: Op, t: f64) -> rules::Condition {
    rules::Condition::new(f, name, op, t)
}

// Known answer by construction: an anchor of precision ≥ 0.95 for a point inside the box must
// imply a > 200 and b <= 300 (any anchor missing one side has precision ≤ 0.75), and the one of
// largest coverage among the quartile predicates is exactly {a > 200, b <= 300} (coverage ≈
// 0.5 · 0.75). The beam search (B = 4) finds that one; the greedy search (B = 1, anchor-exp's
// effective setting) may settle on a tighter box (a > 300 ties with a > 200 at precision 0.75 in
// the first round), but always one inside the true box.
#[test]
fn recovers_a_known_box() {
    let ex = AnchorExplainer::new(names(), &grid_train(7)).unwrap();
    let quartiles = ex.discretizer(Discretization::Quartiles).unwrap();
    assert_eq!(quartiles.cuts(0), &[100.0, 200.0, 300.0]);
    let want = Rule::new([cond(0, "a", Op::Gt, 200.0), cond(1, "b", Op::Le, 300.0)]);
    let points = [250.0, 50.0, 10.0, 380.0, 120.0, 390.0, 210.0, 290.0, 200.0];
    for beam in [1, 4] {
        let cfg = AnchorConfig {
            beam_size: beam,
            discretization: Discretization::Quartiles,
            ..AnchorConfig::default()
        };
        let exps = ex.explain_many(&points, &boxed, &cfg, 3).unwrap();
        for e in &exps {
            assert_eq!(e.label, 1);
            assert!(e.precision >= 0.95 && e.valid);
            if beam == 4 {
                assert_eq!(e.rule, want, "beam {beam}: {}", e.display());
                assert!((e.coverage - 0.375).abs() < 0.03, "coverage {}", e.coverage);
            } else {
                let c = e.rule.conditions();
                assert_eq!(c.len(), 2, "{}", e.display());
                assert!(c[0].feature == 0 && c[0].op == Op::Gt && c[0].threshold >= 200.0);
                assert!(c[1].feature == 1 && c[1].op == Op::Le && c[1].threshold <= 300.0);
            }
        }
        if beam == 4 {
            // anchor-exp's display: one term per feature, 2 decimals, in insertion order.
            let mut names = exps[0].names.clone();
            names.sort();
            assert_eq!(
                names,
                vec!["a > 200.00".to_string(), "b <= 300.00".to_string()]
            );
        }
    }
}

/// Fresh perturbation samples of D(z|A) drawn by the test itself (training rows with every
/// constrained feature re-drawn from the training values that satisfy the anchor), to check the
/// anchors' precision independently of the explainer's own estimates.
fn fresh_precision(
    train: &[f64],
    f: usize,
    rule: &Rule,
    label: i8,
    model: fn(&[f64]) -> i8,
) -> f64 {
    let n_rows = train.len() / f;
    let mut rng = Lcg(12345);
    let mut hits = 0;
    let n = 20_000;
    let options: Vec<Vec<f64>> = (0..f)
        .map(|j| {
            (0..n_rows)
                .map(|r| train[r * f + j])
                .filter(|&v| {
                    rule.conditions()
                        .iter()
                        .filter(|c| c.feature == j)
                        .all(|c| c.op.holds(v, c.threshold))
                })
                .collect()
        })
        .collect();
    for _ in 0..n {
        let r = rng.below(n_rows);
        let mut z = train[r * f..(r + 1) * f].to_vec();
        for c in rule.conditions() {
            if !c.holds(&z) {
                let o = &options[c.feature];
                z[c.feature] = o[rng.below(o.len())];
            }
        }
        hits += (model(&z) == label) as usize;
    }
    hits as f64 / n as f64
}

/// +1 inside the disc (a − 200)² + (b − 200)² < 150², −1 outside: no box matches it exactly.
fn disc(x: &[f64]) -> i8 {
    let (a, b) = (x[0] - 200.0, x[1] - 200.0);
    if a * a + b * b < 150.0 * 150.0 { 1 } else { -1 }
}

// Property of a valid anchor: its precision, re-estimated on 20 000 fresh samples drawn by this
// test, is at least the threshold (0.95) minus a tolerance of 0.01. Why 0.01: the code's check
// needs >= 1920 of 2000 fresh hits (Clopper-Pearson at 97.5 % or more), which an anchor of true
// precision 0.94 reaches with probability 4.3e-5 (scipy binom.sf(1919, 2000, 0.94)), and this
// test's own estimate has 3 sd = 0.0046 at 0.95. Measured (deciles, default settings): all >= 0.994.
#[test]
fn precision_holds_on_fresh_samples() {
    let train = grid_train(11);
    let ex = AnchorExplainer::new(names(), &train).unwrap();
    let cfg = AnchorConfig::default();
    let mut rng = Lcg(99);
    let points: Vec<f64> = (0..30)
        .flat_map(|_| {
            [
                rng.below(401) as f64,
                rng.below(401) as f64,
                rng.below(401) as f64,
            ]
        })
        .collect();
    let exps = ex.explain_many(&points, &disc, &cfg, 5).unwrap();
    let mut sum = 0.0;
    let mut n = 0;
    for e in exps.iter().filter(|e| e.valid && !e.rule.is_empty()) {
        let v = e
            .validation
            .expect("the default settings check every anchor");
        assert!(v.lower_bound >= cfg.threshold && v.samples == 2000, "{v:?}");
        let p = fresh_precision(&train, 3, &e.rule, e.label, disc);
        assert!(
            p >= cfg.threshold - 0.01,
            "{} label {} fresh precision {p}, check {v:?}",
            e.display(),
            e.label
        );
        sum += p;
        n += 1;
    }
    assert!(n >= 10, "only {n} non-empty valid anchors");
    assert!(
        sum / n as f64 >= cfg.threshold,
        "mean fresh precision {}",
        sum / n as f64
    );
}

// Without a check (the paper's settings) nothing is validated; with one, an invalid anchor's
// fresh-sample precision is still reported, and `valid` is exactly "the check passed".
#[test]
fn validity_is_the_check() {
    let train = grid_train(11);
    let ex = AnchorExplainer::new(names(), &train).unwrap();
    let points = [200.0, 350.0, 10.0, 60.0, 60.0, 60.0];
    let paper = ex
        .explain_many(&points, &disc, &AnchorConfig::paper(), 5)
        .unwrap();
    assert!(paper.iter().all(|e| e.validation.is_none()));
    // A threshold no anchor can reach on fresh samples: every point is invalid, with its check.
    let strict = AnchorConfig {
        threshold: 1.0,
        ..AnchorConfig::default()
    };
    for e in ex.explain_many(&points, &disc, &strict, 5).unwrap() {
        let v = e.validation.unwrap();
        assert_eq!(e.valid, v.passes(1.0));
        assert!(!e.valid && v.lower_bound < 1.0);
    }
}

fn run_with_threads(threads: usize, seed: u64) -> Vec<Explanation> {
    let ex = AnchorExplainer::new(names(), &grid_train(11)).unwrap();
    let mut rng = Lcg(5);
    let points: Vec<f64> = (0..12)
        .flat_map(|_| [rng.below(401) as f64, rng.below(401) as f64, 7.0])
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        ex.explain_many(&points, &disc, &AnchorConfig::default(), seed)
            .unwrap()
    })
}

// Determinism: the same seed gives bit-identical explanations with 1 and 3 threads and across
// runs; another seed changes the sampling (the sample counts differ somewhere).
#[test]
fn seeded_and_thread_count_independent() {
    let one = run_with_threads(1, 42);
    let three = run_with_threads(3, 42);
    assert_eq!(one, three);
    assert_eq!(one, run_with_threads(2, 42));
    let other = run_with_threads(1, 43);
    assert_ne!(
        one.iter().map(|e| e.n_samples).collect::<Vec<_>>(),
        other.iter().map(|e| e.n_samples).collect::<Vec<_>>()
    );
}

// A point explained alone equals the same point inside explain_many (same (seed, index) stream).
#[test]
fn single_and_batch_agree() {
    let ex = AnchorExplainer::new(names(), &grid_train(11)).unwrap();
    let pts = [10.0, 20.0, 30.0, 200.0, 210.0, 5.0];
    let many = ex
        .explain_many(&pts, &disc, &AnchorConfig::default(), 9)
        .unwrap();
    let second = ex
        .explain(&pts[3..6], &disc, &AnchorConfig::default(), 9, 1)
        .unwrap();
    assert_eq!(many[1], second);
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(
        AnchorExplainer::new(names(), &[]).unwrap_err(),
        AnchorError::EmptyTrain
    );
    assert!(matches!(
        AnchorExplainer::new(names(), &[1.0, 2.0]),
        Err(AnchorError::BadShape { .. })
    ));
    let err = AnchorExplainer::new(names(), &[1.0, f64::NAN, 3.0]).unwrap_err();
    assert!(err.to_string().contains("feature `b`"), "{err}");
    let ex = AnchorExplainer::new(names(), &grid_train(1)).unwrap();
    assert!(matches!(
        ex.explain(&[1.0, 2.0], &boxed, &AnchorConfig::default(), 0, 0),
        Err(AnchorError::PointWidth { .. })
    ));
    let bad = AnchorConfig {
        threshold: 1.5,
        ..AnchorConfig::default()
    };
    assert!(matches!(
        ex.explain(&[1.0, 2.0, 3.0], &boxed, &bad, 0, 0),
        Err(AnchorError::BadConfig {
            name: "threshold",
            ..
        })
    ));
}
