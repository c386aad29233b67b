//! Runs tables / paper datasets: any bytes load or fail with an error, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = safety::Dataset::from_reader("fuzz-input.csv", data);
});
