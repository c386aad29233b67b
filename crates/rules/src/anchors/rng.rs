//! Seeding and the few random draws the explainer needs (independent of `rand`'s distributions,
//! so a `rand` upgrade cannot change an anchor).

use rand::Rng;
use rand_pcg::Pcg64;

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The generator of point `index` of a run seeded with `seed`: PCG-XSL-RR 128/64 with state
/// `splitmix64(seed) · 2^64 + splitmix64(seed + 1)` and stream `index`, so every point has its own
/// stream and the result does not depend on which thread explains it, or in which order.
pub fn point_rng(seed: u64, index: u64) -> Pcg64 {
    let hi = splitmix64(seed) as u128;
    let lo = splitmix64(seed.wrapping_add(1)) as u128;
    Pcg64::new((hi << 64) | lo, index as u128)
}

/// The generator of the validity checks of point `index`: the same construction with the seed
/// xor-ed with a constant ("VALIDATE" in ASCII), so the checks' samples are independent of the
/// search's and adding the check leaves the search's draws unchanged.
pub fn validation_rng(seed: u64, index: u64) -> Pcg64 {
    point_rng(seed ^ 0x5641_4c49_4441_5445, index)
}

/// Uniform integer in 0..n (n ≥ 1), Lemire's multiply-and-reject on 64-bit draws (unbiased).
#[inline]
pub fn below<R: Rng>(rng: &mut R, n: usize) -> usize {
    let n = n as u64;
    let threshold = n.wrapping_neg() % n;
    loop {
        let m = (rng.next_u64() as u128) * (n as u128);
        if (m as u64) >= threshold {
            return (m >> 64) as usize;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Property (no reference value needed): draws stay in range and cover all values.
    #[test]
    fn below_is_in_range_and_covers() {
        let mut rng = point_rng(1, 2);
        let mut seen = [false; 7];
        for _ in 0..1000 {
            let v = below(&mut rng, 7);
            seen[v] = true;
        }
        assert!(seen.iter().all(|&s| s));
    }
}
