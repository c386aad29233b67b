//! Command-line errors name what is wrong (reliability issue): a missing required argument is
//! named in the one `error:` line, not only "the following required arguments were not provided".

use std::process::Command;

#[test]
fn missing_required_arguments_are_named() {
    let o = Command::new(env!("CARGO_BIN_EXE_toposafe"))
        .args(["regions", "--out", "x"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(e.trim().lines().count(), 1, "one line: {e}");
    assert!(e.contains("--dataset") && e.contains("--label"), "{e}");
    assert!(e.contains("(see --help)"), "{e}");
}
