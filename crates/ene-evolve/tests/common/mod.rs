//! Genomes for the tests: plain [`Chromosomes`] of a PLAN shape (one
//! matrix, a potentiation) and of an MLP shape (a matrix per layer, one
//! activation per hidden layer), drawn as `ene-train`'s genomes draw them.

#![allow(dead_code, clippy::unwrap_used)]

use ene_evolve::{ActivationGenes, Chromosomes, random_activation, random_weight};
use plan_activations::Activation;
use plan_core::Matrix;
use rand::Rng;

fn random_matrix(rows: usize, cols: usize, rng: &mut impl Rng) -> Matrix {
    Matrix::new(
        rows,
        cols,
        (0..rows * cols).map(|_| random_weight(rng)).collect(),
    )
    .unwrap()
}

/// Random `rows × cols` weights, then one random activation.
pub fn plan(rows: usize, cols: usize, rng: &mut impl Rng) -> Chromosomes {
    let w = random_matrix(rows, cols, rng);
    Chromosomes::new(
        vec![w],
        ActivationGenes::Potentiation(vec![random_activation(rng)]),
    )
    .unwrap()
}

/// Random layers of `sizes` (inputs, hidden…, outputs) and random hidden
/// activations.
pub fn mlp(sizes: &[usize], rng: &mut impl Rng) -> Chromosomes {
    let layers = sizes
        .windows(2)
        .map(|w| random_matrix(w[1], w[0], rng))
        .collect();
    let acts = (0..sizes.len() - 2)
        .map(|_| random_activation(rng))
        .collect();
    Chromosomes::new(layers, ActivationGenes::PerLayer(acts)).unwrap()
}

/// What the tests read of a genome.
pub trait Parts {
    /// The first (PLAN: only) weight matrix.
    fn weights(&self) -> &Matrix;
    /// The activation genes.
    fn genes(&self) -> &[Activation];
}

impl Parts for Chromosomes {
    fn weights(&self) -> &Matrix {
        &self.matrices()[0]
    }

    fn genes(&self) -> &[Activation] {
        self.activations().as_slice()
    }
}
