//! Eugenic mutation: the weaker the genome, the more it changes.

use plan_core::Matrix;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::genome::{ActivationGenes, Genome};
use crate::params::{EvolverParams, WeightMutation};
use crate::random;

/// How strongly a genome's weights are mutated: its normalised fitness
/// and the evolver's weight-mutation threshold (named, so that the two
/// numbers cannot be swapped).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MutationRate {
    /// The genome's normalised fitness, 0 to 1.
    pub nf: f64,
    /// `EvolverParams::weight_mutate_threshold`.
    pub threshold: f64,
}

/// Number of weights mutated in a `len`-element matrix at `rate`:
/// `min(⌊threshold / (nf + ε)⌋, len)`.
///
/// ```
/// use ene_evolve::{weight_mutations, MutationRate};
/// assert_eq!(weight_mutations(MutationRate { nf: 0.5, threshold: 16.0 }, 100), 31);
/// assert_eq!(weight_mutations(MutationRate { nf: 0.0, threshold: 16.0 }, 100), 100);
/// ```
pub fn weight_mutations(rate: MutationRate, len: usize) -> usize {
    let MutationRate { nf, threshold } = rate;
    let n = (threshold / (nf + f64::EPSILON)).floor();
    if n >= len as f64 { len } else { n as usize }
}

/// Gives [`weight_mutations`] uniformly drawn positions of `matrix` new
/// values from U(−1, 1). Positions are drawn with replacement, so at most
/// that many elements change. Returns the number of draws.
pub fn mutate_weights(matrix: &mut Matrix, rate: MutationRate, rng: &mut impl Rng) -> usize {
    let data = matrix.as_mut_slice();
    let n = weight_mutations(rate, data.len());
    for _ in 0..n {
        let at = random::index(rng, data.len());
        data[at] = random::weight(rng);
    }
    n
}

/// Moves every weight of `matrix` by `sigma·N(0, 1)`
/// ([`WeightMutation::Perturb`]'s step for the genome).
///
/// ```
/// use ene_evolve::perturb_weights;
/// use plan_core::Matrix;
/// use rand::SeedableRng;
/// let mut m = Matrix::new(1, 3, vec![0.5, -0.5, 0.0])?;
/// perturb_weights(&mut m, 0.01, &mut rand_chacha::ChaCha8Rng::seed_from_u64(0));
/// let moved: Vec<f32> = m.as_slice().iter().zip([0.5, -0.5, 0.0]).map(|(a, b)| a - b).collect();
/// assert!(moved.iter().all(|d| *d != 0.0 && d.abs() < 0.06));
/// # Ok::<(), plan_core::CoreError>(())
/// ```
pub fn perturb_weights(matrix: &mut Matrix, sigma: f64, rng: &mut impl Rng) {
    for w in matrix.as_mut_slice() {
        let z: f64 = StandardNormal.sample(rng);
        *w = (f64::from(*w) + sigma * z) as f32;
    }
}

/// `max(1, ⌈len / (threshold / (nf + ε))⌉)` rounds; in each, with their
/// probabilities: delete a random activation (never the last), append a
/// random pool activation (unless at
/// [`EvolverParams::max_activations`]), change a random one (the picks as
/// [`Deviations::uniform_indices`](crate::Deviations) says). Per-layer genes (MLP) are
/// only changed.
pub fn mutate_activations(
    genes: &mut ActivationGenes,
    nf: f64,
    params: &EvolverParams,
    rng: &mut impl Rng,
) {
    if genes.is_empty() {
        return;
    }
    let rounds =
        (genes.len() as f64 / (params.activation_mutate_threshold / (nf + f64::EPSILON))).ceil();
    let rounds = (rounds as usize).max(1);
    let uniform = params.deviations.uniform_indices;
    for _ in 0..rounds {
        if genes.can_grow() {
            if random::chance(rng, params.activation_delete_prob) {
                let at = random::index(rng, genes.len());
                genes.remove(at);
            }
            if random::chance(rng, params.activation_add_prob)
                && genes.has_room(params.max_activations)
            {
                genes.push(random::pool_activation(rng, uniform));
            }
        }
        if random::chance(rng, params.activation_change_prob) {
            let at = random::pick(rng, genes.len(), uniform);
            genes.as_mut_slice()[at] = random::pool_activation(rng, uniform);
        }
    }
}

/// A mutated copy of `genome` (normalised fitness `nf`): its weights with
/// probability `weight_mutate_prob` (when `weight_evolve` is on, as
/// [`EvolverParams::weight_mutation`] says), its
/// activations with probability `activation_mutate_prob`. The genome
/// itself is left alone, so parents stay intact for later crossovers.
pub fn mutate<G: Genome>(genome: &G, nf: f64, params: &EvolverParams, rng: &mut impl Rng) -> G {
    let mut m = genome.clone();
    let c = m.chromosomes_mut();
    if params.weight_evolve && random::chance(rng, params.weight_mutate_prob) {
        for matrix in c.matrices_mut() {
            match params.weight_mutation {
                WeightMutation::Redraw => {
                    let threshold = params.weight_mutate_threshold;
                    mutate_weights(matrix, MutationRate { nf, threshold }, rng);
                }
                perturb @ WeightMutation::Perturb { .. } => {
                    perturb_weights(matrix, perturb.sigma(nf), rng);
                }
            }
        }
    }
    if random::chance(rng, params.activation_mutate_prob) {
        mutate_activations(c.activations_mut(), nf, params, rng);
    }
    m
}
