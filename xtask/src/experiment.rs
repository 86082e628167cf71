//! The experiments of `reproduce-paper`.
//!
//! At this stage: the plain cumulative PLAN fit (linear potentiation,
//! standard scaler) on the shipped fixtures, 80/20 stratified split, one
//! split per seed.

use std::time::Instant;

use ene_fitness::{Scored, accuracy};
use plan_core::{PlanModel, train_test_split};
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
