//! # ene-evolve
//!
//! ENE, Eugenic NeuroEvolution: a genetic algorithm whose crossover and
//! mutation are driven by normalised fitness, so strong genomes pass on
//! more and change less, and weak ones pass on less and change more.
//!
//! - [`Genome`] exposes a genome's [`Chromosomes`] (weight matrices and
//!   activation genes). The operators are written once against it and serve
//!   [`PlanGenome`] (one classes × features matrix + a potentiation) and
//!   [`MlpGenome`] (a matrix per layer + an activation per hidden layer).
//! - The operators are public functions, usable on their own:
//!   [`normalize_fitness`], [`select_second_parent`],
//!   [`first_parent_dominates`], [`crossover_block`] / [`tpm_crossover`] /
//!   [`crossover`], and [`mutate_weights`] / [`mutate_activations`] /
//!   [`mutate`].
//! - [`Evolver::next_generation`] makes the next population (SPEC §4);
//!   [`AskTell`] is the same loop for callers who own the evaluation, and
//!   [`evaluate_parallel`] scores a population with rayon.
//! - [`EvolverParams`] is a validated builder with the paper's defaults and
//!   strategies.
//! - [`train_plan`] trains a PLAN model in every mode of the paper
//!   ([`Mode`]: cumulative, activations, weights, weights-fit-start) and
//!   [`train_mlp`] an MLP, from a validated [`TrainParams`], telling an
//!   [`Observer`] about each generation and returning the model with its
//!   history ([`Trained`]). `docs/TRAINING.md` explains the modes, the
//!   overfitting guards and what was measured.
//!
//! Randomness is seeded `rand_chacha`; every child and mutant of a
//! generation has its own stream, keyed by (seed, generation, index), so a
//! run is bit-identical on any number of threads. Where the reference
//! implementation is broken (a crossover whose fitness scaling never acts,
//! an endless loop on one-row matrices, parents mutated in place, a last
//! index never drawn, random numbers when all fitness values are equal) we
//! do what the paper describes; `docs/DEVIATIONS.md` lists each case.
//!
//! ```
//! use ene_evolve::{evaluate_parallel, Evolver, EvolverParams, Genome, PlanGenome};
//! use rand::SeedableRng;
//!
//! // Evolve 2×3 PLAN genomes towards weights that are all 0.5.
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
//! let mut population: Vec<PlanGenome> = (0..20).map(|_| PlanGenome::random(2, 3, &mut rng)).collect();
//! let fitness = |g: &PlanGenome| -> f64 {
//!     -g.weights().as_slice().iter().map(|w| f64::from((w - 0.5).abs())).sum::<f64>()
//! };
//! let mut evolver = Evolver::new(EvolverParams::default(), 42);
//! let start = evaluate_parallel(&population, fitness).into_iter().fold(f64::MIN, f64::max);
//! for _ in 0..30 {
//!     let scores = evaluate_parallel(&population, fitness);
//!     population = evolver.next_generation(&population, &scores)?;
//! }
//! let end = evaluate_parallel(&population, fitness).into_iter().fold(f64::MIN, f64::max);
//! assert!(end >= start); // the best genome is kept, so the best never gets worse
//! # Ok::<(), ene_evolve::EvolveError>(())
//! ```

mod crossover;
mod error;
mod evolver;
mod genome;
mod mlp_genome;
mod mutation;
mod normalize;
mod params;
mod plan_genome;
mod random;
mod selection;
mod train;

pub use crossover::{Block, crossover, crossover_block, tpm_crossover};
pub use error::EvolveError;
pub use evolver::{AskTell, Evolver, check_population, evaluate_parallel};
pub use genome::{ActivationGenes, Chromosomes, Genome};
pub use mlp_genome::MlpGenome;
pub use mutation::{mutate, mutate_activations, mutate_weights, weight_mutations};
pub use normalize::normalize_fitness;
pub use params::{EvolverParams, EvolverParamsBuilder, Policy, Strategy};
pub use plan_genome::PlanGenome;
pub use selection::{first_parent_dominates, select_second_parent};

/// The training guide's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/TRAINING.md")]
struct TrainingGuideExample;
pub use train::{
    FIT_START_POPULATION, GenerationRecord, MlpShape, Mode, Observer, Silent, StopReason,
    TrainParams, TrainParamsBuilder, Trained, train_mlp, train_plan,
};
