//! The report built from synthetic data: every file is produced, the HTML is self-contained,
//! and the tables/figures survive into CSV, Markdown and HTML.

mod common;

use base64::Engine;

#[test]
fn files_are_complete_and_html_is_last() {
    let report = common::build_report();
    let files = report.files().unwrap();
    let names: Vec<String> = files.iter().map(|f| f.path.display().to_string()).collect();
    for want in [
        "tables/table1.csv",
        "tables/counts.csv",
        "figures/pairplot_safe.png",
        "figures/pairplot_safe.svg",
        "figures/entropy_series.png",
        "figures/cloud_barcode.svg",
        "figures/regions_safe.png",
        "figures/rates.png",
        "provenance.json",
        "report.md",
    ] {
        assert!(
            names.contains(&want.to_string()),
            "missing {want}: {names:?}"
        );
    }
    assert_eq!(names.last().unwrap(), "report.html");
    // PNG signature (PNG spec §5.2) and an SVG root element.
    for f in &files {
        let p = f.path.display().to_string();
        if p.ends_with(".png") {
            assert_eq!(&f.bytes[..8], b"\x89PNG\r\n\x1a\n", "{p}");
        }
        if p.ends_with(".svg") {
            assert!(String::from_utf8_lossy(&f.bytes).contains("<svg"), "{p}");
        }
    }
    let dir = testkit::temp_dir("report-synthetic");
    common::write_report(&report, &dir);
    eprintln!("synthetic report written to {}", dir.display());
}

#[test]
fn html_is_self_contained() {
    let html = common::build_report().to_html().unwrap();
    assert!(!html.contains("<script"), "no scripts");
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "no external URL"
    );
    assert!(
        !html.contains("@font-face") && !html.contains("<link"),
        "no external fonts or sheets"
    );
    let imgs: Vec<&str> = html.split("<img src=\"").skip(1).collect();
    assert_eq!(imgs.len(), 5, "one <img> per figure");
    for img in imgs {
        let data = img
            .strip_prefix("data:image/png;base64,")
            .expect("figures are data URIs");
        let b64 = &data[..data.find('"').unwrap()];
        let png = base64::engine::general_purpose::STANDARD
            .decode(b64)
            .unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    }
    // Table text is escaped, "not run" is shown, never a number in its place.
    assert!(html.contains("Counts &lt;b&gt;escaped&lt;/b&gt;"));
    assert!(html.contains("not run [1]") && html.contains("[1] not run: rules crate missing"));
    assert!(html.contains("<b>Anchors</b>: not run: the rules crate has no Anchors API yet"));
}

#[test]
fn markdown_and_csv_carry_the_comparison() {
    let report = common::build_report();
    let md = report.to_markdown().unwrap();
    // Row written by hand from the inputs: paper 84.6, ours 84.1, difference -0.5.
    assert!(
        md.contains("| topological | ACC | 84.6 | 84.1 | -0.5 |"),
        "{md}"
    );
    assert!(md.contains("| PS \\| x | 449 | 0.7434 |"));
    assert!(md.contains("![Persistent entropy per step (synthetic)](figures/entropy_series.png)"));
    let t = report.tables().next().unwrap();
    let csv = String::from_utf8(t.to_csv().unwrap()).unwrap();
    // The missing value is an empty cell (the column stays numeric), its reason in `status`.
    assert!(csv.starts_with("features,metric,paper,this run,difference,status\n"));
    assert!(csv.contains("topological,F1,84.6,,,not run: this run: rules crate missing\n"));
    assert!(csv.contains(",ok\n"));
}

#[test]
fn duplicate_ids_are_refused() {
    let mut report = common::build_report();
    let t = report.tables().next().unwrap().clone();
    report.sections[0].table(t);
    assert!(matches!(
        report.files(),
        Err(report::Error::DuplicateId { .. })
    ));
}

#[test]
fn bad_plot_input_is_an_error_not_a_panic() {
    let good = [true, false];
    let short = [1.0];
    let r = report::plots::pair_plot(
        "x",
        "x",
        "x",
        &report::plots::PairPlot {
            features: vec![("a", &short)],
            good: &good,
            good_label: "g",
            bad_label: "b",
            max_points_per_class: 10,
        },
    );
    assert!(matches!(r, Err(report::Error::Data { .. })));
}
