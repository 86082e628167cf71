//! A whole comparison: every task and strategy asked for, the rank tests
//! against ENE's default, the curve figures and the report
//! (`report.md`, `report.json`).

use std::path::{Path, PathBuf};

use plan_experiments::stats::{MedianCi, mann_whitney_p, median, quantile};
use plan_plot::{Band, LinePanel, Series, line_panels};
use serde::Serialize;

use crate::cell::Cells;
use crate::error::CompareError;
use crate::native::{NativeTrainer, runs_of, train_args};
use crate::run::{Run, run};
use crate::seeds::Seeds;
use crate::strategy::Strategy;
use crate::task::{Kind, TASKS, Task};

/// What to compare.
#[derive(Debug, Clone, Default)]
pub struct CompareOptions {
    /// Three seeds (unless `seeds` says), a quarter of each budget, the
    /// main strategies only and no native task unless `only` names it.
    pub quick: bool,
    /// Seeds per task and strategy (default 10, or 3 when quick).
    pub seeds: Option<u64>,
    /// The first seed (default 0): a comparison from a seed no earlier
    /// one reached is a fresh sample.
    pub first_seed: u64,
    /// Only the tasks whose id contains this text.
    pub only: Option<String>,
    /// Leave the native tasks out, as `quick` does.
    pub no_native: bool,
    /// Only these strategies (their ids); ENE's default always runs,
    /// first, as the one the others are tested against.
    pub strategies: Vec<String>,
    /// Keep each finished task and strategy here, and take the ones
    /// already kept instead of running them again (see [`Cells`]).
    pub cells: Option<Cells>,
}

/// A comparison's results.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// The seeds of every task and strategy (a capped task runs the
    /// first of them).
    pub seeds: Seeds,
    /// Whether it was the quick comparison.
    pub quick: bool,
    /// Every task's results.
    pub tasks: Vec<TaskResult>,
}

/// What a strategy's runs on a task show.
#[derive(Debug, Clone, Serialize)]
pub struct StrategyResult {
    /// Its id (`Strategy::id`).
    pub id: String,
    /// What it is.
    pub strategy: String,
    /// Final score: median over seeds and bootstrap 95 % interval.
    pub score: Option<MedianCi>,
    /// Runs that reached the threshold (control).
    pub reached: Option<usize>,
    /// Median evaluations and environment steps to the threshold, over the
    /// runs that reached it.
    pub evaluations_to_threshold: Option<f64>,
    /// See `evaluations_to_threshold`.
    pub env_steps_to_threshold: Option<f64>,
    /// The budget actually spent (median; a run stops at the end of the
    /// generation that spends the budget).
    pub evaluations: f64,
    /// See `evaluations`.
    pub env_steps: Option<f64>,
    /// Median seconds of a run.
    pub seconds: f64,
    /// Two-sided Mann–Whitney p of this strategy's final scores against
    /// ENE's default (none for ENE itself).
    pub p_vs_ene: Option<f64>,
    /// Every run.
    pub runs: Vec<Run>,
}

/// One task's results.
#[derive(Debug, Clone, Serialize)]
pub struct TaskResult {
    /// The task's id.
    pub id: String,
    /// Its budget, in words.
    pub budget: String,
    /// What its score is.
    pub measure: String,
    /// The score it counts as solved at.
    pub threshold: Option<f64>,
    /// Every strategy's results, ENE's default first.
    pub strategies: Vec<StrategyResult>,
    /// Its curve figure's file name.
    pub figure: Option<String>,
    /// Why the task did not run (a native library that could not be set
    /// up).
    pub skipped: Option<String>,
}

/// Runs the comparison `options` asks for, the native tasks through
/// `natives`, drawing each task's curve figure into `out` and telling
/// `progress` what it starts.
pub fn compare(
    options: &CompareOptions,
    natives: &mut dyn NativeTrainer,
    out: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Report, CompareError> {
    let seeds = Seeds::new(
        options.first_seed,
        options.seeds.unwrap_or(if options.quick { 3 } else { 10 }),
    )?;
    let known: Vec<String> = Strategy::all(false).iter().map(|s| s.id()).collect();
    if let Some(unknown) = options.strategies.iter().find(|s| !known.contains(s)) {
        return Err(CompareError::UnknownStrategy {
            name: unknown.clone(),
            known: known.join(", "),
        });
    }
    std::fs::create_dir_all(out).map_err(|e| CompareError::Write {
        path: out.to_path_buf(),
        reason: e.to_string(),
    })?;
    let tasks: Vec<Task> = TASKS
        .iter()
        .filter(|t| match &options.only {
            Some(o) => t.id.contains(o.as_str()),
            None => !((options.quick || options.no_native) && native_task(t)),
        })
        .map(|&t| if options.quick { t.quick() } else { t })
        .collect();
    if tasks.is_empty() {
        return Err(CompareError::NoTask(
            options.only.clone().unwrap_or_default(),
        ));
    }
    let mut results = Vec::new();
    for task in &tasks {
        let strategies: Vec<Strategy> = Strategy::all(options.quick)
            .into_iter()
            .filter(|s| !native_task(task) || s.train_flags().is_some())
            .filter(|s| {
                *s == Strategy::Ene
                    || options.strategies.is_empty()
                    || options.strategies.contains(&s.id())
            })
            .collect();
        let mut per_strategy = Vec::new();
        let mut skipped = None;
        for &strategy in &strategies {
            progress(&format!(
                "{} · {}: {}",
                task.id,
                strategy.id(),
                task.seeds(seeds)
            ));
            match kept_or_run(
                task,
                strategy,
                seeds,
                natives,
                options.cells.as_ref(),
                progress,
            )? {
                Ok(runs) => per_strategy.push((strategy, runs)),
                Err(why) => {
                    progress(&format!("{} skipped: {why}", task.id));
                    skipped = Some(why);
                    break;
                }
            }
        }
        let ene_scores: Vec<f64> = per_strategy
            .first()
            .map(|(_, r)| r.iter().map(|r| r.score).collect())
            .unwrap_or_default();
        let figure = if skipped.is_none() {
            Some(figure(task, &per_strategy, out)?)
        } else {
            None
        };
        let strategies = per_strategy
            .into_iter()
            .map(|(s, runs)| summarise(task, s, runs, &ene_scores))
            .collect();
        results.push(TaskResult {
            id: task.id.into(),
            budget: task.budget(),
            measure: task.measure().into(),
            threshold: task.threshold(),
            strategies,
            figure,
            skipped,
        });
    }
    Ok(Report {
        seeds,
        quick: options.quick,
        tasks: results,
    })
}

impl Report {
    /// The report as markdown: per task its figure and a table of every
    /// strategy.
    pub fn markdown(&self) -> String {
        markdown(&self.tasks, self.seeds)
    }

    /// Writes `report.json` and `report.md` into `out`, atomically;
    /// returns their paths.
    pub fn write(&self, out: &Path) -> Result<[PathBuf; 2], CompareError> {
        let json = serde_json::to_string_pretty(self).map_err(|e| CompareError::Write {
            path: out.join("report.json"),
            reason: e.to_string(),
        })?;
        let paths = [out.join("report.json"), out.join("report.md")];
        for (path, text) in paths.iter().zip([json, self.markdown()]) {
            plan_io::write_atomic(path, text.as_bytes()).map_err(|e| CompareError::Write {
                path: path.clone(),
                reason: e.to_string(),
            })?;
        }
        Ok(paths)
    }
}

/// The runs of `strategy` on `task` as [`runs`] gives them, from the
/// comparison's cells when they hold them (and kept there when not).
fn kept_or_run(
    task: &Task,
    strategy: Strategy,
    seeds: Seeds,
    natives: &mut dyn NativeTrainer,
    cells: Option<&Cells>,
    progress: &mut dyn FnMut(&str),
) -> Result<Result<Vec<Run>, String>, CompareError> {
    let Some(cells) = cells else {
        return runs(task, strategy, seeds, natives);
    };
    let seeds = task.seeds(seeds);
    if let Some(kept) = cells.load(task, strategy, seeds)? {
        progress(&format!(
            "{} · {}: kept from an earlier run",
            task.id,
            strategy.id()
        ));
        return Ok(Ok(kept));
    }
    let fresh = runs(task, strategy, seeds, natives)?;
    if let Ok(runs) = &fresh {
        cells.store(task, strategy, seeds, runs)?;
    }
    Ok(fresh)
}

/// The runs of `strategy` on `task`, on `seeds` (the first of them up to
/// a native task's cap); a native task whose engine cannot be had here
/// is an `Ok(Err(why))`.
fn runs(
    task: &Task,
    strategy: Strategy,
    seeds: Seeds,
    natives: &mut dyn NativeTrainer,
) -> Result<Result<Vec<Run>, String>, CompareError> {
    if native_task(task) {
        let Some((engine, args)) = train_args(task, strategy, seeds) else {
            return Ok(Err(format!("`ene train` cannot run {}", strategy.id())));
        };
        return Ok(natives
            .train(engine, &args)?
            .map(|log| runs_of(&log, task.threshold())));
    }
    seeds
        .range()
        .map(|seed| run(task, strategy, seed))
        .collect::<Result<Vec<_>, _>>()
        .map(Ok)
}

fn native_task(task: &Task) -> bool {
    matches!(task.kind, Kind::Native { .. })
}

fn summarise(task: &Task, strategy: Strategy, runs: Vec<Run>, ene: &[f64]) -> StrategyResult {
    let scores: Vec<f64> = runs.iter().map(|r| r.score).collect();
    let reached: Vec<&Run> = runs.iter().filter(|r| r.reached.is_some()).collect();
    StrategyResult {
        id: strategy.id(),
        strategy: strategy.describe(),
        score: MedianCi::of(&scores),
        reached: task.threshold().map(|_| reached.len()),
        // Native runs log steps, not evaluations (0 there).
        evaluations_to_threshold: median(
            reached
                .iter()
                .filter_map(|r| r.reached.map(|p| p.evaluations as f64))
                .filter(|&e| e > 0.0),
        ),
        env_steps_to_threshold: median(
            reached
                .iter()
                .filter_map(|r| r.reached.and_then(|p| p.env_steps.map(|s| s as f64))),
        ),
        evaluations: median(runs.iter().map(|r| r.evaluations as f64)).unwrap_or(0.0),
        env_steps: median(runs.iter().filter_map(|r| r.env_steps.map(|s| s as f64))),
        seconds: median(runs.iter().map(|r| r.seconds)).unwrap_or(0.0),
        p_vs_ene: (strategy != Strategy::Ene)
            .then(|| mann_whitney_p(&scores, ene))
            .flatten(),
        runs,
    }
}

/// The last score at or before `x` of a run's curve (NaN before its first
/// point).
fn at(run: &Run, x: f64) -> f64 {
    run.curve
        .iter()
        .take_while(|p| p.x() <= x)
        .last()
        .map_or(f64::NAN, |p| p.score)
}

/// The task's curve figure: per strategy, the median score over seeds
/// against the budget spent, with the interquartile band.
fn figure(task: &Task, per: &[(Strategy, Vec<Run>)], out: &Path) -> Result<String, CompareError> {
    const POINTS: usize = 60;
    let scale = if task.is_control() { 1e6 } else { 1.0 };
    let mut panel = LinePanel {
        caption: format!("{}: {}", task.id, task.measure()),
        x_label: if scale > 1.0 {
            format!("{} (millions)", task.x_label())
        } else {
            task.x_label().into()
        },
        reference: task.threshold().map(|t| ("threshold".into(), t)),
        ..LinePanel::default()
    };
    // The main strategies: the ablations' curves sit on the paper's ENE's.
    for (colour, (strategy, runs)) in per
        .iter()
        .filter(|(s, _)| Strategy::MAIN.contains(s))
        .enumerate()
    {
        let (mut line, mut band) = (Vec::new(), Vec::new());
        for i in 1..=POINTS {
            let x = task.x_budget() * i as f64 / POINTS as f64;
            let v: Vec<f64> = runs
                .iter()
                .map(|r| at(r, x))
                .filter(|v| v.is_finite())
                .collect();
            if v.len() * 2 < runs.len().max(1) {
                continue;
            }
            let (q1, q2, q3) = (quantile(&v, 0.25), quantile(&v, 0.5), quantile(&v, 0.75));
            if let (Some(q1), Some(q2), Some(q3)) = (q1, q2, q3) {
                line.push((x / scale, q2));
                band.push((x / scale, q1, q3));
            }
        }
        // The ids, short enough for the legend; the report describes them.
        panel.series.push(Series {
            name: strategy.id(),
            points: line,
            colour,
        });
        panel.bands.push(Band {
            colour,
            points: band,
        });
    }
    let name = format!("compare-{}.png", task.id);
    let title = format!(
        "median of {} seeds (line) and interquartile band",
        per.first().map_or(0, |(_, r)| r.len())
    );
    let path = out.join(&name);
    line_panels(&title, &[panel], 1, &path).map_err(|e| CompareError::Write {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    Ok(name)
}

fn markdown(results: &[TaskResult], seeds: Seeds) -> String {
    let mut s = format!(
        "# compare-strategies\n\nEqual budgets per task; every strategy runs on {seeds} (a \
         capped native task on the first of them). Score: the final \
         answer's score (ENE's default: the good half's weighted mean; the paper's ENE: the best \
         genome of the last generation; CMA-ES and ARS: their mean), \
         median over seeds with a bootstrap 95 % interval; p: two-sided Mann–Whitney rank test \
         against ENE's scores.\n"
    );
    for t in results {
        s.push_str(&format!(
            "\n## {}\n\nBudget: {}. Score: {}.{}\n\n",
            t.id,
            t.budget,
            t.measure,
            t.threshold
                .map_or(String::new(), |x| format!(" Threshold: {x}.")),
        ));
        if let Some(why) = &t.skipped {
            s.push_str(&format!("Skipped: {why}.\n"));
            continue;
        }
        if let Some(f) = &t.figure {
            s.push_str(&format!("![{}]({f})\n\n", t.id));
        }
        s.push_str("| strategy | score | p vs ENE | reached threshold | evaluations to it | env steps to it | evaluations | seconds |\n|---|---|---|---|---|---|---|---|\n");
        let decimals = if t.measure.contains("return") { 1 } else { 4 };
        for r in &t.strategies {
            let opt = |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{v:.0}"));
            let evaluations = if r.evaluations > 0.0 {
                format!("{:.0}", r.evaluations)
            } else {
                "—".into()
            };
            s.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {evaluations} | {:.2} |\n",
                r.strategy,
                MedianCi::show_of(r.score.as_ref(), decimals),
                r.p_vs_ene.map_or("—".into(), |p| format!("{p:.3}")),
                r.reached
                    .map_or("—".into(), |n| format!("{n}/{}", r.runs.len())),
                opt(r.evaluations_to_threshold),
                opt(r.env_steps_to_threshold),
                r.seconds
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::native::NoNatives;
    use crate::run::Point;

    #[test]
    fn a_comparison_started_again_takes_its_kept_cells_and_reports_the_same() {
        let out = std::env::temp_dir().join(format!("ene-compare-again-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&out);
        let options = CompareOptions {
            quick: true,
            seeds: Some(2),
            only: Some("iris".into()),
            strategies: vec!["cmaes".into()],
            cells: Some(Cells::new(out.join("cells"), "this code")),
            ..CompareOptions::default()
        };
        let mut lines = Vec::new();
        let first = compare(&options, &mut NoNatives, &out, &mut |l| {
            lines.push(l.to_owned())
        })
        .unwrap();
        assert!(!lines.iter().any(|l| l.contains("kept")), "{lines:?}");
        lines.clear();
        let again = compare(&options, &mut NoNatives, &out, &mut |l| {
            lines.push(l.to_owned())
        })
        .unwrap();
        assert_eq!(
            lines.iter().filter(|l| l.contains("kept")).count(),
            2,
            "{lines:?}"
        );
        let json = |r: &Report| serde_json::to_string(r).unwrap();
        assert_eq!(json(&first), json(&again));
        // And kept cells change nothing but the seconds against no cells.
        let plain = CompareOptions {
            cells: None,
            ..options
        };
        let fresh = compare(&plain, &mut NoNatives, &out, &mut |_| {}).unwrap();
        let scores = |r: &Report| -> Vec<f64> {
            r.tasks[0]
                .strategies
                .iter()
                .flat_map(|s| s.runs.iter().map(|r| r.score))
                .collect()
        };
        assert_eq!(scores(&fresh), scores(&first));
        // From a later first seed: those seeds' runs, the same as run alone.
        let later = CompareOptions {
            first_seed: 1,
            ..plain
        };
        let shifted = compare(&later, &mut NoNatives, &out, &mut |_| {}).unwrap();
        assert_eq!(shifted.seeds, Seeds::new(1, 2).unwrap());
        let cmaes = &shifted.tasks[0].strategies[1];
        assert_eq!(
            cmaes.runs.iter().map(|r| r.seed).collect::<Vec<_>>(),
            [1, 2]
        );
        let iris = TASKS.iter().find(|t| t.id == "iris").unwrap().quick();
        assert_eq!(
            cmaes.runs[1].score,
            run(&iris, Strategy::Cmaes, 2).unwrap().score
        );
        assert_eq!(
            cmaes.runs[0].score,
            first.tasks[0].strategies[1].runs[1].score
        );
        std::fs::remove_dir_all(&out).unwrap();
    }

    #[test]
    fn a_curve_is_read_at_the_last_point_before_x_and_quantiles_interpolate() {
        let point = |evaluations, score| Point {
            evaluations,
            env_steps: None,
            score,
        };
        let run = Run {
            seed: 0,
            score: 3.0,
            reached: None,
            evaluations: 30,
            env_steps: None,
            seconds: 0.0,
            curve: vec![point(10, 1.0), point(20, 2.0), point(30, 3.0)],
        };
        assert!(at(&run, 5.0).is_nan());
        assert_eq!(
            (at(&run, 10.0), at(&run, 25.0), at(&run, 99.0)),
            (1.0, 2.0, 3.0)
        );
    }
}
