//! The classification section of `reproduce-paper`: every training method
//! on the paper's heart-disease splits (the reference's exact split, when
//! the data directory has it), on the shipped fixtures (an 80/20
//! stratified split per seed) and on the 2-D sets, with their figures.

use std::path::Path;
use std::time::Instant;

use ene_train::{Mode, Silent, TrainParams, train_mlp, train_plan};
use plan_activations::Activation;
use plan_core::{Classifier, Dataset, split_indices, train_test_split};
use plan_fixtures::{Fixture, HeartSplit};

use crate::error::ReproduceError;
use crate::report::{AccuracySummary, Entry};
use crate::{baselines, figures, toy_data};

/// A training method of the comparison.
#[derive(Debug, Clone, Copy)]
enum Method {
    Plan(Mode),
    Mlp,
    LogisticRegression,
    RandomForest,
}

impl Method {
    const ALL: [Method; 7] = [
        Method::Plan(Mode::Cumulative),
        Method::Plan(Mode::Activations),
        Method::Plan(Mode::Weights),
        Method::Plan(Mode::WeightsFitStart),
        Method::Mlp,
        Method::LogisticRegression,
        Method::RandomForest,
    ];

    fn id(self) -> String {
        match self {
            Method::Plan(m) => format!("plan-{}", m.name()),
            Method::Mlp => "ene-mlp".into(),
            Method::LogisticRegression => "logistic-regression".into(),
            Method::RandomForest => "random-forest".into(),
        }
    }

    fn describe(self, population: usize, generations: usize) -> String {
        match self {
            Method::LogisticRegression => {
                "logistic regression, scikit-learn's defaults (smartcore, scaled)".into()
            }
            Method::RandomForest => {
                "random forest, scikit-learn's defaults (smartcore, scaled)".into()
            }
            Method::Plan(Mode::Cumulative) => "PLAN cumulative fit (linear)".into(),
            Method::Plan(m) => format!(
                "PLAN + ENE {} (pop {population}, {generations} gen)",
                m.name()
            ),
            Method::Mlp => {
                format!("ENE + MLP, 16 tanh hidden (pop {population}, {generations} gen)")
            }
        }
    }

    /// Trains on `train` and returns the test accuracy on `test`.
    fn run(
        self,
        train: &Dataset,
        test: &Dataset,
        population: usize,
        generations: usize,
        seed: u64,
    ) -> Result<f64, String> {
        let predicted = match self {
            Method::Plan(mode) => {
                let params = TrainParams::plan()
                    .mode(mode)
                    .population(population)
                    .generations(generations)
                    .seed(seed)
                    .build()
                    .map_err(|e| e.to_string())?;
                train_plan(train, &params, &mut Silent)
                    .and_then(|t| Ok(t.model.predict_indices(test.x())?))
            }
            Method::Mlp => {
                let params = TrainParams::mlp()
                    .hidden(vec![16])
                    .hidden_activations(vec![Activation::Tanh])
                    .population(population)
                    .generations(generations)
                    .seed(seed)
                    .build()
                    .map_err(|e| e.to_string())?;
                train_mlp(train, &params, &mut Silent)
                    .and_then(|t| Ok(t.model.predict_indices(test.x())?))
            }
            Method::LogisticRegression => {
                return baselines::logistic_regression(train, test).map_err(|e| e.to_string());
            }
            Method::RandomForest => {
                return baselines::random_forest(train, test, seed).map_err(|e| e.to_string());
            }
        }
        .map_err(|e| e.to_string())?;
        let hits = predicted
            .iter()
            .zip(test.targets())
            .filter(|(p, t)| p == t)
            .count();
        Ok(hits as f64 / test.n_samples() as f64)
    }
}

/// The classification experiments and their figures, `seeds` runs each.
pub fn section(
    data_dir: &Path,
    seeds: u64,
    quick: bool,
    out: &Path,
) -> Result<Vec<Entry>, ReproduceError> {
    experiments(data_dir, seeds, quick, out).map_err(|reason| ReproduceError::Run {
        what: "the classification section".into(),
        reason,
    })
}

fn experiments(data_dir: &Path, seeds: u64, quick: bool, out: &Path) -> Result<Vec<Entry>, String> {
    let mut entries = heart_disease(data_dir, seeds, out)?;
    for fixture in Fixture::ALL {
        entries.extend(fixture_experiments(fixture, seeds)?);
    }
    eprintln!("[reproduce-paper] figure: digits class images");
    let digits = figures::digits_classes(out)?;
    attach(&mut entries, "digits-plan-cumulative", &digits);
    let generations = if quick { 15 } else { 40 };
    eprintln!("[reproduce-paper] figure: decision boundaries on the 2-D sets");
    let boundaries = figures::decision_boundaries(out, generations)?;
    for set in toy_data::SETS {
        for method in [
            Method::Plan(Mode::Cumulative),
            Method::Plan(Mode::Activations),
        ] {
            let id = format!("{set}-{}", method.id());
            progress(&id, seeds);
            let (accuracy, seconds) = repeat(seeds, |seed| {
                let data = toy_data::make(set, 400, seed)?;
                let (train, test) =
                    train_test_split(&data, 0.3, seed, true).map_err(|e| e.to_string())?;
                method.run(&train, &test, 26, generations, seed)
            })?;
            entries.push(Entry {
                id,
                dataset: format!("{set} (generated, 400 points, 30 % test)"),
                method: method.describe(26, generations),
                paper: None,
                accuracy,
                seconds,
                figures: vec![boundaries.clone()],
                note: None,
            });
        }
    }
    Ok(entries)
}

/// Adds `figure` to the entry `id`.
fn attach(entries: &mut [Entry], id: &str, figure: &str) {
    if let Some(e) = entries.iter_mut().find(|e| e.id == id) {
        e.figures.push(figure.to_owned());
    }
}

fn progress(id: &str, seeds: u64) {
    eprintln!("[reproduce-paper] {id}: {seeds} seeds");
}

/// Mean seconds and accuracies of `seeds` runs of `run(seed)`.
fn repeat(
    seeds: u64,
    mut run: impl FnMut(u64) -> Result<f64, String>,
) -> Result<(AccuracySummary, f64), String> {
    let start = Instant::now();
    let accs = (0..seeds).map(&mut run).collect::<Result<Vec<_>, _>>()?;
    Ok((
        AccuracySummary::of(&accs),
        start.elapsed().as_secs_f64() / seeds as f64,
    ))
}

fn fixture_experiments(fixture: Fixture, seeds: u64) -> Result<Vec<Entry>, String> {
    let data = fixture.load().map_err(|e| e.to_string())?;
    // Digits is 1797 × 64 with 10 classes: fewer generations keep the full
    // run within minutes.
    let (population, generations) = if fixture == Fixture::Digits {
        (26, 20)
    } else {
        (26, 50)
    };
    Method::ALL
        .into_iter()
        .map(|method| {
            let id = format!("{}-{}", fixture.name(), method.id());
            progress(&id, seeds);
            let (accuracy, seconds) = repeat(seeds, |seed| {
                let (train, test) =
                    train_test_split(&data, 0.2, seed, true).map_err(|e| e.to_string())?;
                method.run(&train, &test, population, generations, seed)
            })?;
            Ok(Entry {
                id,
                dataset: fixture.name().into(),
                method: method.describe(population, generations),
                paper: None,
                accuracy,
                seconds,
                figures: Vec::new(),
                note: None,
            })
        })
        .collect()
}

/// The paper's heart-disease table (ALGORITHM.md §7): PLAN in every mode and ENE +
/// MLP on the reference's exact 20 % and 90 % test splits, beside the
/// paper's figures.
fn heart_disease(data_dir: &Path, seeds: u64, out: &Path) -> Result<Vec<Entry>, String> {
    // (split, the paper's PLAN figure and range, then its MLP, LR, RF and XGBoost figures)
    let splits = [
        ("0.2", 0.95, "0.8833–0.9500", 0.93, 0.8833, 0.9000, 0.8833),
        ("0.9", 0.8235, "0.8235", 0.4596, 0.7353, 0.7757, 0.7647),
    ];
    let mut entries = Vec::new();
    for (heart, (split, paper_plan, plan_range, paper_mlp, paper_lr, paper_rf, paper_xgb)) in
        HeartSplit::ALL.into_iter().zip(splits)
    {
        let loaded = heart.load_from(data_dir);
        for method in Method::ALL {
            let id = format!("heart-{split}-{}", method.id());
            let paper = match method {
                Method::Plan(Mode::WeightsFitStart) => Some(paper_plan),
                Method::Mlp => Some(paper_mlp),
                Method::LogisticRegression => Some(paper_lr),
                Method::RandomForest => Some(paper_rf),
                _ => None,
            };
            let (population, generations) = (100, 100);
            let mut entry = Entry {
                id: id.clone(),
                dataset: format!(
                    "heart disease, {}% test",
                    if split == "0.2" { 20 } else { 90 }
                ),
                method: method.describe(population, generations),
                paper,
                accuracy: AccuracySummary::of(&[]),
                seconds: 0.0,
                figures: Vec::new(),
                note: None,
            };
            match &loaded {
                Ok((train, test)) => {
                    progress(&id, seeds);
                    let (accuracy, seconds) = repeat(seeds, |seed| {
                        method.run(train, test, population, generations, seed)
                    })?;
                    entry.accuracy = accuracy;
                    entry.seconds = seconds;
                    if matches!(method, Method::Mlp) {
                        entry.note = Some(format!(
                            "paper's figure is its Keras MLP (gradient-trained){}",
                            if split == "0.2" {
                                ", range 0.8333–0.9300"
                            } else {
                                ""
                            }
                        ));
                    }
                    if matches!(method, Method::Plan(Mode::WeightsFitStart)) {
                        entry.note = Some(format!("paper's PLAN figure: {plan_range}"));
                        if split == "0.2" {
                            eprintln!("[reproduce-paper] figure: heart-disease training history");
                            entry.figures.push(figures::heart_history(train, out)?);
                        }
                    }
                }
                Err(why) => {
                    entry.note = Some(format!(
                        "skipped: {why}. The splits ship in fixtures/datasets/heart-splits/; \
                         --data-dir or PLAN_DATA_DIR names another folder holding heart-splits/"
                    ));
                }
            }
            entries.push(entry);
        }
        entries.push(Entry {
            id: format!("heart-{split}-xgboost"),
            dataset: format!("heart disease, {}% test", if split == "0.2" { 20 } else { 90 }),
            method: "XGBoost (the paper's row)".into(),
            paper: Some(paper_xgb),
            accuracy: AccuracySummary::of(&[]),
            seconds: 0.0,
            figures: Vec::new(),
            note: Some("paper only: no XGBoost here; the random forest row is the tree-ensemble baseline we run".into()),
        });
    }
    Ok(entries)
}

/// Writes, for every fixture, the train/test indices of the 80/20 stratified
/// split of `seed` and our plain-fit test accuracy on it.
pub fn export_splits(seed: u64, out: &Path) -> Result<(), ReproduceError> {
    splits(seed, out).map_err(|reason| ReproduceError::Run {
        what: "export-splits".into(),
        reason,
    })
}

fn splits(seed: u64, out: &Path) -> Result<(), String> {
    let mut entries = Vec::new();
    for fixture in Fixture::ALL {
        let data = fixture.load().map_err(|e| e.to_string())?;
        let (train_idx, test_idx) =
            split_indices(&data, 0.2, seed, true).map_err(|e| e.to_string())?;
        let (train, test) = (data.subset(&train_idx), data.subset(&test_idx));
        let (train, test) = (
            train.map_err(|e| e.to_string())?,
            test.map_err(|e| e.to_string())?,
        );
        let accuracy = Method::Plan(Mode::Cumulative).run(&train, &test, 2, 1, seed)?;
        entries.push(serde_json::json!({
            "dataset": fixture.name(),
            "file": fixture.path(),
            "train": train_idx,
            "test": test_idx,
            "accuracy": accuracy,
        }));
    }
    let text = serde_json::to_string(&entries).map_err(|e| e.to_string())?;
    plan_io::write_atomic(out, text.as_bytes())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    eprintln!("wrote {}", out.display());
    Ok(())
}
