//! # ene-evolve
//!
//! ENE, Eugenic NeuroEvolution: a genetic algorithm whose crossover and
//! mutation are driven by normalised fitness, so strong genomes pass on
//! more and change less, and weak ones pass on less and change more.
//!
//! This crate is the algorithm alone, for any genome; it knows nothing of
//! PLAN training (that is `ene-train`, built on it) or of control tasks
//! (`ene-control`).
//!
//! - [`Genome`] exposes a genome's [`Chromosomes`] (weight matrices and
//!   [`ActivationGenes`]: a growable potentiation, or one activation per
//!   layer). The operators are written once against it; `Chromosomes` is
//!   itself a genome, and `ene-train`'s PLAN and MLP genomes wrap it.
//! - The operators are public functions, usable on their own:
//!   [`normalize_fitness`], [`select_second_parent`],
//!   [`first_parent_dominates`], [`crossover_block`] / [`tpm_crossover`] /
//!   [`crossover`], and [`mutate_weights`] / [`mutate_activations`] /
//!   [`mutate`]; [`random_weight`] and [`random_activation`] are the draws
//!   they make, for building random genomes.
//! - [`Evolver::next_generation`] makes the next population (ALGORITHM.md §4);
//!   [`AskTell`] is the same loop for callers who own the evaluation, and
//!   [`evaluate_parallel`] scores a population with rayon.
//! - [`Search`] is the one ask/tell interface of every strategy: ENE's
//!   `AskTell` implements it, and `ene-baselines` adds CMA-ES and ARS over
//!   [`Chromosomes::flat_weights`], so a caller switches with one line.
//!   [`Deviations`] switches each of our departures from the reference's
//!   operators, to run the reference's semantics; [`BlockScale`] says
//!   what scales a crossover block (relative to the best suits tasks
//!   whose every return is negative). Beyond the paper,
//!   [`WeightMutation::Perturb`] mutates weights by Gaussian steps (fixed,
//!   or scaled over the run by a success rule, [`StepScale`]) instead of
//!   redrawing them, [`FitnessShaping::Ranks`] normalises fitness by
//!   rank ([`rank_fitness`], [`perturb_weights`]), and
//!   [`Recombination::Weighted`] makes every child from the good half's
//!   mean weighted by rank ([`recombination_weights`]), moved by a step
//!   that adapts over the run; all three are off by default.
//! - [`EvolverParams`] is built by a builder with the paper's defaults and
//!   validated by `build()`; [`Strategy`] presets the selection
//!   probabilities and [`ParentPolicy`] picks the first parent.
//!
//! Randomness is seeded `rand_chacha`; every child and mutant of a
//! generation has its own stream, keyed by (seed, generation, index), so a
//! run is bit-identical on any number of threads. Where the reference
//! implementation is broken (a crossover whose fitness scaling never acts,
//! an endless loop on one-row matrices, parents mutated in place, a last
//! index never drawn, a last row and column never crossed over, random
//! numbers when all fitness values are equal) we
//! do what the paper describes; `docs/DEVIATIONS.md` lists each case.
//!
//! ```
//! use ene_evolve::{
//!     evaluate_parallel, random_activation, random_weight, ActivationGenes, Chromosomes,
//!     Evolver, EvolverParams, Genome,
//! };
//! use plan_core::Matrix;
//! use rand::SeedableRng;
//!
//! // Evolve 2×3 weight matrices (with a potentiation that plays no part
//! // here) towards weights that are all 0.5.
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
//! let mut population = (0..20)
//!     .map(|_| {
//!         let w = Matrix::new(2, 3, (0..6).map(|_| random_weight(&mut rng)).collect())?;
//!         Chromosomes::new(vec![w], ActivationGenes::Potentiation(vec![random_activation(&mut rng)]))
//!     })
//!     .collect::<Result<Vec<_>, _>>()?;
//! let distance = |g: &Chromosomes| -> f64 {
//!     g.matrices()[0].as_slice().iter().map(|w| f64::from((w - 0.5).abs())).sum()
//! };
//! let fitness = |g: &Chromosomes| -distance(g);
//! let mut evolver = Evolver::new(EvolverParams::default(), 42);
//! let start = evaluate_parallel(&population, fitness).into_iter().fold(f64::MIN, f64::max);
//! for _ in 0..50 {
//!     let scores = evaluate_parallel(&population, fitness);
//!     population = evolver.next_generation(&population, &scores)?;
//! }
//! let end = evaluate_parallel(&population, fitness).into_iter().fold(f64::MIN, f64::max);
//! // The best genome's summed distance from 0.5 shrank to under half.
//! assert!(-end < 0.5 * -start, "{start} → {end}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod crossover;
mod error;
mod evolver;
mod genome;
mod mutation;
mod normalize;
mod params;
mod random;
mod recombination;
mod search;
mod selection;

pub use crossover::{Block, Parents, crossover, crossover_block, tpm_crossover};
pub use error::EvolveError;
pub use evolver::{AskTell, AskTellState, Evolver, StepScale, check_population, evaluate_parallel};
pub use genome::{ActivationGenes, Chromosomes, Genome};
pub use mutation::{
    MutationRate, mutate, mutate_activations, mutate_weights, perturb_weights, weight_mutations,
};
pub use normalize::{normalize_fitness, rank_fitness};
pub use params::{
    BlockScale, Deviations, EvolverParams, EvolverParamsBuilder, FitnessShaping, MIN_STEP_SCALE,
    ParentPolicy, RECOMBINE_MAX_ACTIVATIONS, RECOMBINE_MIN_STEP, RECOMBINE_SIGMA, Recombination,
    Strategy, WeightMutation,
};
pub use random::{activation as random_activation, weight as random_weight};
pub use recombination::{StepSizeConstants, keep_better_siblings, recombination_weights};
pub use search::Search;
pub use selection::{first_parent_dominates, select_second_parent};

/// The deviations page's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/DEVIATIONS.md")]
struct DeviationsExample;
