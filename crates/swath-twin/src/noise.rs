//! Reproducible randomness for the simulated devices.
//!
//! Every random draw comes from a `ChaCha8Rng` seeded from the model's seed and the position of
//! the draw in the data (profile sequence number, chunk of samples), never from a shared
//! stream. So results are identical bit for bit however rayon schedules the work, and two
//! runs with the same seed give the same data.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// Samples drawn from one RNG in a profile: the unit of parallel work.
pub const CHUNK_SAMPLES: usize = 64;

/// SplitMix64 finaliser: a bijective 64-bit mix, so nearby inputs give unrelated seeds.
pub fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The RNG for chunk `chunk` of profile `seq` of a device seeded with `seed`.
pub fn chunk_rng(seed: u64, seq: u64, chunk: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(mix64(mix64(seed ^ mix64(seq)) ^ chunk))
}

/// A standard normal draw (mean 0, σ 1).
pub fn gauss(rng: &mut impl Rng) -> f64 {
    rng.sample::<f64, _>(StandardNormal)
}

/// True with probability `p` (p ≤ 0 never, p ≥ 1 always).
pub fn chance(rng: &mut impl Rng, p: f64) -> bool {
    rng.random::<f64>() < p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbouring_chunks_get_different_streams() {
        let a: u64 = chunk_rng(1, 2, 3).random();
        let b: u64 = chunk_rng(1, 2, 4).random();
        let c: u64 = chunk_rng(1, 3, 3).random();
        let again: u64 = chunk_rng(1, 2, 3).random();
        assert_ne!(a, b);
        assert_ne!(a, c);
        assert_eq!(a, again);
    }
}
