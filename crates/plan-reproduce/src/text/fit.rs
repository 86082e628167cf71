//! PLAN on documents: fitted as the text rows fit it, scored by test
//! accuracy, and the cumulative fit's whole pipeline timed from the files
//! to the predictions.

use std::fs;
use std::path::Path;
use std::time::Instant;

use plan_core::{Classes, Label, PlanModel};
use plan_text::{Corpus, TextClassifier, TfidfParams};
use serde::{Deserialize, Serialize};

use crate::ReproduceError;

/// The corpora the accuracy and speed table covers.
pub const CORPORA: [&str; 2] = ["20newsgroups", "reuters-r8"];

/// scikit-learn's models beside PLAN.
pub const BASELINES: [&str; 4] = [
    "NearestCentroid",
    "MultinomialNB",
    "LogisticRegression",
    "LinearSVC",
];

/// What one pipeline process reports.
#[derive(Debug, Serialize, Deserialize)]
pub struct PipelineRun {
    /// Test accuracy.
    pub accuracy: f64,
    /// Seconds from the files to the predictions.
    pub seconds: f64,
    /// Peak resident memory of the process, KiB.
    pub peak_kib: u64,
}

/// How PLAN is fitted in a text experiment (TF-IDF at scikit-learn's
/// defaults either way).
#[derive(Debug, Clone, Copy)]
pub enum PlanFit {
    /// The cumulative fit (linear), with or without the scaler.
    Cumulative {
        /// Whether the scaler is folded in.
        standardize: bool,
    },
    /// ENE's activation search: [`ENE_POPULATION`] genomes for
    /// `generations`, each scored on [`ENE_VALIDATION`] of the training
    /// documents after its fit on the rest.
    Activations {
        /// Generations of the search.
        generations: usize,
        /// Its seed.
        seed: u64,
    },
}

/// ENE's population on documents.
pub const ENE_POPULATION: usize = 26;
/// The share of the training documents ENE scores a genome on.
pub const ENE_VALIDATION: f64 = 0.2;

impl PlanFit {
    /// The classifier of `docs` and their `labels`, keeping the `select`
    /// features of the largest chi² if asked.
    pub fn fit<S, L>(
        self,
        docs: &[S],
        labels: &[L],
        select: Option<usize>,
    ) -> Result<TextClassifier, ReproduceError>
    where
        S: AsRef<str> + Sync,
        L: Clone + Into<Label>,
    {
        let failed = |e: &dyn std::fmt::Display| ReproduceError::Run {
            what: "fitting PLAN on documents".into(),
            reason: e.to_string(),
        };
        let tfidf = TfidfParams::default();
        match self {
            PlanFit::Cumulative { standardize } => {
                let plan = PlanModel::params()
                    .standardize(standardize)
                    .build()
                    .map_err(|e| failed(&e))?;
                TextClassifier::fit(docs, labels, &tfidf, select, &plan).map_err(|e| failed(&e))
            }
            PlanFit::Activations { generations, seed } => {
                let params = ene_train::TrainParams::plan()
                    .mode(ene_train::Mode::Activations)
                    .population(ENE_POPULATION)
                    .generations(generations)
                    .validation_fraction(ENE_VALIDATION)
                    .seed(seed)
                    .build()
                    .map_err(|e| failed(&e))?;
                TextClassifier::fit_with(
                    docs,
                    labels,
                    &tfidf,
                    select,
                    |x, t, classes| -> Result<_, Box<dyn std::error::Error>> {
                        let trained = ene_train::train_plan_sparse(
                            x,
                            t,
                            classes,
                            &params,
                            &mut ene_train::Silent,
                        )?;
                        Ok(trained.model)
                    },
                )
                .map_err(|e| failed(&e))
            }
        }
    }
}

/// The train and test documents of `corpus` (Orange `.tab` files).
pub fn read_split(corpora: &Path, corpus: &str) -> Result<(Corpus, Corpus), ReproduceError> {
    let read = |part: &str| {
        let path = corpora.join(format!("{corpus}-{part}.tab"));
        Corpus::read_orange_tab(&path).map_err(|e| ReproduceError::File {
            reason: e.to_string(),
            path,
        })
    };
    Ok((read("train")?, read("test")?))
}

/// The classes of `labels` (sorted) and each label's index among them.
pub(crate) fn encode(labels: &[String]) -> (Classes, Vec<usize>) {
    Classes::encode(labels.iter().map(|l| Label::from(l.as_str())))
}

/// Files to predictions with plan-text and PLAN (TF-IDF defaults, every
/// term), with the seconds and this process's peak resident memory: run
/// it in a process of its own for the memory to be the pipeline's.
pub fn pipeline(
    corpora: &Path,
    corpus: &str,
    standardize: bool,
) -> Result<PipelineRun, ReproduceError> {
    timed_pipeline(corpora, corpus, standardize)
        .map_err(ReproduceError::step("PLAN's text pipeline"))
}

fn timed_pipeline(corpora: &Path, corpus: &str, standardize: bool) -> Result<PipelineRun, String> {
    let start = Instant::now();
    let (train, test) = read_split(corpora, corpus)?;
    let model = PlanFit::Cumulative { standardize }.fit(&train.texts, &train.labels, None)?;
    let predicted = model.predict(&test.texts).map_err(|e| e.to_string())?;
    let seconds = start.elapsed().as_secs_f64();
    let status = fs::read_to_string("/proc/self/status").unwrap_or_default();
    let peak_kib = status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
        .unwrap_or(0);
    Ok(PipelineRun {
        accuracy: accuracy(&predicted, &test.labels),
        seconds,
        peak_kib,
    })
}

/// The share of `predicted` labels equal to the `truth`.
pub fn accuracy(predicted: &[Label], truth: &[impl AsRef<str>]) -> f64 {
    let hits = predicted
        .iter()
        .zip(truth)
        .filter(|(p, t)| **p == Label::from(t.as_ref()))
        .count();
    hits as f64 / truth.len() as f64
}
