//! Errors of this crate.

use ene_evolve::EvolveError;
use thiserror::Error;

/// Bad parameters or starting genomes given to a strategy.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BaselineError {
    /// A parameter outside its range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// The starting genome has no weights to search.
    #[error("the starting genome has no weights")]
    NoWeights,
    /// An error of the genome layer.
    #[error(transparent)]
    Evolve(#[from] EvolveError),
}
