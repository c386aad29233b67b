//! `series_stats` against the real peers: numpy 2.2.6 (mean, median, std, percentiles), scipy
//! 1.15.3 (iqr, kurtosis, skew) and statsmodels 0.14.4 (acf), run by
//! `scripts/gudhi_ref.py stats` exactly as the paper's `getdataset_TopologicalFeatures.py` calls them.

mod common;

use common::Rng;
use std::fmt::Write as _;
use topo::series_stats;

/// Seeded series: lengths around numpy's pairwise thresholds (8, 128) and buffer size (8192),
/// entropy-like values rounded to 4 decimals (many ties) and raw values of mixed magnitude.
fn series() -> Vec<(String, Vec<f64>)> {
    let mut rng = Rng::new(77);
    let mut out = Vec::new();
    for n in [
        3, 7, 8, 9, 16, 17, 127, 128, 129, 500, 1204, 2000, 2001, 8193, 20000,
    ] {
        let e: Vec<f64> = (0..n)
            .map(|_| ((2.6 + 0.25 * rng.unit()) * 1e4).round() / 1e4)
            .collect();
        out.push((format!("entropy_like_{n}"), e));
        let mut walk = 0.0;
        let w: Vec<f64> = (0..n)
            .map(|_| {
                walk += rng.range(-1.0, 1.0) * 10f64.powi(rng.below(6) as i32 - 2);
                walk
            })
            .collect();
        out.push((format!("walk_{n}"), w));
    }
    let skewed: Vec<f64> = (0..999).map(|_| rng.unit().powi(4) * 3.0).collect();
    out.push(("skewed".into(), skewed));
    out.push(("constant".into(), vec![2.6931; 50]));
    out
}

fn close(a: f64, b: f64) -> bool {
    (a.is_nan() && b.is_nan()) || (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

#[test]
fn series_stats_match_numpy_scipy_statsmodels() {
    let series = series();
    let dir = testkit::temp_dir("stats_peer");
    let path = dir.join("series.csv");
    let mut s = String::from("series,value\n");
    for (name, v) in &series {
        for x in v {
            writeln!(s, "{name},{x:?}").unwrap();
        }
    }
    std::fs::write(&path, s).unwrap();
    let out = testkit::run_python(
        "peers",
        "scripts/gudhi_ref.py",
        &["stats", path.to_str().unwrap()],
    );
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), series.len());
    for ((name, v), line) in series.iter().zip(lines) {
        let j: serde_json::Value = serde_json::from_str(line).unwrap();
        assert_eq!(j["series"], name.as_str());
        // Values are repr strings, parsed by Rust's correctly rounded parser.
        let p = |k: &str| j[k].as_str().unwrap().parse::<f64>().unwrap();
        let st = series_stats(v);
        assert_eq!(st.steps, j["steps"].as_u64().unwrap() as usize);
        let exact = [
            ("mean", st.mean),
            ("median", st.median),
            ("std", st.std),
            ("iqr", st.iqr),
            ("range", st.range),
            ("p10", st.p10),
            ("p25", st.p25),
            ("p75", st.p75),
            ("p90", st.p90),
        ];
        for (k, ours) in exact {
            assert_eq!(
                ours.to_bits(),
                p(k).to_bits(),
                "{name} {k}: {ours} vs {}",
                p(k)
            );
        }
        // scipy / statsmodels: same formulas, statsmodels via FFT, so agreement to 1e-12.
        for (k, ours) in [
            ("kurtosis", st.kurtosis),
            ("skewness", st.skewness),
            ("acf1", st.acf1),
        ] {
            assert!(close(ours, p(k)), "{name} {k}: {ours} vs {}", p(k));
        }
    }
}

// Hand-checked: [1, 2, 3, 4]: mean 2.5, median 2.5, var 1.25, P25 1.75, P75 3.25, P10 1.3,
// m4 = (2*(1.5^4) + 2*(0.5^4))/4 = 2.5625, kurtosis 2.5625/1.5625 - 3 = -1.36, skew 0,
// acf1 = (-1.5*-0.5 + -0.5*0.5 + 0.5*1.5) / 5 = 0.25.
#[test]
fn series_stats_by_hand() {
    let s = series_stats(&[1.0, 2.0, 3.0, 4.0]);
    assert_eq!(
        (s.mean, s.median, s.std, s.iqr),
        (2.5, 2.5, 1.25f64.sqrt(), 1.5)
    );
    assert_eq!((s.p25, s.p75, s.range), (1.75, 3.25, 3.0));
    assert!((s.p10 - 1.3).abs() < 1e-15 && (s.p90 - 3.7).abs() < 1e-15);
    assert!((s.kurtosis + 1.36).abs() < 1e-15);
    assert_eq!(s.skewness, 0.0);
    assert_eq!(s.acf1, 0.25);
    let one = series_stats(&[2.5]);
    assert_eq!(
        (one.steps, one.mean, one.median, one.std, one.iqr),
        (1, 2.5, 2.5, 0.0, 0.0)
    );
    assert!(one.kurtosis.is_nan() && one.acf1.is_nan());
    let empty = series_stats(&[]);
    assert_eq!(empty.steps, 0);
    assert!(empty.mean.is_nan() && empty.iqr.is_nan());
}
