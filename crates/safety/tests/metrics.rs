//! Confusion rates against the paper's published table (docs/paper-pipeline.md §9, values from the
//! notebooks' `EvaluateModel`, rounded to 4 decimals there).

use safety::Confusion;
use safety::metrics::{bad_given_region, joint_bad_in_region, rates};
use vocab::ZeroDivision;

#[test]
fn rates_match_the_papers_table() {
    // (TP, FP, TN, FN) -> ACC, F1, PPV, NPV, TPR, TNR, FPR, FNR
    let rows = [
        (
            (449, 47, 349, 155),
            [
                0.798, 0.8164, 0.9052, 0.6925, 0.7434, 0.8813, 0.1187, 0.2566,
            ],
        ),
        (
            (289, 15, 547, 149),
            [
                0.836, 0.7790, 0.9507, 0.7859, 0.6598, 0.9733, 0.0267, 0.3402,
            ],
        ),
        (
            (452, 124, 330, 94),
            [
                0.782, 0.8057, 0.7847, 0.7783, 0.8278, 0.7269, 0.2731, 0.1722,
            ],
        ),
    ];
    for ((tp, fp, tn, fn_), want) in rows {
        let c = Confusion { tp, fp, tn, fn_ };
        for ((name, got), w) in rates(&c).iter().zip(want) {
            assert!((got - w).abs() <= 5e-5, "{name}: {got} vs {w}");
        }
        assert_eq!(joint_bad_in_region(&c), fp as f64 / 1000.0);
        assert_eq!(bad_given_region(&c), fp as f64 / (tp + fp) as f64);
    }
}

#[test]
fn counts_from_predictions_and_empty_denominators() {
    let y = [1, 1, -1, -1, 1];
    let inside = [true, false, true, false, true];
    let c = Confusion::from_predictions(&y, &inside);
    assert_eq!((c.tp, c.fp, c.tn, c.fn_), (2, 1, 1, 1));
    // Nothing predicted +1: PPV = 0/0.
    let c = Confusion::from_predictions(&y, &[false; 5]);
    assert!(rates(&c)[2].1.is_nan(), "PPV 0/0 is NaN in metrics.csv");
    assert_eq!(c.precision(ZeroDivision::Zero), 0.0);
    assert_eq!(rates(&c)[3].1, 2.0 / 5.0);
}
