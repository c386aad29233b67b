//! Property tests (proptest): invariances of persistent entropy that follow from its definition
//! (it depends only on pairwise distances, and on them only through their ratios), and the H0 bar
//! count of a Rips filtration (n - 1 finite bars + 1 infinite for n distinct points).

mod common;

use proptest::prelude::*;
use topo::{EntropyOptions, InfiniteBar, h0_barcode, persistent_entropy};

const TOL: f64 = 1e-9;

fn cloud() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec(prop::array::uniform2(-10.0f64..10.0), 1..40)
}

fn opts() -> impl Strategy<Value = EntropyOptions> {
    prop_oneof![Just(InfiniteBar::Cap), Just(InfiniteBar::Drop)].prop_map(|infinite_bar| {
        EntropyOptions {
            infinite_bar,
            round: None,
        }
    })
}

fn distinct(pts: &[[f64; 2]]) -> bool {
    common::distinct_count(pts) == pts.len()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    // Distances are symmetric bit for bit and the MST length multiset is unique, so a permutation
    // gives exactly the same entropy.
    #[test]
    fn invariant_under_permutation(pts in cloud(), seed in any::<u64>(), o in opts()) {
        let mut perm = pts.clone();
        let mut s = seed;
        for i in (1..perm.len()).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            perm.swap(i, (s >> 33) as usize % (i + 1));
        }
        prop_assert_eq!(persistent_entropy(&pts, &o).to_bits(), persistent_entropy(&perm, &o).to_bits());
    }

    #[test]
    fn invariant_under_translation(pts in cloud(), t in prop::array::uniform2(-100.0f64..100.0), o in opts()) {
        let moved: Vec<[f64; 2]> = pts.iter().map(|p| [p[0] + t[0], p[1] + t[1]]).collect();
        prop_assume!(distinct(&pts) && distinct(&moved));
        let (a, b) = (persistent_entropy(&pts, &o), persistent_entropy(&moved, &o));
        prop_assert!((a - b).abs() <= TOL, "{} vs {}", a, b);
    }

    #[test]
    fn invariant_under_rotation(pts in cloud(), angle in 0.0f64..std::f64::consts::TAU, o in opts()) {
        let (s, c) = angle.sin_cos();
        let turned: Vec<[f64; 2]> = pts.iter().map(|p| [c * p[0] - s * p[1], s * p[0] + c * p[1]]).collect();
        prop_assume!(distinct(&pts) && distinct(&turned));
        let (a, b) = (persistent_entropy(&pts, &o), persistent_entropy(&turned, &o));
        prop_assert!((a - b).abs() <= TOL, "{} vs {}", a, b);
    }

    #[test]
    fn invariant_under_uniform_scaling(pts in cloud(), log10 in -3.0f64..3.0, o in opts()) {
        let k = 10f64.powf(log10);
        let scaled: Vec<[f64; 2]> = pts.iter().map(|p| [k * p[0], k * p[1]]).collect();
        prop_assume!(distinct(&scaled));
        let (a, b) = (persistent_entropy(&pts, &o), persistent_entropy(&scaled, &o));
        prop_assert!((a - b).abs() <= TOL, "{} vs {}", a, b);
    }

    // Scaling by a power of two is exact in binary, so the entropy is bit-identical.
    #[test]
    fn power_of_two_scaling_is_exact(pts in cloud(), e in -20i32..20, o in opts()) {
        let k = 2f64.powi(e);
        let scaled: Vec<[f64; 2]> = pts.iter().map(|p| [k * p[0], k * p[1]]).collect();
        prop_assert_eq!(persistent_entropy(&pts, &o).to_bits(), persistent_entropy(&scaled, &o).to_bits());
    }

    #[test]
    fn bar_count_without_duplicates(pts in cloud()) {
        prop_assume!(distinct(&pts));
        let bc = h0_barcode(&pts);
        prop_assert_eq!(bc.finite.len(), pts.len() - 1);
        prop_assert_eq!(bc.infinite.len(), 1);
        prop_assert!(bc.finite.windows(2).all(|w| w[0].death <= w[1].death));
        prop_assert!(bc.finite.iter().all(|b| b.birth == 0.0 && b.death > 0.0 && b.death <= bc.diameter));
    }

    // The entropy of n positive bars lies in [0, ln n] (n bars counted as the entropy uses them).
    #[test]
    fn entropy_bounds(pts in cloud(), o in opts()) {
        let bc = h0_barcode(&pts);
        let n = bc.lengths(o.infinite_bar).iter().filter(|&&l| l > 0.0).count().max(1);
        let pe = persistent_entropy(&pts, &o);
        prop_assert!(pe >= 0.0 && pe <= (n as f64).ln() + 1e-12, "{} for {} bars", pe, n);
        prop_assert_eq!(pe.to_bits(), topo::barcode_entropy(&bc, &o).to_bits());
    }
}
