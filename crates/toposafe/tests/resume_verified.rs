//! Resume verifies what it reuses (reliability issue): each chunk of a run directory carries a
//! checksum written after its data; an edited or truncated chunk is dropped and its runs are
//! simulated again (with a message), so the finished runs.csv equals an uninterrupted run's; and
//! resuming with other output options is refused, naming them. Expected values: the same binary's
//! uninterrupted run (the property is "an interruption or a damaged chunk changes nothing").

mod common;
use common::{stored_chunks, wait_for};
use std::path::Path;
use std::process::{Command, Stdio};

const ARGS: [&str; 9] = [
    "simulate",
    "--preset",
    "collision",
    "--runs",
    "640",
    "--steps",
    "200",
    "--threads",
    "1",
];

fn run(out: &Path, extra: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(ARGS)
        .args(extra)
        .args(["--quiet", "--out"])
        .arg(out)
        .output()
        .unwrap()
}

fn chunks(out: &Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(out.join("chunks"))
        .map(|d| d.map(|e| e.unwrap().path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|e| e == "csv"));
    v.sort();
    v
}

#[test]
fn damaged_chunks_are_redone_and_other_options_refused() {
    let dir = testkit::temp_dir("resume-verified");
    let whole = dir.join("whole");
    assert!(run(&whole, &[]).status.success());

    let out = dir.join("part");
    let mut child = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(ARGS)
        .args(["--quiet", "--out"])
        .arg(&out)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_for(&mut child, "two chunks were seen", || {
        stored_chunks(&out) >= 2
    });
    child.kill().unwrap();
    child.wait().unwrap();
    let c = chunks(&out);
    assert!(c.len() >= 2, "{c:?}");

    // Other output options than the interrupted run's: refused, naming them.
    let o = run(&out, &["--record-positions", "csv"]);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("output options") && e.contains("positions"),
        "{e}"
    );

    // Edit one collision count in the first chunk and truncate the second.
    let text = std::fs::read_to_string(&c[0]).unwrap();
    let mut fields: Vec<String> = text
        .lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect();
    fields[5] = (fields[5].parse::<u64>().unwrap() + 7).to_string();
    let edited = text.replacen(text.lines().next().unwrap(), &fields.join(","), 1);
    std::fs::write(&c[0], edited).unwrap();
    let bytes = std::fs::read(&c[1]).unwrap();
    std::fs::write(&c[1], &bytes[..bytes.len() / 2]).unwrap();

    let o = run(&out, &[]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    assert!(e.matches("checksum does not match").count() >= 2, "{e}");
    assert_eq!(
        std::fs::read(whole.join("runs.csv")).unwrap(),
        std::fs::read(out.join("runs.csv")).unwrap(),
        "the damaged chunks' runs were simulated again"
    );
}
