//! Errors of this crate.

use std::path::PathBuf;

use plan_core::CoreError;
use thiserror::Error;

/// A fixture file that could not be read or parsed.
#[derive(Debug, Error)]
pub enum FixtureError {
    /// The file could not be opened or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A malformed line.
    #[error("{path}:{line}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: u64,
        /// What is wrong.
        message: String,
    },
    /// A labelled CSV file that could not be read (see `plan_io::read_csv`).
    #[error(transparent)]
    Csv(#[from] plan_io::CsvError),
    /// The parsed data is not a valid data set.
    #[error("{path}: {source}")]
    Data {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: CoreError,
    },
}
