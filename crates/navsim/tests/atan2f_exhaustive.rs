//! `core::atan2f` against the platform library (glibc's `atanf` and `atan2f`, which navground
//! calls), bit for bit. `atanf`: every non-negative f32 (2³¹ values, every quotient `|y / x|`
//! that `atan2` can form). `atan2`: every quotient `t` of its ordinary path
//! (2⁻⁶⁰ ≤ t ≤ 2⁶⁰, 1.0 G values) in each of the four sign quadrants, as `(±2t, ±2)` (the
//! library's result depends on `(y, x)` only through `t` and the signs there: `core::atan2f`'s
//! docs). Whole runs equal the library-forced runs. The file takes ~55 s on 2 cores in the test profile (~48 s in release), measured on the
//! 2-vCPU AMD EPYC VM of docs/simulator.md: CI runs it whole.

mod common;

use navsim::core::atan2f::{PROBES, Variant, atan2, atanf, library, ordinary, variant};

const THREADS: u32 = 2;

/// The tests that read or force the process's variant run one at a time.
static VARIANT: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Runs `f` on every value of `lo..hi`, split over [`THREADS`]; the count of values.
fn scan(lo: u32, hi: u32, f: impl Fn(u32) + Sync) -> u64 {
    std::thread::scope(|s| {
        let parts: Vec<_> = (0..THREADS)
            .map(|t| {
                let f = &f;
                s.spawn(move || {
                    let mut n = 0u64;
                    let mut b = lo + t;
                    while b < hi {
                        f(b);
                        n += 1;
                        b = match b.checked_add(THREADS) {
                            Some(v) => v,
                            None => break,
                        };
                    }
                    n
                })
            })
            .collect();
        parts.into_iter().map(|p| p.join().unwrap()).sum()
    })
}

#[test]
fn atanf_equals_the_library_on_every_non_negative_f32() {
    let n = scan(0, 0x8000_0000, |b| {
        let x = f32::from_bits(b);
        let (got, want) = (atanf(x).to_bits(), x.atan().to_bits());
        assert_eq!(got, want, "atanf({x:e}) ({b:#x})");
    });
    assert_eq!(n, 1 << 31);
    // and negative ones where the sign decides the branch
    for x in [
        -0.0f32,
        -1e-30,
        -0.3,
        -0.5,
        -1.0,
        -2.0,
        -10.0,
        -1e30,
        f32::NEG_INFINITY,
    ] {
        assert_eq!(atanf(x).to_bits(), x.atan().to_bits(), "{x}");
    }
}

/// The probe's quotients are where fdlibm's `atanf` is not correctly rounded (so a correctly
/// rounded library fails the probe), and this process's library passes it.
#[test]
fn the_probe_separates_fdlibm_from_a_correctly_rounded_library() {
    let _one = VARIANT.lock().unwrap_or_else(|e| e.into_inner());
    let not_cr: Vec<u32> = PROBES
        .iter()
        .copied()
        .filter(|&b| {
            let t = f32::from_bits(b);
            atanf(t) != (t as f64).atan() as f32
        })
        .collect();
    assert_eq!(
        not_cr,
        PROBES[..5],
        "the first five are not correctly rounded"
    );
    #[cfg(all(target_arch = "x86_64", target_env = "gnu"))]
    assert_eq!(
        variant(),
        Variant::Fdlibm,
        "glibc's atan2f is not fdlibm's here"
    );
}

fn quadrants() {
    // t = 2^-60 .. 2^60: every quotient of the ordinary path with y = 2t, x = 2
    let (lo, hi) = (0x21800000u32, 0x5d800001u32);
    let n = scan(lo, hi, |b| {
        let t = f32::from_bits(b);
        for (y, x) in [
            (2.0 * t, 2.0f32),
            (-2.0 * t, 2.0),
            (2.0 * t, -2.0),
            (-2.0 * t, -2.0),
        ] {
            assert!(ordinary(y, x), "{y:e} {x}");
            let (got, want) = (atan2(y, x).to_bits(), library(y, x).to_bits());
            assert_eq!(got, want, "atan2({y:e}, {x}) (t = {b:#x})");
        }
    });
    assert_eq!(n, u64::from(hi - lo));
}

#[test]
fn atan2_equals_the_library_on_every_quotient_in_every_quadrant() {
    quadrants();
    // outside the ordinary path: the library itself
    for (y, x) in [
        (0.0f32, -1.0f32),
        (-0.0, -1.0),
        (1.0, 0.0),
        (1e38, 1e-38),
        (1e-38, -1e38),
    ] {
        assert!(!ordinary(y, x));
        assert_eq!(atan2(y, x).to_bits(), library(y, x).to_bits(), "{y} {x}");
    }
    for (y, x) in [(f32::NAN, 1.0), (1.0, f32::INFINITY), (2.0, 1.0)] {
        assert_eq!(atan2(y, x).to_bits(), library(y, x).to_bits(), "{y} {x}");
    }
}

/// Every pose of whole runs (seeds 0–2 of both paper configs, 600 steps, both semantics) with
/// toposafe's `atan2f` and with the library forced (`force_library`), bit for bit: the dispatch's
/// two paths in the simulation itself.
#[test]
fn simulation_equals_the_library_path() {
    use navsim::core::atan2f::force_library;
    let _one = VARIANT.lock().unwrap_or_else(|e| e.into_inner());
    let configs = [
        navsim::ExperimentConfig::paper_collision(),
        navsim::ExperimentConfig::paper_deadlock(),
    ]
    .map(|mut c| {
        c.steps = 600;
        c
    });
    let poses = |library: bool| {
        force_library(library);
        // ours must be in use on glibc (x86-64), else both sides would be the library
        if library {
            assert_eq!(variant(), Variant::Libm);
        } else if cfg!(all(target_arch = "x86_64", target_env = "gnu")) {
            assert_eq!(variant(), Variant::Fdlibm);
        }
        let all = common::poses(&configs, 0..3);
        force_library(false);
        all
    };
    let ours = poses(false);
    assert!(ours.len() > 3 * 600 * 20 * 3);
    assert!(ours == poses(true), "the runs differ");
}
