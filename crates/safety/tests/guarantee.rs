//! The PS and CP guarantees hold empirically on a synthetic problem with a known distribution:
//! x ~ U[0, 1], P(y = -1 | x) = x, score rho_bar(x) = 1 - 2x. By hand calculation the joint rate of a
//! threshold t is P(y = -1, rho_bar(x) > t) = a^2 / 2 with a = clamp((1 - t) / 2, 0, 1), and the
//! conformal coverage of a quantile q is (a' - a'^2/2) + (1 - c^2)/2, a' = clamp((1 + q)/2),
//! c = clamp((1 - q)/2). The binomial index is checked against scipy.stats.binom.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use safety::conformal::{QuantileRule, conformal};
use safety::scaling::{PsIndex, binomial_index, probabilistic_scaling};

fn uniform(rng: &mut Pcg64Mcg) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn draw(rng: &mut Pcg64Mcg, n: usize) -> (Vec<f64>, Vec<i8>) {
    (0..n)
        .map(|_| {
            let x = uniform(rng);
            let y = if uniform(rng) < x { -1 } else { 1 };
            (1.0 - 2.0 * x, y)
        })
        .unzip()
}

fn joint_rate(t: f64) -> f64 {
    let a = ((1.0 - t) / 2.0).clamp(0.0, 1.0);
    a * a / 2.0
}

fn coverage(q: f64) -> f64 {
    let a = ((1.0 + q) / 2.0).clamp(0.0, 1.0);
    let c = ((1.0 - q) / 2.0).clamp(0.0, 1.0);
    (a - a * a / 2.0) + (1.0 - c * c) / 2.0
}

#[test]
fn binomial_index_matches_scipy() {
    let cases = [
        "5000,0.1,1e-6",
        "1000,0.05,1e-6",
        "1000,0.1,0.05",
        "300,0.1,1e-3",
        "50,0.1,1e-6",
    ];
    let out = testkit::run_python("peers", "scripts/sklearn_binom_index.py", &cases);
    for (case, line) in cases.iter().zip(out.lines()) {
        let p: Vec<f64> = case.split(',').map(|v| v.parse().unwrap()).collect();
        let r_ref: usize = line.split(' ').next().unwrap().parse().unwrap();
        let cdf_ref: f64 = line.split(' ').nth(1).unwrap().parse().unwrap();
        match binomial_index(p[0] as usize, p[1], p[2]) {
            Ok(r) => {
                assert_eq!(r, r_ref, "{case}");
                let ln = safety::scaling::ln_binomial_cdf(r - 1, p[0] as usize, p[1]);
                assert!(
                    (ln.exp() - cdf_ref).abs() <= 1e-9 * cdf_ref,
                    "{case}: {} vs {cdf_ref}",
                    ln.exp()
                );
            }
            Err(e) => {
                assert_eq!(r_ref, 0, "{case}: {e}");
                assert!(e.to_string().contains("calibration set too small"));
            }
        }
    }
}

#[test]
fn probabilistic_scaling_bounds_the_joint_rate() {
    let (eps, delta, n, draws) = (0.1, 0.05, 1000, 2000);
    let mut rng = Pcg64Mcg::seed_from_u64(11);
    let r = binomial_index(n, eps, delta).unwrap();
    // P(violation) = P(Binomial(n, eps) <= r - 1) exactly for a continuous score.
    let p_violation = safety::scaling::ln_binomial_cdf(r - 1, n, eps).exp();
    assert!(p_violation <= delta);
    let mut violations = 0;
    let mut mean = 0.0;
    for _ in 0..draws {
        let (s, y) = draw(&mut rng, n);
        let ps = probabilistic_scaling(&s, &y, eps, PsIndex::Binomial { delta }).unwrap();
        let p = joint_rate(ps.rho_eps);
        mean += p / draws as f64;
        if p > eps {
            violations += 1;
        }
    }
    let expected = p_violation * draws as f64;
    let sd = (p_violation * (1.0 - p_violation) * draws as f64).sqrt();
    eprintln!(
        "PS: {violations} of {draws} draws exceed eps (expected {expected}), mean joint {mean}"
    );
    assert!((violations as f64 - expected).abs() <= 3.5 * sd);
    assert!(mean <= eps);
}

#[test]
fn conformal_covers_at_least_one_minus_eps() {
    let (eps, n, draws) = (0.1, 200, 4000);
    let mut rng = Pcg64Mcg::seed_from_u64(12);
    let (mut cov, mut cov2, mut joint) = (0.0, 0.0, 0.0);
    for _ in 0..draws {
        let (s, y) = draw(&mut rng, n);
        let cp = conformal(&s, &y, eps, QuantileRule::OrderStatistic).unwrap();
        let c = coverage(cp.s_eps);
        cov += c / draws as f64;
        cov2 += c * c / draws as f64;
        joint += joint_rate(cp.rho_eps) / draws as f64;
    }
    let se = ((cov2 - cov * cov) / draws as f64).sqrt();
    eprintln!("CP: mean coverage {cov} (se {se}), mean joint rate {joint}");
    // Exact split conformal: 1 - eps <= E[coverage] <= 1 - eps + 1/(n + 1).
    assert!(cov >= 1.0 - eps - 4.0 * se);
    assert!(cov <= 1.0 - eps + 1.0 / (n as f64 + 1.0) + 4.0 * se);
    assert!(joint <= eps);
}

#[test]
fn calibration_edge_cases_are_errors() {
    let s = vec![0.5, -0.2, 0.1];
    let y = vec![1, -1, -1];
    for eps in [0.0, 1.0, -0.1, f64::NAN] {
        assert!(probabilistic_scaling(&s, &y, eps, PsIndex::Binomial { delta: 1e-6 }).is_err());
        assert!(conformal(&s, &y, eps, QuantileRule::OrderStatistic).is_err());
    }
    // (1 - 0.1)^3 = 0.729 > 1e-6: no index r >= 1 exists.
    let e = probabilistic_scaling(&s, &y, 0.1, PsIndex::Binomial { delta: 1e-6 }).unwrap_err();
    assert!(e.to_string().contains("calibration set too small"), "{e}");
    // ceil(4 * 0.9) = 4 > 3 points.
    assert!(conformal(&s, &y, 0.1, QuantileRule::OrderStatistic).is_err());
    // Hand calculation: eps 0.5, n 3 -> k = ceil(4 * 0.5) = 2; s = -y rho = [-0.5, -0.2, 0.1];
    // sorted [-0.5, -0.2, 0.1]; 2nd smallest -0.2; rho = |-0.2| = 0.2.
    let cp = conformal(&s, &y, 0.5, QuantileRule::OrderStatistic).unwrap();
    assert_eq!((cp.k, cp.s_eps, cp.rho_eps), (2, -0.2, 0.2));
    // numpy.quantile([-0.5, -0.2, 0.1], 2/3) = -0.2 + (0.1 - -0.2) * (4/3 - 1) = -0.1 (by hand).
    let cp = conformal(&s, &y, 0.5, QuantileRule::NumpyLinear).unwrap();
    assert!((cp.s_eps + 0.1).abs() < 1e-12, "{}", cp.s_eps);
}
