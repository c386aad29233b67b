//! `toposafe reproduce --from-published --compat paper` end to end on the paper's published
//! datasets, splits and exported SVMs. Expected values are the paper's (hard-coded in the report as
//! reference constants, from paper.tex Tables 1-3 and docs/paper-pipeline.md §5.4 / §9 / §10.2,
//! i.e. the paper's notebook outputs); the test reads the report's CSV tables, whose "paper" column
//! carries them, and the anchors the rules issue states (paper.tex §5.3, spec §10.2). The report is
//! then opened in headless Chromium (scripts/check_report_browser.sh).

use std::path::Path;
use std::process::Command;

mod common;
mod rebuild_check;
use common::assert_no_staging_left;

/// Rows of a CSV written by the report (header + rows, no quoted commas in the checked columns).
fn csv_rows(path: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let mut r = csv::Reader::from_path(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            header
                .iter()
                .cloned()
                .zip(rec.iter().map(String::from))
                .collect()
        })
        .collect()
}

fn num(s: &str) -> f64 {
    s.parse().unwrap_or_else(|_| panic!("not a number: `{s}`"))
}

#[test]
fn published_compat_paper_reproduces_the_paper() {
    let dir = testkit::temp_dir("reproduce-published");
    let out = dir.join("report");
    let data = testkit::reference("paper-data");
    testkit::run_ok(
        Command::new(env!("CARGO_BIN_EXE_toposafe"))
            .args(["reproduce", "--from-published"])
            .arg(&data)
            .args(["--compat", "paper", "--threads", "2", "--out"])
            .arg(&out),
    );
    for f in [
        "report.html",
        "report.md",
        "provenance.json",
        "figures/pairplot_safe.png",
        "figures/pairplot_safe.svg",
    ] {
        assert!(out.join(f).is_file(), "missing {f}");
    }

    // SVM / PS / CP: every confusion count and threshold equals the notebook's (spec §9).
    let counts = csv_rows(&out.join("tables/region_counts.csv"));
    assert_eq!(
        counts.len(),
        9 * 5,
        "3 experiments x 3 methods x (rho + 4 counts)"
    );
    for r in &counts {
        let d = num(&r["difference"]);
        let tol = if r["count"] == "ρ_ε" { 5e-7 } else { 0.0 };
        assert!(d.abs() <= tol, "{r:?}");
    }

    // SkopeRules (Table 1): averages within 2 points, rule counts equal.
    for r in csv_rows(&out.join("tables/table1_skope_rules.csv")) {
        let d = num(&r["difference"]);
        if r["metric"] == "# of rules" {
            assert_eq!(d, 0.0, "{r:?}");
        } else {
            assert!(d.abs() <= 2.0, "{r:?}");
        }
    }

    // Anchors of the border points: the sets the paper reports (spec §10.2); collision CP also has
    // `medianEntropy > 2.68` on the row the paper's unseeded run left empty (docs/rules-anchors.md).
    let anchors = csv_rows(&out.join("tables/anchors_found.csv"));
    let set = |target: &str, method: &str| -> (std::collections::BTreeSet<String>, String) {
        let rows: Vec<_> = anchors
            .iter()
            .filter(|r| {
                r["target"] == target && r["features"] == "topological" && r["method"] == method
            })
            .collect();
        let n = rows
            .first()
            .map(|r| r["border points"].clone())
            .unwrap_or_default();
        (rows.iter().map(|r| r["anchor"].clone()).collect(), n)
    };
    let want = |v: &[&str]| {
        v.iter()
            .map(|s| s.to_string())
            .collect::<std::collections::BTreeSet<_>>()
    };
    assert_eq!(
        set("safe", "PS"),
        (
            want(&["meanEntropy > 2.68", "medianEntropy > 2.68"]),
            "22".into()
        )
    );
    assert_eq!(
        set("safe", "CP"),
        (
            want(&[
                "meanEntropy > 2.66",
                "medianEntropy > 2.65",
                "medianEntropy > 2.68"
            ]),
            "19".into()
        )
    );
    assert_eq!(
        set("efficient", "PS"),
        (
            want(&["meanEntropy <= 2.75", "medianEntropy <= 2.75"]),
            "11".into()
        )
    );
    assert_eq!(
        set("efficient", "CP"),
        (
            want(&["meanEntropy <= 2.75 and medianEntropy <= 2.75"]),
            "7".into()
        )
    );

    // The report rebuilt from the saved results.json, figure_data.json and provenance.json is
    // byte-identical to the one written (every figure is drawn here).
    rebuild_check::assert_rebuilds(&out);

    // Nothing is left behind next to the output.
    assert_no_staging_left(&dir, "reproduce");

    // The report in a real browser: no errors, every figure decoded; screenshot kept.
    let shot = dir.join("screenshot.png");
    testkit::run_ok(
        Command::new("bash")
            .arg(testkit::workspace_root().join("scripts/check_report_browser.sh"))
            .arg(out.join("report.html"))
            .arg(&shot)
            .arg("10"),
    );
    eprintln!("report {} screenshot {}", out.display(), shot.display());
}
