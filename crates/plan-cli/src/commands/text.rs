//! Documents: `plan fit` on a CSV column of text or on a folder of one
//! sub-folder of files per class, and the text models' reading of raw
//! documents for `predict` and `evaluate`.

use std::path::Path;

use ene_train::{Mode, TrainParams, train_plan_sparse};
use plan_core::{PlanModel, split_targets};
use plan_io::{ModelFile, SavedModel, TextInput, TrainingMetadata};
use plan_text::{Corpus, DocFrequency, TextClassifier, TfidfParams};

use crate::cli::{FitArgs, GenomeArg};
use crate::error::{CliError, outln};
use crate::progress::Progress;

/// Whether `plan fit` fits on documents: a text column is named, or the
/// data is a folder.
pub(super) fn is_text(a: &FitArgs) -> bool {
    a.text.is_some() || a.data.is_dir()
}

/// Labelled documents: a folder's files by sub-folder, or a CSV's
/// `column` and `target`.
pub(super) fn read_labelled(
    path: &Path,
    column: Option<&str>,
    target: Option<&str>,
) -> Result<Corpus, CliError> {
    if path.is_dir() {
        return Ok(Corpus::read_folder(path)?);
    }
    let column = column.ok_or_else(|| {
        CliError(format!(
            "{}: a CSV of documents needs its text column (--text COLUMN)",
            path.display()
        ))
    })?;
    let target = target.ok_or_else(|| {
        CliError(format!(
            "{}: the labels' column is needed (--target COLUMN)",
            path.display()
        ))
    })?;
    Ok(Corpus::read_csv(path, column, Some(target))?)
}

/// The classifier of a model file fitted on documents, if it is one.
pub(super) fn classifier(file: &ModelFile) -> Result<Option<TextClassifier>, CliError> {
    let (Some(text), SavedModel::Plan(model)) = (&file.text, &file.model) else {
        return Ok(None);
    };
    Ok(Some(TextClassifier::from_parts(
        text.vectorizer.clone(),
        text.selection.clone(),
        model.clone(),
    )?))
}

/// The documents' class indices into `clf`'s classes; an unknown label
/// is an error naming it.
pub(super) fn targets(
    clf: &TextClassifier,
    labels: &[String],
    path: &Path,
) -> Result<Vec<usize>, CliError> {
    labels
        .iter()
        .map(|l| clf.classes().index_of(&l.as_str().into()))
        .collect::<Result<_, _>>()
        .map_err(|e| CliError(format!("{}: {e}", path.display())))
}

/// `plan fit` on documents: TF-IDF (and a chi-squared selection, if
/// asked), then PLAN's cumulative fit on the sparse features, or ENE's
/// search in the `--mode` given.
pub(super) fn fit(a: &FitArgs) -> Result<(), CliError> {
    check_options(a)?;
    let corpus = read_labelled(&a.data, a.text.as_deref(), a.target.as_deref())?;
    let (train, test) = match (a.test_fraction, &a.test) {
        (Some(f), _) => {
            let (_, targets) = plan_core::Classes::encode(
                corpus
                    .labels
                    .iter()
                    .map(|l| plan_core::Label::from(l.as_str())),
            );
            let (tr, te) = split_targets(&targets, f, a.seed, true)
                .map_err(|e| CliError(format!("--test-fraction: {e}")))?;
            (pick(&corpus, &tr), Some(pick(&corpus, &te)))
        }
        (None, Some(path)) => (
            corpus,
            Some(read_labelled(path, a.text.as_deref(), a.target.as_deref())?),
        ),
        (None, None) => (corpus, None),
    };
    let mode = a.mode.unwrap_or(Mode::Cumulative);
    let tfidf = tfidf_params(a);
    let (clf, history) = if mode == Mode::Cumulative {
        let plan = PlanModel::params()
            .potentiation(super::fit::potentiation(a)?)
            .build()?;
        let clf = TextClassifier::fit(&train.texts, &train.labels, &tfidf, a.select, &plan)?;
        (clf, Vec::new())
    } else {
        let params = super::fit::shared(a, TrainParams::plan().mode(mode))
            .build()
            .map_err(super::fit::invalid)?;
        let mut progress = Progress::new(a.generations, a.quiet);
        let mut history = Vec::new();
        let clf = TextClassifier::fit_with(
            &train.texts,
            &train.labels,
            &tfidf,
            a.select,
            |x, targets, classes| -> Result<_, CliError> {
                let trained = train_plan_sparse(x, targets, classes, &params, &mut progress)?;
                history = trained.history;
                Ok(trained.model)
            },
        )?;
        progress.finish();
        (clf, history)
    };
    let mut file = ModelFile::new(SavedModel::Plan(clf.model().clone()));
    let from_csv = !a.data.is_dir();
    file.text = Some(TextInput::of(
        &clf,
        a.text.clone().filter(|_| from_csv),
        a.target.clone().filter(|_| from_csv),
    ));
    file.metadata = TrainingMetadata::of_run(mode.name(), a.seed, &history);
    file.save(&a.out)?;
    if a.quiet {
        return Ok(());
    }
    let terms = clf.vectorizer().vocabulary().len();
    let kept = match clf.selection() {
        Some(s) => format!(", {} selected by chi²", s.kept().len()),
        None => String::new(),
    };
    outln!(
        "model: {} (PLAN on text, {} classes × {terms} terms{kept}, potentiation {})",
        a.out.display(),
        clf.classes().len(),
        clf.model().potentiation()
    )?;
    for (name, part) in [("train", Some(&train)), ("test ", test.as_ref())] {
        if let Some(part) = part {
            outln!(
                "{name} accuracy: {:.4} ({} documents)",
                accuracy(&clf, part, &a.data)?,
                part.texts.len()
            )?;
        }
    }
    Ok(())
}

/// The documents of `corpus` at `rows`.
fn pick(corpus: &Corpus, rows: &[usize]) -> Corpus {
    Corpus {
        texts: rows.iter().map(|&i| corpus.texts[i].clone()).collect(),
        labels: rows.iter().map(|&i| corpus.labels[i].clone()).collect(),
    }
}

fn accuracy(clf: &TextClassifier, corpus: &Corpus, path: &Path) -> Result<f64, CliError> {
    let want = targets(clf, &corpus.labels, path)?;
    let got = clf.predict_indices(&corpus.texts)?;
    let right = want.iter().zip(&got).filter(|(w, g)| w == g).count();
    Ok(right as f64 / want.len().max(1) as f64)
}

fn tfidf_params(a: &FitArgs) -> TfidfParams {
    TfidfParams::default()
        .min_df(DocFrequency::Count(a.min_df.unwrap_or(1)))
        .ngram_range(1, a.ngrams.unwrap_or(1))
        .sublinear_tf(a.sublinear_tf)
}

/// Refuses what a fit on documents does not do: none is silently ignored.
fn check_options(a: &FitArgs) -> Result<(), CliError> {
    let mode = a.mode.unwrap_or(Mode::Cumulative);
    let cumulative = mode == Mode::Cumulative;
    let wrong = super::given(&[
        (a.genome == GenomeArg::Mlp, "--genome mlp"),
        (!a.hidden.is_empty(), "--hidden"),
        (a.hidden_activation.is_some(), "--hidden-activation"),
        (a.balance, "--balance"),
        (
            cumulative && a.validation.is_some(),
            "--validation without a search --mode",
        ),
        (
            cumulative && (a.batch_fraction.is_some() || a.batch_size.is_some()),
            "--batch-fraction without a search --mode",
        ),
        (
            !cumulative && a.activations.is_some(),
            "--activations with a search --mode",
        ),
    ]);
    if wrong.is_empty() {
        return Ok(());
    }
    Err(CliError(format!(
        "{} do not apply to documents: a text model is PLAN on TF-IDF features, its cumulative fit by default or ENE's search with --mode",
        wrong.join(", ")
    )))
}

/// Refuses the text options on a fit that is not on documents.
pub(super) fn refuse_text_options(a: &FitArgs) -> Result<(), CliError> {
    let given = super::given(&[
        (a.select.is_some(), "--select"),
        (a.min_df.is_some(), "--min-df"),
        (a.ngrams.is_some(), "--ngrams"),
        (a.sublinear_tf, "--sublinear-tf"),
    ]);
    if given.is_empty() {
        return Ok(());
    }
    Err(CliError(format!(
        "{} only apply to documents (--text COLUMN, or a --data folder)",
        given.join(", ")
    )))
}
