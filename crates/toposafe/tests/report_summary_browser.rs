//! The default-mode report of `reproduce --from-published`, opened in headless Chromium (Debian
//! package `chromium`, installed by CI): the page loads cleanly, it opens with the summary of what
//! was found, and the summary's numbers are those of the tables it summarises (read back from the
//! CSV files the same run wrote, rounded as the summary prints them).

use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let headers = r.headers().unwrap().clone();
    r.records()
        .map(|rec| {
            let rec = rec.unwrap();
            headers
                .iter()
                .zip(rec.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

fn pct(v: &str) -> String {
    format!("{:.1}", v.parse::<f64>().unwrap())
}

#[test]
fn report_opens_with_a_summary_whose_numbers_match_its_tables() {
    let out = testkit::temp_dir("summary-browser");
    let status = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(["reproduce", "--from-published", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let html = out.join("report.html");
    let shot = out.join("top.png");
    let check = Command::new("bash")
        .arg(testkit::workspace_root().join("scripts/check_report_browser.sh"))
        .arg(&html)
        .arg(&shot)
        .arg("10")
        .output()
        .unwrap();
    assert!(
        check.status.success(),
        "browser check failed: {}{}",
        String::from_utf8_lossy(&check.stdout),
        String::from_utf8_lossy(&check.stderr)
    );
    // What the browser shows: the rendered DOM, tags stripped.
    let chromium = ["chromium", "chromium-browser"]
        .iter()
        .find(|c| Command::new(c).arg("--version").output().is_ok())
        .expect("chromium");
    let profile = out.join("profile");
    let dom = Command::new(chromium)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--dump-dom"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("file://{}", html.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&dom.stdout).to_string();
    let body = &dom[dom.find("</h1>").expect("a title")..];
    let paragraphs: Vec<String> = body
        .split("<p>")
        .skip(1)
        .take(10)
        .map(|p| {
            let p = &p[..p.find("</p>").unwrap()];
            p.replace("&lt;", "<")
                .replace("&#39;", "'")
                .replace("&quot;", "\"")
        })
        .collect();
    // The summary comes first: at most ten lines before the first table.
    let first_table = body.find("<table").unwrap();
    let before: usize = body[..first_table].matches("<p>").count();
    assert!(before <= 10, "{before} paragraphs before the first table");
    let find = |start: &str| {
        paragraphs
            .iter()
            .find(|p| p.starts_with(start))
            .unwrap_or_else(|| panic!("no summary line starting {start:?} in {paragraphs:#?}"))
            .clone()
    };

    let tables = out.join("tables");
    let table2 = rows(&tables.join("table2_safety_regions.csv"));
    let acc = |features: &str| {
        pct(&table2
            .iter()
            .find(|r| r["features"] == features && r["method"] == "classic" && r["metric"] == "ACC")
            .unwrap()["this run"])
    };
    let collisions = find("Collisions:");
    assert!(
        collisions.contains(&format!("{} %", acc("topological"))),
        "{collisions}"
    );
    assert!(
        collisions.contains(&format!("{} %", acc("behaviour parameters"))),
        "{collisions}"
    );

    let boxes = rows(&tables.join("compliant_box.csv"));
    let compliant = find("Compliant (no collision, no deadlock):");
    let fitted = &boxes[0];
    assert!(compliant.contains(&fitted["rule"]), "{compliant}");
    assert!(
        compliant.contains(&format!(
            "covers {} % of the compliant test runs with error FP/(FP+TP) {} %",
            pct(&fitted["coverage"]),
            pct(&fitted["error (FP/(FP+TP))"])
        )),
        "{compliant}"
    );
    let paper = &boxes[1];
    assert!(
        compliant.contains(&format!(
            "{} % and {} %",
            pct(&paper["coverage"]),
            pct(&paper["error (FP/(FP+TP))"])
        )),
        "{compliant}"
    );
    let ps = boxes
        .iter()
        .find(|r| r["how"].contains("set by PS"))
        .unwrap();
    assert!(
        compliant.contains(&format!("measured {} %", pct(&ps["violation (FP/n)"]))),
        "{compliant}"
    );
    let validity = rows(&tables.join("anchors_validity.csv"));
    let count = |col: &str| -> usize {
        validity
            .iter()
            .map(|r| r[col].parse::<usize>().unwrap())
            .sum()
    };
    let valid = count("valid anchors");
    let anchors = find("Anchors:");
    assert!(
        anchors.starts_with(&format!(
            "Anchors: {valid} of {} border points have a valid anchor",
            valid + count("no valid anchor")
        )),
        "{anchors}"
    );
    assert!(
        anchors.contains(&format!("the {} unions", validity.len())),
        "{anchors}"
    );
    find("Regions:");
    find("Differs from the paper:");
    let png = std::fs::read(&shot).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}
