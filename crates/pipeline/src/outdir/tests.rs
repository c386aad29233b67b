//! Unit tests of the output-folder rules (locks, staging, replacement).
use super::*;

#[test]
fn a_staging_folder_without_a_manifest_is_cleared_one_with_work_kept() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let staging = staging_path(&out);
    fs::create_dir_all(staging.join("sub")).unwrap();
    fs::write(staging.join("sub/junk"), "x").unwrap();
    let s = Staging::open(&out, "a").unwrap();
    assert!(!s.resumed && !staging.join("sub").exists());
    drop(s);
    // Only its manifest: nothing to resume, taken over by another request.
    let s = Staging::open(&out, "b").unwrap();
    fs::write(s.dir().join("work"), "1").unwrap();
    drop(s);
    assert!(Staging::open(&out, "a").is_err());
    assert_eq!(fs::read_to_string(staging.join("work")).unwrap(), "1");
}

#[test]
fn a_held_lock_keeps_its_staging_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    let s = Staging::open(&out, "a").unwrap();
    fs::write(s.dir().join("work"), "1").unwrap();
    let e = Staging::open(&out, "b").unwrap_err().to_string();
    assert!(e.contains("in use by pid"), "{e}");
    assert!(s.dir().join("work").is_file());
    s.publish().unwrap();
    assert!(out.join("work").is_file() && !lock_path(&out).exists());
}

#[test]
fn an_interrupted_publish_is_undone() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    // Killed between the two renames: the old result is aside, the new one not in place.
    fs::create_dir_all(old_path(&out)).unwrap();
    fs::write(old_path(&out).join("runs.csv"), "old").unwrap();
    drop(Lock::acquire(&out).unwrap());
    assert_eq!(fs::read_to_string(out.join("runs.csv")).unwrap(), "old");
    // Killed after them: the old one is removed.
    fs::create_dir_all(old_path(&out)).unwrap();
    drop(Lock::acquire(&out).unwrap());
    assert!(!old_path(&out).exists() && out.join("runs.csv").is_file());
}

#[test]
fn a_stale_lock_is_taken_over() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    fs::write(lock_path(&out), "4194999").unwrap();
    let lock = Lock::acquire(&out).unwrap();
    let pid = fs::read_to_string(lock_path(&out)).unwrap();
    assert_eq!(pid, std::process::id().to_string());
    drop(lock);
}
