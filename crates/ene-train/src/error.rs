//! Errors of this crate.

use ene_evolve::EvolveError;
use plan_core::CoreError;
use thiserror::Error;

/// Bad training parameters, a start population that does not fit the
/// data, or an error of the evolver or the model layer.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrainError {
    /// A parameter outside its range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// A start genome whose shape does not fit the data.
    #[error("start genome {index} does not fit the data: {what}")]
    ShapeMismatch {
        /// Genome position.
        index: usize,
        /// What differs.
        what: String,
    },
    /// An error of the evolver (population size, fitness values, …).
    #[error(transparent)]
    Evolve(#[from] EvolveError),
    /// An error of the model layer (data, shapes, …).
    #[error(transparent)]
    Core(#[from] CoreError),
}
