//! `pipeline::design` against oracles whose P(target | parameters) is known, so the search is
//! tested without simulating: the verified bound must lie below the true average rate inside the
//! chosen box at least the requested confidence fraction of the time, and a design is a pure
//! function of its seed whatever the thread count.

use pipeline::design::{DesignOptions, Dimension, Oracle, Strategy, design};

/// A Bernoulli trial with known probability `p(u)` (u normalised), decided by the run's seed:
/// success iff seed / 2^32 < p(u). Seeds are uniform 32-bit draws, so the trial is exact to 2^-32.
struct Known<F: Fn(&[f64]) -> f64 + Sync> {
    dims: Vec<Dimension>,
    p: F,
}

impl<F: Fn(&[f64]) -> f64 + Sync> Oracle for Known<F> {
    fn dimensions(&self) -> &[Dimension] {
        &self.dims
    }
    fn target(&self, x: &[f64], seed: u32) -> pipeline::Result<bool> {
        let u: Vec<f64> = self
            .dims
            .iter()
            .zip(x)
            .map(|(d, x)| (x - d.from) / (d.to - d.from))
            .collect();
        Ok((seed as f64) / 4294967296.0 < (self.p)(&u))
    }
    fn describe(&self) -> String {
        "known P".into()
    }
}

fn dims(n: usize) -> Vec<Dimension> {
    ["safety_margin", "eta", "tau"][..n]
        .iter()
        .map(|name| Dimension {
            name: name.to_string(),
            unit: "s".into(),
            from: 0.0,
            to: 0.5,
        })
        .collect()
}

/// Linear P over two parameters: P(u) = 1 - 0.3 u0 - 0.1 u1. Its average over a box is its value
/// at the box's centre (hand calculation: P is affine).
fn linear(u: &[f64]) -> f64 {
    1.0 - 0.3 * u[0] - 0.1 * u[1]
}

/// A step in the first parameter: P = 0.95 below u0 = 0.4, 0.5 above. Average over [a, b] in u0
/// (hand calculation): (0.95 |[a,b] ∩ [0,0.4]| + 0.5 |[a,b] ∩ [0.4,1]|) / (b - a).
fn step(u: &[f64]) -> f64 {
    if u[0] < 0.4 { 0.95 } else { 0.5 }
}

fn step_average(lo: f64, hi: f64) -> f64 {
    let below = (hi.min(0.4) - lo.min(0.4)).max(0.0);
    let above = (hi.max(0.4) - lo.max(0.4)).max(0.0);
    (0.95 * below + 0.5 * above) / (hi - lo)
}

fn opts(seed: u64, confidence: f64) -> DesignOptions {
    DesignOptions {
        epsilon: 0.15,
        confidence,
        budget: 120,
        round: 40,
        verify: 150,
        seed,
        grid: 10,
        candidates: 500,
        ..DesignOptions::default()
    }
}

/// Over `reps` designs, how often the reported bound exceeds the true box average.
fn violations(
    o: &dyn Oracle,
    truth: &dyn Fn(&[f64], &[f64]) -> f64,
    reps: u64,
    conf: f64,
) -> (usize, usize) {
    let (mut bad, mut found) = (0, 0);
    for seed in 0..reps {
        let d = design(o, &opts(seed, conf), &pipeline::Silent).unwrap();
        let true_rate = truth(&d.chosen.unit.lo, &d.chosen.unit.hi);
        if d.verification.lower_bound > true_rate {
            bad += 1;
        }
        found += d.found as usize;
    }
    eprintln!(
        "{bad} of {reps} bounds above the true average at confidence {conf}; {found} boxes found"
    );
    (bad, found)
}

#[test]
fn bound_is_below_the_true_box_average_at_the_confidence_linear() {
    let o = Known {
        dims: dims(2),
        p: linear,
    };
    let truth = |lo: &[f64], hi: &[f64]| {
        let c: Vec<f64> = lo.iter().zip(hi).map(|(l, h)| 0.5 * (l + h)).collect();
        linear(&c)
    };
    // Confidence 0.9, 200 designs: at most 10 % may have a bound above the truth.
    let (bad, found) = violations(&o, &truth, 200, 0.9);
    assert!(bad <= 20, "{bad} of 200 bounds above the true average");
    // The search does find boxes here (P reaches 1 at u = 0), so the check is not vacuous.
    assert!(found >= 100, "only {found} of 200 designs found a box");
}

#[test]
fn bound_is_below_the_true_box_average_at_the_confidence_step() {
    let o = Known {
        dims: dims(1),
        p: step,
    };
    let truth = |lo: &[f64], hi: &[f64]| step_average(lo[0], hi[0]);
    let (bad, found) = violations(&o, &truth, 200, 0.9);
    assert!(bad <= 20, "{bad} of 200 bounds above the true average");
    assert!(found >= 100, "only {found} of 200 designs found a box");
}

#[test]
fn a_found_box_holds_mostly_where_the_target_does() {
    // The step's good side is u0 < 0.4: a found box at 1 - 0.15 must lie mostly there.
    let o = Known {
        dims: dims(1),
        p: step,
    };
    let d = design(&o, &opts(3, 0.99), &pipeline::Silent).unwrap();
    assert!(d.found, "{:?}", d.verification);
    assert!(step_average(d.chosen.unit.lo[0], d.chosen.unit.hi[0]) >= 0.85);
    assert_eq!(d.search_runs.len(), 120);
    assert_eq!(d.rounds.len(), 3);
}

#[test]
fn deterministic_whatever_the_thread_count() {
    let o = Known {
        dims: dims(3),
        p: |u: &[f64]| 1.0 - 0.3 * u[0] - 0.1 * u[1] * u[2],
    };
    let run = |threads: usize, strategy: Strategy| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let o2 = DesignOptions {
            strategy,
            ..opts(11, 0.99)
        };
        pool.install(|| {
            design(&o, &o2, &pipeline::Silent)
                .unwrap()
                .to_json()
                .unwrap()
        })
    };
    for s in [Strategy::Adaptive, Strategy::Uniform] {
        let one = run(1, s);
        assert!(one == run(4, s), "{s:?}: 1 and 4 threads differ");
        assert!(one == run(3, s), "{s:?}: 1 and 3 threads differ");
    }
    // Another seed is another design.
    let other = design(&o, &opts(12, 0.99), &pipeline::Silent)
        .unwrap()
        .to_json()
        .unwrap();
    assert!(other != run(1, Strategy::Adaptive));
}

#[test]
fn options_that_cannot_work_are_bad_input() {
    let o = Known {
        dims: dims(1),
        p: step,
    };
    let e = design(
        &o,
        &DesignOptions {
            budget: 30,
            round: 40,
            ..opts(0, 0.99)
        },
        &pipeline::Silent,
    )
    .unwrap_err();
    assert!(e.is_bad_input());
    assert_eq!(
        e.to_string(),
        "--budget 30: smaller than one round of 40 runs; expected at least 40"
    );
    // 20 runs, all good, give 0.01^(1/20) = 0.794 < 0.85 at 99 %.
    let e = design(
        &o,
        &DesignOptions {
            verify: 20,
            ..opts(0, 0.99)
        },
        &pipeline::Silent,
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("--verify 20: too few runs"),
        "{e}"
    );
    let e = design(
        &o,
        &DesignOptions {
            epsilon: 1.0,
            ..opts(0, 0.99)
        },
        &pipeline::Silent,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "--epsilon 1: expected a number in (0, 1)");
    // A grid whose boxes could not be enumerated in reasonable time (64 cells, 3 parameters:
    // 2080^3 = 9.0e9 boxes) is refused before any run, naming the largest usable grid
    // ((24 * 25 / 2)^3 = 2.7e7 <= 3e7 < (25 * 26 / 2)^3 = 3.4e7: hand calculation).
    let o3 = Known {
        dims: dims(3),
        p: linear,
    };
    let e = design(
        &o3,
        &DesignOptions {
            grid: 64,
            ..opts(0, 0.99)
        },
        &pipeline::Silent,
    )
    .unwrap_err();
    assert!(e.is_bad_input());
    assert!(
        e.to_string().contains("at most 24 cells for 3 parameters"),
        "{e}"
    );
}
