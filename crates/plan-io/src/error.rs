//! Errors of this crate: one type for model files, one for CSV data.

use std::path::PathBuf;

use plan_core::CoreError;
use thiserror::Error;

/// Why a model file could not be written or read. Loading never panics
/// and never returns a model when any of these applies.
#[derive(Debug, Error)]
pub enum ModelFileError {
    /// The file could not be opened, read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is empty.
    #[error("{0}: the file is empty")]
    Empty(PathBuf),
    /// The file does not start with the model-file magic bytes.
    #[error("{0}: not a PLAN model file (wrong magic bytes)")]
    NotAModel(PathBuf),
    /// The file was written by a newer version of this library.
    #[error(
        "{path}: written by a newer version: format {found}; this is plan-io {}, which reads formats up to {supported}",
        env!("CARGO_PKG_VERSION")
    )]
    NewerVersion {
        /// The file.
        path: PathBuf,
        /// The file's version.
        found: u16,
        /// The newest version this library reads.
        supported: u16,
    },
    /// The file is shorter (or longer) than its header says.
    #[error(
        "{path}: truncated or padded: the header promises {expected} bytes, the file has {found}"
    )]
    Length {
        /// The file.
        path: PathBuf,
        /// Length the header implies.
        expected: u64,
        /// Length found.
        found: u64,
    },
    /// The checksum does not match: the file was corrupted.
    #[error("{path}: corrupted: checksum {found:08x}, expected {expected:08x}")]
    Checksum {
        /// The file.
        path: PathBuf,
        /// Checksum stored in the file.
        expected: u32,
        /// Checksum of the bytes read.
        found: u32,
    },
    /// An unknown model kind byte (with a valid checksum: a file from a
    /// newer library that did not bump the version, or a bug).
    #[error("{path}: unknown model kind {kind}")]
    UnknownKind {
        /// The file.
        path: PathBuf,
        /// The kind byte.
        kind: u8,
    },
    /// The body does not decode, or decodes to an inconsistent model.
    #[error("{path}: invalid model body: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The body decodes, but a part of the model is refused by its checks
    /// (a scaler of the wrong length, weights that are not finite, …).
    #[error("{path}: invalid model: {source}")]
    Model {
        /// The file.
        path: PathBuf,
        /// What the model layer refused.
        source: CoreError,
    },
    /// The model could not be encoded.
    #[error("cannot encode the model: {0}")]
    Encode(String),
    /// A `.npy` file that is not a 2-D little-endian float array.
    #[error("{path}: not a usable .npy weight matrix: {reason}")]
    Npy {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// A model-level error (e.g. shapes of an imported matrix).
    #[error(transparent)]
    Core(#[from] CoreError),
}

/// Why a CSV file could not be read as a data set. Positions are 1-based
/// lines and columns of the file.
#[derive(Debug, Error)]
pub enum CsvError {
    /// The file could not be opened or read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        message: String,
    },
    /// Nothing in the file.
    #[error("{0}: the file is empty")]
    Empty(PathBuf),
    /// A header and no data rows.
    #[error("{0}: the file has a header but no data rows")]
    HeaderOnly(PathBuf),
    /// A row with another number of fields than the header.
    #[error("{path}:{line}: {found} fields, expected {expected} (as in the header)")]
    Ragged {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// Fields expected.
        expected: usize,
        /// Fields found.
        found: usize,
    },
    /// The target column is not in the file.
    #[error("{path}: no target column {target} (columns: {columns})")]
    MissingTarget {
        /// The file.
        path: PathBuf,
        /// The target as given.
        target: String,
        /// The columns present.
        columns: String,
    },
    /// Text in a column whose other values are numbers.
    #[error("{path}:{line}:{column}: `{value}` is not a number, but column `{name}` is numeric")]
    TextInNumeric {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column.
        column: usize,
        /// Column name.
        name: String,
        /// The value.
        value: String,
    },
    /// A row whose label (the target column) is missing.
    #[error("{path}:{line}:{column}: the label (column `{name}`) is missing")]
    MissingLabel {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column.
        column: usize,
        /// The target column's name.
        name: String,
    },
    /// A number too large for the models' `f32` features.
    #[error(
        "{path}:{line}:{column}: `{value}` in column `{name}` is beyond the range of a 32-bit float (±3.4e38)"
    )]
    OutOfRange {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column.
        column: usize,
        /// Column name.
        name: String,
        /// The value.
        value: String,
    },
    /// A category at predict time that training never saw.
    #[error(
        "{path}:{line}:{column}: category `{value}` of column `{name}` was never seen in training"
    )]
    UnseenCategory {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column.
        column: usize,
        /// Column name.
        name: String,
        /// The value.
        value: String,
    },
    /// A column the model needs is missing, or the file has extra ones.
    #[error("{path}: columns do not match the model: missing {missing:?}, extra {extra:?}")]
    Columns {
        /// The file.
        path: PathBuf,
        /// Columns the model needs that the file lacks.
        missing: Vec<String>,
        /// Columns of the file the model does not know.
        extra: Vec<String>,
    },
    /// Two columns of one name.
    #[error("{path}: columns {first} and {second} are both named `{name}`; rename one")]
    DuplicateColumn {
        /// The file.
        path: PathBuf,
        /// The name.
        name: String,
        /// 1-based position of the first.
        first: usize,
        /// 1-based position of the second.
        second: usize,
    },
    /// A column that has only missing values (nothing to impute from).
    #[error("{path}: column `{name}` has no values")]
    EmptyColumn {
        /// The file.
        path: PathBuf,
        /// Column name.
        name: String,
    },
    /// The data is not a valid data set (one class only, …).
    #[error("{path}: {source}")]
    Data {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: CoreError,
    },
    /// Bad options (e.g. column names of the wrong count).
    #[error("{0}")]
    Options(String),
}

impl CsvError {
    /// A function that wraps a model-level error as [`CsvError::Data`] of
    /// the file `path`, for `map_err`.
    pub(crate) fn data(path: &std::path::Path) -> impl FnOnce(CoreError) -> CsvError + '_ {
        move |source| CsvError::Data {
            path: path.to_owned(),
            source,
        }
    }
}
