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
///
/// ```
/// use navsim::core::f32math::norm2;
///
/// assert_eq!(norm2(3.0, 4.0), 5.0);
/// assert_eq!(norm2(-0.6, 0.8), 1.0);
/// ```
#[inline]
pub fn norm2(x: f32, y: f32) -> f32 {
    (x * x + y * y).sqrt()
}

/// Eigen `Rotation2D(a) * (x, y)`: `(x, y)` rotated counter-clockwise by `a` (rad),
/// `(c x - s y, s x + c y)` with `c = cos a`, `s = sin a`.
///
/// ```
/// use navsim::core::f32math::{HALF_PI_F, rotate};
///
/// // A quarter turn counter-clockwise takes the x axis to the y axis (up to f32's cos(π/2) ≈ -4e-8).
/// let (x, y) = rotate(1.0, 0.0, HALF_PI_F);
/// assert!(x.abs() < 1e-7 && (y - 1.0).abs() < 1e-7);
/// // Angle 0 leaves the vector as it is.
/// assert_eq!(rotate(0.25, -2.0, 0.0), (0.25, -2.0));
/// ```
#[inline]
pub fn rotate(x: f32, y: f32, a: f32) -> (f32, f32) {
    let (c, s) = (a.cos(), a.sin());
    (c * x - s * y, s * x + c * y)
}

/// `std::min(a, b)`: `b` only if `b < a` (so `a` when either is NaN or they compare equal,
/// unlike [`f32::min`]).
///
/// ```
/// use navsim::core::f32math::cpp_min;
///
/// assert_eq!(cpp_min(2.0, 1.0), 1.0);
/// // NaN in first place wins, in second place loses; f32::min ignores NaN either way.
/// assert!(cpp_min(f32::NAN, 1.0).is_nan());
/// assert_eq!(cpp_min(1.0, f32::NAN), 1.0);
/// // Equal values give the first one: 0.0 and -0.0 compare equal, so the sign of `a` is kept.
/// assert!(cpp_min(0.0, -0.0).is_sign_positive());
/// ```
#[inline]
pub fn cpp_min(a: f32, b: f32) -> f32 {
    if b < a { b } else { a }
}

/// `std::clamp(v, lo, hi)`: `lo` if `v < lo`, else `hi` if `hi < v`, else `v` (NaN passes
/// through, unlike [`f32::clamp`] it does not panic when `lo > hi`).
///
/// ```
/// use navsim::core::f32math::cpp_clamp;
///
/// assert_eq!(cpp_clamp(5.0, 0.0, 1.0), 1.0);
/// assert_eq!(cpp_clamp(-5.0, 0.0, 1.0), 0.0);
/// assert!(cpp_clamp(f32::NAN, 0.0, 1.0).is_nan());
/// // lo > hi: the `lo` test comes first (f32::clamp would panic).
/// assert_eq!(cpp_clamp(0.5, 1.0, 0.0), 1.0);
/// ```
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
