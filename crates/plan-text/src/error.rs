//! Errors of this crate.

use plan_core::CoreError;
use thiserror::Error;

/// Bad text input, options or corpus files.
#[derive(Debug, Error)]
pub enum TextError {
    /// An option outside its valid range, or options that contradict.
    #[error("invalid option {name}: {reason}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// Why it is invalid.
        reason: String,
    },
    /// Every term was removed (or there were none to begin with).
    #[error("{0}")]
    EmptyVocabulary(&'static str),
    /// Features of another count than the vectoriser or selection knows.
    #[error("expected {expected} features, found {found}")]
    FeatureCount {
        /// What the fitted step has.
        expected: usize,
        /// What was given.
        found: usize,
    },
    /// A negative feature value where counts or frequencies are needed.
    #[error("chi-squared needs non-negative features; row {row}, column {col} is {value}")]
    Negative {
        /// Sample.
        row: usize,
        /// Feature.
        col: usize,
        /// The value.
        value: f32,
    },
    /// A corpus file that cannot be read or is not in its format.
    #[error("{path}: {reason}")]
    Corpus {
        /// The file or folder.
        path: String,
        /// What is wrong.
        reason: String,
    },
    /// A matrix or label error of plan-core.
    #[error(transparent)]
    Core(#[from] CoreError),
}
