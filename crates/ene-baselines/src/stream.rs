//! Seeded normal draws: one ChaCha stream per (seed, generation), so a run
//! is the same on any number of threads.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// `n` standard normal draws of generation `generation` of run `seed`, for
/// sample `index`.
pub(crate) fn normals(seed: u64, generation: u64, index: usize, n: usize) -> Vec<f64> {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&generation.to_le_bytes());
    key[16..24].copy_from_slice(&(index as u64).to_le_bytes());
    // A tag of this crate, so these streams never equal ene-evolve's.
    key[24..].copy_from_slice(b"baseline");
    let mut rng = ChaCha8Rng::from_seed(key);
    (0..n).map(|_| StandardNormal.sample(&mut rng)).collect()
}
