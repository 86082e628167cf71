//! reproduce-paper's text rows: PLAN (its cumulative fit, and ENE's
//! search of its activations) beside scikit-learn's four models on the
//! same TF-IDF features: 20 Newsgroups and Reuters R8 on their own
//! train/test split, each row timed from the files on disk to the
//! predictions; and the paper's IMDB task (figures 17–18) on the IMDB
//! sentences, 10-fold cross-validation at every feature and at 100
//! selected by chi².

use std::path::Path;
use std::time::Instant;

use super::TextPeers;
use super::fit::{
    BASELINES, CORPORA, ENE_POPULATION, ENE_VALIDATION, PlanFit, accuracy, read_split,
};
use super::folds::{ImdbFolds, SELECTED, plan_cv};
use crate::ReproduceError;
use crate::report::{AccuracySummary, Entry};

/// The generations of ENE's search (`quick`: CI's).
fn generations(quick: bool) -> usize {
    if quick { 5 } else { 15 }
}

/// What the text rows run on.
#[derive(Debug)]
pub struct TextInputs<'a> {
    /// The folder of the corpora, or why it is not there (the rows are
    /// then reported as skipped with the reason).
    pub corpora: Result<&'a Path, String>,
    /// Whether the IMDB sentences are in it, or why not.
    pub sentences: Result<(), String>,
    /// Seeds of ENE's search on the train/test corpora (the
    /// cross-validation seeds it by the fold).
    pub seeds: u64,
    /// CI's shorter search.
    pub quick: bool,
}

/// The text rows; `peers` runs what only the caller can.
pub fn experiments(
    inputs: TextInputs<'_>,
    peers: &mut dyn TextPeers,
) -> Result<Vec<Entry>, ReproduceError> {
    rows(inputs, peers).map_err(ReproduceError::step("the text rows"))
}

fn rows(inputs: TextInputs<'_>, peers: &mut dyn TextPeers) -> Result<Vec<Entry>, String> {
    let TextInputs {
        corpora,
        sentences,
        seeds,
        quick,
    } = inputs;
    let generations = generations(quick);
    let mut entries = Vec::new();
    for corpus in CORPORA {
        let rows = methods(generations, seeds);
        match &corpora {
            Ok(corpora) => {
                for (id, method) in rows {
                    eprintln!("[reproduce-paper] text-{corpus}-{id}");
                    entries.push(split_row(corpora, peers, corpus, &id, method)?);
                }
            }
            Err(e) => entries.extend(rows.into_iter().map(|(id, method)| {
                skipped(
                    format!("text-{corpus}-{id}"),
                    dataset(corpus),
                    method.describe(),
                    e,
                )
            })),
        }
    }
    let imdb = corpora.and_then(|corpora| {
        sentences?;
        let folds = ImdbFolds::read(corpora)?;
        let theirs = peers.sklearn_cv(&folds)?;
        Ok((folds, theirs))
    });
    for select in [None, Some(SELECTED)] {
        let features = select.map_or("every feature".to_owned(), |k| {
            format!("{k} selected by chi²")
        });
        let suffix = select.map_or(String::new(), |k| format!("-{k}"));
        let set = format!("IMDB sentences (UCI, 1 000), 10-fold cross-validation, {features}");
        for (id, method) in methods(generations, 1) {
            let id = format!("text-imdb-sentences-{id}{suffix}");
            let Ok((folds, theirs)) = &imdb else {
                let reason = imdb.as_ref().err().cloned().unwrap_or_default();
                entries.push(skipped(id, set.clone(), method.describe(), &reason));
                continue;
            };
            eprintln!("[reproduce-paper] {id}");
            let start = Instant::now();
            let accuracy = match method {
                Method::Plan(fit, _) => plan_cv(&folds.corpus, &folds.folds, select, fit)?,
                Method::Sklearn(model) => {
                    let key = format!("{model}@{}", select.map_or("all".into(), |k| k.to_string()));
                    *theirs
                        .get(&key)
                        .ok_or(format!("scikit-learn's cv has no {key}"))?
                }
            };
            // The seconds of the whole cross-validation (ten fits).
            let seconds = match method {
                Method::Plan(..) => start.elapsed().as_secs_f64(),
                Method::Sklearn(model) => {
                    let key = format!(
                        "{model}@{}@seconds",
                        select.map_or("all".into(), |k| k.to_string())
                    );
                    *theirs
                        .get(&key)
                        .ok_or(format!("scikit-learn's cv has no {key}"))?
                }
            };
            entries.push(Entry {
                id,
                dataset: set.clone(),
                method: method.describe(),
                paper: None,
                accuracy: AccuracySummary::of(&[accuracy]),
                seconds,
                figures: Vec::new(),
                note: Some(
                    "mean test accuracy of the 10 folds; seconds of the whole cross-validation"
                        .into(),
                ),
            });
        }
    }
    Ok(entries)
}

/// A method of the text rows.
#[derive(Debug, Clone, Copy)]
enum Method {
    /// PLAN, fitted so, over this many seeds.
    Plan(PlanFit, u64),
    /// A scikit-learn model, by its name in benches/peers/text_sklearn.py.
    Sklearn(&'static str),
}

impl Method {
    fn describe(self) -> String {
        match self {
            Method::Plan(PlanFit::Cumulative { .. }, _) => {
                "PLAN cumulative fit (linear, scaler folded in)".into()
            }
            Method::Plan(PlanFit::Activations { generations, .. }, _) => format!(
                "PLAN + ENE activations (pop {}, {generations} gen, scored on {} % of the training documents)",
                ENE_POPULATION,
                ENE_VALIDATION * 100.0
            ),
            Method::Sklearn(model) => format!("scikit-learn {model} (1.5.2)"),
        }
    }
}

/// Each method's id and itself, PLAN's two first.
fn methods(generations: usize, ene_seeds: u64) -> Vec<(String, Method)> {
    let mut v = vec![
        (
            "plan-cumulative".to_owned(),
            Method::Plan(PlanFit::Cumulative { standardize: true }, 1),
        ),
        (
            "plan-activations".to_owned(),
            Method::Plan(
                PlanFit::Activations {
                    generations,
                    seed: 0,
                },
                ene_seeds,
            ),
        ),
    ];
    v.extend(BASELINES.map(|m| (m.to_lowercase(), Method::Sklearn(m))));
    v
}

fn dataset(corpus: &str) -> String {
    match corpus {
        "20newsgroups" => "20 Newsgroups (by date, 11 293 train / 7 528 test, 20 classes)".into(),
        _ => "Reuters-21578 R8 (5 485 train / 2 189 test, 8 classes)".into(),
    }
}

/// One row of a train/test corpus: accuracy and seconds from the files to
/// the predictions.
fn split_row(
    corpora: &Path,
    peers: &mut dyn TextPeers,
    corpus: &str,
    id: &str,
    method: Method,
) -> Result<Entry, String> {
    let (accuracy, seconds) = match method {
        Method::Plan(PlanFit::Cumulative { standardize }, _) => {
            let run = peers.plan_pipeline(corpora, corpus, standardize)?;
            (AccuracySummary::of(&[run.accuracy]), run.seconds)
        }
        Method::Plan(PlanFit::Activations { generations, .. }, seeds) => {
            let start = Instant::now();
            let accuracies = (0..seeds)
                .map(|seed| {
                    let (train, test) = read_split(corpora, corpus)?;
                    let fit = PlanFit::Activations { generations, seed };
                    let model = fit.fit(&train.texts, &train.labels, None)?;
                    let predicted = model.predict(&test.texts).map_err(|e| e.to_string())?;
                    Ok(accuracy(&predicted, &test.labels))
                })
                .collect::<Result<Vec<f64>, String>>()?;
            (
                AccuracySummary::of(&accuracies),
                start.elapsed().as_secs_f64() / seeds as f64,
            )
        }
        Method::Sklearn(model) => {
            let run = peers.sklearn_pipeline(corpora, corpus, model)?;
            (AccuracySummary::of(&[run.accuracy]), run.seconds)
        }
    };
    Ok(Entry {
        id: format!("text-{corpus}-{id}"),
        dataset: dataset(corpus),
        method: method.describe(),
        paper: None,
        accuracy,
        seconds,
        figures: Vec::new(),
        note: Some("test accuracy; seconds from the files to the predictions".into()),
    })
}

/// A row that could not run, and why.
fn skipped(id: String, dataset: String, method: String, reason: &str) -> Entry {
    Entry {
        id,
        dataset,
        method,
        paper: None,
        accuracy: AccuracySummary::of(&[]),
        seconds: 0.0,
        figures: Vec::new(),
        note: Some(format!("skipped: {reason}")),
    }
}
