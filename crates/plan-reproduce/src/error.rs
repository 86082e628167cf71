//! What can go wrong in reproducing the paper.

use std::path::PathBuf;

use thiserror::Error;

/// An error of the report's experiments.
#[derive(Debug, Error)]
pub enum ReproduceError {
    /// An experiment or a section could not run: which, and why.
    #[error("{what}: {reason}")]
    Run {
        /// The experiment, section or step.
        what: String,
        /// Why.
        reason: String,
    },
    /// A report, log or figure could not be read or written.
    #[error("{}: {reason}", path.display())]
    File {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A report lacks what it must hold (`check`); the reason names the
    /// report.
    #[error("{reason}")]
    Check {
        /// The report.
        path: PathBuf,
        /// What is missing or wrong.
        reason: String,
    },
}

impl ReproduceError {
    /// The error of step `what`, from the reason it failed.
    pub(crate) fn step(what: &'static str) -> impl FnOnce(String) -> ReproduceError {
        move |reason| ReproduceError::Run {
            what: what.into(),
            reason,
        }
    }
}

/// The xtask's commands report errors as one line of text.
impl From<ReproduceError> for String {
    fn from(e: ReproduceError) -> Self {
        e.to_string()
    }
}
