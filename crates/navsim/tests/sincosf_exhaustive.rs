//! `core::sincosf::sin_cos` against the platform library's `sin`/`cos` (glibc's `sincosf`, which
//! navground calls) on every f32 of the domain where it avoids the call, |y| < 120 (both signs,
//! 2,246,049,792 values), bit for bit; outside it, it is the library call itself. glibc picks its
//! FMA or SSE2 build by CPU: the first test runs under whichever this process got, the second
//! reruns it in a child process with the SSE2 build forced (`GLIBC_TUNABLES`), so both builds are
//! matched on every value. Each takes about 25 s on 2 cores at the test profile's opt-level 2
//! (measured on the 2-vCPU AMD EPYC VM of docs/simulator.md).

mod common;

use navsim::core::sincosf::{DIFFERING, Variant, compute, library, sin_cos, variant};

/// The SSE2 build of glibc's libm, forced on an FMA machine (glibc 2.33+ feature names).
const FORCE_SSE2: &str = "glibc.cpu.hwcaps=-AVX2,-FMA";

/// The tests that read or force the process's variant run one at a time.
static VARIANT: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn bits(p: (f32, f32)) -> (u32, u32) {
    (p.0.to_bits(), p.1.to_bits())
}

#[test]
fn sin_cos_equals_the_library_on_its_whole_domain() {
    let _one = VARIANT.lock().unwrap_or_else(|e| e.into_inner());
    let v = variant();
    if let Ok(want) = std::env::var("TOPOSAFE_EXPECT_SINCOSF") {
        assert_eq!(format!("{v:?}"), want, "the probe picked another build");
    }
    // glibc on x86-64 is one of our two builds; anything else would mean the library fallback.
    #[cfg(all(target_arch = "x86_64", target_env = "gnu"))]
    assert_ne!(v, Variant::Libm, "glibc's sincosf matched neither build");
    let hi = 0x42f0_0000u32; // 120.0: the first value outside
    let threads = 2u32;
    let checked: u64 = std::thread::scope(|s| {
        let parts: Vec<_> = (0..threads)
            .map(|t| {
                s.spawn(move || {
                    let mut n = 0u64;
                    let mut b = t;
                    while b < hi {
                        for y in [f32::from_bits(b), -f32::from_bits(b)] {
                            let (got, want) = (bits(sin_cos(y)), bits(library(y)));
                            assert_eq!(got, want, "y = {y:e} ({:#x}), {v:?}", y.to_bits());
                            n += 1;
                        }
                        b += threads;
                    }
                    n
                })
            })
            .collect();
        parts.into_iter().map(|p| p.join().unwrap()).sum()
    });
    assert_eq!(checked, 2 * u64::from(hi));
    // Outside the domain (and for NaN, infinities): the library.
    for y in [120.0f32, -120.0, 1000.5, 1e30, f32::INFINITY, f32::NAN] {
        assert_eq!(compute(v, y), None);
        assert_eq!(bits(sin_cos(y)), bits(library(y)), "{y}");
    }
}

/// The inputs where the two builds differ are exactly the listed ones (on a CPU with FMA):
/// checked on the whole domain, so the probe's list is complete.
#[test]
fn the_builds_differ_exactly_on_the_probe_list() {
    if compute(Variant::Fma, 1.0).is_none() {
        eprintln!("no FMA on this CPU: glibc and toposafe use the SSE2 build only");
        return;
    }
    let mut found = Vec::new();
    for b in 0..0x42f0_0000u32 {
        let y = f32::from_bits(b);
        if compute(Variant::Fma, y) != compute(Variant::Plain, y) {
            found.push(b);
        }
        let m = -y;
        assert_eq!(
            compute(Variant::Fma, m) != compute(Variant::Plain, m),
            compute(Variant::Fma, y) != compute(Variant::Plain, y),
            "{m:e}"
        );
    }
    assert_eq!(found, DIFFERING);
}

/// Every pose of whole runs (seeds 0–2 of the collision config, 600 steps, both semantics) with
/// the search's inlined `sincosf` of this process's build and with the library call forced,
/// bit for bit: the check that the search compiled for each build (AVX+FMA for glibc's FMA
/// build, AVX for its SSE2 build in the child below) equals the library there.
#[test]
fn simulation_equals_the_library_path() {
    use navsim::core::sincosf::force_library;
    let _one = VARIANT.lock().unwrap_or_else(|e| e.into_inner());
    let mut cfg = navsim::ExperimentConfig::paper_collision();
    cfg.steps = 600;
    let poses = |library: bool| {
        force_library(library);
        let all = common::poses(std::slice::from_ref(&cfg), 0..3);
        force_library(false);
        all
    };
    let ours = poses(false);
    assert_eq!(ours.len(), 2 * 3 * 600 * 20 * 3);
    assert!(ours == poses(true), "{:?}: the runs differ", variant());
}

/// The whole-domain test and the runs again with glibc's SSE2 build forced: the probe must pick
/// the Plain build and match the library everywhere.
#[test]
fn the_sse2_build_too() {
    if std::env::var_os("TOPOSAFE_EXPECT_SINCOSF").is_some() {
        return; // the child itself
    }
    if !cfg!(all(target_arch = "x86_64", target_env = "gnu")) {
        eprintln!("not glibc on x86-64: no second build to force");
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let out = std::process::Command::new(exe)
        .args([
            "--exact",
            "sin_cos_equals_the_library_on_its_whole_domain",
            "simulation_equals_the_library_path",
            "--nocapture",
        ])
        .env("GLIBC_TUNABLES", FORCE_SSE2)
        .env("TOPOSAFE_EXPECT_SINCOSF", "Plain")
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && text.contains("2 passed"),
        "child with {FORCE_SSE2}: {text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
