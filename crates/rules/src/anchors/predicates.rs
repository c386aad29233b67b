//! The candidate predicates of an instance and anchors as bit sets of them.

use super::discretizer::Discretizer;
use crate::algebra::Op;

/// One predicate `x[feature] <= cut` (`Op::Le`) or `x[feature] > cut` (`Op::Gt`), `cut` being the
/// index of a cut of that feature.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Predicate {
    pub feature: usize,
    pub cut: u8,
    pub op: Op,
}

impl Predicate {
    /// Whether a value in bin `bin` satisfies the predicate.
    #[inline]
    pub fn holds_bin(&self, bin: u8) -> bool {
        match self.op {
            Op::Le => bin <= self.cut,
            Op::Gt => bin > self.cut,
        }
    }
}

/// An anchor as the set of its predicate indices (bit i = predicate i).
pub type Mask = u128;

/// The instance's predicates: for every feature j and every cut k, the side of cut k holding
/// x_j (`<= q_k` if bin(x_j) ≤ k, else `> q_k`); feature-major, cuts ascending (anchor-exp's order).
pub fn instance_predicates(disc: &Discretizer, x: &[f64]) -> Vec<Predicate> {
    let mut out = Vec::new();
    for (j, &v) in x.iter().enumerate() {
        let b = disc.bin(j, v);
        for k in 0..disc.cuts(j).len() as u8 {
            let op = if b <= k { Op::Le } else { Op::Gt };
            out.push(Predicate {
                feature: j,
                cut: k,
                op,
            });
        }
    }
    out
}

/// Bit set of the predicates that hold for a row given its per-feature bins.
#[inline]
pub fn row_mask(preds: &[Predicate], bins: &[u8]) -> Mask {
    let mut m: Mask = 0;
    for (i, p) in preds.iter().enumerate() {
        if p.holds_bin(bins[p.feature]) {
            m |= 1 << i;
        }
    }
    m
}

/// Per-feature allowed bin range of an anchor: bins b with `lo < b <= hi`, where `lo` is the
/// largest `>` cut (None = unbounded) and `hi` the smallest `<=` cut (None = unbounded).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BinRange {
    pub lo: Option<u8>,
    pub hi: Option<u8>,
}

impl BinRange {
    #[inline]
    pub fn contains(&self, bin: u8) -> bool {
        self.lo.is_none_or(|l| bin > l) && self.hi.is_none_or(|h| bin <= h)
    }
}

/// The constrained features of an anchor with their bin ranges, in feature order.
pub fn anchor_ranges(preds: &[Predicate], anchor: Mask) -> Vec<(usize, BinRange)> {
    let mut out: Vec<(usize, BinRange)> = Vec::new();
    for (i, p) in preds.iter().enumerate() {
        if anchor & (1 << i) == 0 {
            continue;
        }
        let pos = match out.iter().position(|(f, _)| *f == p.feature) {
            Some(pos) => pos,
            None => {
                out.push((p.feature, BinRange::default()));
                out.len() - 1
            }
        };
        let r = &mut out[pos].1;
        match p.op {
            Op::Gt => r.lo = Some(r.lo.map_or(p.cut, |l| l.max(p.cut))),
            Op::Le => r.hi = Some(r.hi.map_or(p.cut, |h| h.min(p.cut))),
        }
    }
    out.sort_by_key(|(f, _)| *f);
    out
}
