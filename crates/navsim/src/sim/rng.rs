//! navground's random source: `std::mt19937` seeded with the run index and libstdc++'s
//! `uniform_real_distribution<float>` (one 32-bit draw per sample).

use rand_mt::Mt;

/// The world generator of one run (`std::mt19937(seed)`).
///
/// ```
/// use navsim::sim::rng::WorldRng;
///
/// // The same seed gives the same stream.
/// let (mut a, mut b) = (WorldRng::new(42), WorldRng::new(42));
/// assert_eq!(a.uniform_f32(-1.9, 1.9), b.uniform_f32(-1.9, 1.9));
/// assert_eq!(a.next_u32(), b.next_u32());
/// ```
pub struct WorldRng {
    mt: Mt,
}

impl WorldRng {
    /// Seeds like `std::mt19937(seed)`.
    ///
    /// ```
    /// use navsim::sim::rng::WorldRng;
    ///
    /// // The C++ standard's check of mt19937: default seed 5489, the 10000th output is 4123659995.
    /// let mut rng = WorldRng::new(5489);
    /// let last = (0..10_000).map(|_| rng.next_u32()).last();
    /// assert_eq!(last, Some(4_123_659_995));
    /// ```
    pub fn new(seed: u32) -> Self {
        Self { mt: Mt::new(seed) }
    }

    /// One raw tempered 32-bit output.
    ///
    /// ```
    /// use navsim::sim::rng::WorldRng;
    ///
    /// // mt19937's first output for the default seed 5489.
    /// assert_eq!(WorldRng::new(5489).next_u32(), 3_499_211_612);
    /// ```
    pub fn next_u32(&mut self) -> u32 {
        self.mt.next_u32()
    }

    /// `uniform_real_distribution<float>(a, b)`: `r = f32(u) / 2^32` (clamped below 1), then
    /// `r * (b - a) + a`, all in f32.
    ///
    /// ```
    /// use navsim::sim::rng::WorldRng;
    ///
    /// // Seed 5489 first draws 3499211612, which rounds to the f32 3499211520 (f32 steps are 256
    /// // there); divided by 2^32 (exact) that is 0.8147236...
    /// let r = WorldRng::new(5489).uniform_f32(0.0, 1.0);
    /// assert_eq!(r, 3_499_211_520.0f32 / 4_294_967_296.0);
    /// // On [-1, 1): r * 2 - 1.
    /// let x = WorldRng::new(5489).uniform_f32(-1.0, 1.0);
    /// assert_eq!(x, r * 2.0 - 1.0);
    /// ```
    pub fn uniform_f32(&mut self, a: f32, b: f32) -> f32 {
        let mut r = self.next_u32() as f32 / 4_294_967_296.0f32;
        if r >= 1.0 {
            r = f32::from_bits(1.0f32.to_bits() - 1);
        }
        r * (b - a) + a
    }
}
