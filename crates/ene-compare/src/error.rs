//! What can go wrong in a comparison.

use std::path::PathBuf;

use thiserror::Error;

/// A comparison's error.
#[derive(Debug, Error)]
pub enum CompareError {
    /// A strategy id that is not one.
    #[error("no strategy is called {name:?}; these are: {known}")]
    UnknownStrategy {
        /// The id asked for.
        name: String,
        /// The ids there are, comma-separated.
        known: String,
    },
    /// No task's id contains the text asked for.
    #[error("no task's id contains {0:?}")]
    NoTask(String),
    /// Zero seeds.
    #[error("give at least one seed")]
    NoSeeds,
    /// Seeds whose end is past the last `u64`.
    #[error("{count} seeds from {first} run past the last seed there is ({})", u64::MAX - 1)]
    SeedsPastTheEnd {
        /// The first seed asked for.
        first: u64,
        /// How many.
        count: u64,
    },
    /// A run could not be made or failed: what and why.
    #[error("{what}: {reason}")]
    Run {
        /// The task and strategy, or the step that failed.
        what: String,
        /// Why.
        reason: String,
    },
    /// A report file or figure could not be written.
    #[error("{}: {reason}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
}

impl CompareError {
    /// A [`CompareError::Run`] of `what`, for any error.
    pub(crate) fn run(what: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        CompareError::Run {
            what: what.into(),
            reason: reason.to_string(),
        }
    }
}
