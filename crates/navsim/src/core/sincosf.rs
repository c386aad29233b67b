//! `sin` and `cos` of an f32 with the bits of the platform's glibc `sincosf`, without the library
//! call on the angles the simulation forms (|y| < 120 rad).
//!
//! Why our own: the library call was ~10 % of a collision run's instructions (docs/simulator.md),
//! and navground's bits must be kept. glibc (2.28 and later, here 2.36) computes `sincosf` in
//! double precision: `n = ((int32) (y · 2^24 · 2/π) + 2^23) >> 24`, `r = y − n · π/2`, then two
//! polynomials in `r²` whose coefficients depend on `n & 2`, the result rounded to f32 (its
//! `s_sincosf.c`). It ships two builds of that code and picks one at load time by CPU: one with
//! fused multiply-adds (`__sincosf_fma`, on CPUs with FMA and AVX2) and one without
//! (`__sincosf_sse2`); they differ in the last bit on some inputs. [`Variant`] names them;
//! [`variant`] finds, once per process, the one this process's libm gives by comparing it on
//! inputs where the two differ, and falls back to the library where neither matches (another
//! libm). The operation order below was read from both builds' machine code (glibc 2.36,
//! Debian 12) and the coefficients from its table `__sincosf_table`.
//!
//! Exactness is tested on every f32 of the domain against the library
//! (`tests/sincosf_exhaustive.rs`, both glibc builds forced through `GLIBC_TUNABLES`).

use std::sync::atomic::{AtomicU8, Ordering};

/// Which computation [`sin_cos`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// glibc's FMA build: every `a · b + c` of the algorithm rounded once.
    Fma,
    /// glibc's SSE2 build: products and sums rounded separately.
    Plain,
    /// The library call itself (the platform's libm is neither).
    Libm,
}

/// `sign[n & 3]`, `2^24 · 2/π` and `π/2` of glibc's table.
const SIGN: [f64; 4] = [1.0, -1.0, -1.0, 1.0];
const HPI_INV: f64 = f64::from_bits(0x4164_5f30_6dc9_c883);
const HPI: f64 = f64::from_bits(0x3ff9_21fb_5444_2d18);

/// glibc's polynomial coefficients `c0, c1, s1, c2, s2, c3, s3, c4` (its order: the pairs
/// `(s_k, c_k+1)` are adjacent for the two-lane evaluation); the second table, for `n & 2`, has
/// the cosine's coefficients negated.
const TABLES: [[f64; 8]; 2] = [
    [
        f64::from_bits(0x3ff0_0000_0000_0000),
        f64::from_bits(0xbfdf_ffff_fd0c_621c),
        f64::from_bits(0xbfc5_5554_5995_a603),
        f64::from_bits(0x3fa5_5553_e106_8f19),
        f64::from_bits(0x3f81_1076_0523_0bc4),
        f64::from_bits(0xbf56_c087_e89a_359d),
        f64::from_bits(0xbf29_94eb_3774_cf24),
        f64::from_bits(0x3ef9_9343_027b_f8c3),
    ],
    [
        f64::from_bits(0xbff0_0000_0000_0000),
        f64::from_bits(0x3fdf_ffff_fd0c_621c),
        f64::from_bits(0xbfc5_5554_5995_a603),
        f64::from_bits(0xbfa5_5553_e106_8f19),
        f64::from_bits(0x3f81_1076_0523_0bc4),
        f64::from_bits(0x3f56_c087_e89a_359d),
        f64::from_bits(0xbf29_94eb_3774_cf24),
        f64::from_bits(0xbef9_9343_027b_f8c3),
    ],
];

/// `a · b + c`: rounded once (`FMA`) or twice.
#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA { a.mul_add(b, c) } else { a * b + c }
}

/// glibc's argument reduction for `|y| < 120`.
enum Reduced {
    /// `|y| < 2^-12`: glibc returns `(y, 1)` without a polynomial.
    Tiny,
    /// `r = y − n·π/2` in double precision (`|y| < 0.75`: `(y, 0)`).
    Arg(f64, i32),
    /// Outside the domain (NaN and infinities included): the library's job.
    Outside,
}

#[inline(always)]
fn reduce<const FMA: bool>(y: f32) -> Reduced {
    // exponent and top 3 mantissa bits: 0x397 = below 2^-12, 0x3f3 = below 0.75, 0x42e = below 120
    let top = (y.to_bits() >> 20) & 0x7ff;
    let x = f64::from(y);
    if top <= 0x3f3 {
        return if top <= 0x397 {
            Reduced::Tiny
        } else {
            Reduced::Arg(x, 0)
        };
    }
    if top > 0x42e {
        return Reduced::Outside;
    }
    let q = x * HPI_INV;
    // SAFETY: |q| < 120 · 2^24 · 2/π < 2^31: finite and in i32's range.
    let n = unsafe { q.to_int_unchecked::<i32>() }.wrapping_add(0x80_0000) >> 24;
    let nd = f64::from(n);
    let r = if FMA {
        (-nd).mul_add(HPI, x)
    } else {
        x - nd * HPI
    };
    Reduced::Arg(r, n)
}

/// glibc's algorithm on `|y| < 120` (`None` elsewhere): `(sin y, cos y)`, one lane at a time
/// (the reference the two-lane x86-64 form computes lane for lane).
#[inline(always)]
#[cfg_attr(target_arch = "x86_64", allow(dead_code))]
fn glibc_sincosf<const FMA: bool>(y: f32) -> Option<(f32, f32)> {
    let (r, n) = match reduce::<FMA>(y) {
        Reduced::Tiny => return Some((y, 1.0)),
        Reduced::Outside => return None,
        Reduced::Arg(r, n) => (r, n),
    };
    let [c0, c1, s1, c2, s2, c3, s3, c4] = TABLES[usize::from(n & 2 != 0)];
    let xs = r * SIGN[(n & 3) as usize];
    let x2 = r * r;
    let (x3, x4) = (x2 * xs, x2 * x2);
    let (x5, x6) = (x2 * x3, x2 * x4);
    let (sp, cp) = (madd::<FMA>(x2, s3, s2), madd::<FMA>(x2, c4, c3));
    let s = madd::<FMA>(x3, s1, xs);
    let c = madd::<FMA>(x4, c2, madd::<FMA>(x2, c1, c0));
    let a = madd::<FMA>(x5, sp, s) as f32;
    let b = madd::<FMA>(x6, cp, c) as f32;
    // odd quadrants swap the two polynomials
    Some(if n & 1 != 0 { (b, a) } else { (a, b) })
}

/// [`glibc_sincosf`] with the sine and cosine polynomials in the two lanes of one SSE register,
/// as glibc's builds evaluate them (the same operations per lane).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn glibc_sincosf_x2<const FMA: bool>(y: f32) -> Option<(f32, f32)> {
    use std::arch::x86_64::*;
    let (r, n) = match reduce::<FMA>(y) {
        Reduced::Tiny => return Some((y, 1.0)),
        Reduced::Outside => return None,
        Reduced::Arg(r, n) => (r, n),
    };
    let t = &TABLES[usize::from(n & 2 != 0)];
    let xs = r * SIGN[(n & 3) as usize];
    let x2 = r * r;
    // SAFETY: SSE2 is part of x86-64; the loads read pairs inside `t` (8 f64).
    unsafe {
        let madd2 = |a: __m128d, b: __m128d, c: __m128d| {
            if FMA {
                // `FMA` is true only in code compiled with the `fma` feature (`fma_fast`, the
                // AVX + FMA HL search).
                _mm_fmadd_pd(a, b, c)
            } else {
                _mm_add_pd(_mm_mul_pd(a, b), c)
            }
        };
        let x22 = _mm_set1_pd(x2);
        let sc1 = _mm_loadu_pd(t.as_ptr().add(2)); // (s1, c2)
        let sc2 = _mm_loadu_pd(t.as_ptr().add(4)); // (s2, c3)
        let sc3 = _mm_loadu_pd(t.as_ptr().add(6)); // (s3, c4)
        let p34 = _mm_mul_pd(x22, _mm_setr_pd(xs, x2)); // (x3, x4)
        let p56 = _mm_mul_pd(x22, p34); // (x5, x6)
        let sp = madd2(x22, sc3, sc2);
        let c1 = madd::<FMA>(x2, t[1], t[0]);
        let sc = madd2(p34, sc1, _mm_setr_pd(xs, c1));
        let res = _mm_cvtpd_ps(madd2(p56, sp, sc));
        let (a, b) = (
            _mm_cvtss_f32(res),
            _mm_cvtss_f32(_mm_shuffle_ps::<0b01>(res, res)),
        );
        Some(if n & 1 != 0 { (b, a) } else { (a, b) })
    }
}

/// `(sin y, cos y)` by the computation `V` ([`AS_PLAIN`] or [`AS_FMA`]; `None` for the others
/// and outside |y| < 120): the one place that maps a code to a computation.
#[inline(always)]
fn fast<const V: u8>(y: f32) -> Option<(f32, f32)> {
    #[cfg(target_arch = "x86_64")]
    return match V {
        AS_PLAIN => glibc_sincosf_x2::<false>(y),
        // Only inside a function compiled with the `fma` feature (see `AS_FMA`).
        AS_FMA => glibc_sincosf_x2::<true>(y),
        _ => None,
    };
    #[cfg(not(target_arch = "x86_64"))]
    return match V {
        AS_PLAIN => glibc_sincosf::<false>(y),
        _ => None,
    };
}

/// [`fast`] of [`AS_FMA`], compiled with the `fma` feature.
///
/// # Safety
/// The CPU must support FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "fma")]
unsafe fn fma_fast(y: f32) -> Option<(f32, f32)> {
    fast::<AS_FMA>(y)
}

/// `(sin y, cos y)` by `variant`, `None` where it does not apply (outside |y| < 120, or
/// [`Variant::Libm`], or FMA on a CPU without it).
///
/// ```
/// use navsim::core::sincosf::{Variant, compute};
/// assert_eq!(compute(Variant::Plain, 0.0), Some((0.0, 1.0)));
/// assert_eq!(compute(Variant::Plain, 1e30), None);
/// let (s, c) = compute(Variant::Plain, 1.0).unwrap();
/// assert!((s - 1.0f32.sin()).abs() <= f32::EPSILON && (c - 1.0f32.cos()).abs() <= f32::EPSILON);
/// ```
#[inline]
pub fn compute(variant: Variant, y: f32) -> Option<(f32, f32)> {
    match variant {
        Variant::Plain => fast::<AS_PLAIN>(y),
        #[cfg(target_arch = "x86_64")]
        Variant::Fma if fma_available() => {
            // SAFETY: the CPU has FMA (checked just above).
            unsafe { fma_fast(y) }
        }
        _ => None,
    }
}

/// The platform library's `(sin y, cos y)` (the expression navground's and toposafe's code
/// always used: on linux-gnu one `sincosf` call).
///
/// ```
/// assert_eq!(navsim::core::sincosf::library(0.0), (0.0, 1.0));
/// ```
#[inline(never)]
pub fn library(y: f32) -> (f32, f32) {
    (y.sin(), y.cos())
}

fn fma_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// A few ordinary angles, one per branch of the algorithm, probed with [`DIFFERING`] (both signs).
const PROBES: [u32; 12] = [
    0x3f40_0000, // 0.75, first of the reduction branch
    0x3f80_0000, // 1
    0x4049_0fdb, // π
    0x40c9_0fdb, // 2π
    0x0000_0000,
    0x3a00_0000, // 0 and 2^-11 (the small branches)
    0x42ef_ffff, // just below 120
    0x3f7f_ffff,
    0x3fc9_0fdb,
    0x4096_cbe4,
    0x4116_cbe4,
    0x3f00_0001,
];

/// The `AS_*` code of this process's variant, [`UNKNOWN`] before the probe.
static CHOSEN: AtomicU8 = AtomicU8::new(UNKNOWN);
const UNKNOWN: u8 = u8::MAX;

/// The variant [`sin_cos`] uses in this process: the first of Fma (on a CPU with FMA), Plain that
/// agrees bit for bit with the library on the probe inputs (both signs) and on the inputs where
/// the two differ, else Libm. Decided once.
///
/// ```
/// use navsim::core::sincosf::{Variant, variant};
/// // glibc on x86-64 gives Fma or Plain; another libm Libm. Results equal the library's either way.
/// let _: Variant = variant();
/// ```
pub fn variant() -> Variant {
    match CHOSEN.load(Ordering::Relaxed) {
        AS_FMA => Variant::Fma,
        AS_PLAIN => Variant::Plain,
        AS_LIBM => Variant::Libm,
        _ => {
            let v = probe();
            let code = match v {
                Variant::Fma => AS_FMA,
                Variant::Plain => AS_PLAIN,
                Variant::Libm => AS_LIBM,
            };
            CHOSEN.store(code, Ordering::Relaxed);
            v
        }
    }
}

/// Makes every later [`sin_cos`] and HL search of this process call the library (`true`), or
/// probe again (`false`): for tests, which replay navground's runs this way too (the library is
/// always exact; the other variants are chosen only where they equal it).
///
/// ```
/// use navsim::core::sincosf::{Variant, force_library, variant};
/// force_library(true);
/// assert_eq!(variant(), Variant::Libm);
/// force_library(false);
/// ```
pub fn force_library(on: bool) {
    CHOSEN.store(if on { AS_LIBM } else { UNKNOWN }, Ordering::Relaxed);
}

fn probe() -> Variant {
    let inputs: Vec<f32> = PROBES
        .iter()
        .chain(DIFFERING.iter())
        .flat_map(|&b| [f32::from_bits(b), -f32::from_bits(b)])
        .collect();
    let agrees = |v: Variant| {
        inputs.iter().all(|&y| {
            compute(v, y).is_some_and(|(s, c)| {
                let (ls, lc) = library(y);
                (s.to_bits(), c.to_bits()) == (ls.to_bits(), lc.to_bits())
            })
        })
    };
    [Variant::Fma, Variant::Plain]
        .into_iter()
        .find(|&v| agrees(v))
        .unwrap_or(Variant::Libm)
}

/// The 17 positive f32 below 120 where glibc 2.36's FMA and SSE2 builds give different bits
/// (with their negatives, all 34 of the domain): found by `tests/sincosf_exhaustive.rs`'s full
/// scan, which checks the list.
pub const DIFFERING: [u32; 17] = [
    0x418a_3adb,
    0x418a_3adc,
    0x418a_3add,
    0x418a_3ade,
    0x41bc_76d9,
    0x4202_eb4b,
    0x4255_b0a9,
    0x4268_7a55,
    0x4280_ce28,
    0x4287_0e40,
    0x42a3_5c07,
    0x42a3_5d44,
    0x42a9_7360,
    0x42c5_5faa,
    0x42cf_5854,
    0x42d8_d23e,
    0x42e8_7a55,
];

/// `(sin y, cos y)` with the platform library's bits ([`variant`]): our computation for
/// |y| < 120 rad, the library elsewhere.
///
/// ```
/// use navsim::core::sincosf::{library, sin_cos};
/// for y in [0.0f32, 0.5, -1.0, 3.0, 100.0, 1e10] {
///     let (s, c) = sin_cos(y);
///     assert_eq!((s.to_bits(), c.to_bits()), (library(y).0.to_bits(), library(y).1.to_bits()));
/// }
/// ```
#[inline]
pub fn sin_cos(y: f32) -> (f32, f32) {
    match CHOSEN.load(Ordering::Relaxed) {
        // SAFETY: AS_FMA is stored only when `compute(Variant::Fma, ..)` agreed with the library,
        // which it does only on a CPU with FMA.
        #[cfg(target_arch = "x86_64")]
        AS_FMA => unsafe { fma_fast(y) }.unwrap_or_else(|| library(y)),
        AS_PLAIN => sin_cos_as::<AS_PLAIN>(y),
        AS_LIBM => library(y),
        _ => {
            variant();
            sin_cos(y)
        }
    }
}

/// [`sin_cos_as`]'s computation: the library call.
pub(crate) const AS_LIBM: u8 = 0;
/// [`sin_cos_as`]'s computation: [`Variant::Plain`].
pub(crate) const AS_PLAIN: u8 = 1;
/// [`sin_cos_as`]'s computation: [`Variant::Fma`]; only inside a function compiled with the `fma`
/// target feature, and only when [`variant`] is Fma.
pub(crate) const AS_FMA: u8 = 2;
/// [`sin_cos_as`]'s computation: [`sin_cos`], the variant chosen at run time on every call.
pub(crate) const AS_DISPATCH: u8 = 3;

/// [`sin_cos`] with the variant fixed at compile time (`AS_*`), for hot loops compiled once per
/// variant: inlined, no dispatch and no call outside the domain's library fallback (the HL
/// search; callgrind in docs/simulator.md).
#[inline(always)]
pub(crate) fn sin_cos_as<const V: u8>(y: f32) -> (f32, f32) {
    if V == AS_DISPATCH {
        return sin_cos(y);
    }
    fast::<V>(y).unwrap_or_else(|| library(y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "fma")]
    unsafe fn inlined_fma(y: f32) -> (f32, f32) {
        sin_cos_as::<AS_FMA>(y)
    }

    /// The forms inlined into the HL search compute what [`sin_cos`] does (whose equality with
    /// the library `tests/sincosf_exhaustive.rs` checks on every value): every 101st f32 below
    /// 120 in magnitude, and the inputs where the builds differ.
    #[test]
    fn inlined_forms_equal_the_dispatched_one() {
        let v = variant();
        let ys = (0..0x42f0_0000u32)
            .step_by(101)
            .chain(DIFFERING)
            .flat_map(|b| [f32::from_bits(b), -f32::from_bits(b)]);
        for y in ys {
            let want = compute(v, y).unwrap_or_else(|| library(y));
            let got = match v {
                Variant::Plain => sin_cos_as::<AS_PLAIN>(y),
                // SAFETY: Fma is chosen only on a CPU with FMA.
                #[cfg(target_arch = "x86_64")]
                Variant::Fma => unsafe { inlined_fma(y) },
                _ => sin_cos_as::<AS_LIBM>(y),
            };
            assert_eq!(
                (got.0.to_bits(), got.1.to_bits()),
                (want.0.to_bits(), want.1.to_bits()),
                "{y:e}"
            );
            let lib = sin_cos_as::<AS_LIBM>(y);
            assert_eq!(
                (lib.0.to_bits(), lib.1.to_bits()),
                (library(y).0.to_bits(), library(y).1.to_bits())
            );
        }
    }
}
