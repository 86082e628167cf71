//! Evolves PLAN genomes (weights and potentiation) on a toy problem that a
//! linear model cannot solve, and prints the best fitness per generation.
//!
//!     cargo run --release -p ene-train --example evolve_toy
//!
//! The data: points in [−2, 2]², class 1 inside the circle of radius 1.2.
//! Fitness is WALS (accuracy and cross-entropy) on the data.

use ene_evolve::{Evolver, EvolverParams, Genome, evaluate_parallel};
use ene_fitness::{Scored, WalsWeights, accuracy, categorical_crossentropy, wals};
use ene_train::PlanGenome;
use plan_core::{Classes, Classifier, Label, Matrix};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let n = 400;
    let x: Vec<f32> = (0..2 * n).map(|_| rng.random_range(-2.0f32..2.0)).collect();
    let targets: Vec<usize> = x
        .chunks(2)
        .map(|p| usize::from(p[0] * p[0] + p[1] * p[1] < 1.44))
        .collect();
    let x = Matrix::new(n, 2, x)?;
    let classes = Classes::new(vec![Label::Int(0), Label::Int(1)])?;

    // Fitness: WALS of the genome's model on the data (0 if it cannot score).
    let score = |g: &PlanGenome| -> Result<(f64, f64), Box<dyn std::error::Error>> {
        let model = g.to_model(None, classes.clone())?;
        let proba = model.predict_proba(&x)?;
        let scored = Scored::new(&targets, proba.as_slice(), 2)?;
        let acc = accuracy(&scored);
        Ok((
            wals(
                acc,
                categorical_crossentropy(&scored),
                WalsWeights::default(),
            ),
            acc,
        ))
    };
    let fitness = |g: &PlanGenome| score(g).map_or(0.0, |s| s.0);

    let mut population: Vec<PlanGenome> = (0..50)
        .map(|_| PlanGenome::random(2, 2, &mut rng))
        .collect::<Result<_, _>>()?;
    let mut evolver = Evolver::new(EvolverParams::default(), 42);
    println!("generation  best fitness  accuracy  potentiation");
    for generation in 0..40 {
        let scores = evaluate_parallel(&population, fitness);
        let best = (0..scores.len())
            .max_by(|&a, &b| scores[a].total_cmp(&scores[b]))
            .unwrap_or(0);
        let (_, acc) = score(&population[best]).map_err(|e| e.to_string())?;
        if generation % 5 == 0 || generation == 39 {
            println!(
                "{generation:>10}  {:>12.4}  {acc:>8.3}  {}",
                scores[best],
                population[best].potentiation()
            );
        }
        population = evolver.next_generation(&population, &scores)?;
    }
    let genes = population[0].chromosomes().activations().len();
    println!("the best genome carries {genes} activation(s)");
    Ok(())
}
