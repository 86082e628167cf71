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
    std::io::Error,
    csv::Error,
    serde_json::Error,
    plan_plot::PlotError
);

impl From<String> for CliError {
    fn from(s: String) -> Self {
        CliError(s)
    }
}
