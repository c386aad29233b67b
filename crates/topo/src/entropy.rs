//! Persistent entropy `PE = -sum_i p_i ln p_i`, `p_i = l_i / L`, over the bar lengths `l_i`
//! (natural log, nats), computed the way the paper's pipeline does (bit for bit with its
//! fixtures): lengths in gudhi's order (finite bars by increasing death, then the capped infinite
//! bar), `L` and the final sum by numpy's pairwise summation, then optional numpy rounding.
//!
//! Conventions: zero-length bars contribute nothing (the limit of `p ln p` as p -> 0); a barcode
//! without any positive length (no points, one point, or all points equal) has entropy 0. The
//! result is never `-0.0`.
//!
//! Range: a cloud whose squared distances would overflow f64 (a coordinate difference >= 2^511,
//! ~6.7e153) or underflow (a nonzero one < 2^-511, ~1.5e-154) is first multiplied by a power of
//! two that brings every difference into that range; any other cloud is computed as is (bit for
//! bit the paper's arithmetic). Power-of-two scaling is exact and the entropy depends only on the
//! ratios of the lengths, so this changes nothing but the overflow/underflow:
//! `entropy(cloud * 2^k)` is bit-identical to `entropy(cloud)` for every `k` that keeps the
//! coordinates exact, and finite coordinates always give a finite entropy (see
//! `docs/topology.md`).

use crate::barcode::{Barcode, InfiniteBar};
use crate::mst::{PrimScratch, prim_lengths_and_diameter};
use crate::scale::{Rescale, rescale_for};
use vocab::numpy;

/// Options of [`persistent_entropy`] and [`barcode_entropy`]. `Default` is [`EntropyOptions::paper`].
///
/// ```
/// use topo::{EntropyOptions, InfiniteBar, persistent_entropy};
///
/// assert_eq!(EntropyOptions::default(), EntropyOptions::paper());
/// // Unit square: capped lengths 1, 1, 1, sqrt 2 (L = 3 + sqrt 2); without the infinite bar,
/// // three equal lengths give ln 3 nats.
/// let square = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
/// let drop = EntropyOptions { infinite_bar: InfiniteBar::Drop, round: Some(4) };
/// assert_eq!(persistent_entropy(&square, &drop), 1.0986); // ln 3 = 1.098612...
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EntropyOptions {
    /// Whether the infinite H0 bar enters the entropy capped at the diameter, or not at all.
    pub infinite_bar: InfiniteBar,
    /// Round the entropy to this many decimals with numpy's rule ([`numpy::round`]); `None` keeps
    /// full precision.
    pub round: Option<u32>,
}

impl EntropyOptions {
    /// The paper's mode: infinite bar capped at the diameter, entropy rounded to 4 decimals.
    ///
    /// ```
    /// use topo::{EntropyOptions, InfiniteBar, persistent_entropy};
    ///
    /// let opts = EntropyOptions::paper();
    /// assert_eq!((opts.infinite_bar, opts.round), (InfiniteBar::Cap, Some(4)));
    /// // Two points: capped lengths [d, d], PE = ln 2 = 0.693147... nats, rounded to 0.6931.
    /// assert_eq!(persistent_entropy(&[[0.0, 0.0], [1.0, 0.0]], &opts), 0.6931);
    /// ```
    pub fn paper() -> Self {
        Self {
            infinite_bar: InfiniteBar::Cap,
            round: Some(4),
        }
    }

    /// Capped infinite bar, no rounding.
    ///
    /// ```
    /// use topo::{EntropyOptions, InfiniteBar, persistent_entropy};
    ///
    /// let opts = EntropyOptions::unrounded();
    /// assert_eq!((opts.infinite_bar, opts.round), (InfiniteBar::Cap, None));
    /// // Two points: capped lengths [d, d], PE = ln 2 nats at full precision.
    /// let pe = persistent_entropy(&[[0.0, 0.0], [1.0, 0.0]], &opts);
    /// assert!((pe - 2f64.ln()).abs() < 1e-15);
    /// ```
    pub fn unrounded() -> Self {
        Self {
            infinite_bar: InfiniteBar::Cap,
            round: None,
        }
    }
}

impl Default for EntropyOptions {
    fn default() -> Self {
        Self::paper()
    }
}

/// Persistent entropy in nats of bar `lengths` given in gudhi's order (see the module doc).
/// Non-positive (and NaN) lengths are skipped; 0 if none is left. Unrounded. Finite lengths give a
/// finite entropy, also when their sum exceeds f64::MAX; an infinite length gives NaN (an
/// uncapped infinite bar has no entropy).
///
/// ```
/// // The paper's worked example: lengths 1, 1, 2, 2, 8 give ln 3.5 nats ("PE = 1.25").
/// let pe = topo::entropy_of_lengths(&[1.0, 1.0, 2.0, 2.0, 8.0]);
/// assert!((pe - 3.5f64.ln()).abs() < 1e-15);
/// // n equal lengths give ln n; no positive length gives 0.
/// assert!((topo::entropy_of_lengths(&[2.0; 4]) - 4f64.ln()).abs() < 1e-15);
/// assert_eq!(topo::entropy_of_lengths(&[0.0, 0.0]), 0.0);
/// ```
pub fn entropy_of_lengths(lengths: &[f64]) -> f64 {
    let mut buf = Vec::with_capacity(lengths.len());
    buf.extend(lengths.iter().copied().filter(|&l| l > 0.0));
    entropy_in_place(&mut buf)
}

/// `lengths` (all > 0) are overwritten with the terms `p_i ln p_i`.
fn entropy_in_place(lengths: &mut [f64]) -> f64 {
    if lengths.is_empty() {
        return 0.0;
    }
    let mut total = numpy::sum(lengths);
    if total == f64::INFINITY && lengths.iter().all(|l| l.is_finite()) {
        // Finite lengths whose sum overflows (lengths near f64::MAX, given to
        // `entropy_of_lengths`; clouds are rescaled before they get here): the entropy depends
        // only on the ratios, and multiplying by 2^-64 is exact for such lengths (it could only
        // round those below 2^-958, which are then far below the last bit of the entropy).
        const TWO_POW_MINUS_64: f64 = f64::from_bits((1023 - 64) << 52);
        for l in lengths.iter_mut() {
            *l *= TWO_POW_MINUS_64;
        }
        total = numpy::sum(lengths);
    }
    for l in lengths.iter_mut() {
        let p = *l / total;
        *l = p * p.ln();
    }
    let pe = -numpy::sum(lengths);
    if pe == 0.0 { 0.0 } else { pe }
}

fn finish(pe: f64, opts: &EntropyOptions) -> f64 {
    match opts.round {
        Some(k) => {
            let r = numpy::round(pe, k);
            if r == 0.0 { 0.0 } else { r }
        }
        None => pe,
    }
}

/// Persistent entropy in nats of a barcode (any dimension) with the given options: the lengths of
/// [`Barcode::lengths`] through [`entropy_of_lengths`], then the optional rounding.
///
/// ```
/// use topo::{EntropyOptions, barcode_entropy, h0_barcode, persistent_entropy};
///
/// let points = [[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]];
/// let opts = EntropyOptions::unrounded();
/// let pe = barcode_entropy(&h0_barcode(&points), &opts);
/// assert_eq!(pe.to_bits(), persistent_entropy(&points, &opts).to_bits());
/// ```
pub fn barcode_entropy(barcode: &Barcode, opts: &EntropyOptions) -> f64 {
    finish(
        entropy_of_lengths(&barcode.lengths(opts.infinite_bar)),
        opts,
    )
}

/// Points up to which [`persistent_entropy`] works in stack buffers (no allocation).
const STACK_POINTS: usize = 32;

/// Entropy of the H0 barcode of `points`; every buffer has length >= n.
fn h0_entropy_with(
    points: &[[f64; 2]],
    opts: &EntropyOptions,
    scratch: PrimScratch<'_>,
    lengths: &mut [f64],
) -> f64 {
    let n = points.len();
    if n < 2 {
        return 0.0;
    }
    let diameter = prim_lengths_and_diameter(points, scratch, lengths);
    let mut kept = 0;
    for i in 0..n - 1 {
        let l = lengths[i];
        if l > 0.0 {
            lengths[kept] = l;
            kept += 1;
        }
    }
    sort_positive(&mut lengths[..kept]);
    if opts.infinite_bar == InfiniteBar::Cap && diameter > 0.0 {
        lengths[kept] = diameter;
        kept += 1;
    }
    finish(entropy_in_place(&mut lengths[..kept]), opts)
}

/// Sorts positive floats ascending (gudhi's order of finite bars). For positive IEEE doubles the
/// bit patterns order like the values, so an integer sort does it.
fn sort_positive(values: &mut [f64]) {
    let bits: &mut [u64] = &mut [0; STACK_POINTS];
    if values.len() <= bits.len() {
        let bits = &mut bits[..values.len()];
        for (b, v) in bits.iter_mut().zip(values.iter()) {
            *b = v.to_bits();
        }
        bits.sort_unstable();
        for (v, b) in values.iter_mut().zip(bits.iter()) {
            *v = f64::from_bits(*b);
        }
    } else {
        values.sort_unstable_by(f64::total_cmp);
    }
}

/// Reusable scratch space for computing many entropies of large clouds without allocating
/// (clouds of up to 32 points never allocate anyway). Its results are bit-identical to
/// [`persistent_entropy`]'s.
///
/// ```
/// use topo::{EntropyOptions, EntropyWorkspace, persistent_entropy};
///
/// // 40 points 1 m apart on a line: 39 MST edges of 1 m and a diameter of 39 m, so the capped
/// // lengths are 39 ones and 39, L = 78 and PE = (39/78) ln 78 + (1/2) ln 2 = (1/2) ln 156 nats.
/// let opts = EntropyOptions::unrounded();
/// let mut ws = EntropyWorkspace::new();
/// for shift in [0.0, 10.0, -3.5] {
///     let cloud: Vec<[f64; 2]> = (0..40).map(|i| [i as f64 + shift, 2.0]).collect();
///     let pe = ws.persistent_entropy(&cloud, &opts);
///     assert_eq!(pe.to_bits(), persistent_entropy(&cloud, &opts).to_bits());
///     assert!((pe - 0.5 * 156f64.ln()).abs() < 1e-12);
/// }
/// ```
#[derive(Default, Debug, Clone)]
pub struct EntropyWorkspace {
    xs: Vec<f64>,
    ys: Vec<f64>,
    best: Vec<f64>,
    far: Vec<f64>,
    lengths: Vec<f64>,
    /// The rescaled cloud, for the rare clouds out of f64's range (see the module doc).
    scaled: Vec<[f64; 2]>,
}

impl EntropyWorkspace {
    /// An empty workspace; its buffers grow to the largest cloud seen.
    ///
    /// ```
    /// use topo::{EntropyOptions, EntropyWorkspace};
    ///
    /// let mut ws = EntropyWorkspace::new();
    /// // No point: entropy 0 (no positive bar length).
    /// assert_eq!(ws.persistent_entropy(&[], &EntropyOptions::paper()), 0.0);
    /// ```
    pub fn new() -> Self {
        Self::default()
    }

    /// Same as [`persistent_entropy`], reusing this workspace's buffers; in nats.
    ///
    /// ```
    /// use topo::{EntropyOptions, EntropyWorkspace};
    ///
    /// // 33 points 1 m apart on a line: 32 MST edges of 1 m, diameter 32 m, so L = 64 and
    /// // PE = 32 (1/64) ln 64 + (1/2) ln 2 = (1/2) ln 128 nats.
    /// let opts = EntropyOptions::unrounded();
    /// let mut ws = EntropyWorkspace::new();
    /// let line: Vec<[f64; 2]> = (0..33).map(|i| [i as f64, 0.0]).collect();
    /// let pe = ws.persistent_entropy(&line, &opts);
    /// assert!((pe - 0.5 * 128f64.ln()).abs() < 1e-12);
    /// // Scaling by a power of two leaves it unchanged to the bit.
    /// let doubled: Vec<[f64; 2]> = line.iter().map(|p| [p[0] * 2.0, p[1] * 2.0]).collect();
    /// assert_eq!(ws.persistent_entropy(&doubled, &opts).to_bits(), pe.to_bits());
    /// ```
    pub fn persistent_entropy(&mut self, points: &[[f64; 2]], opts: &EntropyOptions) -> f64 {
        let n = points.len();
        if n <= STACK_POINTS {
            return persistent_entropy(points, opts);
        }
        for buf in [
            &mut self.xs,
            &mut self.ys,
            &mut self.best,
            &mut self.far,
            &mut self.lengths,
        ] {
            buf.resize(n, 0.0);
        }
        let points = match rescale_for(points, &mut self.best) {
            None => points,
            Some(rescale) => {
                self.scaled.resize(n, [0.0; 2]);
                rescale.apply(points, &mut self.scaled);
                &self.scaled
            }
        };
        let scratch = PrimScratch {
            xs: &mut self.xs,
            ys: &mut self.ys,
            best: &mut self.best,
            far: &mut self.far,
        };
        h0_entropy_with(points, opts, scratch, &mut self.lengths)
    }
}

/// Persistent entropy in nats of the H0 Vietoris-Rips barcode of `points` (coordinates in any one
/// length unit; the entropy does not depend on it, down to the bit under scaling by a power of
/// two, including coordinates like 1e160 or 1e-170 whose squared distances leave f64's range: see
/// the module doc). See the module doc for the exact arithmetic; fewer than two distinct points
/// give 0. Equals [`barcode_entropy`] of [`crate::h0_barcode`],
/// without building the barcode.
///
/// ```
/// use topo::{EntropyOptions, InfiniteBar, persistent_entropy};
///
/// // A 3-4-5 right triangle: MST edges 3 and 4, diameter 5, so the capped lengths are 3, 4, 5
/// // and PE = -(1/4 ln 1/4 + 1/3 ln 1/3 + 5/12 ln 5/12) = 1.07755... nats.
/// let points = [[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]];
/// let exact: f64 = [3.0f64, 4.0, 5.0].iter().map(|l| -(l / 12.0) * (l / 12.0).ln()).sum();
/// let pe = persistent_entropy(&points, &EntropyOptions::unrounded());
/// assert!((pe - exact).abs() < 1e-15);
/// // The paper's mode rounds to 4 decimals.
/// assert_eq!(persistent_entropy(&points, &EntropyOptions::paper()), 1.0776);
/// // Dropping the infinite bar leaves lengths 3 and 4.
/// let drop = EntropyOptions { infinite_bar: InfiniteBar::Drop, round: None };
/// let p = 3.0 / 7.0f64;
/// let pe = persistent_entropy(&points, &drop);
/// assert!((pe - (-p * p.ln() - (1.0 - p) * (1.0 - p).ln())).abs() < 1e-15);
/// // One point, or all points equal: no positive length, entropy 0.
/// assert_eq!(persistent_entropy(&[[1.0, 2.0]; 3], &EntropyOptions::paper()), 0.0);
/// ```
pub fn persistent_entropy(points: &[[f64; 2]], opts: &EntropyOptions) -> f64 {
    if points.len() > STACK_POINTS {
        return EntropyWorkspace::new().persistent_entropy(points, opts);
    }
    let mut xs = [0.0; STACK_POINTS];
    let mut ys = [0.0; STACK_POINTS];
    let mut best = [0.0; STACK_POINTS];
    let mut far = [0.0; STACK_POINTS];
    let mut lengths = [0.0; STACK_POINTS];
    let rescale = rescale_for(points, &mut best);
    let scratch = PrimScratch {
        xs: &mut xs,
        ys: &mut ys,
        best: &mut best,
        far: &mut far,
    };
    match rescale {
        None => h0_entropy_with(points, opts, scratch, &mut lengths),
        Some(rescale) => rescaled_h0_entropy(points, rescale, opts, scratch, &mut lengths),
    }
}

/// [`h0_entropy_with`] of `points` rescaled (at most [`STACK_POINTS`] of them); kept out of line,
/// so the ordinary path does not set up the extra buffer.
#[cold]
#[inline(never)]
fn rescaled_h0_entropy(
    points: &[[f64; 2]],
    rescale: Rescale,
    opts: &EntropyOptions,
    scratch: PrimScratch<'_>,
    lengths: &mut [f64],
) -> f64 {
    let mut scaled = [[0.0; 2]; STACK_POINTS];
    let scaled = &mut scaled[..points.len()];
    rescale.apply(points, scaled);
    h0_entropy_with(scaled, opts, scratch, lengths)
}

#[cfg(test)]
mod tests {
    use super::*;

    // The paper's worked example (Sec. "Persistent Entropy"): lengths 1,1,2,2,8, L = 14, "PE = 1.25".
    // By hand: PE = (2/14) ln 14 + (4/14) ln 7 + (8/14) ln(14/8) = ln 14 - (28/14) ln 2 = ln 3.5
    // = 1.2527629684953681 nats; in bits it would be 1.807, so the paper uses the natural log.
    #[test]
    fn paper_example_is_ln_3_5_nats() {
        let pe = entropy_of_lengths(&[1.0, 1.0, 2.0, 2.0, 8.0]);
        assert!((pe - 3.5f64.ln()).abs() < 1e-15, "{pe}");
        assert_eq!(numpy::round(pe, 2), 1.25);
    }

    // By hand: n equal lengths give ln n; one bar gives 0; no bar gives 0 (convention).
    #[test]
    fn equal_lengths_and_degenerate() {
        assert!((entropy_of_lengths(&[3.0; 20]) - 20f64.ln()).abs() < 1e-14);
        assert_eq!(entropy_of_lengths(&[5.0]).to_bits(), 0.0f64.to_bits());
        assert_eq!(entropy_of_lengths(&[]), 0.0);
        assert_eq!(entropy_of_lengths(&[0.0, 0.0]), 0.0);
    }

    // By hand: points (0,0), (3,4): one MST edge of length 5 and diameter 5, so capped lengths
    // [5, 5] -> ln 2; dropped -> [5] -> 0.
    #[test]
    fn two_points_by_hand() {
        let pts = [[0.0, 0.0], [3.0, 4.0]];
        let cap = persistent_entropy(&pts, &EntropyOptions::unrounded());
        assert!((cap - 2f64.ln()).abs() < 1e-16);
        let drop = EntropyOptions {
            infinite_bar: InfiniteBar::Drop,
            round: None,
        };
        assert_eq!(persistent_entropy(&pts, &drop).to_bits(), 0.0f64.to_bits());
        assert_eq!(
            persistent_entropy(&[[1.0, 2.0]], &EntropyOptions::paper()),
            0.0
        );
        assert_eq!(
            persistent_entropy(&[[1.0, 2.0]; 4], &EntropyOptions::paper()),
            0.0
        );
        assert_eq!(persistent_entropy(&[], &EntropyOptions::paper()), 0.0);
    }
}
