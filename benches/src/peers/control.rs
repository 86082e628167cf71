//! The control part of `bench-peers`: ENE on our native environments
//! against the reference's ENE on gymnasium, same genomes, population,
//! episodes, normaliser and held-out judging: timed to solve, and judged
//! on quality at equal generations (the best held-out return within the
//! generations both runs of a seed reached, capped at the threshold since
//! a solved run stops there: median, bootstrap 95 % interval and a
//! Mann–Whitney rank test).
//! The reference's runs are cached in `target/peer-control-cache/` by
//! case, seed and budget, so a change on our side re-runs only ours.

use std::path::Path;
use std::process::Command;

use serde::Serialize;

use plan_experiments::stats::MedianCi;
use plan_reproduce::against_reference::{CASES, Quality};
use plan_reproduce::control::{self, ControlRun, PolicyKind, RunSummary, Task};

const CACHE: &str = "target/peer-control-cache";

/// One compared case.
#[derive(Debug, Serialize)]
pub struct ControlRow {
    case: String,
    ours: RunSummary,
    reference: RunSummary,
    /// Reference seconds to solve over ours (medians), when both solved.
    solve_ratio: Option<f64>,
    /// Reference seconds per generation over ours (medians).
    generation_ratio: f64,
    quality: Quality,
}

/// Runs every case `seeds` times on each side, alternating, the reference
/// stopped after `budget` seconds a run.
pub fn compare(python: &Path, seeds: u64, budget: f64) -> Result<Vec<ControlRow>, String> {
    let mut rows = Vec::new();
    for (task, policy) in &CASES {
        let case = format!(
            "{} {} pop {} × {} episodes",
            task.env,
            policy.name(),
            task.population,
            task.episodes
        );
        eprintln!("[bench-peers] control: {case}");
        let states = serde_json::to_string(&control::held_out_states(task.env)?)
            .map_err(|e| e.to_string())?;
        let (mut ours, mut theirs) = (Vec::new(), Vec::new());
        for seed in 0..seeds {
            ours.push(control::run(task, *policy, seed)?);
            theirs.push(reference(
                python,
                &Run {
                    task,
                    policy: *policy,
                    seed,
                    budget,
                    states: &states,
                },
            )?);
        }
        let quality = Quality::of(task, &ours, &theirs);
        let (ours, reference) = (RunSummary::of(&ours), RunSummary::of(&theirs));
        rows.push(ControlRow {
            quality,
            case,
            solve_ratio: reference
                .median_seconds_to_solve
                .zip(ours.median_seconds_to_solve)
                .map(|(r, o)| r / o),
            generation_ratio: reference.median_seconds_per_generation
                / ours.median_seconds_per_generation,
            ours,
            reference,
        });
    }
    Ok(rows)
}

/// One run of the reference's: a case, a seed, the wall-clock budget
/// and the held-out start states (JSON).
struct Run<'a> {
    task: &'a Task,
    policy: PolicyKind,
    seed: u64,
    budget: f64,
    states: &'a str,
}

/// The reference's run: from the cache, else run and cached.
fn reference(python: &Path, run: &Run<'_>) -> Result<ControlRun, String> {
    let task = run.task;
    let key = format!(
        "{}-{}-p{}-e{}-g{}-s{}-b{}.json",
        task.env,
        run.policy.name(),
        task.population,
        task.episodes,
        task.generations,
        run.seed,
        run.budget
    );
    let cached = Path::new(CACHE).join(key);
    if let Ok(text) = std::fs::read_to_string(&cached)
        && let Ok(run) = serde_json::from_str::<ControlRun>(&text)
    {
        return Ok(run);
    }
    let text = run_reference(python, run)?;
    std::fs::create_dir_all(CACHE).map_err(|e| format!("cannot create {CACHE}: {e}"))?;
    plan_io::write_atomic(&cached, text.as_bytes()).map_err(|e| e.to_string())?;
    serde_json::from_str(&text).map_err(|e| e.to_string())
}

fn run_reference(python: &Path, run: &Run<'_>) -> Result<String, String> {
    let Run { task, policy, .. } = *run;
    let out = Command::new(python)
        .arg("benches/peers/reference_control.py")
        .args([task.env, policy.name()])
        .args([task.population, task.episodes, task.generations].map(|v| v.to_string()))
        .args([
            run.seed.to_string(),
            run.budget.to_string(),
            run.states.to_owned(),
        ])
        .output()
        .map_err(|e| format!("running the reference: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout).trim().to_owned();
    match serde_json::from_str::<ControlRun>(&text) {
        Ok(_) => Ok(text),
        Err(_) => Err(format!(
            "the reference's {} {} run printed {text:?} (exit {})",
            task.env,
            policy.name(),
            out.status
        )),
    }
}

/// The Markdown table of the rows.
pub fn print(rows: &[ControlRow]) {
    let secs = |v: Option<f64>| v.map_or("—".to_owned(), plan_experiments::seconds);
    println!(
        "\n| control case | side | solved | generation | seconds to solve | seconds / generation | best held-out |\n|---|---|---|---|---|---|---|"
    );
    for r in rows {
        for (name, s) in [("reference", &r.reference), ("ours", &r.ours)] {
            println!(
                "| {} | {name} | {}/{} | {} | {} | {:.4} | {:.1} |",
                r.case,
                s.solved,
                s.runs,
                s.median_generation_to_solve
                    .map_or("—".into(), |g| format!("{g:.0}")),
                secs(s.median_seconds_to_solve),
                s.median_seconds_per_generation,
                s.mean_best_held_out
            );
        }
        println!(
            "| {} | ratio | | | {} | {:.0}× | |",
            r.case,
            r.solve_ratio.map_or("—".into(), |x| format!("{x:.0}×")),
            r.generation_ratio
        );
    }
    println!(
        "\nQuality at equal generations: best held-out return within the generations both runs of a seed reached, capped at the threshold \
         (median [bootstrap 95 % interval]; two-sided Mann–Whitney p).\n\n\
         | control case | reference | ours | p | ours significantly worse |\n|---|---|---|---|---|"
    );
    for r in rows {
        let q = &r.quality;
        println!(
            "| {} | {} | {} | {} | {} |",
            r.case,
            MedianCi::show_of(q.reference.as_ref(), 1),
            MedianCi::show_of(q.ours.as_ref(), 1),
            q.p_value.map_or("—".into(), |p| format!("{p:.3}")),
            if q.ours_significantly_worse {
                "**yes**"
            } else {
                "no"
            }
        );
    }
}
