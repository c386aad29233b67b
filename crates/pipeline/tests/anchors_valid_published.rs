//! Default-mode Anchors on the paper's published splits: every anchor `reproduce` reports (the
//! members of each PS/CP union, collision and deadlock, topological and behaviour features) has
//! precision >= the threshold on fresh samples that this test draws itself, and each union has at
//! most 5 anchors.
//!
//! The fresh samples follow anchor-exp's D(z|A) (`sample_from_train`): a uniformly drawn training
//! row whose values outside the anchor's bounds are re-drawn from the training values of that
//! feature that satisfy them. They are labelled by the region's own classifier (the black box being
//! explained), so the reference is the sampling definition, not the explainer's estimate.
//!
//! Set `TOPOSAFE_ANCHORS_DIR` to a folder in the published layout, or `TOPOSAFE_ANCHORS_RUNS` to
//! the output folder of a full default `toposafe reproduce --out DIR` (its `data/*/runs.csv`, split
//! seed 0 as the run's), to check those instead of the embedded data.

use pipeline::published::{Published, Source};
use pipeline::region_classifier::RegionClassifier;
use pipeline::reproduce::anchors::anchors_experiment;
use pipeline::reproduce::data::{SimSets, load_published, prepare_simulated};
use pipeline::reproduce::regions::fit_regions;
use rules::Rule;
use rules::anchors::Classifier;

/// A small deterministic generator (SplitMix64), independent of the explainer's.
struct Mix(u64);

impl Mix {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) % n as u64) as usize
    }
}

/// Share of `n` fresh samples of D(z|A) for `rule` that `clf` labels +1.
fn fresh_precision<C: Classifier>(train: &[Vec<f64>], rule: &Rule, clf: &C, n: usize) -> f64 {
    let f = train[0].len();
    let options: Vec<Vec<f64>> = (0..f)
        .map(|j| {
            train
                .iter()
                .map(|r| r[j])
                .filter(|&v| {
                    rule.conditions()
                        .iter()
                        .filter(|c| c.feature == j)
                        .all(|c| c.op.holds(v, c.threshold))
                })
                .collect()
        })
        .collect();
    let mut rng = Mix(20261216);
    let mut batch = Vec::with_capacity(n * f);
    for _ in 0..n {
        let mut z = train[rng.below(train.len())].clone();
        for j in 0..f {
            let bound = rule.conditions().iter().any(|c| c.feature == j);
            if bound
                && !rule
                    .conditions()
                    .iter()
                    .all(|c| c.feature != j || c.holds(&z))
            {
                let o = &options[j];
                assert!(!o.is_empty(), "no training value satisfies {rule}");
                z[j] = o[rng.below(o.len())];
            }
        }
        batch.extend(z);
    }
    let mut labels = Vec::new();
    clf.predict(&batch, f, &mut labels);
    labels.iter().filter(|&&l| l == 1).count() as f64 / n as f64
}

// Tolerance 0.01 below the threshold 0.95: a reported anchor passed the explainer's check (at least
// 1920 of 2000 fresh samples at the 97.5 % level or stricter), which an anchor of true precision
// 0.94 passes with probability 4.3e-5 (scipy binom.sf(1919, 2000, 0.94)); this test's estimate on
// 20 000 samples has 3 sd = 0.0046 at 0.95.
#[test]
fn every_reported_anchor_holds_its_precision_on_fresh_samples() {
    let compat = vocab::Compat::Correct;
    let prepared = if let Some(out) = std::env::var_os("TOPOSAFE_ANCHORS_RUNS") {
        let out = std::path::PathBuf::from(out);
        let load = |name: &str| {
            std::sync::Arc::new(
                safety::Dataset::load(&out.join("data").join(name).join("runs.csv")).unwrap(),
            )
        };
        let collision = load("collision");
        let sets = SimSets {
            collision: collision.clone(),
            deadlock: load("deadlock"),
            baseline: collision,
            baseline_steps: 2000,
        };
        prepare_simulated(&sets, compat, 0, &pipeline::Silent).unwrap()
    } else {
        let source = match std::env::var_os("TOPOSAFE_ANCHORS_DIR") {
            Some(dir) => Source::Dir(dir.into()),
            None => Source::Embedded,
        };
        let published = Published::resolve(&source).unwrap();
        load_published(&published, compat, 10_000, false, &pipeline::Silent).unwrap()
    };
    let mut checked = 0;
    let mut unions = 0;
    let mut lowest = 1.0f64;
    for p in &prepared {
        // Only a stage not run by design (e.g. no border point) may be skipped; a failure fails.
        let (fitted, _) = match fit_regions(p, compat, None) {
            Ok(f) => f,
            Err(why) if !why.is_failed() => continue,
            Err(why) => panic!("{}: regions failed: {}", p.spec.folder, why.reason()),
        };
        let outs = match anchors_experiment(p, &fitted, compat) {
            Ok(o) => o,
            Err(why) if !why.is_failed() => continue,
            Err(why) => panic!("{}: anchors failed: {}", p.spec.folder, why.reason()),
        };
        for out in &outs {
            let r = &out.result;
            let e = fitted
                .regions
                .evaluations
                .iter()
                .find(|e| e.region.method == r.method)
                .unwrap();
            let clf = RegionClassifier::new(&fitted.model, e.region.rho, false, &p.data.train.x);
            assert!(
                out.rules.len() <= 5,
                "{} {:?}: {} anchors in the union",
                p.spec.folder,
                r.method,
                out.rules.len()
            );
            unions += 1;
            for rule in &out.rules {
                let precision = fresh_precision(&p.data.train.x, rule, &clf, 20_000);
                assert!(
                    precision >= 0.95 - 0.01,
                    "{} {:?}: anchor {rule} has fresh precision {precision}",
                    p.spec.folder,
                    r.method
                );
                lowest = lowest.min(precision);
                checked += 1;
            }
        }
    }
    eprintln!("{checked} anchors in {unions} unions, lowest fresh precision {lowest}");
    assert!(unions >= 4, "only {unions} unions explained");
    assert!(checked >= unions, "{checked} anchors in {unions} unions");
}
