//! The paper's published fixtures (`reference/paper-data/fixtures`, navground 0.2.2 runs that
//! reproduce rows of the paper's `dataset.csv` bit for bit): per-step diameter, total bar length,
//! unrounded and 4-decimal entropy, and the run's four statistics.

mod common;

use common::{fixture, fixture_positions};
use topo::{EntropyOptions, InfiniteBar, h0_barcode, numpy, persistent_entropy, series_stats};

struct StepRef {
    diameter: f64,
    sum_bar_lengths: f64,
    unrounded: f64,
    rounded4: f64,
}

fn step_refs(name: &str) -> Vec<StepRef> {
    let mut rdr = csv::Reader::from_path(fixture(name)).unwrap();
    rdr.records()
        .enumerate()
        .map(|(i, r)| {
            let r = r.unwrap();
            assert_eq!(r[0].parse::<usize>().unwrap(), i);
            let f = |k: usize| r[k].parse::<f64>().unwrap();
            StepRef {
                diameter: f(1),
                sum_bar_lengths: f(2),
                unrounded: f(3),
                rounded4: f(4),
            }
        })
        .collect()
}

fn check_run(run: &str) {
    let steps = fixture_positions(&format!("{run}_positions.csv"));
    let refs = step_refs(&format!("{run}_entropy_per_step.csv"));
    assert_eq!(steps.len(), refs.len());
    let mut rounded = Vec::with_capacity(steps.len());
    let mut unrounded_exact = 0;
    for (j, (pts, r)) in steps.iter().zip(&refs).enumerate() {
        assert_eq!(pts.len(), 20);
        let bc = h0_barcode(pts);
        assert_eq!(
            bc.diameter.to_bits(),
            r.diameter.to_bits(),
            "{run} step {j}: diameter"
        );
        let total = numpy::sum(&bc.lengths(InfiniteBar::Cap));
        assert_eq!(
            total.to_bits(),
            r.sum_bar_lengths.to_bits(),
            "{run} step {j}: L"
        );
        let pe = persistent_entropy(pts, &EntropyOptions::unrounded());
        assert!(
            (pe - r.unrounded).abs() <= 1e-15,
            "{run} step {j}: {pe} vs {}",
            r.unrounded
        );
        unrounded_exact += usize::from(pe.to_bits() == r.unrounded.to_bits());
        let paper = persistent_entropy(pts, &EntropyOptions::paper());
        assert_eq!(
            paper.to_bits(),
            r.rounded4.to_bits(),
            "{run} step {j}: rounded"
        );
        rounded.push(paper);
    }
    eprintln!(
        "{run}: unrounded entropy bit-exact at {unrounded_exact} of {} steps",
        refs.len()
    );

    let text = std::fs::read_to_string(fixture(&format!("{run}_summary.json"))).unwrap();
    let summary: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(
        summary["recorded_steps"].as_u64().unwrap() as usize,
        steps.len()
    );
    let want = |k: &str| json_number_exact(&text, k);
    let s = series_stats(&rounded);
    assert_eq!(s.steps, steps.len());
    // Bit for bit: the paper's numpy mean / median / std (ddof 0) / scipy iqr.
    for (stat, ours, key) in [
        ("mean", s.mean, "meanEntropy"),
        ("median", s.median, "medianEntropy"),
        ("std", s.std, "stdsEntropy"),
        ("iqr", s.iqr, "iqrsEntropy"),
    ] {
        assert_eq!(ours.to_bits(), want(key).to_bits(), "{run}: {stat} {ours}");
    }
}

/// The number after `"key":` parsed by Rust's correctly rounded `f64::from_str`: serde_json's
/// default float parser is not correctly rounded (it reads deadlock_run0's stdsEntropy 1 ulp low).
fn json_number_exact(text: &str, key: &str) -> f64 {
    let start = text.find(&format!("\"{key}\":")).expect(key) + key.len() + 3;
    let rest = &text[start..];
    let end = rest.find([',', '}', '\n']).unwrap_or(rest.len());
    rest[..end].trim().parse().unwrap()
}

#[test]
fn collision_run2_matches_fixture() {
    check_run("collision_run2");
}

#[test]
fn deadlock_run0_matches_fixture() {
    check_run("deadlock_run0");
}

// The brief's warning, checked on the fixture: a plain running sum of the 2000 rounded entropies
// does not give the paper's mean, numpy's pairwise sum does (so the test above can fail).
#[test]
fn running_sum_differs_from_numpy_on_fixture() {
    let steps = fixture_positions("collision_run2_positions.csv");
    let rounded: Vec<f64> = steps
        .iter()
        .map(|p| persistent_entropy(p, &EntropyOptions::paper()))
        .collect();
    let naive = rounded.iter().fold(0.0, |a, &x| a + x) / rounded.len() as f64;
    assert_ne!(naive.to_bits(), numpy::mean(&rounded).to_bits());
}
