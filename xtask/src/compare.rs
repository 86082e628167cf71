//! `cargo xtask compare-strategies`: how good ENE's search is per
//! evaluation, against the reference's operator semantics, our ablations,
//! CMA-ES and ARS, at equal budgets (docs/ENE.md reads the result).

use std::path::{Path, PathBuf};

use plan_plot::{Band, LinePanel, Series, line_panels};
use serde::Serialize;

use crate::compare_strategy::Strategy;
use crate::compare_task::{self, Natives, Run, TASKS, Task};
use plan_experiments::stats::MedianCi;
use plan_experiments::stats::mann_whitney_p;
use plan_experiments::stats::{median, quantile};

/// Options of `compare-strategies`.
#[derive(clap::Args)]
pub(crate) struct CompareArgs {
    /// Three seeds, a quarter of each budget and no ablations (the main
    /// four strategies).
    #[arg(long)]
    quick: bool,
    /// Seeds per task and strategy (default 10, or 3 with --quick).
    #[arg(long)]
    seeds: Option<u64>,
    /// Where report.md, report.json and the figures go.
    #[arg(long, default_value = "target/compare-strategies")]
    out: PathBuf,
    /// Only the tasks whose id contains this text (e.g. `pendulum`).
    #[arg(long)]
    only: Option<String>,
    /// Leave out the native tasks (MuJoCo, Box2D), as --quick does.
    #[arg(long)]
    no_native: bool,
    /// Only these strategies (ids as report.json spells them,
    /// comma-separated); ENE's default always runs, first, as the one the
    /// others are tested against.
    #[arg(long, value_delimiter = ',')]
    strategies: Vec<String>,
    /// The Python whose pip fetches MuJoCo and cmake for the native tasks
    /// (Pusher, LunarLander; not run with --quick unless --only names
    /// them).
    #[arg(long, default_value = "python3")]
    python: String,
}

/// What a strategy's runs on a task show.
#[derive(Debug, Serialize)]
struct StrategyResult {
    id: String,
    strategy: String,
    /// Final score: median over seeds and bootstrap 95 % interval.
    score: Option<MedianCi>,
    /// Runs that reached the threshold (control).
    reached: Option<usize>,
    /// Median evaluations and environment steps to the threshold, over the
    /// runs that reached it.
    evaluations_to_threshold: Option<f64>,
    env_steps_to_threshold: Option<f64>,
    /// The budget actually spent (median; a run stops at the end of the
    /// generation that spends the budget).
    evaluations: f64,
    env_steps: Option<f64>,
    seconds: f64,
    /// Two-sided Mann–Whitney p of this strategy's final scores against
    /// ENE's (none for ENE itself).
    p_vs_ene: Option<f64>,
    runs: Vec<Run>,
}

/// One task's results.
#[derive(Debug, Serialize)]
struct TaskResult {
    id: String,
    budget: String,
    measure: String,
    threshold: Option<f64>,
    strategies: Vec<StrategyResult>,
    figure: Option<String>,
    /// Why the task did not run (a native library that could not be set
    /// up).
    skipped: Option<String>,
}

pub(crate) fn compare_strategies(args: &CompareArgs) -> Result<(), String> {
    let seeds = args.seeds.unwrap_or(if args.quick { 3 } else { 10 });
    if seeds == 0 {
        return Err("--seeds must be at least 1".into());
    }
    let known: Vec<String> = Strategy::all(false).iter().map(|s| s.id()).collect();
    if let Some(unknown) = args.strategies.iter().find(|s| !known.contains(s)) {
        return Err(format!(
            "no strategy is called {unknown:?}; these are: {}",
            known.join(", ")
        ));
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| format!("cannot create {}: {e}", args.out.display()))?;
    let native = |t: &Task| matches!(t.kind, compare_task::Kind::Native { .. });
    let tasks: Vec<Task> = TASKS
        .iter()
        .filter(|t| match &args.only {
            Some(o) => t.id.contains(o.as_str()),
            None => !((args.quick || args.no_native) && native(t)),
        })
        .map(|&t| if args.quick { t.quick() } else { t })
        .collect();
    if tasks.is_empty() {
        return Err(format!("no task's id contains {:?}", args.only));
    }
    let mut natives = Natives::new(&args.python);
    let mut results = Vec::new();
    for task in &tasks {
        let strategies: Vec<Strategy> = Strategy::all(args.quick)
            .into_iter()
            .filter(|s| !native(task) || s.train_flags().is_some())
            .filter(|s| {
                *s == Strategy::Ene
                    || args.strategies.is_empty()
                    || args.strategies.contains(&s.id())
            })
            .collect();
        let mut per_strategy = Vec::new();
        let mut skipped = None;
        for &strategy in &strategies {
            eprintln!(
                "[compare-strategies] {} · {}: {} seeds",
                task.id,
                strategy.id(),
                task.seeds(seeds)
            );
            match compare_task::runs(task, strategy, seeds, &mut natives, &args.out)? {
                Ok(runs) => per_strategy.push((strategy, runs)),
                Err(why) => {
                    eprintln!("[compare-strategies] {} skipped: {why}", task.id);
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
            Some(figure(task, &per_strategy, &args.out)?)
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
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "seeds": seeds,
        "quick": args.quick,
        "tasks": results,
    }))
    .map_err(|e| e.to_string())?;
    write(&args.out.join("report.json"), &json)?;
    let md = markdown(&results, seeds);
    write(&args.out.join("report.md"), &md)?;
    println!("{md}");
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    plan_io::write_atomic(path, text.as_bytes()).map_err(|e| e.to_string())?;
    eprintln!("[compare-strategies] wrote {}", path.display());
    Ok(())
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
fn figure(task: &Task, per: &[(Strategy, Vec<Run>)], out: &Path) -> Result<String, String> {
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
        panel.series.push(Series {
            name: strategy.describe(),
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
        "{}: each strategy's median {} over {} seeds (line) and interquartile band",
        task.id,
        task.measure(),
        per.first().map_or(0, |(_, r)| r.len())
    );
    line_panels(&title, &[panel], 1, &out.join(&name)).map_err(|e| e.to_string())?;
    Ok(name)
}

fn markdown(results: &[TaskResult], seeds: u64) -> String {
    let mut s = format!(
        "# compare-strategies\n\nEqual budgets per task; {seeds} seeds per strategy. Score: the final \
         answer's score (ENE: the best genome of the last generation; CMA-ES and ARS: their mean), \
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
    use crate::compare_task::Point;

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
