//! Clouds whose squared distances would overflow or underflow f64 (coordinates around 1e160,
//! 1e-170 and beyond, up to f64::MAX and down to subnormals): the entropy stays finite and equals
//! the entropy of the same shape at scale 1. Scaling by a power of two is exact in binary, and
//! persistent entropy depends only on the ratios of the bar lengths, so `entropy(cloud * 2^k)`
//! must equal `entropy(cloud)` bit for bit for every `k` that keeps the coordinates exact.
//! Expected values are hand calculations (in the comments) or that invariance itself.

mod common;

use common::Rng;
use proptest::prelude::*;
use topo::{
    EntropyOptions, EntropyWorkspace, InfiniteBar, barcode_entropy, h0_barcode, persistent_entropy,
};

/// 2^k, built from its bits (exact for -1022 <= k <= 1023).
fn pow2(k: i32) -> f64 {
    assert!((-1022..=1023).contains(&k));
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// `cloud * 2^k`, asserting that every scaled coordinate is exact (scales back to the original).
fn scaled(cloud: &[[f64; 2]], k: i32) -> Vec<[f64; 2]> {
    let (up, down) = (pow2(k), pow2(-k));
    cloud
        .iter()
        .map(|p| {
            let q = [p[0] * up, p[1] * up];
            assert!(
                q[0] * down == p[0] && q[1] * down == p[1],
                "test setup: {p:?} * 2^{k} is not exact"
            );
            q
        })
        .collect()
}

fn all_options() -> Vec<EntropyOptions> {
    let mut out = Vec::new();
    for infinite_bar in [InfiniteBar::Cap, InfiniteBar::Drop] {
        for round in [None, Some(4)] {
            out.push(EntropyOptions {
                infinite_bar,
                round,
            });
        }
    }
    out
}

fn random_cloud(rng: &mut Rng, n: usize, half: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|_| [rng.range(-half, half), rng.range(-half, half)])
        .collect()
}

/// Seeded random clouds (sizes on both sides of the 32-point stack buffers), clusters, and hand
/// clouds; all coordinates are 0 or at least 1e-6 in magnitude, so the scalings below are exact.
fn clouds() -> Vec<(String, Vec<[f64; 2]>)> {
    let mut rng = Rng::new(0x5CA1E);
    let mut out = vec![
        (
            "line_0_1_3".into(),
            vec![[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]],
        ),
        (
            "triangle_3_4_5".into(),
            vec![[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]],
        ),
        (
            "square_with_duplicate".into(),
            vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 1.0]],
        ),
    ];
    for n in [2, 5, 20, 32, 33, 64, 150] {
        let pts = random_cloud(&mut rng, n, 10.0)
            .into_iter()
            .map(|p| p.map(|c| if c.abs() < 1e-6 { 0.0 } else { c }))
            .collect();
        out.push((format!("uniform{n}"), pts));
    }
    // Two tight clusters far apart: lengths from ~1e-3 to ~50 in one cloud.
    let mut pts = Vec::new();
    for c in [[-20.0, 5.0], [30.0, -7.0]] {
        for _ in 0..12 {
            pts.push([c[0] + rng.range(1e-3, 2e-2), c[1] + rng.range(1e-3, 2e-2)]);
        }
    }
    out.push(("clusters".into(), pts));
    out
}

/// Coordinates reach ~1e-170 (k = -560 on coordinates <= 10) and ~1e160 (k = 531), beyond in both
/// directions, and ordinary scales in between.
const KS: [i32; 13] = [
    -900, -600, -560, -520, -200, -1, 1, 200, 500, 531, 560, 600, 1000,
];

// Property (a): for every cloud, option and k, entropy(cloud * 2^k) == entropy(cloud) bit for
// bit, through persistent_entropy, EntropyWorkspace and barcode_entropy(h0_barcode); the H0
// deaths and the diameter scale by exactly 2^k.
#[test]
fn power_of_two_scaling_never_changes_the_entropy() {
    let mut ws = EntropyWorkspace::new();
    for (name, cloud) in clouds() {
        let bc = h0_barcode(&cloud);
        for opts in all_options() {
            let want = persistent_entropy(&cloud, &opts);
            assert!(want.is_finite() && want >= 0.0, "{name}: {want}");
            for k in KS {
                let big = scaled(&cloud, k);
                let got = persistent_entropy(&big, &opts);
                assert_eq!(
                    got.to_bits(),
                    want.to_bits(),
                    "{name}, 2^{k}, {opts:?}: {got}"
                );
                let got = ws.persistent_entropy(&big, &opts);
                assert_eq!(got.to_bits(), want.to_bits(), "{name}, 2^{k}, workspace");
                let bck = h0_barcode(&big);
                let got = barcode_entropy(&bck, &opts);
                assert_eq!(got.to_bits(), want.to_bits(), "{name}, 2^{k}, barcode");
                assert_eq!(bck.finite.len(), bc.finite.len(), "{name}, 2^{k}");
                for (a, b) in bck.finite.iter().zip(&bc.finite) {
                    assert_eq!(a.death.to_bits(), (b.death * pow2(k)).to_bits(), "{name}");
                }
                assert_eq!(bck.diameter.to_bits(), (bc.diameter * pow2(k)).to_bits());
            }
        }
    }
}

// (b) By hand: points 0, 1, 3 on a line. MST edges 1 and 2, diameter 3.
// Capped: lengths 1, 2, 3, L = 6, PE = (1/6) ln 6 + (1/3) ln 3 + (1/2) ln 2 = (2/3) ln 2 + (1/2) ln 3
// = 1.0114042647073518 nats (4 decimals: 1.0114). Dropped: lengths 1, 2, PE = ln 3 - (2/3) ln 2
// = 0.6365141682948128 nats. The same at 1e160 (squared distances 1e320 > f64::MAX) and at
// 1e-170 (squared distances 1e-340, below the smallest subnormal) as at scale 1. The decimal
// scales are not powers of two, so `3.0 * s` is 3 s up to one rounding: the lengths' ratios, and
// so the entropy, agree with the hand value to ~1e-16.
#[test]
fn three_points_on_a_line_by_hand_at_1e160_and_1e_170() {
    let cap = (2.0 / 3.0) * 2f64.ln() + 0.5 * 3f64.ln();
    let drop = 3f64.ln() - (2.0 / 3.0) * 2f64.ln();
    let drop_opts = EntropyOptions {
        infinite_bar: InfiniteBar::Drop,
        round: None,
    };
    for s in [1.0, 1e160, 1e-170, 1e300, 1e-300] {
        let pts = [[0.0, 0.0], [s, 0.0], [3.0 * s, 0.0]];
        let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
        assert!((pe - cap).abs() < 1e-14, "scale {s}: {pe} vs {cap}");
        assert_eq!(persistent_entropy(&pts, &EntropyOptions::paper()), 1.0114);
        let pe = persistent_entropy(&pts, &drop_opts);
        assert!((pe - drop).abs() < 1e-14, "scale {s}: {pe} vs {drop}");
        // The same points shifted off the axis and in the other order.
        let pts = [[3.0 * s, -s], [0.0, -s], [s, -s]];
        let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
        assert!((pe - cap).abs() < 1e-14, "scale {s}: {pe} vs {cap}");
    }
}

// By hand: the 3-4-5 triangle at 1e160: MST edges 3 s, 4 s, diameter 5 s, so PE =
// -(1/4 ln 1/4 + 1/3 ln 1/3 + 5/12 ln 5/12) = 1.0775563270668007 nats (docs/topology.md), 4 decimals
// 1.0776; its barcode reports the deaths in the input's unit (3e160, 4e160, diameter 5e160).
#[test]
fn triangle_at_1e160_by_hand_and_its_barcode_in_the_input_unit() {
    let exact: f64 = [3.0f64, 4.0, 5.0]
        .iter()
        .map(|l| -(l / 12.0) * (l / 12.0).ln())
        .sum();
    let s = 1e160;
    let pts = [[0.0, 0.0], [3.0 * s, 0.0], [3.0 * s, 4.0 * s]];
    let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
    assert!((pe - exact).abs() < 1e-14, "{pe} vs {exact}");
    assert_eq!(persistent_entropy(&pts, &EntropyOptions::paper()), 1.0776);
    let bc = h0_barcode(&pts);
    let deaths: Vec<f64> = bc.finite.iter().map(|b| b.death).collect();
    assert_eq!(deaths.len(), 2);
    assert!((deaths[0] / 3e160 - 1.0).abs() < 1e-15, "{deaths:?}");
    assert!((deaths[1] / 4e160 - 1.0).abs() < 1e-15, "{deaths:?}");
    assert!((bc.diameter / 5e160 - 1.0).abs() < 1e-15, "{}", bc.diameter);
}

// By hand: (-1e308, 0), (0, 0), (1e308, 0): the coordinate differences themselves (2e308) exceed
// f64::MAX. MST edges 1e308 and 1e308, diameter 2e308, so capped lengths 1:1:2 give
// PE = 2 (1/4) ln 4 + (1/2) ln 2 = (3/2) ln 2 nats and dropped ones 1:1 give ln 2.
#[test]
fn coordinates_near_f64_max() {
    let pts = [[-1e308, 0.0], [0.0, 0.0], [1e308, 0.0]];
    let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
    assert!((pe - 1.5 * 2f64.ln()).abs() < 1e-15, "{pe}");
    let drop = EntropyOptions {
        infinite_bar: InfiniteBar::Drop,
        round: None,
    };
    let pe = persistent_entropy(&pts, &drop);
    assert!((pe - 2f64.ln()).abs() < 1e-15, "{pe}");
    // The barcode: deaths 1e308 in the input's unit; the diameter 2e308 is beyond f64::MAX.
    let bc = h0_barcode(&pts);
    assert_eq!(bc.finite.len(), 2);
    assert!(bc.finite.iter().all(|b| b.death == 1e308), "{bc:?}");
    assert_eq!(bc.diameter, f64::INFINITY);
}

// By hand, in units u = 2^-1074 (the smallest subnormal): points (0,0), (u,0), (2u,u). Distances
// u (first-second), sqrt(2) u (second-third), sqrt(5) u (first-third): MST edges u and sqrt(2) u,
// diameter sqrt(5) u, so PE is the entropy of the lengths 1, sqrt(2), sqrt(5) (capped) or
// 1, sqrt(2) (dropped), whatever u is. Every squared distance is 0 in f64 at this scale.
#[test]
fn subnormal_coordinates_by_hand() {
    let u = f64::from_bits(1);
    let pts = [[0.0, 0.0], [u, 0.0], [2.0 * u, u]];
    let hand = |lengths: &[f64]| -> f64 {
        let total: f64 = lengths.iter().sum();
        lengths
            .iter()
            .map(|l| -(l / total) * (l / total).ln())
            .sum()
    };
    let cap = hand(&[1.0, 2f64.sqrt(), 5f64.sqrt()]);
    let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
    assert!((pe - cap).abs() < 1e-15, "{pe} vs {cap}");
    let drop = EntropyOptions {
        infinite_bar: InfiniteBar::Drop,
        round: None,
    };
    let pe = persistent_entropy(&pts, &drop);
    let want = hand(&[1.0, 2f64.sqrt()]);
    assert!((pe - want).abs() < 1e-15, "{pe} vs {want}");
}

// A cloud of ordinary size with one coordinate 1e-200 (its squared difference to 0, 1e-400,
// underflows to 0 at scale 1): its entropy is the same at every scale 2^k that keeps 1e-200 exact.
// Its bar of length 1e-200 is 1e-200 of the total, far below the last bit of the entropy.
#[test]
fn tiny_difference_inside_an_ordinary_cloud() {
    let cloud = vec![
        [0.0, 0.0],
        [1e-200, 0.0],
        [1.0, 0.0],
        [1.0, 1.0],
        [-0.5, 2.0],
    ];
    for opts in all_options() {
        let want = persistent_entropy(&cloud, &opts);
        assert!(want.is_finite() && want > 0.0);
        for k in [-300, -100, -1, 1, 100, 531, 600, 1000] {
            let got = persistent_entropy(&scaled(&cloud, k), &opts);
            assert_eq!(got.to_bits(), want.to_bits(), "2^{k}, {opts:?}");
        }
    }
}

// Coincident points stay at the documented convention (no positive length: entropy 0, not NaN),
// at any magnitude; so does one point.
#[test]
fn coincident_points_at_extreme_magnitudes_have_entropy_0() {
    for c in [
        1e300,
        -1e-300,
        f64::MAX,
        f64::MIN_POSITIVE,
        f64::from_bits(1),
    ] {
        for opts in all_options() {
            assert_eq!(persistent_entropy(&[[c, -c]; 5], &opts).to_bits(), 0);
            assert_eq!(persistent_entropy(&[[c, c]; 40], &opts).to_bits(), 0);
            assert_eq!(persistent_entropy(&[[c, 0.0]], &opts).to_bits(), 0);
        }
        assert!(h0_barcode(&[[c, c]; 3]).finite.is_empty());
    }
}

// A constant axis at a huge magnitude next to a tiny spread on the other one: x = 1e300 for every
// point, y = 0, 1e-300, 3e-300. Only y matters: the line 0, 1, 3 of the hand case above.
#[test]
fn constant_axis_at_huge_magnitude() {
    let pts = [[1e300, 0.0], [1e300, 1e-300], [1e300, 3e-300]];
    let cap = (2.0 / 3.0) * 2f64.ln() + 0.5 * 3f64.ln();
    let pe = persistent_entropy(&pts, &EntropyOptions::unrounded());
    assert!((pe - cap).abs() < 1e-14, "{pe} vs {cap}");
}

fn cloud_strategy() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec(prop::array::uniform2(-10.0f64..10.0), 2..40)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    // Property (a) on random clouds and random k across the whole exponent range.
    #[test]
    fn random_power_of_two_scaling_is_bit_identical(pts in cloud_strategy(), k in -900i32..=1000) {
        let exact = pts.iter().all(|p| p.iter().all(|&c| c == 0.0 || c.abs() >= 1e-30));
        prop_assume!(exact);
        let big = scaled(&pts, k);
        for opts in all_options() {
            let want = persistent_entropy(&pts, &opts);
            let got = persistent_entropy(&big, &opts);
            prop_assert!(got.is_finite());
            prop_assert_eq!(got.to_bits(), want.to_bits(), "2^{} {:?}", k, opts);
        }
    }
}
