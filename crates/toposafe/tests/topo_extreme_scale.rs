//! `toposafe entropy` and `toposafe features` on coordinates whose squared distances overflow or
//! underflow f64 (around 1e160 and 1e-170): exit 0, finite values, no NaN/inf anywhere in the
//! output, and the same entropies as the same shapes at scale 1 (persistent entropy only depends
//! on the ratios of the bar lengths; scaling by a power of two is exact in binary).

mod common;
use common::{toposafe, write};
use std::process::Output;

fn ok_stdout(o: &Output) -> String {
    assert_eq!(
        o.status.code(),
        Some(0),
        "failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn assert_no_nan_or_inf(what: &str, text: &str) {
    let lower = text.to_ascii_lowercase();
    assert!(
        !lower.contains("nan") && !lower.contains("inf"),
        "{what} holds NaN or inf:\n{text}"
    );
}

/// 2^k from its bits (-1022 <= k <= 1023).
fn pow2(k: i32) -> f64 {
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// A 5-point shape (no two distances equal), at scale 1.
const SHAPE: [[f64; 2]; 5] = [
    [0.0, 0.0],
    [1.0, 0.0],
    [3.0, 0.0],
    [1.0, 2.5],
    [-0.75, 1.25],
];

// 2^531 = 1.1e160 and 2^-565 = 1.5e-170: the shape's squared distances are ~1e321 (> f64::MAX)
// and ~1e-339 (below the smallest subnormal). Coordinates are written in shortest round-trip form,
// so the file holds exactly SHAPE * 2^k; every cloud must print the same entropy as `unit`, in
// every mode. Plus, by hand: points 0, 1e160, 3e160 on a line: MST edges 1e160 and 2e160,
// diameter 3e160, capped lengths 1:2:3, PE = (2/3) ln 2 + (1/2) ln 3 = 1.0114042647073518 nats
// (the decimal 3e160 is 3 * 1e160 up to one rounding, so agreement is ~1e-16).
#[test]
fn entropy_at_1e160_and_1e_170_equals_scale_1() {
    let dir = testkit::temp_dir("cli_extreme_entropy");
    let mut csv = String::from("cloud,x,y\n");
    for (name, k) in [("unit", 0), ("big", 531), ("tiny", -565), ("huge", 1000)] {
        for p in SHAPE {
            csv += &format!("{name},{:?},{:?}\n", p[0] * pow2(k), p[1] * pow2(k));
        }
    }
    csv += "line,0,0\nline,1e160,0\nline,3e160,0\n";
    let path = write(&dir, "clouds.csv", csv.as_bytes());
    let p = path.to_str().unwrap();
    for extra in [
        &[][..],
        &["--round", "4"][..],
        &["--infinite-bar", "drop"][..],
    ] {
        let mut args = vec!["entropy", "--points", p];
        args.extend_from_slice(extra);
        let out = ok_stdout(&toposafe(&args));
        assert_no_nan_or_inf("entropy output", &out);
        let rows: Vec<Vec<&str>> = out
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        assert_eq!(rows.len(), 5, "{out}");
        let unit = rows[0][2];
        let v: f64 = unit.parse().unwrap();
        assert!(v.is_finite() && v > 0.0, "{out}");
        for row in &rows[1..4] {
            assert_eq!(row[1], "5");
            assert_eq!(row[2], unit, "{extra:?}: {} vs unit\n{out}", row[0]);
        }
        if extra.is_empty() {
            let line: f64 = rows[4][2].parse().unwrap();
            let hand = (2.0 / 3.0) * 2f64.ln() + 0.5 * 3f64.ln();
            assert!((line - hand).abs() < 1e-14, "{line} vs {hand}");
        }
    }
}

// `features`: three steps holding the same shape at scales 1, 2^531 (~1e160) and 2^-565
// (~1e-170): the three per-step entropies are equal (full precision and the default 4 decimals),
// so the series is constant (mean = that value, std ~0 up to the rounding of the mean); no NaN or inf in
// entropy.csv or summary.json.
#[test]
fn features_at_1e160_and_1e_170_equal_scale_1() {
    let dir = testkit::temp_dir("cli_extreme_features");
    let mut csv = String::from("step,agent,x,y\n");
    for (step, k) in [(0, 0), (1, 531), (2, -565)] {
        for (agent, p) in SHAPE.iter().enumerate() {
            csv += &format!("{step},{agent},{:?},{:?}\n", p[0] * pow2(k), p[1] * pow2(k));
        }
    }
    let path = write(&dir, "positions.csv", csv.as_bytes());
    for (sub, extra) in [("raw", &["--no-round"][..]), ("paper", &[][..])] {
        let out = dir.join(sub);
        let mut args = vec![
            "features",
            "--positions",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        ok_stdout(&toposafe(&args));
        let series = std::fs::read_to_string(out.join("entropy.csv")).unwrap();
        let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
        assert_no_nan_or_inf("entropy.csv", &series);
        assert_no_nan_or_inf("summary.json", &summary);
        let values: Vec<&str> = series
            .lines()
            .skip(1)
            .map(|l| l.split_once(',').unwrap().1)
            .collect();
        assert_eq!(values.len(), 3, "{series}");
        let v: f64 = values[0].parse().unwrap();
        assert!(v.is_finite() && v > 0.0, "{series}");
        assert_eq!(values[1], values[0], "{sub}: step 1 (1e160)\n{series}");
        assert_eq!(values[2], values[0], "{sub}: step 2 (1e-170)\n{series}");
        let j: serde_json::Value = serde_json::from_str(&summary).unwrap();
        let (mean, std) = (j["mean_entropy"].as_f64(), j["std_entropy"].as_f64());
        assert!((mean.unwrap() - v).abs() < 1e-15, "{summary}");
        assert!(std.unwrap().abs() < 1e-15, "{summary}");
    }
}
