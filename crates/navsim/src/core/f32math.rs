//! Single-precision helpers with navground's exact operation order. Trigonometry is the platform
//! libm (`f32::sin/cos/atan2/exp` lower to glibc's `sinf/cosf/atan2f/expf` on linux-gnu), which is
//! what navground calls; no FMA anywhere (Rust never contracts `a * b + c`).

/// π rounded to f32 (3.14159274).
pub const PI_F: f32 = std::f64::consts::PI as f32;
/// 2π rounded to f32.
pub const TWO_PI_F: f32 = (2.0 * std::f64::consts::PI) as f32;
/// π/2 rounded to f32.
pub const HALF_PI_F: f32 = (std::f64::consts::PI / 2.0) as f32;

/// Euclidean norm `sqrt(x*x + y*y)` in f32.
#[inline]
pub fn norm2(x: f32, y: f32) -> f32 {
    (x * x + y * y).sqrt()
}

/// Eigen `Rotation2D(a) * (x, y)`: `(x, y)` rotated counter-clockwise by `a` (rad),
/// `(c x - s y, s x + c y)` with `c = cos a`, `s = sin a`.
#[inline]
pub fn rotate(x: f32, y: f32, a: f32) -> (f32, f32) {
    let (c, s) = (a.cos(), a.sin());
    (c * x - s * y, s * x + c * y)
}

/// `std::min(a, b)`: `b` only if `b < a` (so `a` when either is NaN or they compare equal,
/// unlike [`f32::min`]).
#[inline]
pub fn cpp_min(a: f32, b: f32) -> f32 {
    if b < a { b } else { a }
}

/// `std::clamp(v, lo, hi)`: `lo` if `v < lo`, else `hi` if `hi < v`, else `v` (NaN passes
/// through, unlike [`f32::clamp`] it does not panic when `lo > hi`).
#[inline]
pub fn cpp_clamp(v: f32, lo: f32, hi: f32) -> f32 {
    if v < lo {
        lo
    } else if hi < v {
        hi
    } else {
        v
    }
}
