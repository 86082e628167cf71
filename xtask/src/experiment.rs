//! The experiments of `reproduce-paper`.
//!
//! At this stage: the plain cumulative PLAN fit (linear potentiation,
//! standard scaler) on the shipped fixtures, 80/20 stratified split, one
//! split per seed.

use std::time::Instant;

use ene_fitness::{Scored, accuracy};
use plan_core::{Classifier, PlanModel, split_indices, train_test_split};
use plan_fixtures::Fixture;

use crate::ReproduceArgs;
use crate::report::{self, AccuracySummary, Entry};

/// Runs every experiment, prints a progress line for each and the table,
/// and writes the report files.
pub(crate) fn reproduce_paper(args: &ReproduceArgs) -> Result<(), String> {
    let seeds = args.seeds.unwrap_or(if args.quick { 3 } else { 10 });
    if seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    let mut entries = Vec::new();
    for fixture in Fixture::ALL {
        eprintln!(
            "[reproduce-paper] {}: plain PLAN fit, {seeds} seeds",
            fixture.name()
        );
        entries.push(plain_fit(fixture, seeds)?);
    }
    print!("{}", report::markdown(&entries));
    report::write(&args.out, &entries)?;
    eprintln!(
        "[reproduce-paper] wrote {}/report.md and report.json",
        args.out.display()
    );
    Ok(())
}

fn plain_fit(fixture: Fixture, seeds: u64) -> Result<Entry, String> {
    let data = fixture.load().map_err(|e| e.to_string())?;
    let mut accs = Vec::new();
    let mut seconds = 0.0;
    for seed in 0..seeds {
        let (train, test) = train_test_split(&data, 0.2, seed, true).map_err(|e| e.to_string())?;
        let start = Instant::now();
        let model = PlanModel::params().fit(&train).map_err(|e| e.to_string())?;
        let proba = model.predict_proba(test.x()).map_err(|e| e.to_string())?;
        seconds += start.elapsed().as_secs_f64();
        let scored = Scored::new(test.targets(), proba.as_slice(), test.n_classes())
            .map_err(|e| e.to_string())?;
        accs.push(accuracy(&scored));
    }
    Ok(Entry {
        id: format!("{}-plan-cumulative", fixture.name()),
        dataset: fixture.name().into(),
        method: "PLAN cumulative fit (linear)".into(),
        paper: None,
        accuracy: AccuracySummary::of(&accs),
        seconds: seconds / seeds as f64,
        figures: Vec::new(),
    })
}

/// Writes, for every fixture, the train/test indices of the 80/20 stratified
/// split of `seed` and our plain-fit test accuracy on it.
pub(crate) fn export_splits(seed: u64, out: &std::path::Path) -> Result<(), String> {
    let mut entries = Vec::new();
    for fixture in Fixture::ALL {
        let data = fixture.load().map_err(|e| e.to_string())?;
        let (train_idx, test_idx) =
            split_indices(&data, 0.2, seed, true).map_err(|e| e.to_string())?;
        let (train, test) = train_test_split(&data, 0.2, seed, true).map_err(|e| e.to_string())?;
        let model = PlanModel::params().fit(&train).map_err(|e| e.to_string())?;
        let proba = model.predict_proba(test.x()).map_err(|e| e.to_string())?;
        let scored = Scored::new(test.targets(), proba.as_slice(), test.n_classes())
            .map_err(|e| e.to_string())?;
        entries.push(serde_json::json!({
            "dataset": fixture.name(),
            "file": fixture.path(),
            "train": train_idx,
            "test": test_idx,
            "accuracy": accuracy(&scored),
        }));
    }
    let text = serde_json::to_string(&entries).map_err(|e| e.to_string())?;
    std::fs::write(out, text).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    eprintln!("wrote {}", out.display());
    Ok(())
}
