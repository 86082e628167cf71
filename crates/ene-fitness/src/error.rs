//! Errors of this crate.

use thiserror::Error;

/// Bad input to a metric.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitnessError {
    /// No samples to score.
    #[error("no samples to score")]
    Empty,
    /// A buffer does not have the length the shapes imply.
    #[error("{what}: expected {expected} values, found {found}")]
    ShapeMismatch {
        /// Which buffer.
        what: &'static str,
        /// Length the shapes imply.
        expected: usize,
        /// Length given.
        found: usize,
    },
    /// A class index at or beyond the number of classes.
    #[error(
        "class index {index} at sample {sample} is not below the number of classes {n_classes}"
    )]
    ClassOutOfRange {
        /// Sample position.
        sample: usize,
        /// The index found.
        index: usize,
        /// Number of classes.
        n_classes: usize,
    },
    /// A NaN or infinite value where a probability or score was expected.
    #[error("non-finite value {value} at position {position} of {what}")]
    NonFinite {
        /// Which buffer.
        what: &'static str,
        /// Position in the buffer.
        position: usize,
        /// The value.
        value: f64,
    },
    /// An impact weight that is negative or not finite.
    #[error("{what} must be finite and non-negative, found {value}")]
    BadImpact {
        /// Which weight.
        what: &'static str,
        /// The value.
        value: f64,
    },
}
