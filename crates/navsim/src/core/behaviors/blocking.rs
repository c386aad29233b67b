//! Candidate directions of HL's search that an overlapping neighbour certainly blocks, decided
//! from the direction's angle alone, before its sine and cosine are computed.
//!
//! navground's dynamic free distance is 0 along a unit direction `e` when some neighbour with
//! `C < 0` (inflated discs overlapping) has `b ≥ |dv| |δ| cos β`, where `dv = s e − v` (`s` the
//! target speed, m/s; `v` the neighbour's velocity, m/s), `b = δ · dv` and `β` the barrier angle;
//! a candidate whose free distance is 0 has distance-to-target `h` and never replaces the best
//! one (see [`crate::core::behaviors::Hl::desired_velocity`]). In congested runs most candidates
//! are blocked (78 % of a deadlock run's; docs/simulator.md), and the sine and cosine plus the
//! blocking test cost more than this check.
//!
//! The check, in f64, for the candidate at angle `start + off` (rad, world frame): with
//! `θ = bearing(δ) − start − off`, `cos θ ≥ cos β + 10⁻⁵ + 2|v|/s`. It implies the f32 test
//! above: in exact arithmetic `b − |dv||δ| cos β ≥ s|δ| (cos θ − cos β − 2|v|/s)` for any sign
//! of `cos β`; the f32 direction differs from the exact angle's by under 5·10⁻⁷ in `cos θ` (the
//! rounding of `start + off` to f32, at most 2.4·10⁻⁷ rad as |start + off| < π + 1.6 < 8, and of
//! its sine and cosine; the check's own f32 sine and cosine of `start` and of `off` add under
//! 2.5·10⁻⁷), and the f32 evaluation of the test errs by under 1.2·10⁻⁶ s|δ|
//! (ten roundings of 2⁻²⁴ on terms bounded by `(s + |v|)|δ|`, `|v| < s`): the margin `10⁻⁵` is
//! 5 times their sum. A candidate the check does not decide is computed in full, so the check can
//! only skip work, never change a result; the search's parity tests and the whole-run replays
//! hold with it (`blocked_candidates_are_blocked` tests it against the f32 kernel directly).

use crate::core::collision_computation::Neighbours;

/// At most this many overlapping neighbours are used (ignoring one only decides fewer).
const MAX: usize = 8;

/// Margin on `cos θ` (see the module docs).
const MARGIN: f64 = 1e-5;

/// The overlapping neighbours of one search as bearings relative to its start direction.
///
/// ```
/// use navsim::core::behaviors::blocking::Blocking;
/// use navsim::core::collision_computation::{Neighbour, Neighbours};
///
/// // A still neighbour overlapping at bearing +90° (δ = (0, 0.2) m, C < 0); search from 0 rad,
/// // 0.12 m/s, barrier angle π/2 (cos β = 0).
/// let mut ns = Neighbours::default();
/// ns.push(Neighbour { dx: 0.0, dy: 0.2, vx: 0.0, vy: 0.0, c: -0.05 });
/// let b = Blocking::new(&ns, 0.0, 0.12, 0.0);
/// let at = |off: f32| b.blocks(off.cos(), off.sin());
/// // Towards it (+90°) and up to 89.4° from it: blocked; away from it and across: not decided.
/// assert!(at(1.5) && at(0.01) && !at(0.0) && !at(-1.0));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Blocking {
    n: usize,
    /// `cos φ`, `sin φ`, `φ = bearing(δ) − start`.
    cos_phi: [f64; MAX],
    sin_phi: [f64; MAX],
    /// `cos β + margin + 2|v|/s`: the least `cos θ` that certainly blocks.
    least: [f64; MAX],
}

impl Blocking {
    /// Checks nothing.
    pub const NONE: Blocking = Blocking {
        n: 0,
        cos_phi: [0.0; MAX],
        sin_phi: [0.0; MAX],
        least: [0.0; MAX],
    };

    /// The check for a search from the absolute direction `start` (rad) at target speed `speed`
    /// (m/s) with `cos β = cos_barrier`, over `ns`'s overlapping neighbours (those with a
    /// usable margin: `|δ|` and `speed` above 10⁻⁶, finite values, `|v|` small enough).
    pub fn new(ns: &Neighbours, start: f32, speed: f32, cos_barrier: f32) -> Self {
        let mut b = Blocking::NONE;
        let s = f64::from(speed);
        if !(ns.has_overlap() && s > 1e-6 && s.is_finite()) {
            return b;
        }
        // f32 sine and cosine: 6e-8 more error in cos θ, well within the margin
        let (s0, c0) = start.sin_cos();
        let (s0, c0) = (f64::from(s0), f64::from(c0));
        for (n, _) in ns.overlapping() {
            // squares of f32 values neither overflow nor lose precision in f64
            let (dx, dy) = (f64::from(n.dx), f64::from(n.dy));
            let r = (dx * dx + dy * dy).sqrt();
            let (vx, vy) = (f64::from(n.vx), f64::from(n.vy));
            let v = (vx * vx + vy * vy).sqrt();
            let least = f64::from(cos_barrier) + MARGIN + 2.0 * v / s;
            // `least < 1` also rejects NaN
            if !(r > 1e-6 && r.is_finite() && least < 1.0) || b.n == MAX {
                continue;
            }
            let (ux, uy) = (dx / r, dy / r);
            b.cos_phi[b.n] = ux * c0 + uy * s0;
            b.sin_phi[b.n] = uy * c0 - ux * s0;
            b.least[b.n] = least;
            b.n += 1;
        }
        b
    }

    /// Whether no neighbour is checked (then [`Blocking::blocks`] is always false).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// Whether the candidate at `start + off` is certainly blocked, given `cos off` and
    /// `sin off` (the f32 values of the search's angle table, with the sign of `off`).
    #[inline]
    pub fn blocks(&self, cos_off: f32, sin_off: f32) -> bool {
        let (c, s) = (f64::from(cos_off), f64::from(sin_off));
        (0..self.n).any(|j| self.cos_phi[j] * c + self.sin_phi[j] * s >= self.least[j])
    }
}

#[cfg(test)]
mod tests;
