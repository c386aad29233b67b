//! Power-of-two rescaling of point clouds whose squared distances would leave f64's normal range.
//!
//! The H0 computation squares coordinate differences (`dx*dx + dy*dy`, gudhi's formula). For
//! differences of 2^511 (~6.7e153) or more a square can overflow to infinity (NaN entropy); for
//! nonzero differences below 2^-511 (~1.5e-154) a square is subnormal or 0 (lost precision, lost
//! bars, entropy 0). A cloud is **in range** when every nonzero coordinate difference `d` (as f64
//! computes it, along x or y) has `2^-511 <= |d| < 2^511`: then every square, sum, square root and
//! the total bar length are finite normal numbers, so multiplying the cloud by 2^k changes every
//! intermediate value by exactly 2^k (or 2^2k) as long as the scaled cloud is in range too, and the
//! entropy (a function of the ratios `l_i / L`) comes out bit-identical.
//!
//! [`rescale_for`] returns `None` for a cloud in range (it is then computed as is, bit for bit as
//! before, which covers every cloud of ordinary coordinates, and every cloud of f32 coordinates);
//! otherwise a [`Rescale`] by a power of two that puts the cloud in range (centred in it), if any
//! power of two can, that is if its largest and smallest nonzero differences are less than about
//! 2^1021 apart. Beyond that no single scale fits both: the largest differences are kept in range
//! (finite entropy) and the smallest ones lose precision, as they would at any scale; their bars
//! are then below 2^-1021 of the total and do not reach the entropy's last bit unless the
//! entropy itself is that small.

/// A coordinate difference below 2^511 has a square below 2^1022; two of them sum to < 2^1023.
const TOP: f64 = f64::from_bits((1023 + 511) << 52);
/// Every float of magnitude >= 2^-459 is an integer multiple of 2^-511 (its ulp is at least
/// 2^(-459-52)), so two such coordinates (or 0) that differ, differ by at least 2^-511.
const FAST_SMALL: f64 = f64::from_bits((1023 - 459) << 52);
/// Exponent bounds of "in range": `2^-511 <= |d| < 2^511` means `-511 <= exponent(d) <= 510`.
const E_BOTTOM: i32 = -511;
const E_TOP: i32 = 510;

/// 2^k for -1022 <= k <= 1023.
fn pow2(k: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&k));
    f64::from_bits(((1023 + k) as u64) << 52)
}

/// `x * 2^n` with a single rounding (C's `scalbn`, after musl): the intermediate factors keep the
/// value normal, only the last multiplication can round (to a subnormal) or overflow.
pub(crate) fn scalbn(mut x: f64, mut n: i32) -> f64 {
    if n > 1023 {
        x *= pow2(1023);
        n -= 1023;
        if n > 1023 {
            x *= pow2(1023);
            n -= 1023;
            n = n.min(1023);
        }
    } else if n < -1022 {
        // 2^-1022 * 2^53: stays 53 bits clear of the subnormals.
        x *= pow2(-1022 + 53);
        n += 1022 - 53;
        if n < -1022 {
            x *= pow2(-1022 + 53);
            n += 1022 - 53;
            n = n.max(-1022);
        }
    }
    x * pow2(n)
}

/// `floor(log2 x)` of a finite `x > 0` (subnormals included).
fn exponent(x: f64) -> i32 {
    debug_assert!(x > 0.0 && x.is_finite());
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: x = m * 2^-1074.
        let m = bits & ((1 << 52) - 1);
        63 - m.leading_zeros() as i32 - 1074
    } else {
        biased - 1023
    }
}

/// Exponent of `fl(b - a)` for finite `b > a`, also where that difference overflows (it is then
/// computed at half scale, which is exact for such large values).
fn difference_exponent(a: f64, b: f64) -> i32 {
    let d = b - a;
    if d.is_finite() {
        exponent(d)
    } else {
        exponent(b * 0.5 - a * 0.5) + 1
    }
}

/// A power-of-two rescaling of a cloud: coordinates along an axis on which the points differ are
/// multiplied by 2^`exp`; an axis on which all points are equal is set to 0 (its differences are 0
/// either way, and its magnitude may be unrelated to the cloud's spread, e.g. x = 1e300 for all).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Rescale {
    pub exp: i32,
    moving: [bool; 2],
}

impl Rescale {
    /// Writes the rescaled `points` into `out[..points.len()]`.
    pub fn apply(&self, points: &[[f64; 2]], out: &mut [[f64; 2]]) {
        for (q, p) in out.iter_mut().zip(points) {
            for a in 0..2 {
                q[a] = if self.moving[a] {
                    scalbn(p[a], self.exp)
                } else {
                    0.0
                };
            }
        }
    }

    /// A filtration value of the rescaled cloud, in the unit of the original coordinates.
    pub fn unscale(&self, v: f64) -> f64 {
        scalbn(v, -self.exp)
    }
}

/// `None` if `points` are in range (see the module doc) or hold a non-finite coordinate (left to
/// the computation as is, as before); else the rescaling to apply. `sort_buf` (length >= n) is
/// scratch, used only when the O(n) check cannot decide alone.
pub(crate) fn rescale_for(points: &[[f64; 2]], sort_buf: &mut [f64]) -> Option<Rescale> {
    if points.len() < 2 {
        return None;
    }
    // Every coordinate 0 or of magnitude in [2^-459, 2^509): then every difference along an axis
    // is below 2^510 (so `hi - lo` rounds below TOP) and the smallest nonzero magnitude is at least
    // FAST_SMALL, which is the answer `None` of the checks below, taken without their per-axis
    // minima and maxima (one branch-free pass; callgrind: docs/simulator.md).
    const QUARTER_TOP: f64 = f64::from_bits((1023 + 509) << 52);
    let ordinary = |c: f64| {
        let m = c.abs();
        (m == 0.0 || m >= FAST_SMALL) & (m < QUARTER_TOP)
    };
    if points
        .iter()
        .fold(true, |ok, p| ok & ordinary(p[0]) & ordinary(p[1]))
    {
        return None;
    }
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    // Smallest nonzero |coordinate| per axis.
    let mut small = [f64::INFINITY; 2];
    for p in points {
        for a in 0..2 {
            let c = p[a];
            if !c.is_finite() {
                return None;
            }
            lo[a] = lo[a].min(c);
            hi[a] = hi[a].max(c);
            let m = c.abs();
            if m != 0.0 && m < small[a] {
                small[a] = m;
            }
        }
    }
    // The largest coordinate difference along an axis is fl(hi - lo) (rounding is monotone).
    let range = [hi[0] - lo[0], hi[1] - lo[1]];
    let moving = [range[0] != 0.0, range[1] != 0.0];
    if moving == [false, false] {
        return None; // all points coincide: every distance is exactly 0
    }
    let top_fits = range[0] < TOP && range[1] < TOP;
    if top_fits && (0..2).all(|a| !moving[a] || small[a] >= FAST_SMALL) {
        return None;
    }
    // The smallest nonzero difference along an axis is between two neighbours in sorted order.
    let n = points.len();
    let mut e_bottom = i32::MAX;
    let mut e_top = i32::MIN;
    for a in (0..2).filter(|&a| moving[a]) {
        e_top = e_top.max(difference_exponent(lo[a], hi[a]));
        let buf = &mut sort_buf[..n];
        for (b, p) in buf.iter_mut().zip(points) {
            *b = p[a];
        }
        buf.sort_unstable_by(f64::total_cmp);
        for w in buf.windows(2) {
            if w[1] > w[0] {
                e_bottom = e_bottom.min(difference_exponent(w[0], w[1]));
            }
        }
    }
    if e_top <= E_TOP && e_bottom >= E_BOTTOM {
        return None;
    }
    // The scale exponents s that fit: e_top + s <= E_TOP and e_bottom + s >= E_BOTTOM.
    let (s_max, s_min) = (E_TOP - e_top, E_BOTTOM - e_bottom);
    let exp = if s_min <= s_max {
        s_min + (s_max - s_min) / 2
    } else {
        s_max
    };
    Some(Rescale { exp, moving })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponent_and_scalbn_by_hand() {
        assert_eq!(exponent(1.0), 0);
        assert_eq!(exponent(1.5), 0);
        assert_eq!(exponent(0.75), -1);
        assert_eq!(exponent(f64::MAX), 1023);
        assert_eq!(exponent(f64::MIN_POSITIVE), -1022);
        assert_eq!(exponent(f64::from_bits(1)), -1074);
        assert_eq!(exponent(f64::from_bits(3)), -1073);
        assert_eq!(TOP, 2f64.powi(511));
        assert_eq!(FAST_SMALL, 2f64.powi(-459));
        assert_eq!(scalbn(1.0, 1500), f64::INFINITY);
        assert_eq!(scalbn(f64::from_bits(1), 2000), 2f64.powi(926));
        assert_eq!(scalbn(2f64.powi(900), -1900), 2f64.powi(-1000));
        // One rounding to the subnormal result: 3 * 2^-1075 = 1.5 ulps rounds to 2 ulps (even).
        assert_eq!(scalbn(3.0, -1075), f64::from_bits(2));
        assert_eq!(scalbn(1.0, -1080), 0.0);
    }

    #[test]
    fn ordinary_clouds_are_left_alone() {
        let mut buf = [0.0; 8];
        for pts in [
            &[[0.0, 0.0], [1.0, 2.0], [-3.5, 1e-100]][..],
            &[[1e150, 0.0], [-1e150, 1.0]][..],
            &[[1e300, 1.0], [1e300, 2.0]][..],    // constant huge x
            &[[5e-324, 1.0], [5e-324, 2.0]][..],  // constant subnormal x
            &[[0.0, 0.0], [1e-150, 1e-140]][..],  // 2^-511 < 1e-150
            &[[1.0, 1.0], [1.0, 1.0]][..],        // coincident
            &[[f64::NAN, 0.0], [1e300, 0.0]][..], // not finite: as before
        ] {
            assert_eq!(rescale_for(pts, &mut buf), None, "{pts:?}");
        }
    }

    #[test]
    fn out_of_range_clouds_are_centred() {
        let mut buf = [0.0; 8];
        // Smallest difference 1e160 = 2^531.5, range 3e160 = 2^533.1: s in [-511 - 531, 510 - 533]
        // = [-1042, -23], centred at -1042 + 1019 / 2 = -533.
        let r = rescale_for(&[[0.0, 0.0], [1e160, 0.0], [3e160, 0.0]], &mut buf).unwrap();
        assert_eq!(r.exp, -533);
        // One difference of 2^-600 and the largest of 1: s in [89, 510], centred at 299.
        let r = rescale_for(&[[0.0, 0.0], [2f64.powi(-600), 0.0], [1.0, 0.0]], &mut buf).unwrap();
        assert_eq!(r.exp, 299);
        // Differences from 2^-1074 to 2^1000: no scale fits both, the largest are kept in range.
        let r = rescale_for(
            &[[0.0, 0.0], [f64::from_bits(1), 0.0], [2f64.powi(1000), 0.0]],
            &mut buf,
        )
        .unwrap();
        assert_eq!(r.exp, 510 - 1000);
    }
}
