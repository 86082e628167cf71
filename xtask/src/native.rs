//! The rows of `reproduce-paper` whose tasks link a native library (MuJoCo,
//! Box2D): each runs through its crate's `train` example, built with the
//! library by the xtask (which itself must build without it), and its
//! JSON (`ene_control::TrainLog`) becomes a report row and a figure.

use std::path::Path;
use std::process::Command;

use ene_control::{RunLog, TrainLog};
use plan_plot::{LinePanel, Series, line_panels};

use crate::control::{ControlEntry, ControlRun, Point};

/// One experiment and its budget.
pub(crate) struct Experiment {
    pub(crate) id: &'static str,
    /// The example's `--task`.
    pub(crate) task: &'static str,
    pub(crate) policy: &'static str,
    pub(crate) describe: &'static str,
    pub(crate) population: usize,
    pub(crate) episodes: usize,
    pub(crate) generations: usize,
    pub(crate) quick_generations: usize,
    /// Held-out episodes each generation's best is judged on.
    pub(crate) held_out: u64,
    /// At most this many seeds (these runs take minutes).
    pub(crate) max_seeds: u64,
    pub(crate) threshold: Option<f64>,
    /// Wall-clock cap of a run in the full budget, seconds (a run stops
    /// after the generation that passes it).
    pub(crate) seconds: Option<f64>,
    /// Further arguments of the example.
    pub(crate) extra: &'static [&'static str],
    /// The figure it is drawn in.
    pub(crate) figure: &'static str,
    pub(crate) note: Option<&'static str>,
}

impl Experiment {
    /// The generation budget, full or quick.
    fn generations(&self, quick: bool) -> usize {
        if quick {
            self.quick_generations
        } else {
            self.generations
        }
    }
}

/// Every experiment reported as skipped, with `reason`.
pub(crate) fn skipped(experiments: &[Experiment], reason: &str, quick: bool) -> Vec<ControlEntry> {
    experiments
        .iter()
        .map(|e| {
            entry(
                e,
                String::new(),
                Vec::new(),
                Some(format!("skipped: {reason}")),
                quick,
            )
        })
        .collect()
}

/// Runs `experiments` through the `train` example at `binary`: `seeds`
/// runs each (capped per experiment), or one run on the quick budgets.
pub(crate) fn run(
    experiments: &[Experiment],
    binary: &Path,
    seeds: u64,
    quick: bool,
    out: &Path,
) -> Result<Vec<ControlEntry>, String> {
    let mut entries = Vec::new();
    for e in experiments {
        let seeds = if quick { 1 } else { seeds.min(e.max_seeds) };
        eprintln!("[reproduce-paper] {}: {seeds} seeds", e.id);
        let json = out.join(format!("{}.json", e.id));
        let mut cmd = Command::new(binary);
        cmd.args(["--task", e.task, "--policy", e.policy])
            .args(["--seeds", &seeds.to_string()])
            .args(["--population", &e.population.to_string()])
            .args(["--episodes", &e.episodes.to_string()])
            .args(["--generations", &e.generations(quick).to_string()])
            .args(["--held-out", &e.held_out.to_string()])
            .args(e.extra)
            .arg("--json")
            .arg(&json);
        if let Some(t) = e.threshold {
            cmd.args(["--target", &t.to_string()]);
        }
        if let (Some(limit), false) = (e.seconds, quick) {
            cmd.args(["--seconds", &limit.to_string()]);
        }
        let status = cmd
            .status()
            .map_err(|err| format!("{}: {err}", binary.display()))?;
        if !status.success() {
            return Err(format!("{}: the run failed ({status})", e.id));
        }
        let log = read_train_log(&json)?;
        let _ = std::fs::remove_file(&json);
        let note = [
            e.note.map(str::to_owned),
            Some(format!(
                "best training return of a generation (the paper's measure): {}",
                log.runs
                    .iter()
                    .map(|r| format!("{:.0}", r.best_training()))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join("; ");
        let runs = log.runs.iter().map(control_run).collect();
        entries.push(entry(e, log.env, runs, Some(note), quick));
    }
    figures(experiments, &entries, out)?;
    Ok(entries)
}

/// The JSON a `train` example wrote to `path`.
pub(crate) fn read_train_log(path: &Path) -> Result<TrainLog, String> {
    let text = std::fs::read_to_string(path).map_err(|err| format!("{}: {err}", path.display()))?;
    serde_json::from_str(&text).map_err(|err| format!("{}: {err}", path.display()))
}

/// A run of a log as a report row's run.
pub(crate) fn control_run(r: &RunLog) -> ControlRun {
    ControlRun {
        seed: r.seed,
        generations: r.curve.len(),
        seconds: r.seconds,
        solved_generation: r.solved_generation,
        solved_seconds: r
            .solved_generation
            .and_then(|g| r.curve.get(g))
            .map(|g| g.seconds),
        best_held_out: r.best_held_out,
        env_steps: r.curve.last().map(|g| g.env_steps),
        curve: r
            .curve
            .iter()
            .map(|g| Point {
                seconds: g.seconds,
                env_steps: g.env_steps,
                held_out: g.held_out,
            })
            .collect(),
    }
}

fn entry(
    e: &Experiment,
    env: String,
    runs: Vec<ControlRun>,
    note: Option<String>,
    quick: bool,
) -> ControlEntry {
    let generations = e.generations(quick);
    ControlEntry {
        id: e.id.into(),
        environment: if env.is_empty() { e.task.into() } else { env },
        method: e.describe.into(),
        threshold: e.threshold,
        budget: format!(
            "pop {} × {} episode{}, ≤ {generations} generations{}{}",
            e.population,
            e.episodes,
            if e.episodes == 1 { "" } else { "s" },
            match (e.seconds, quick) {
                (Some(limit), false) => format!(" or {limit:.0} s"),
                _ => String::new(),
            },
            if quick { " (quick budget)" } else { "" }
        ),
        figures: if runs.is_empty() {
            Vec::new()
        } else {
            vec![e.figure.into()]
        },
        runs,
        note,
    }
}

/// One figure per task: held-out return of each generation's best against
/// environment steps and against seconds, a line per run.
fn figures(experiments: &[Experiment], entries: &[ControlEntry], out: &Path) -> Result<(), String> {
    let mut names: Vec<(&str, u64)> = experiments.iter().map(|e| (e.figure, e.held_out)).collect();
    names.dedup();
    for (figure, held_out) in names {
        let mine: Vec<&ControlEntry> = entries
            .iter()
            .filter(|e| e.figures.iter().any(|f| f == figure))
            .collect();
        let Some(first) = mine.first() else { continue };
        let panel = |x_label: &str, x: fn(&Point) -> f64| LinePanel {
            caption: format!("{}, against {x_label}", first.environment),
            x_label: x_label.into(),
            series: mine
                .iter()
                .enumerate()
                .flat_map(|(colour, e)| {
                    e.runs.iter().map(move |r| Series {
                        name: e.method.clone(),
                        points: r.curve.iter().map(|p| (x(p), p.held_out)).collect(),
                        colour,
                    })
                })
                .collect(),
            reference: first.threshold.map(|t| ("threshold".into(), t)),
        };
        eprintln!("[reproduce-paper] figure: {figure}");
        line_panels(
            &format!(
                "ENE on {}: held-out return ({held_out} episodes) of each generation's best genome",
                first.environment
            ),
            &[
                panel("environment steps (millions)", |p| p.env_steps as f64 / 1e6),
                panel("seconds", |p| p.seconds),
            ],
            2,
            &out.join(figure),
        )
        .map_err(|e| e.to_string())?;
    }
    Ok(())
}
