//! The synthetic report opened in real headless Chromium (Debian package `chromium`, installed by
//! CI): it loads offline with no script/resource/console error and every figure is decoded and
//! shown. A deliberately broken page must fail the same check, so the check can fail.

mod common;

use std::path::Path;
use std::process::Command;

fn check(html: &Path, shot: &Path, min_images: usize) -> std::process::Output {
    Command::new("bash")
        .arg(testkit::workspace_root().join("scripts/check_report_browser.sh"))
        .arg(html)
        .arg(shot)
        .arg(min_images.to_string())
        .output()
        .expect("run scripts/check_report_browser.sh")
}

#[test]
fn synthetic_report_loads_cleanly_in_chromium() {
    let dir = testkit::temp_dir("report-browser");
    let report = common::build_report();
    common::write_report(&report, &dir);
    let shot = dir.join("screenshot.png");
    let out = check(&dir.join("report.html"), &shot, report.figures().count());
    assert!(
        out.status.success(),
        "browser check failed (exit {:?}):\n{}\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let seen = String::from_utf8_lossy(&out.stdout);
    assert!(seen.contains("\"errors\": []"), "{seen}");
    let png = std::fs::read(&shot).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "screenshot is a PNG");
    eprintln!("screenshot: {}", shot.display());
}

#[test]
fn broken_page_fails_the_check() {
    let dir = testkit::temp_dir("report-browser-broken");
    let html = dir.join("broken.html");
    // An undecodable data-URI image and an external script (network is blocked in the check).
    std::fs::write(
        &html,
        "<!DOCTYPE html><html><head><title>x</title></head><body>\
         <img src=\"data:image/png;base64,AAAA\">\
         <script src=\"http://example.invalid/x.js\"></script></body></html>",
    )
    .unwrap();
    let out = check(&html, &dir.join("shot.png"), 1);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("failed to load"), "{err}");
}
