//! The navground-YAML experiment loader must return Ok or a typed error for any input, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = navsim::config::parse(text);
    }
});
