//! Positions files (CSV `step,agent,x,y` or the compact binary): any bytes load or fail, never panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = navsim::positions::read_compact(&mut &data[..]);
    let path = std::env::temp_dir().join(format!("toposafe-fuzz-positions-{}.csv", std::process::id()));
    std::fs::write(&path, data).expect("write temp input");
    let _ = pipeline::features::load_positions(&path);
});
