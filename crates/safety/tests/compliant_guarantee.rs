//! The compliant constructions keep their guarantee on synthetic problems with a known
//! distribution, over many calibration draws (hand calculations below).
//!
//! 1. Intersection: x ~ U[0, 1]², a collision with probability x0 and, independently, a deadlock
//!    with probability x1; scores rho_safe(x) = 1 - 2 x0 and rho_eff(x) = 1 - 2 x1, each region
//!    calibrated at ε/2. The region {rho_safe > r1, rho_eff > r2} is the box [0, a) x [0, b) with
//!    a = (1 - r1)/2, b = (1 - r2)/2 (clamped to [0, 1]), and
//!    P(not compliant, x in it) = ab - (a - a²/2)(b - b²/2), since P(compliant | x) = (1-x0)(1-x1).
//! 2. Calibrated box: x ~ U[0, 1]², bad with probability 0.3 everywhere, the box (0.25, 0.75]²
//!    grown by t (unit 1): B_t = (0.25 - t, 0.75 + t)², so P(bad, x in B_t) = 0.3 (0.5 + 2t)²
//!    clamped to the unit square.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use safety::boxes::{FeatureBox, GrownBox};
use safety::scaling::{PsIndex, binomial_index, ln_binomial_cdf, probabilistic_scaling};
use safety::{QuantileRule, ScoreModel, conformal};

fn uniform(rng: &mut Pcg64Mcg) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn side(r: f64) -> f64 {
    ((1.0 - r) / 2.0).clamp(0.0, 1.0)
}

fn intersection_violation(r1: f64, r2: f64) -> f64 {
    let (a, b) = (side(r1), side(r2));
    a * b - (a - a * a / 2.0) * (b - b * b / 2.0)
}

/// n calibration runs: scores and labels of the safe and the efficient region.
#[allow(clippy::type_complexity)]
fn draw(rng: &mut Pcg64Mcg, n: usize) -> ((Vec<f64>, Vec<i8>), (Vec<f64>, Vec<i8>)) {
    let mut safe = (Vec::new(), Vec::new());
    let mut eff = (Vec::new(), Vec::new());
    for _ in 0..n {
        let (x0, x1) = (uniform(rng), uniform(rng));
        let collision = uniform(rng) < x0;
        let deadlock = uniform(rng) < x1;
        safe.0.push(1.0 - 2.0 * x0);
        safe.1.push(if collision { -1 } else { 1 });
        eff.0.push(1.0 - 2.0 * x1);
        eff.1.push(if deadlock { -1 } else { 1 });
    }
    (safe, eff)
}

#[test]
fn intersection_at_half_epsilon_each_bounds_the_compliant_violation() {
    let (eps, delta, n, draws) = (0.1, 0.05, 1000, 2000);
    let mut rng = Pcg64Mcg::seed_from_u64(21);
    let r = binomial_index(n, eps / 2.0, delta).unwrap();
    // Each region exceeds ε/2 with probability P(Binomial(n, ε/2) <= r - 1) <= δ (continuous
    // scores), so the intersection exceeds ε with probability at most twice that.
    let p_each = ln_binomial_cdf(r - 1, n, eps / 2.0).exp();
    assert!(p_each <= delta);
    let (mut over, mut mean_ps, mut mean_cp, mut mean_safe) = (0usize, 0.0, 0.0, 0.0);
    for _ in 0..draws {
        let ((ss, ys), (se, ye)) = draw(&mut rng, n);
        let ps = |s: &[f64], y: &[i8]| {
            probabilistic_scaling(s, y, eps / 2.0, PsIndex::Binomial { delta })
                .unwrap()
                .rho_eps
        };
        let (r1, r2) = (ps(&ss, &ys), ps(&se, &ye));
        let v = intersection_violation(r1, r2);
        // The safe region alone: P(collision, x0 < a) = a²/2.
        mean_safe += side(r1).powi(2) / 2.0 / draws as f64;
        mean_ps += v / draws as f64;
        if v > eps {
            over += 1;
        }
        let cp = |s: &[f64], y: &[i8]| {
            conformal(s, y, eps / 2.0, QuantileRule::OrderStatistic)
                .unwrap()
                .rho_eps
        };
        mean_cp += intersection_violation(cp(&ss, &ys), cp(&se, &ye)) / draws as f64;
    }
    let p_bound = 2.0 * p_each;
    let sd = (p_bound * (1.0 - p_bound) * draws as f64).sqrt();
    eprintln!(
        "intersection: PS violation > eps in {over} of {draws} draws (bound {}), mean PS {mean_ps}, mean CP {mean_cp}",
        p_bound * draws as f64
    );
    assert!(over as f64 <= p_bound * draws as f64 + 3.5 * sd + 1.0);
    assert!(mean_ps <= eps && mean_cp <= eps);
    // Not vacuous: each region uses most of its ε/2 budget (PS with δ = 0.05 sits a little
    // below it), and the intersection keeps a non-trivial violation.
    assert!(mean_safe > 0.035 && mean_safe <= eps / 2.0, "{mean_safe}");
    assert!(mean_ps > 0.01 && mean_cp > 0.005, "{mean_ps} {mean_cp}");
}

fn box_violation(t: f64) -> f64 {
    let lo = (0.25 - t).clamp(0.0, 1.0);
    let hi = (0.75 + t).clamp(0.0, 1.0);
    let w = (hi - lo).max(0.0);
    0.3 * w * w
}

#[test]
fn calibrated_box_bounds_the_joint_rate() {
    let (eps, delta, n, draws) = (0.1, 0.05, 1000, 2000);
    let family = GrownBox::new(
        FeatureBox {
            features: vec![0, 1],
            lo: vec![0.25, 0.25],
            hi: vec![0.75, 0.75],
        },
        vec![1.0, 1.0],
    )
    .unwrap();
    let r = binomial_index(n, eps, delta).unwrap();
    let p_violation = ln_binomial_cdf(r - 1, n, eps).exp();
    let mut rng = Pcg64Mcg::seed_from_u64(22);
    let (mut over, mut mean_ps, mut mean_cp) = (0usize, 0.0, 0.0);
    for _ in 0..draws {
        let mut scores = Vec::with_capacity(n);
        let mut y = Vec::with_capacity(n);
        for _ in 0..n {
            let x = [uniform(&mut rng), uniform(&mut rng)];
            scores.push(family.score(&x));
            y.push(if uniform(&mut rng) < 0.3 { -1 } else { 1 });
        }
        let ps = probabilistic_scaling(&scores, &y, eps, PsIndex::Binomial { delta }).unwrap();
        // Region {score > rho} = B_(-rho).
        let v = box_violation(-ps.rho_eps);
        mean_ps += v / draws as f64;
        if v > eps {
            over += 1;
        }
        let cp = conformal(&scores, &y, eps, QuantileRule::OrderStatistic).unwrap();
        mean_cp += box_violation(-cp.rho_eps) / draws as f64;
    }
    let sd = (p_violation * (1.0 - p_violation) * draws as f64).sqrt();
    eprintln!(
        "box: PS violation > eps in {over} of {draws} (expected {}), mean PS {mean_ps}, mean CP {mean_cp}",
        p_violation * draws as f64
    );
    assert!((over as f64 - p_violation * draws as f64).abs() <= 3.5 * sd + 1.0);
    assert!(mean_ps <= eps && mean_cp <= eps);
    assert!(mean_ps > 0.05, "{mean_ps}");
    // The calibrated box agrees with the family's own bounds: B_(-rho) contains exactly the
    // points scored above rho.
    let b = family.bounds_at(-0.1);
    assert_eq!((b.lo[0], b.hi[0]), (0.15, 0.85));
}
