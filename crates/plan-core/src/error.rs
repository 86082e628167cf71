//! Errors of this crate.

use plan_activations::ActivationError;
use thiserror::Error;

use crate::labels::Label;

/// Bad input to a model or a data preparation step.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CoreError {
    /// No samples, or no features.
    #[error("empty data: {0}")]
    Empty(&'static str),
    /// A buffer or matrix has the wrong size.
    #[error("shape mismatch in {what}: expected {expected}, found {found}")]
    ShapeMismatch {
        /// What was being checked.
        what: &'static str,
        /// The size required.
        expected: usize,
        /// The size given.
        found: usize,
    },
    /// A NaN or infinite feature value.
    #[error("non-finite value {value} at row {row}, column {col}")]
    NonFinite {
        /// Sample index.
        row: usize,
        /// Feature index.
        col: usize,
        /// The value.
        value: f32,
    },
    /// Training data with fewer than two classes.
    #[error("training data has only one class ({0}); a classifier needs at least two")]
    SingleClass(Label),
    /// A label that the model was not trained on.
    #[error("label `{0}` is not one of the model's classes")]
    UnknownClass(Label),
    /// A parameter outside its valid range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Why it is invalid.
        reason: String,
    },
    /// Exact update needs the raw class sums, which only a cumulative fit has.
    #[error("this model was not fitted by the cumulative rule, so it has no raw sums to update")]
    NotCumulative,
    /// An activation error (unknown name, empty potentiation, bad batch).
    #[error(transparent)]
    Activation(#[from] ActivationError),
}
