//! One module per subcommand; shared helpers here.

mod evaluate;
mod explain;
mod fit;
mod inspect;
mod predict;
mod reverse;
mod text;

use std::path::Path;

use plan_core::PlanModel;
use plan_io::{ModelFile, Preprocessing, SavedModel};

use crate::cli::{Cli, Command};
use crate::error::CliError;

/// Runs the chosen subcommand.
pub(crate) fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Fit(a) => fit::run(&a),
        Command::Predict(a) => predict::run(&a),
        Command::Evaluate(a) => evaluate::run(&a),
        Command::Explain(a) => explain::run(&a),
        Command::Reverse(a) => reverse::run(&a),
        Command::Inspect(a) => inspect::run(&a),
    }
}

/// How a model file trained from a CSV reads raw columns (an error for
/// other files).
fn preprocessing(file: &ModelFile, path: &Path) -> Result<Preprocessing, CliError> {
    file.preprocessing.clone().ok_or_else(|| {
        CliError(format!(
            "{}: this model has no CSV column encoding (it was not trained by `plan fit`)",
            path.display()
        ))
    })
}

/// The flags of `options` that were given (each a flag and whether it
/// was), in order: what a command refuses in one line.
fn given(options: &[(bool, &'static str)]) -> Vec<&'static str> {
    options.iter().filter(|o| o.0).map(|o| o.1).collect()
}

/// The PLAN model of a file, or an error for other kinds.
fn plan_model<'a>(file: &'a ModelFile, path: &Path) -> Result<&'a PlanModel, CliError> {
    match &file.model {
        SavedModel::Plan(m) => Ok(m),
        SavedModel::Mlp(_) => Err(CliError(format!(
            "{}: an MLP has no per-feature weights to show; this command needs a PLAN model",
            path.display()
        ))),
    }
}

/// What a model is, as `fit` and `inspect` show it: its kind, its layer
/// sizes (PLAN: classes × features; MLP: features, hidden units…,
/// classes) and its activations (a potentiation, or each hidden layer's).
pub(crate) struct Description {
    pub(crate) kind: &'static str,
    pub(crate) shape: Vec<usize>,
    pub(crate) activations: String,
}

impl Description {
    pub(crate) fn of(model: &SavedModel) -> Self {
        match model {
            SavedModel::Plan(m) => Self {
                kind: "PLAN",
                shape: vec![m.n_classes(), m.n_features()],
                activations: m.potentiation().to_string(),
            },
            SavedModel::Mlp(m) => {
                let mut shape = vec![m.n_features()];
                shape.extend(m.layers().iter().map(plan_core::Matrix::rows));
                let acts: Vec<&str> = m.activations().iter().map(|a| a.name()).collect();
                Self {
                    kind: "MLP",
                    shape,
                    activations: acts.join(","),
                }
            }
        }
    }
}
