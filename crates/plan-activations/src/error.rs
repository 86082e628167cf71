//! Errors of this crate.

use thiserror::Error;

/// What can go wrong when naming activations or transforming a batch.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ActivationError {
    /// A name that is not in the pool. The message lists every valid name.
    #[error("unknown activation `{name}`; valid names are: {valid}")]
    UnknownName {
        /// The name as given.
        name: String,
        /// The valid names, comma separated.
        valid: String,
    },
    /// A repeat count (`sine×N`) that is not a whole number of at least 1.
    #[error("`{part}`: a repeat count must be a whole number of at least 1, as in `sine×3`")]
    BadRepeat {
        /// The part as given.
        part: String,
    },
    /// A potentiation needs at least one activation.
    #[error("a potentiation needs at least one activation")]
    EmptyPotentiation,
    /// The batch buffer does not hold a whole number of rows of `n_features`.
    #[error("batch of {len} values is not a whole number of rows of {n_features} features")]
    RaggedBatch {
        /// Length of the input buffer.
        len: usize,
        /// Features per row.
        n_features: usize,
    },
    /// Input and output buffers differ in length.
    #[error("output buffer holds {output} values, input holds {input}")]
    OutputLength {
        /// Length of the input buffer.
        input: usize,
        /// Length of the output buffer.
        output: usize,
    },
}
