//! Text: PLAN on TF-IDF features beside scikit-learn, as
//! `cargo xtask cross-check-text` and reproduce-paper's text rows run it.
//!
//! - [`agreement`]: ours against scikit-learn's dump of the same
//!   vectoriser and selection, value by value.
//! - [`PlanFit`] fits PLAN on documents as the rows do; [`pipeline`] times
//!   the cumulative fit from the files to the predictions;
//!   [`ImdbFolds`] and [`plan_cv`] run the paper's IMDB task on the IMDB
//!   sentences.
//! - [`experiments`]: the report's rows; [`cross_validation`]: the IMDB
//!   table of `cross-check-text`.
//!
//! scikit-learn runs in Python and a pipeline's memory is measured in a
//! process of its own, which only the caller can start: it hands them in
//! as [`TextPeers`].
//!
//! ```
//! use plan_reproduce::text::{PlanFit, accuracy};
//!
//! let docs = ["good fine film", "bad awful plot", "fine good acting", "awful bad acting"];
//! let labels = ["pos", "neg", "pos", "neg"];
//! let model = PlanFit::Cumulative { standardize: true }.fit(&docs, &labels, None)?;
//! let predicted = model.predict(&["a good film", "an awful film"])?;
//! assert_eq!(accuracy(&predicted, &["pos", "neg"]), 1.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod agreement;
mod fit;
mod folds;
mod rows;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::ReproduceError;

pub use fit::{
    BASELINES, CORPORA, ENE_POPULATION, ENE_VALIDATION, PipelineRun, PlanFit, accuracy, pipeline,
    read_split,
};
pub use folds::{FOLDS, ImdbFolds, SELECTED, plan_cv};
pub use rows::{TextInputs, experiments};

/// What the text experiments need run outside this process.
pub trait TextPeers {
    /// scikit-learn's `model` on the split of `corpus` in `corpora`, from
    /// the files to the predictions, in a process of its own.
    fn sklearn_pipeline(
        &mut self,
        corpora: &Path,
        corpus: &str,
        model: &str,
    ) -> Result<PipelineRun, String>;
    /// [`pipeline`] in a process of its own (so that its peak memory is
    /// its own).
    fn plan_pipeline(
        &mut self,
        corpora: &Path,
        corpus: &str,
        standardize: bool,
    ) -> Result<PipelineRun, String>;
    /// scikit-learn's mean test accuracies on `folds`, keyed `MODEL@all`
    /// and `MODEL@100` (and the seconds of each cross-validation,
    /// `MODEL@all@seconds`, `MODEL@100@seconds`).
    fn sklearn_cv(&mut self, folds: &ImdbFolds) -> Result<BTreeMap<String, f64>, String>;
}

/// The paper's IMDB task on the IMDB sentences: 10-fold cross-validation
/// (stratified folds, [`plan_core::stratified_folds`], given to
/// scikit-learn as they are) of PLAN and of scikit-learn's models, at every
/// TF-IDF feature and at the 100 of the largest chi² (selected on each
/// training fold); a table of the mean test accuracies.
pub fn cross_validation(
    corpora: &Path,
    peers: &mut dyn TextPeers,
) -> Result<String, ReproduceError> {
    table(corpora, peers).map_err(ReproduceError::step("the IMDB sentences' cross-validation"))
}

fn table(corpora: &Path, peers: &mut dyn TextPeers) -> Result<String, String> {
    let imdb = ImdbFolds::read(corpora)?;
    let corpus = &imdb.corpus;
    let folds = &imdb.folds;
    let theirs = peers.sklearn_cv(&imdb)?;
    let mut table = format!(
        "\n| IMDB sentences, {FOLDS}-fold cross-validation | every feature | {SELECTED} selected by chi² |\n|---|---|---|\n"
    );
    for (name, standardize) in [
        ("PLAN (scaler folded in)", true),
        ("PLAN (the paper's fit on raw TF-IDF)", false),
    ] {
        let fit = PlanFit::Cumulative { standardize };
        let all = plan_cv(corpus, folds, None, fit)?;
        let some = plan_cv(corpus, folds, Some(SELECTED), fit)?;
        let _ = writeln!(table, "| {name} | {all:.4} | {some:.4} |");
    }
    for model in BASELINES {
        let at = |k: &str| {
            theirs
                .get(&format!("{model}@{k}"))
                .copied()
                .unwrap_or(f64::NAN)
        };
        let _ = writeln!(
            table,
            "| scikit-learn {model} | {:.4} | {:.4} |",
            at("all"),
            at(&SELECTED.to_string())
        );
    }
    Ok(table)
}
