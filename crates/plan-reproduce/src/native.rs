//! The rows of `reproduce-paper` whose tasks link a native library (MuJoCo,
//! Box2D): each runs through `ene train` of an `ene` binary built with the
//! library (by the caller: the xtask, which itself must build without
//! it), its JSON (`ene_control::TrainLog`) becomes a report row and a
//! curve figure, and `ene play` draws its best policy's episode.

use std::path::Path;
use std::process::Command;

use plan_setup::succeed;

use ene_control::{RunLog, TrainLog};
use plan_plot::{LinePanel, Series, line_panels};

use crate::control::{ControlEntry, ControlRun, Point};
use crate::error::ReproduceError;

/// One experiment and its budget.
pub struct Experiment {
    /// The row's id.
    pub id: &'static str,
    /// `ene train`'s `--env`.
    pub task: &'static str,
    /// `plan` or `mlp`.
    pub policy: &'static str,
    /// `ene train`'s `--strategy`: [`PAPER`] or [`OURS`].
    pub strategy: &'static str,
    /// What ran, for the table.
    pub describe: &'static str,
    /// Genomes per generation.
    pub population: usize,
    /// Episodes per genome per generation.
    pub episodes: usize,
    /// The generation budget…
    pub generations: usize,
    /// …and the quick one.
    pub quick_generations: usize,
    /// A budget of environment steps too (`ene train --steps`): the run
    /// ends at whichever budget it meets first.
    pub steps: Option<u64>,
    /// Held-out episodes each generation's best is judged on.
    pub held_out: u64,
    /// At most this many seeds (these runs take minutes).
    pub max_seeds: u64,
    /// The return a run counts as solved at (judged on the held-out
    /// curve).
    pub threshold: Option<f64>,
    /// When a run stops early.
    pub stop: Stop,
    /// Further arguments of `ene train`.
    pub extra: &'static [&'static str],
    /// The figure it is drawn in.
    pub figure: &'static str,
    /// What the table should say beside it.
    pub note: Option<&'static str>,
}

/// The paper's ENE (with our deviations), as most rows run it.
pub const PAPER: &str = "ene-paper";
/// ENE as this project ships it, in the rows beside the paper's.
pub const OURS: &str = "ene";

/// When a run stops before its budget (`ene train --target`).
pub enum Stop {
    /// When its held-out return reaches the threshold.
    AtThreshold,
    /// When it reaches this higher bar: the run shows how far past the
    /// threshold it goes.
    At(f64),
    /// Never: the whole budget runs.
    Never,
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

/// `experiments` run through the `ene` binary at `ene` (built with their
/// engine), `seeds` runs each (one on the quick budgets), or all
/// reported as skipped with the reason there is no such binary.
pub fn run_or_skip(
    experiments: &[Experiment],
    ene: Result<&Path, String>,
    (seeds, quick): (u64, bool),
    out: &Path,
) -> Result<Vec<ControlEntry>, ReproduceError> {
    match ene {
        Ok(binary) => {
            run(experiments, binary, seeds, quick, out).map_err(|reason| ReproduceError::Run {
                what: "the native rows".into(),
                reason,
            })
        }
        Err(reason) => {
            let ids: Vec<&str> = experiments.iter().map(|e| e.id).collect();
            eprintln!("[reproduce-paper] {} skipped: {reason}", ids.join(", "));
            Ok(skipped(experiments, &reason, quick))
        }
    }
}

/// Every experiment reported as skipped, with `reason`.
fn skipped(experiments: &[Experiment], reason: &str, quick: bool) -> Vec<ControlEntry> {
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

/// Runs `experiments` through `ene train` at `binary`: `seeds` runs each
/// (capped per experiment), or one run on the quick budgets.
fn run(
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
        // The run directory keeps the best policy, which the row's
        // filmstrip plays.
        let run_dir = out.join("runs").join(e.id);
        let _ = std::fs::remove_dir_all(&run_dir);
        let mut cmd = Command::new(binary);
        cmd.args(["train", "--env", e.task, "--policy", e.policy])
            .args(["--strategy", e.strategy])
            .arg("--out")
            .arg(&run_dir)
            .args(["--seeds", &seeds.to_string()])
            .args(["--population", &e.population.to_string()])
            .args(["--episodes", &e.episodes.to_string()])
            .args(["--generations", &e.generations(quick).to_string()])
            .args(["--held-out", &e.held_out.to_string()])
            // As many fresh episodes as held-out ones: the held-out
            // episodes chose the best controller, the test did not.
            .args(["--test", &e.held_out.to_string()])
            .args(e.extra)
            .arg("--json")
            .arg(&json);
        let target = match e.stop {
            Stop::AtThreshold => e.threshold,
            Stop::At(t) => Some(t),
            Stop::Never => None,
        };
        if let Some(t) = target {
            cmd.args(["--target", &t.to_string()]);
        }
        if let Some(steps) = e.steps {
            cmd.args(["--steps", &steps.to_string()]);
        }
        succeed(&mut cmd, &format!("{}: the run", e.id))?;
        let log = read_train_log(&json).map_err(|e| e.to_string())?;
        let _ = std::fs::remove_file(&json);
        let strip = out.join(play_figure(e));
        succeed(
            Command::new(binary)
                .arg("play")
                .arg(run_dir.join("policy.enepolicy"))
                .arg("--png")
                .arg(&strip),
            &format!("{}: drawing its best policy's episode", e.id),
        )?;
        let note = [
            e.note.map(str::to_owned),
            Some(format!(
                "{}: {}",
                if e.episodes == 1 {
                    "best training episode of a generation (the paper's measure)".to_owned()
                } else {
                    format!(
                        "best mean training return of a generation ({} episodes)",
                        e.episodes
                    )
                },
                log.runs
                    .iter()
                    .map(|r| format!("{:.0}", r.best_training()))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
            Some(format!(
                "test return of each run's best controller on {} fresh episodes: {}",
                e.held_out,
                log.runs
                    .iter()
                    .map(|r| r.test_return.map_or("—".to_owned(), |t| format!("{t:.1}")))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join("; ");
        let runs = log
            .runs
            .iter()
            .map(|r| control_run(r, e.threshold))
            .collect();
        entries.push(entry(e, log.env, runs, Some(note), quick));
    }
    figures(experiments, &entries, out)?;
    Ok(entries)
}

/// The JSON `ene train --json` wrote to `path`.
pub fn read_train_log(path: &Path) -> Result<TrainLog, ReproduceError> {
    let file = |reason: String| ReproduceError::File {
        path: path.to_path_buf(),
        reason,
    };
    let text = std::fs::read_to_string(path).map_err(|e| file(e.to_string()))?;
    serde_json::from_str(&text).map_err(|e| file(e.to_string()))
}

/// A run of a log as a report row's run, solved at the first generation
/// whose held-out return reaches `threshold`.
pub fn control_run(r: &RunLog, threshold: Option<f64>) -> ControlRun {
    let solved = threshold.and_then(|t| r.curve.iter().position(|g| g.held_out >= t));
    ControlRun {
        seed: r.seed,
        generations: r.curve.len(),
        seconds: r.seconds,
        solved_generation: solved,
        solved_seconds: solved.and_then(|g| r.curve.get(g)).map(|g| g.seconds),
        best_held_out: r.best_held_out,
        test_return: r.test_return,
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
            e.steps.map_or(String::new(), |s| format!(
                " and {} M steps",
                s as f64 / 1e6
            )),
            if quick { " (quick budget)" } else { "" }
        ),
        figures: if runs.is_empty() {
            Vec::new()
        } else {
            vec![e.figure.into(), play_figure(e)]
        },
        runs,
        note,
    }
}

/// The filmstrip of an experiment's best policy: one test episode, eight
/// frames (`ene play --png`); it sorts next to the task's curve.
fn play_figure(e: &Experiment) -> String {
    format!("{}-play.png", e.id)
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
                    // The row's id: the table beside the figure says
                    // what ran, and a method's description overruns
                    // the legend.
                    e.runs.iter().map(move |r| Series {
                        name: e.id.clone(),
                        points: r.curve.iter().map(|p| (x(p), p.held_out)).collect(),
                        colour,
                    })
                })
                .collect(),
            reference: first.threshold.map(|t| ("threshold".into(), t)),
            bands: Vec::new(),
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
