//! The CLI's error: a message, from any of the libraries' typed errors.

use std::fmt;

/// One line for the user.
#[derive(Debug)]
pub(crate) struct CliError(pub(crate) String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

macro_rules! from_error {
    ($($t:ty),*) => {$(
        impl From<$t> for CliError {
            fn from(e: $t) -> Self {
                CliError(e.to_string())
            }
        }
    )*};
}

from_error!(
    plan_io::CsvError,
    plan_io::ModelFileError,
    plan_core::CoreError,
    ene_train::TrainError,
    ene_fitness::FitnessError,
    plan_activations::ActivationError,
    serde_json::Error,
    plan_plot::PlotError,
    plan_text::TextError
);

/// What a write to a closed pipe becomes (`plan inspect m.plan | head -1`):
/// not a message, but a quiet, successful end, as for `head`'s other
/// writers.
const BROKEN_PIPE: &str = "\0broken pipe";

impl CliError {
    /// Whether this is the end of a reader that stopped reading.
    pub(crate) fn is_broken_pipe(&self) -> bool {
        self.0 == BROKEN_PIPE
    }
}

impl From<std::io::Error> for CliError {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            CliError(BROKEN_PIPE.to_owned())
        } else {
            CliError(e.to_string())
        }
    }
}

impl From<csv::Error> for CliError {
    fn from(e: csv::Error) -> Self {
        if e.is_io_error() {
            if let csv::ErrorKind::Io(io) = e.into_kind() {
                return CliError::from(io);
            }
            return CliError("input/output error".into());
        }
        CliError(e.to_string())
    }
}

/// `println!` that returns the write's error instead of panicking on it
/// (Rust's `println!` panics on a closed pipe).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*).map_err($crate::error::CliError::from)
    }};
}

/// `print!` that returns the write's error instead of panicking on it.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*).map_err($crate::error::CliError::from)
    }};
}

pub(crate) use {out, outln};

impl From<String> for CliError {
    fn from(s: String) -> Self {
        CliError(s)
    }
}
