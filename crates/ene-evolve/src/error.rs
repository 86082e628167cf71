//! Errors of this crate.

use plan_core::CoreError;
use thiserror::Error;

/// Bad parameters or populations given to the evolver.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EvolveError {
    /// A probability outside [0, 1] (or NaN).
    #[error("{name} must be a probability in [0, 1], found {value}")]
    Probability {
        /// Parameter name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter outside its range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// No genomes.
    #[error("the population is empty")]
    EmptyPopulation,
    /// ENE splits the population into a good and a bad half.
    #[error("the population size must be even, found {0}")]
    OddPopulation(usize),
    /// One fitness value per genome is needed.
    #[error("{found} fitness values for {expected} genomes")]
    FitnessLength {
        /// Genomes.
        expected: usize,
        /// Fitness values given.
        found: usize,
    },
    /// A NaN or infinite fitness value.
    #[error("fitness of genome {index} is not finite ({value})")]
    NonFiniteFitness {
        /// Genome position.
        index: usize,
        /// The value.
        value: f64,
    },
    /// Genomes of one population must have the same chromosome shapes.
    #[error("genome {index} differs in shape from genome 0: {what}")]
    ShapeMismatch {
        /// Genome position.
        index: usize,
        /// What differs.
        what: String,
    },
    /// An error from the model layer (building a genome's model).
    #[error(transparent)]
    Core(#[from] CoreError),
}
