//! ENE for a genome of your own: a linear regression's weights, evolved by
//! ask/tell against the mean squared error, with no PLAN anywhere.
//!
//!     cargo run --release -p ene-evolve --example own_genome
//!
//! The genome wraps [`Chromosomes`] (one 1 × 3 weight matrix; its
//! activation genes are unused here) and implements [`Genome`]; the
//! operators and the evolver need nothing more. Mutation replaces a weight
//! with a fresh U(−1, 1) draw instead of nudging it, so the search finds
//! the neighbourhood of the answer fast and then refines it slowly: the
//! error stalls near 0.003 here.

use ene_evolve::{ActivationGenes, AskTell, Chromosomes, EvolverParams, Genome, random_weight};
use plan_core::Matrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The weights of `y = w · x`.
#[derive(Debug, Clone)]
struct Regression {
    chromosomes: Chromosomes,
}

impl Genome for Regression {
    fn chromosomes(&self) -> &Chromosomes {
        &self.chromosomes
    }

    fn chromosomes_mut(&mut self) -> &mut Chromosomes {
        &mut self.chromosomes
    }
}

impl Regression {
    fn random(rng: &mut impl Rng) -> Result<Self, Box<dyn std::error::Error>> {
        let w = Matrix::new(1, 3, (0..3).map(|_| random_weight(rng)).collect())?;
        Ok(Self {
            chromosomes: Chromosomes::new(vec![w], ActivationGenes::PerLayer(vec![]))?,
        })
    }

    fn weights(&self) -> &[f32] {
        self.chromosomes.matrices()[0].as_slice()
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Data from y = 0.5·x₀ − 0.8·x₁ + 0.1·x₂, with a little noise.
    let truth = [0.5f32, -0.8, 0.1];
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let samples: Vec<([f32; 3], f32)> = (0..200)
        .map(|_| {
            let x = [(); 3].map(|()| rng.random_range(-1.0f32..1.0));
            let y = x.iter().zip(&truth).map(|(a, b)| a * b).sum::<f32>();
            (x, y + rng.random_range(-0.01f32..0.01))
        })
        .collect();
    let mse = |g: &Regression| -> f64 {
        let w = g.weights();
        let total: f64 = samples
            .iter()
            .map(|(x, y)| {
                let p: f32 = x.iter().zip(w).map(|(a, b)| a * b).sum();
                f64::from((p - y) * (p - y))
            })
            .sum();
        total / samples.len() as f64
    };

    let population = (0..40)
        .map(|_| Regression::random(&mut rng))
        .collect::<Result<Vec<_>, _>>()?;
    let mut search = AskTell::new(population, EvolverParams::default(), 11)?;
    for generation in 0..60 {
        // Fitness is maximised: the negative error.
        let fitness: Vec<f64> = search.ask().iter().map(|g| -mse(g)).collect();
        search.tell(&fitness)?;
        if generation % 10 == 0 {
            let (_, best) = search.best().ok_or("told at least once")?;
            println!("generation {generation:>2}  best mse {:.5}", -best);
        }
    }
    let (best, fitness) = search.best().ok_or("told at least once")?;
    println!(
        "best weights {:?} (truth {truth:?}), mse {:.5}",
        best.weights(),
        -fitness
    );
    Ok(())
}
