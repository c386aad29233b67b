//! navground's random source: `std::mt19937` seeded with the run index and libstdc++'s
//! `uniform_real_distribution<float>` (one 32-bit draw per sample).

use rand_mt::Mt;

/// The world generator of one run (`std::mt19937(seed)`).
pub struct WorldRng {
    mt: Mt,
}

impl WorldRng {
    /// Seeds like `std::mt19937(seed)`.
    pub fn new(seed: u32) -> Self {
        Self { mt: Mt::new(seed) }
    }

    /// One raw tempered 32-bit output.
    pub fn next_u32(&mut self) -> u32 {
        self.mt.next_u32()
    }

    /// `uniform_real_distribution<float>(a, b)`: `r = f32(u) / 2^32` (clamped below 1), then
    /// `r * (b - a) + a`, all in f32.
    pub fn uniform_f32(&mut self, a: f32, b: f32) -> f32 {
        let mut r = self.next_u32() as f32 / 4_294_967_296.0f32;
        if r >= 1.0 {
            r = f32::from_bits(1.0f32.to_bits() - 1);
        }
        r * (b - a) + a
    }
}
