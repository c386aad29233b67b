//! The monitor's run-level guarantee on held-out simulated runs: fitted on runs 0..200,
//! calibrated on 200..400, evaluated on fresh runs 400..1000 of the collision preset (60 s runs),
//! at several epsilons the miss rate (event and no alarm before it) stays within the binomial
//! error of epsilon: miss <= eps + 2.33 sqrt(eps (1 - eps) / n) (one-sided 99 %). The bound is the
//! issue's; the events are the simulator's own collision records (navground-exact, see
//! crates/navsim/tests/free_running.rs).

use pipeline::monitor::{FitRequest, evaluate, fit, simulate_monitored};
use vocab::Outcome;

#[test]
fn miss_rate_within_binomial_error_on_held_out_runs() {
    let mut cfg = navsim::ExperimentConfig::paper_collision();
    cfg.steps = 600;
    let sem = navsim::Semantics::default();
    let runs = simulate_monitored(&cfg, sem, 0..1000, Outcome::Safe, &pipeline::Silent).unwrap();
    let (train, rest) = runs.split_at(200);
    let (calib, test) = rest.split_at(200);
    let events = test.iter().filter(|r| r.event.is_some()).count();
    assert!(
        events >= 30,
        "only {events} collisions in the held-out runs"
    );
    let model = fit(&FitRequest {
        train,
        calib,
        label: Outcome::Safe,
        every_s: 5.0,
        window_steps: 50,
        max_steps: 600,
        epsilon: 0.1,
        delta: 0.05,
        max_rows: 4000,
        experiment_yaml: String::new(),
        semantics: sem.to_string(),
    })
    .unwrap();
    // The entropy monitor and both baselines (same threshold rule): every certified threshold
    // keeps its miss rate within the binomial error.
    let evals = evaluate(&model, test, &[0.05, 0.1, 0.2]);
    let names: Vec<&str> = evals.iter().map(|e| e.monitor.as_str()).collect();
    assert_eq!(
        names,
        [
            "entropy",
            "entropy",
            "entropy",
            "min_distance",
            "min_distance",
            "min_distance",
            "params",
            "params",
            "params"
        ]
    );
    for e in &evals {
        println!(
            "{} eps {}: missed {}/{} (bound {:.3}), false alarms {}, guaranteed {}",
            e.monitor, e.epsilon, e.missed, e.runs, e.miss_bound, e.false_alarm_runs, e.guaranteed
        );
        if e.guaranteed {
            assert!(e.miss_rate <= e.miss_bound, "{e:?}");
        }
    }
    // The entropy monitor certifies all three epsilons here (the test is not vacuous).
    assert!(evals[..3].iter().all(|e| e.guaranteed));
    // Useful, not only valid: at eps 0.2 some events are caught before they happen.
    assert!(evals[2].missed < evals[2].events, "{:?}", evals[2]);
}
