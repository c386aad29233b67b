//! Shared by `reproduce_rebuild.rs` and `reproduce_published.rs`: the report rebuilt from a
//! reproduction's saved results equals the files it wrote.

use std::path::Path;

/// Every file under `dir`, relative, sorted.
fn files(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).unwrap().display().to_string());
            }
        }
    }
    out.sort();
    out
}

/// Asserts that the rebuilt report equals the folder's files, and that it covers all of them.
pub fn assert_rebuilds(out: &Path) {
    let rebuilt = report::reproduction::rebuild(out).expect("rebuild from the saved results");
    let mut names: Vec<String> = rebuilt
        .files
        .iter()
        .map(|f| f.path.display().to_string())
        .collect();
    for f in &rebuilt.files {
        let on_disk = std::fs::read(out.join(&f.path)).unwrap();
        assert!(
            on_disk == f.bytes,
            "{} differs when rebuilt",
            f.path.display()
        );
    }
    names.sort();
    let written: Vec<String> = files(out)
        .into_iter()
        // data/ holds the inputs, request.json the rerun record (tests/rerun_rule.rs): neither
        // is report content.
        .filter(|f| !f.starts_with("data/") && f != pipeline::outdir::REQUEST_FILE)
        .collect();
    assert_eq!(names, written, "the rebuilt report has every file");
}
