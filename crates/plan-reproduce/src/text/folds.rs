//! The paper's IMDB task on the IMDB sentences: stratified folds, and
//! PLAN's mean test accuracy over them.

use std::path::{Path, PathBuf};

use plan_text::Corpus;

use super::fit::{PlanFit, accuracy, encode};
use crate::ReproduceError;

/// Folds of the IMDB sentences' cross-validation.
pub const FOLDS: usize = 10;
/// The features of the paper's smaller fit.
pub const SELECTED: usize = 100;

/// The IMDB sentences and their stratified folds.
pub struct ImdbFolds {
    /// The sentences.
    pub corpus: Corpus,
    /// Each sentence's fold.
    pub folds: Vec<usize>,
    /// The file they were read from.
    pub path: PathBuf,
}

impl ImdbFolds {
    /// The sentences of `corpora`'s `sentiment-imdb.json` and their folds.
    pub fn read(corpora: &Path) -> Result<Self, ReproduceError> {
        let path = corpora.join("sentiment-imdb.json");
        let corpus = Corpus::read_sentiment_json(&path).map_err(|e| ReproduceError::File {
            path: path.clone(),
            reason: e.to_string(),
        })?;
        let (_, targets) = encode(&corpus.labels);
        let folds = plan_core::stratified_folds(&targets, FOLDS)
            .map_err(|e| ReproduceError::step("the IMDB folds")(e.to_string()))?;
        Ok(Self {
            corpus,
            folds,
            path,
        })
    }
}

/// PLAN's mean test accuracy over the folds (ENE's search seeded by its
/// seed plus the fold).
pub fn plan_cv(
    corpus: &Corpus,
    folds: &[usize],
    select: Option<usize>,
    fit: PlanFit,
) -> Result<f64, ReproduceError> {
    let mut total = 0.0;
    for fold in 0..FOLDS {
        let part = |test: bool| -> (Vec<&str>, Vec<&str>) {
            folds
                .iter()
                .zip(corpus.texts.iter().zip(&corpus.labels))
                .filter(|(f, _)| (**f == fold) == test)
                .map(|(_, (t, l))| (t.as_str(), l.as_str()))
                .unzip()
        };
        let ((train_x, train_y), (test_x, test_y)) = (part(false), part(true));
        let fit = match fit {
            PlanFit::Activations { generations, seed } => PlanFit::Activations {
                generations,
                seed: seed + fold as u64,
            },
            cumulative => cumulative,
        };
        let model = fit.fit(&train_x, &train_y, select)?;
        let predicted = model
            .predict(&test_x)
            .map_err(|e| ReproduceError::step("PLAN's cross-validation")(e.to_string()))?;
        total += accuracy(&predicted, &test_y);
    }
    Ok(total / FOLDS as f64)
}
