//! The regions' guarantee assumes training and calibration parts drawn alike (reliability issue):
//! a calibration part filtered to safe rows only is reported on stderr and in regions.json,
//! instead of silently giving a region that covers everything. Fixture: the paper's collision
//! split with its calibration part cut down by hand to the rows whose `output` is 0.

use std::process::Command;

#[test]
fn a_calibration_part_without_bad_outcomes_is_reported() {
    let src = testkit::reference("paper-data/repo_csv/ExpTopologicalCollision");
    let dir = testkit::temp_dir("calib-warning");
    let split = dir.join("split");
    std::fs::create_dir_all(&split).unwrap();
    for f in ["train.csv", "test.csv"] {
        std::fs::copy(src.join(f), split.join(f)).unwrap();
    }
    let calib = std::fs::read_to_string(src.join("calib.csv")).unwrap();
    let mut lines = calib.lines();
    let header = lines.next().unwrap();
    let out_col = header.split(',').position(|h| h == "output").unwrap();
    let mut kept = vec![header.to_string()];
    kept.extend(
        lines
            .filter(|l| l.split(',').nth(out_col) == Some("0"))
            .map(str::to_string),
    );
    assert!(kept.len() > 1000, "enough safe calibration rows");
    std::fs::write(split.join("calib.csv"), kept.join("\n") + "\n").unwrap();
    let out = dir.join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(["regions", "--dataset"])
        .arg(src.join("dataset.csv"))
        .arg("--split-dir")
        .arg(&split)
        .args(["--label", "safe", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    // PS refuses (or CP gives no guarantee): either way the run must say why.
    assert!(
        err.contains("warning:") || o.status.code() == Some(2),
        "no word about the calibration part: {err}"
    );
    if o.status.success() {
        let json = std::fs::read_to_string(out.join("regions.json")).unwrap();
        let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
        let warnings = doc["warnings"].as_array().unwrap();
        assert!(!warnings.is_empty(), "{json}");
        assert!(err.to_lowercase().contains("calibration"), "{err}");
    } else {
        assert!(err.to_lowercase().contains("calibration"), "{err}");
    }
}
