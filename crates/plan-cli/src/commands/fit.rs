//! `plan fit`.

use ene_fitness::{Scored, accuracy};
use ene_train::{Observer, TrainParams, TrainParamsBuilder, train_mlp, train_plan};
use plan_core::{Classifier, Dataset, balance, train_test_split};
use plan_io::{CsvOptions, ModelFile, SavedModel, TrainingMetadata, read_csv, read_labelled};

use crate::cli::{FitArgs, GenomeArg};
use crate::error::{CliError, outln};
use crate::progress::Progress;

pub(super) fn run(a: &FitArgs) -> Result<(), CliError> {
    let mut inputs = vec![("--data", a.data.as_path())];
    if let Some(t) = &a.test {
        inputs.push(("--test", t.as_path()));
    }
    crate::paths::refuse_overwrite("--out", &a.out, &inputs)?;
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| CliError(format!("--threads {n}: {e}")))?;
    }
    if super::text::is_text(a) {
        return super::text::fit(a);
    }
    super::text::refuse_text_options(a)?;
    check_options(a)?;
    let target = a.target.as_deref().ok_or_else(|| {
        CliError(format!(
            "{}: the labels' column is needed (--target COLUMN)",
            a.data.display()
        ))
    })?;
    let (data, prep) = read_csv(&a.data, &CsvOptions::target_name(target).build()?)?;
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
    let mut progress = Progress::new(a.generations, a.quiet);
    let (model, metadata) = match a.genome {
        GenomeArg::Plan => train_plan_model(a, &train, &mut progress)?,
        GenomeArg::Mlp => train_mlp_model(a, &train, &mut progress)?,
    };
    progress.finish();

    let mut file = ModelFile::new(model);
    file.metadata = metadata;
    file.preprocessing = Some(prep);
    file.save(&a.out)?;
    if a.quiet {
        return Ok(());
    }
    outln!("model: {} ({})", a.out.display(), describe(&file.model))?;
    outln!(
        "train accuracy: {:.4} ({} samples)",
        accuracy_on(&file.model, &train)?,
        train.n_samples()
    )?;
    if let Some(test) = test {
        outln!(
            "test accuracy:  {:.4} ({} samples)",
            accuracy_on(&file.model, &test)?,
            test.n_samples()
        )?;
    }
    Ok(())
}

/// Refuses the options of the other kind of model: none is silently ignored.
fn check_options(a: &FitArgs) -> Result<(), CliError> {
    let (options, applies_to) = match a.genome {
        GenomeArg::Plan => (
            [
                (!a.hidden.is_empty(), "--hidden"),
                (a.hidden_activation.is_some(), "--hidden-activation"),
            ],
            "--genome mlp",
        ),
        GenomeArg::Mlp => (
            [
                (a.mode.is_some(), "--mode"),
                (a.activations.is_some(), "--activations"),
            ],
            "a PLAN model (--genome plan)",
        ),
    };
    let wrong = super::given(&options);
    if wrong.is_empty() {
        return Ok(());
    }
    Err(CliError(format!(
        "{} only apply to {applies_to}",
        wrong.join(" and ")
    )))
}

/// The shared options, whatever is trained.
pub(super) fn shared<K>(a: &FitArgs, builder: TrainParamsBuilder<K>) -> TrainParamsBuilder<K> {
    let mut builder = builder
        .population(a.population)
        .generations(a.generations)
        .seed(a.seed);
    if let Some(b) = a.batch_size {
        eprintln!("plan: warning: --batch-size is deprecated; it is --batch-fraction");
        builder = builder.batch_fraction(b);
    }
    if let Some(b) = a.batch_fraction {
        builder = builder.batch_fraction(b);
    }
    if let Some(v) = a.validation {
        builder = builder.validation_fraction(v);
    }
    builder
}

pub(super) fn invalid(e: ene_train::TrainError) -> CliError {
    CliError(format!("invalid option: {e}"))
}

/// The potentiation of `--activations` (default linear).
pub(super) fn potentiation(a: &FitArgs) -> Result<plan_activations::Potentiation, CliError> {
    a.activations
        .as_deref()
        .unwrap_or("linear")
        .parse()
        .map_err(|e| CliError(format!("--activations: {e}")))
}

fn train_plan_model(
    a: &FitArgs,
    train: &Dataset,
    observer: &mut dyn Observer,
) -> Result<(SavedModel, TrainingMetadata), CliError> {
    let mode = a.mode.unwrap_or_default();
    let params = shared(
        a,
        TrainParams::plan()
            .mode(mode)
            .potentiation(potentiation(a)?),
    )
    .build()
    .map_err(invalid)?;
    let trained = train_plan(train, &params, observer)?;
    let meta = TrainingMetadata::of_run(mode.name(), a.seed, &trained.history);
    Ok((SavedModel::Plan(trained.model), meta))
}

fn train_mlp_model(
    a: &FitArgs,
    train: &Dataset,
    observer: &mut dyn Observer,
) -> Result<(SavedModel, TrainingMetadata), CliError> {
    let mut builder = TrainParams::mlp().hidden(a.hidden.clone());
    if let Some(act) = a.hidden_activation {
        builder = builder.hidden_activations(vec![act; a.hidden.len()]);
    }
    let params = shared(a, builder).build().map_err(invalid)?;
    let trained = train_mlp(train, &params, observer)?;
    let meta = TrainingMetadata::of_run("mlp", a.seed, &trained.history);
    Ok((SavedModel::Mlp(trained.model), meta))
}

/// What the model is, in a few words.
fn describe(model: &SavedModel) -> String {
    let d = super::Description::of(model);
    let acts = if d.activations.is_empty() {
        "none"
    } else {
        &d.activations
    };
    match model {
        SavedModel::Plan(_) => format!(
            "PLAN, {} classes × {} features, potentiation {acts}",
            d.shape[0], d.shape[1]
        ),
        SavedModel::Mlp(_) => {
            let sizes: Vec<String> = d.shape.iter().map(ToString::to_string).collect();
            format!(
                "MLP, layers {}, hidden activations {acts}",
                sizes.join(" → ")
            )
        }
    }
}

fn accuracy_on(model: &impl Classifier, data: &Dataset) -> Result<f64, CliError> {
    let p = model.predict_proba(data.x())?;
    Ok(accuracy(&Scored::new(
        data.targets(),
        p.as_slice(),
        data.n_classes(),
    )?))
}
