//! Runs tables / paper datasets: any bytes load or fail with an error, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::env::temp_dir().join(format!("toposafe-fuzz-dataset-{}.csv", std::process::id()));
    std::fs::write(&path, data).expect("write temp input");
    let _ = safety::Dataset::load(&path);
});
