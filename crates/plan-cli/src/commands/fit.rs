//! `plan fit`.

use ene_evolve::{Mode, TrainParams, train_plan};
use ene_fitness::{Scored, accuracy};
use plan_core::{Classifier, Dataset, balance, train_test_split};
use plan_io::{CsvOptions, ModelFile, SavedModel, TrainingMetadata, read_csv, read_labelled};

use crate::cli::{FitArgs, ModeArg};
use crate::error::CliError;
use crate::progress::Progress;

pub(super) fn run(a: &FitArgs) -> Result<(), CliError> {
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| CliError(format!("--threads {n}: {e}")))?;
    }
    let (data, prep) = read_csv(&a.data, &CsvOptions::target_name(&a.target))?;
    let (mut train, test) = match (a.test_fraction, &a.test) {
        (Some(f), _) => {
            let (tr, te) = train_test_split(&data, f, a.seed, true)
                .map_err(|e| CliError(format!("--test-fraction: {e}")))?;
            (tr, Some(te))
        }
        (None, Some(path)) => {
            let (x, labels) = read_labelled(path, &prep)?;
            let targets = labels
                .iter()
                .map(|l| data.classes().index_of(l))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|e| CliError(format!("{}: {e}", path.display())))?;
            (
                data.clone(),
                Some(Dataset::from_indices(x, targets, data.classes().clone())?),
            )
        }
        (None, None) => (data.clone(), None),
    };
    if a.balance {
        train = balance(&train, a.seed)?;
    }
    let mode = match a.mode {
        ModeArg::Cumulative => Mode::Cumulative,
        ModeArg::Activations => Mode::Activations,
        ModeArg::Weights => Mode::Weights,
        ModeArg::WeightsFitStart => Mode::WeightsFitStart,
    };
    let mut builder = TrainParams::builder()
        .mode(mode)
        .population(a.population)
        .generations(a.generations)
        .seed(a.seed)
        .potentiation(
            a.activations
                .parse()
                .map_err(|e| CliError(format!("--activations: {e}")))?,
        );
    if let Some(b) = a.batch_size {
        builder = builder.batch_fraction(b);
    }
    if let Some(v) = a.validation {
        builder = builder.validation_fraction(v);
    }
    let params = builder
        .build()
        .map_err(|e| CliError(format!("invalid option: {e}")))?;
    let mut progress = Progress::new(a.generations, a.quiet);
    let trained = train_plan(&train, &params, &mut progress)?;
    progress.finish();

    let mut file = ModelFile::new(SavedModel::Plan(trained.model.clone()));
    file.metadata = TrainingMetadata::of_run(&params, &trained);
    file.preprocessing = Some(prep);
    file.save(&a.out)?;
    if a.quiet {
        return Ok(());
    }
    let model = &trained.model;
    println!(
        "model: {} ({} classes × {} features, potentiation {})",
        a.out.display(),
        model.n_classes(),
        model.n_features(),
        model.potentiation()
    );
    println!(
        "train accuracy: {:.4} ({} samples)",
        accuracy_on(model, &train)?,
        train.n_samples()
    );
    if let Some(test) = test {
        println!(
            "test accuracy:  {:.4} ({} samples)",
            accuracy_on(model, &test)?,
            test.n_samples()
        );
    }
    Ok(())
}

fn accuracy_on(model: &impl Classifier, data: &Dataset) -> Result<f64, CliError> {
    let p = model.predict_proba(data.x())?;
    Ok(accuracy(&Scored::new(
        data.targets(),
        p.as_slice(),
        data.n_classes(),
    )?))
}
