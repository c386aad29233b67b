//! Helpers shared by the toposafe CLI test binaries (each one uses `mod common;`).
#![allow(dead_code)]

use std::path::Path;

/// How many chunks of the run directory `dir` carry their checksum (`chunks/*.sha256`).
pub fn stored_chunks(dir: &Path) -> usize {
    std::fs::read_dir(dir.join("chunks"))
        .map(|d| {
            d.filter(|e| {
                e.as_ref()
                    .unwrap()
                    .path()
                    .extension()
                    .is_some_and(|x| x == "sha256")
            })
            .count()
        })
        .unwrap_or(0)
}
