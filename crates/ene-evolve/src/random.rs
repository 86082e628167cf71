//! Seeded random streams and the draws the operators make.

use plan_activations::Activation;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What a stream is for, so streams of one generation never coincide.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Purpose {
    Child = 1,
    Mutant = 2,
    Mirror = 3,
}

/// The random stream of one (seed, generation, index, purpose): a ChaCha
/// key made of the four numbers. Each child and mutant has its own stream,
/// so a generation is the same whichever thread makes which genome.
pub(crate) fn stream(seed: u64, generation: u64, index: usize, purpose: Purpose) -> ChaCha8Rng {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    key[8..16].copy_from_slice(&generation.to_le_bytes());
    key[16..24].copy_from_slice(&(index as u64).to_le_bytes());
    key[24..].copy_from_slice(&(purpose as u64).to_le_bytes());
    ChaCha8Rng::from_seed(key)
}

/// True with probability `p` (`p` in [0, 1]; 0 never, 1 always).
pub(crate) fn chance(rng: &mut impl Rng, p: f64) -> bool {
    rng.random::<f64>() < p
}

/// A uniform index in `0..n` (every index reachable, the last included).
pub(crate) fn index(rng: &mut impl Rng, n: usize) -> usize {
    rng.random_range(0..n)
}

/// An index in `0..n` as a pick of the operators draws it: uniform over
/// all `n`, or (`uniform` off, the reference's `int(uniform(0, n−1))`)
/// `⌊U·(n−1)⌋`, which never picks the last.
pub(crate) fn pick(rng: &mut impl Rng, n: usize, uniform: bool) -> usize {
    if uniform {
        index(rng, n)
    } else {
        ((rng.random::<f64>() * (n.saturating_sub(1)) as f64) as usize).min(n.saturating_sub(1))
    }
}

/// An activation of the pool, picked as [`pick`] does.
pub(crate) fn pool_activation(rng: &mut impl Rng, uniform: bool) -> Activation {
    Activation::ALL[pick(rng, Activation::ALL.len(), uniform)]
}

/// A uniform weight in [−1, 1), the draw of a random genome's weights.
pub fn weight(rng: &mut impl Rng) -> f32 {
    rng.random_range(-1.0f32..1.0)
}

/// A uniform activation of the pool, the draw of a random gene.
pub fn activation(rng: &mut impl Rng) -> Activation {
    pool_activation(rng, true)
}
