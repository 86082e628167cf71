//! One module per subcommand; shared helpers here.

mod evaluate;
mod explain;
mod fit;
mod inspect;
mod predict;
mod reverse;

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

/// Loads a model file that was trained from a CSV (so it knows how to read
/// raw columns).
fn load_with_preprocessing(path: &Path) -> Result<(ModelFile, Preprocessing), CliError> {
    let file = ModelFile::load(path)?;
    let prep = file.preprocessing.clone().ok_or_else(|| {
        CliError(format!(
            "{}: this model has no CSV column encoding (it was not trained by `plan fit`)",
            path.display()
        ))
    })?;
    Ok((file, prep))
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

/// Probabilities of a saved model of either kind.
fn predict_proba(file: &ModelFile, x: &plan_core::Matrix) -> Result<plan_core::Matrix, CliError> {
    use plan_core::Classifier;
    Ok(match &file.model {
        SavedModel::Plan(m) => m.predict_proba(x)?,
        SavedModel::Mlp(m) => m.predict_proba(x)?,
    })
}

fn classes(file: &ModelFile) -> &plan_core::Classes {
    use plan_core::Classifier;
    match &file.model {
        SavedModel::Plan(m) => m.classes(),
        SavedModel::Mlp(m) => m.classes(),
    }
}
