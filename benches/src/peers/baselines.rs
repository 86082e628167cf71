//! `bench-peers --baselines-only`: our logistic regression and random
//! forest (smartcore, set up as scikit-learn's defaults) beside
//! scikit-learn's own on the same splits: the heart-disease splits of the
//! paper's table and the 80/20 split of seed 0 of every shipped data set.

use std::path::Path;
use std::process::Command;

use plan_core::{Dataset, split_indices};
use plan_fixtures::{Fixture, HeartSplit};
use serde::Serialize;

use plan_experiments::stats::median;
use plan_reproduce as baselines;
use plan_setup::pinned_venv;

/// scikit-learn 1.5.2's venv (also `cross-check-text`'s).
pub const VENV: &str = "target/peer-venv-sklearn";
/// Its hash-pinned requirements.
pub const REQUIREMENTS: &str = "benches/peers/sklearn-requirements.txt";
const CASES: &str = "target/baseline-splits.json";
/// How far from scikit-learn's accuracy ours may be.
pub const TOLERANCE: f64 = 0.01;
/// Forest seeds per split (each side's median is compared).
const FOREST_SEEDS: u64 = 5;

/// One split's accuracies, ours and scikit-learn's.
#[derive(Debug, Serialize)]
pub struct BaselineRow {
    name: String,
    lr_ours: f64,
    lr_sklearn: f64,
    rf_ours_median: f64,
    rf_sklearn_median: f64,
    lr_within: bool,
    rf_within: bool,
}

/// The splits compared: (name, train, test).
fn splits(data_dir: &Path) -> Result<Vec<(String, Dataset, Dataset)>, String> {
    let mut out = Vec::new();
    for heart in HeartSplit::ALL {
        let (train, test) = heart.load_from(data_dir).map_err(|e| e.to_string())?;
        out.push((format!("heart-{}", heart.name()), train, test));
    }
    for fixture in Fixture::ALL {
        let data = fixture.load().map_err(|e| e.to_string())?;
        let (tr, te) = split_indices(&data, 0.2, 0, true).map_err(|e| e.to_string())?;
        let subset = |i: &[usize]| data.subset(i).map_err(|e| e.to_string());
        out.push((fixture.name().to_owned(), subset(&tr)?, subset(&te)?));
    }
    Ok(out)
}

fn rows(d: &Dataset) -> Vec<Vec<f32>> {
    (0..d.n_samples())
        .filter_map(|i| d.x().row(i).map(<[f32]>::to_vec))
        .collect()
}

/// Runs both sides and returns a row per split.
pub fn compare(python: &str, data_dir: &Path) -> Result<Vec<BaselineRow>, String> {
    let python = pinned_venv(python, VENV, &[REQUIREMENTS])?;
    let splits = splits(data_dir)?;
    let seeds: Vec<u64> = (0..FOREST_SEEDS).collect();
    let cases: Vec<_> = splits
        .iter()
        .map(|(name, train, test)| {
            serde_json::json!({
                "name": name,
                "train": rows(train), "train_y": train.targets(),
                "test": rows(test), "test_y": test.targets(),
                "seeds": seeds,
            })
        })
        .collect();
    let text = serde_json::to_string(&cases).map_err(|e| e.to_string())?;
    std::fs::write(CASES, text).map_err(|e| format!("cannot write {CASES}: {e}"))?;
    eprintln!(
        "[bench-peers] scikit-learn's baselines on {} splits",
        splits.len()
    );
    let theirs: Vec<serde_json::Value> = plan_setup::json_output(
        Command::new(&python).args(["benches/peers/sklearn_baselines.py", CASES]),
        "scikit-learn's baselines",
    )?;
    let mut result = Vec::new();
    for ((name, train, test), t) in splits.iter().zip(&theirs) {
        let lr_ours = baselines::logistic_regression(train, test)?;
        let rf_ours = seeds
            .iter()
            .map(|&s| baselines::random_forest(train, test, s))
            .collect::<Result<Vec<_>, _>>()?;
        let lr_sklearn = t["logistic_regression"].as_f64().unwrap_or(f64::NAN);
        let rf_sklearn: Vec<f64> = t["random_forest"]
            .as_array()
            .map(|a| a.iter().filter_map(serde_json::Value::as_f64).collect())
            .unwrap_or_default();
        let (rf_ours_median, rf_sklearn_median) = (
            median(rf_ours).unwrap_or(f64::NAN),
            median(rf_sklearn).unwrap_or(f64::NAN),
        );
        result.push(BaselineRow {
            name: name.clone(),
            lr_ours,
            lr_sklearn,
            rf_ours_median,
            rf_sklearn_median,
            lr_within: (lr_ours - lr_sklearn).abs() <= TOLERANCE,
            rf_within: (rf_ours_median - rf_sklearn_median).abs() <= TOLERANCE,
        });
    }
    Ok(result)
}

/// The table, and an error when our logistic regression is not within
/// [`TOLERANCE`] of scikit-learn's on every split (the forests' draws
/// differ, so theirs is reported, not required).
pub fn print(rows: &[BaselineRow]) -> Result<(), String> {
    println!(
        "\n| split | LR ours | LR scikit-learn | RF ours (median of {FOREST_SEEDS}) | RF scikit-learn |\n|---|---|---|---|---|"
    );
    let mark = |ok: bool| if ok { "" } else { " ✗" };
    for r in rows {
        println!(
            "| {} | {:.4} | {:.4}{} | {:.4} | {:.4}{} |",
            r.name,
            r.lr_ours,
            r.lr_sklearn,
            mark(r.lr_within),
            r.rf_ours_median,
            r.rf_sklearn_median,
            mark(r.rf_within)
        );
    }
    let off: Vec<&str> = rows
        .iter()
        .filter(|r| !r.lr_within)
        .map(|r| r.name.as_str())
        .collect();
    if off.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "logistic regression is more than {TOLERANCE} from scikit-learn's on {}",
            off.join(", ")
        ))
    }
}
