//! `atan2` of f32 with the bits of the platform's glibc `atan2f`, without the library call for
//! ordinary arguments.
//!
//! Why our own: `atan2f` (two calls per agent and step: the direction to the target and the
//! heading of the desired velocity) was 8 % of a collision run's instructions (docs/simulator.md),
//! and navground's bits must be kept. glibc 2.36 on x86-64 has one build of it (no CPU variants):
//! fdlibm's `e_atan2f.c` and `s_atanf.c`, whose operation order and constants we read from its
//! machine code (`__atan2f_finite` and `atanf` in Debian 12's libm.so.6). For finite non-zero
//! `y`, `x` with `x ≠ 1` and exponents at most 60 apart it returns a function of three things
//! only: the quotient `t = |fl(y / x)|`, the signs of `y` and `x`, and `z = atanf(t)`:
//! `z`, `−z`, `π − (z + π_lo)` or `(z + π_lo) − π`. So [`atan2`] computes exactly that there
//! (and calls the library for everything else: zeros, infinities, NaN, `x = 1`, extreme ratios),
//! [`atanf`] is glibc's `atanf` on every f32, and the tests check both reductions exhaustively:
//! `atanf` against the library on all 2³¹ non-negative f32 (every `t` the quotient can give),
//! and the whole of [`atan2`] against the library's `atan2f` on every `t` in each of the four
//! sign quadrants (`tests/atan2f_exhaustive.rs`). [`variant`] probes the library once per process
//! on inputs where fdlibm's `atanf` is not correctly rounded; a libm that disagrees (another
//! glibc with a correctly rounded `atan2f`, another libm) is then always called instead.

use std::sync::atomic::{AtomicU8, Ordering};

const fn f(bits: u32) -> f32 {
    f32::from_bits(bits)
}

/// fdlibm's `aT[0..=10]` (glibc's table; the odd ones negative).
const AT: [f32; 11] = [
    f(0x3eaa_aaab),
    f(0xbe4c_cccd),
    f(0x3e12_4925),
    f(0xbde3_8e38),
    f(0x3dba_2e6e),
    f(0xbd9d_8795),
    f(0x3d88_6b35),
    f(0xbd6e_f16b),
    f(0x3d4b_da59),
    f(0xbd15_a221),
    f(0x3c85_69d7),
];
/// `atan(0.5)`, `atan(1)`, `atan(1.5)`, `atan(∞)`: high and low parts.
const ATANHI: [f32; 4] = [
    f(0x3eed_6338),
    f(0x3f49_0fda),
    f(0x3f7b_985e),
    f(0x3fc9_0fda),
];
const ATANLO: [f32; 4] = [
    f(0x31ac_3769),
    f(0x3322_2168),
    f(0x3314_0fb4),
    f(0x33a2_2168),
];
/// `π` (f32) and `−π_lo`, the correction glibc adds (`z − pi_lo` with `pi_lo < 0`).
const PI: f32 = f(0x4049_0fdb);
const MINUS_PI_LO: f32 = f(0x33bb_bd2e);

/// glibc's `atanf` (fdlibm's `s_atanf.c` in glibc 2.36's operation order), on every f32.
///
/// ```
/// use navsim::core::atan2f::atanf;
/// for x in [0.0f32, 0.3, 0.5, 1.0, 2.0, -7.5, 1e30, f32::INFINITY] {
///     assert_eq!(atanf(x).to_bits(), x.atan().to_bits());
/// }
/// ```
pub fn atanf(x: f32) -> f32 {
    let hx = x.to_bits() as i32;
    let ix = hx & 0x7fff_ffff;
    if ix >= 0x4c00_0000 {
        // |x| ≥ 2^25, NaN
        if ix > 0x7f80_0000 {
            return x + x;
        }
        return if hx > 0 {
            ATANLO[3] + ATANHI[3]
        } else {
            -ATANHI[3] - ATANLO[3]
        };
    }
    let (id, x) = if ix < 0x3ee0_0000 {
        // |x| < 0.4375; below 2^-29 atan(x) rounds to x
        if ix < 0x3100_0000 {
            return x;
        }
        (None, x)
    } else {
        let a = x.abs();
        if ix < 0x3f98_0000 {
            if ix < 0x3f30_0000 {
                (Some(0), (a + a - 1.0) / (a + 2.0))
            } else {
                (Some(1), (a - 1.0) / (a + 1.0))
            }
        } else if ix < 0x401c_0000 {
            (Some(2), (a - 1.5) / (a * 1.5 + 1.0))
        } else {
            (Some(3), -1.0 / a)
        }
    };
    let z = x * x;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    let xs = x * (s1 + s2);
    match id {
        None => x - xs,
        Some(i) => {
            let z = ATANHI[i] - ((xs - ATANLO[i]) - x);
            if hx < 0 { -z } else { z }
        }
    }
}

/// Whether `(y, x)` takes glibc's ordinary path (finite, non-zero, `x ≠ 1`, exponents at most
/// 60 apart), where `atan2f(y, x)` depends only on `|y / x|` and the signs.
#[inline]
pub fn ordinary(y: f32, x: f32) -> bool {
    let (hx, hy) = (x.to_bits() as i32, y.to_bits() as i32);
    let (ix, iy) = (hx & 0x7fff_ffff, hy & 0x7fff_ffff);
    let d = iy - ix;
    ix != 0
        && iy != 0
        && ix < 0x7f80_0000
        && iy < 0x7f80_0000
        && hx != 0x3f80_0000
        && d <= 0x1e7f_ffff
        && (d >> 23) >= -60
}

/// `atan2(y, x)` (rad, in `[−π, π]`) with the library's bits: ours on the ordinary path when
/// [`variant`] says glibc's algorithm is the library's, else the library.
///
/// ```
/// use navsim::core::atan2f::atan2;
/// for (y, x) in [(1.0f32, 2.0f32), (-3.0, 0.5), (0.25, -4.0), (-1.0, -1.0), (0.0, -1.0)] {
///     assert_eq!(atan2(y, x).to_bits(), y.atan2(x).to_bits());
/// }
/// ```
#[inline]
pub fn atan2(y: f32, x: f32) -> f32 {
    if !(ordinary(y, x) && variant() == Variant::Fdlibm) {
        return library(y, x);
    }
    ordinary_path(y, x)
}

/// glibc's ordinary path: `z = atanf(|y / x|)`, then by the signs of `y` and `x` (its `m`).
#[inline]
fn ordinary_path(y: f32, x: f32) -> f32 {
    let z = atanf((y / x).abs());
    let (hx, hy) = (x.to_bits() as i32, y.to_bits() as i32);
    match ((hy >> 31) & 1) | ((hx >> 30) & 2) {
        0 => z,
        1 => -z,
        2 => PI - (z + MINUS_PI_LO),
        _ => (z + MINUS_PI_LO) - PI,
    }
}

/// The platform library's `atan2f` (what navground calls).
///
/// ```
/// assert_eq!(navsim::core::atan2f::library(1.0, 1.0), 1.0f32.atan2(1.0));
/// ```
#[inline(never)]
pub fn library(y: f32, x: f32) -> f32 {
    y.atan2(x)
}

/// Which computation [`atan2`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// glibc's fdlibm algorithm, ours.
    Fdlibm,
    /// The library call (the platform's libm is not fdlibm's algorithm).
    Libm,
}

/// Quotients where fdlibm's `atanf` is not correctly rounded, one per reduction interval
/// (found by a scan; `tests/atan2f_exhaustive.rs` checks each), so that a correctly rounded
/// library fails the probe, then ordinary values.
pub const PROBES: [u32; 9] = [
    0x3a27_ba3b, // no reduction (|t| < 0.4375)
    0x3efa_aac1, // id 0 (7/16 ≤ t < 11/16)
    0x3f52_aaac, // id 1 (11/16 ≤ t < 19/16)
    0x3fc4_0019, // id 2 (19/16 ≤ t < 2.4375)
    0x4412_aee9, // id 3 (t ≥ 2.4375)
    0x3e80_0000, // 0.25
    0x3f80_0000, // 1
    0x4000_0000, // 2
    0x4120_0000, // 10
];

static CHOSEN: AtomicU8 = AtomicU8::new(UNKNOWN);
const UNKNOWN: u8 = 0;
const FDLIBM: u8 = 1;
const LIBM: u8 = 2;

/// The computation of this process's [`atan2`]: Fdlibm when the library's `atanf` and `atan2f`
/// agree with ours on [`PROBES`] (each quotient in the four sign quadrants), else Libm. Decided
/// once.
///
/// ```
/// use navsim::core::atan2f::{Variant, variant};
/// let _: Variant = variant(); // results equal the library's either way
/// ```
#[inline]
pub fn variant() -> Variant {
    match CHOSEN.load(Ordering::Relaxed) {
        FDLIBM => Variant::Fdlibm,
        LIBM => Variant::Libm,
        _ => {
            let v = probe();
            CHOSEN.store(
                if v == Variant::Fdlibm { FDLIBM } else { LIBM },
                Ordering::Relaxed,
            );
            v
        }
    }
}

/// Makes every later [`atan2`] of this process call the library (`true`) or probe again
/// (`false`): for tests.
///
/// ```
/// use navsim::core::atan2f::{Variant, force_library, variant};
/// force_library(true);
/// assert_eq!(variant(), Variant::Libm);
/// force_library(false);
/// ```
pub fn force_library(on: bool) {
    CHOSEN.store(if on { LIBM } else { UNKNOWN }, Ordering::Relaxed);
}

#[cold]
fn probe() -> Variant {
    let agrees = PROBES.iter().all(|&b| {
        let t = f32::from_bits(b);
        atanf(t).to_bits() == t.atan().to_bits()
            && [(t, 2.0f32), (-t, 2.0), (t, -2.0), (-t, -2.0)]
                .iter()
                .all(|&(y, x)| ordinary_path(2.0 * y, x).to_bits() == library(2.0 * y, x).to_bits())
    });
    if agrees {
        Variant::Fdlibm
    } else {
        Variant::Libm
    }
}
