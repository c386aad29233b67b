//! The report rebuilt from the results `reproduce` saved (`results.json`, `figure_data.json`,
//! `provenance.json`) by `report::reproduction::rebuild` is the report `reproduce` wrote, byte for
//! byte: every file of the output folder except the simulated runs under `data/`. Expected values:
//! the files of the same run (the property is "the saved results are the whole report"; that
//! needs every number to survive the JSON round trip exactly). `reproduce_published.rs` checks the
//! same on the paper's data, where every figure is drawn.

use std::process::Command;

mod rebuild_check;

#[test]
fn report_rebuilt_from_saved_results_is_byte_identical() {
    let dir = testkit::temp_dir("reproduce-rebuild");
    let out = dir.join("r");
    testkit::run_ok(
        Command::new(env!("CARGO_BIN_EXE_toposafe"))
            .args(["reproduce", "--runs", "40", "--threads", "2", "--out"])
            .arg(&out),
    );
    for f in ["results.json", "figure_data.json", "provenance.json"] {
        assert!(out.join(f).is_file(), "missing {f}");
    }
    let results = std::fs::read_to_string(out.join("results.json")).unwrap();
    assert!(
        results.contains("\"format\": \"toposafe reproduce 1: numbers are exact"),
        "the JSON says its number convention"
    );
    rebuild_check::assert_rebuilds(&out);
}
