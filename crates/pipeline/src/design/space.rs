//! The searched parameter space: the sampled behaviour parameters of a config (each a range in its
//! unit), boxes in it, and the seeded, stateless draws the search makes in it.

use serde::Serialize;

/// One searched parameter: a behaviour parameter the config samples uniformly in `[from, to]`.
///
/// ```
/// use pipeline::design::Dimension;
/// let d = Dimension { name: "safety_margin".into(), unit: "m".into(), from: 0.0, to: 0.5 };
/// assert_eq!(d.at(0.5), 0.25);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Dimension {
    /// The runs-table column (`safety_margin`, `eta`, `tau`, or an oracle's own name).
    pub name: String,
    /// Its unit (`m`, `s`).
    pub unit: String,
    /// Lower end of the sampled range, in `unit`.
    pub from: f64,
    /// Upper end, `> from`.
    pub to: f64,
}

impl Dimension {
    /// The value at normalised coordinate `u` in [0, 1].
    pub fn at(&self, u: f64) -> f64 {
        self.from + u * (self.to - self.from)
    }
}

/// An axis-aligned box in normalised coordinates ([0, 1] per dimension, in the dimensions'
/// order): `lo[k] <= u[k] <= hi[k]`.
///
/// ```
/// use pipeline::design::UnitBox;
/// let b = UnitBox { lo: vec![0.2, 0.0], hi: vec![0.4, 0.5] };
/// assert!((b.volume() - 0.1).abs() < 1e-15);
/// assert!(b.contains(&[0.3, 0.5]) && !b.contains(&[0.5, 0.1]));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnitBox {
    /// Lower corner.
    pub lo: Vec<f64>,
    /// Upper corner.
    pub hi: Vec<f64>,
}

impl UnitBox {
    /// The whole sampled box of `d` dimensions.
    pub fn whole(d: usize) -> UnitBox {
        UnitBox {
            lo: vec![0.0; d],
            hi: vec![1.0; d],
        }
    }

    /// Its volume as a fraction of the sampled box's.
    pub fn volume(&self) -> f64 {
        self.lo.iter().zip(&self.hi).map(|(l, h)| h - l).product()
    }

    /// Whether `u` (normalised) lies in it, borders included.
    pub fn contains(&self, u: &[f64]) -> bool {
        u.iter()
            .zip(self.lo.iter().zip(&self.hi))
            .all(|(x, (l, h))| *l <= *x && *x <= *h)
    }

    /// The box grown by `by` on every side, clipped to [0, 1].
    ///
    /// ```
    /// use pipeline::design::UnitBox;
    /// let b = UnitBox { lo: vec![0.05, 0.5], hi: vec![0.5, 1.0] }.grown(0.1);
    /// assert_eq!((b.lo, b.hi), (vec![0.0, 0.4], vec![0.6, 1.0]));
    /// ```
    pub fn grown(&self, by: f64) -> UnitBox {
        UnitBox {
            lo: self.lo.iter().map(|l| (l - by).max(0.0)).collect(),
            hi: self.hi.iter().map(|h| (h + by).min(1.0)).collect(),
        }
    }

    /// The point at `t` (each in [0, 1]) of the box: `lo + t (hi - lo)`.
    pub fn at(&self, t: &[f64]) -> Vec<f64> {
        t.iter()
            .zip(self.lo.iter().zip(&self.hi))
            .map(|(t, (l, h))| l + t * (h - l))
            .collect()
    }
}

/// SplitMix64's finaliser (Steele et al. 2014): a bijective mix of 64 bits.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// What a draw is for; each stream of draws is keyed by it, so that the search's, the
/// verification's and the candidates' draws never share a key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// The points of the search runs (uniform ones, and the uniform strategy's).
    Search,
    /// The points of the verification runs, uniform in the chosen box.
    Verify,
    /// The candidate pool of one adaptive round.
    Candidates(u32),
    /// The runs of one adaptive round placed uniformly in and around the current best box.
    Inside(u32),
    /// The simulator seeds of the search runs.
    SearchSeed,
    /// The simulator seeds of the verification runs.
    VerifySeed,
}

impl Stream {
    fn code(self) -> u64 {
        match self {
            Stream::Search => 1,
            Stream::Verify => 2,
            Stream::SearchSeed => 3,
            Stream::VerifySeed => 4,
            Stream::Candidates(r) => 16 + 2 * r as u64,
            Stream::Inside(r) => 17 + 2 * r as u64,
        }
    }
}

/// Stateless seeded draws: the value of draw `index` (coordinate `k`) of `stream` depends on
/// the design seed, the stream, the index and the coordinate only, never on the order or the
/// thread that asks, so a design is a pure function of its seed.
///
/// ```
/// use pipeline::design::{Draws, Stream};
/// let d = Draws::new(7);
/// let u = d.unit(Stream::Search, 3, 0);
/// assert!((0.0..1.0).contains(&u));
/// assert_eq!(u, Draws::new(7).unit(Stream::Search, 3, 0));
/// assert_ne!(u, d.unit(Stream::Verify, 3, 0));
/// assert_ne!(d.seed(Stream::SearchSeed, 0), d.seed(Stream::VerifySeed, 0));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Draws {
    seed: u64,
}

impl Draws {
    /// Draws of design seed `seed`.
    pub fn new(seed: u64) -> Draws {
        Draws { seed }
    }

    fn bits(&self, stream: Stream, index: u64, k: u64) -> u64 {
        mix(mix(mix(self.seed) ^ stream.code()) ^ index.wrapping_mul(0x100) ^ k)
    }

    /// A uniform number in [0, 1) (53 random bits).
    pub fn unit(&self, stream: Stream, index: u64, k: usize) -> f64 {
        (self.bits(stream, index, k as u64) >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform point of `d` coordinates in [0, 1).
    pub fn point(&self, stream: Stream, index: u64, d: usize) -> Vec<f64> {
        (0..d).map(|k| self.unit(stream, index, k)).collect()
    }

    /// A 32-bit simulator seed.
    pub fn seed(&self, stream: Stream, index: u64) -> u32 {
        (self.bits(stream, index, 0xFFFF) >> 32) as u32
    }
}
