//! The control section of `reproduce-paper`: ENE with PLAN and MLP genomes
//! on the native classic-control tasks, the generation and wall-clock
//! second at which each run first solved its task, and a
//! return-versus-seconds figure (the paper's figure 9 is of this kind).

use std::path::Path;

use ene_control::{ControlParams, train_control, train_control_mlp};
use ene_env::Environment;
use ene_train::{GenerationRecord, Silent};
use plan_activations::Activation;
use plan_plot::{LinePanel, Series, line_panels};
use serde::{Deserialize, Serialize};

use plan_experiments::stats::median;

use crate::error::ReproduceError;

/// Held-out episode seeds on which "solved" is judged: never trained on.
pub const HELD_OUT: std::ops::Range<u64> = 1_000_000..1_000_010;

/// One task and its budget.
#[derive(Debug, Clone, Copy)]
pub struct Task {
    /// gymnasium's id.
    pub env: &'static str,
    /// gymnasium's solved threshold, over 10 held-out episodes.
    pub threshold: f64,
    /// Genomes per generation.
    pub population: usize,
    /// Episodes per genome per generation.
    pub episodes: usize,
    /// The generation budget.
    pub generations: usize,
}

/// The classic tasks, at the paper's budgets.
pub const TASKS: [Task; 4] = [
    Task {
        env: "CartPole-v1",
        threshold: 475.0,
        population: 50,
        episodes: 3,
        generations: 100,
    },
    Task {
        env: "Acrobot-v1",
        threshold: -100.0,
        population: 50,
        episodes: 3,
        generations: 100,
    },
    Task {
        env: "MountainCarContinuous-v0",
        threshold: 90.0,
        population: 50,
        episodes: 3,
        generations: 100,
    },
    // Ten episodes a genome: with three, selection chases lucky start states.
    Task {
        env: "Pendulum-v1",
        threshold: -200.0,
        population: 100,
        episodes: 10,
        generations: 300,
    },
];

/// The genome kind of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PolicyKind {
    /// No hidden layer.
    Plan,
    /// 16 tanh hidden units.
    Mlp,
}

impl PolicyKind {
    /// Its name in the row ids.
    pub fn name(self) -> &'static str {
        match self {
            PolicyKind::Plan => "plan",
            PolicyKind::Mlp => "mlp",
        }
    }

    fn describe(self) -> &'static str {
        match self {
            PolicyKind::Plan => "ENE + PLAN policy (no hidden layer)",
            PolicyKind::Mlp => "ENE + MLP policy (16 tanh hidden)",
        }
    }
}

/// One run's outcome.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ControlRun {
    /// (The reference's script does not print it.)
    #[serde(default)]
    pub seed: u64,
    /// Generations it ran.
    pub generations: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// The generation that first reached the threshold.
    pub solved_generation: Option<usize>,
    /// The second at which it did.
    pub solved_seconds: Option<f64>,
    /// The best held-out return of any generation.
    pub best_held_out: f64,
    /// The best controller's mean return on fresh test episodes (the
    /// native rows; none for the others and the reference's runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub test_return: Option<f64>,
    /// Environment steps of the rollouts that scored genomes (held-out
    /// evaluations not counted); absent for the reference's runs.
    #[serde(default)]
    pub env_steps: Option<u64>,
    /// Per generation, its best genome's held-out return.
    #[serde(skip)]
    pub curve: Vec<Point>,
}

/// One generation of a run's curve.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Point {
    /// Seconds since the start.
    pub seconds: f64,
    /// Environment steps spent.
    pub env_steps: u64,
    /// The generation's held-out return.
    pub held_out: f64,
}

/// What the runs of one case show.
#[derive(Debug, Serialize)]
pub struct RunSummary {
    /// Runs that reached the threshold.
    pub solved: usize,
    /// Runs.
    pub runs: usize,
    /// Medians over the solved runs.
    pub median_generation_to_solve: Option<f64>,
    /// Over the runs that reached it.
    pub median_seconds_to_solve: Option<f64>,
    /// Median over all runs (NaN without runs).
    pub median_seconds_per_generation: f64,
    /// Mean over the runs.
    pub mean_best_held_out: f64,
}

impl RunSummary {
    /// The summary of `runs`.
    pub fn of(runs: &[ControlRun]) -> Self {
        Self {
            solved: runs
                .iter()
                .filter(|r| r.solved_generation.is_some())
                .count(),
            runs: runs.len(),
            median_generation_to_solve: median(
                runs.iter()
                    .filter_map(|r| r.solved_generation.map(|g| g as f64)),
            ),
            median_seconds_to_solve: median(runs.iter().filter_map(|r| r.solved_seconds)),
            median_seconds_per_generation: median(
                runs.iter().map(|r| r.seconds / r.generations.max(1) as f64),
            )
            .unwrap_or(f64::NAN),
            mean_best_held_out: runs.iter().map(|r| r.best_held_out).sum::<f64>()
                / runs.len().max(1) as f64,
        }
    }
}

/// One row of the control table.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ControlEntry {
    /// The row's id.
    pub id: String,
    /// The task.
    pub environment: String,
    /// What ran.
    pub method: String,
    /// The solved threshold, where the task has one.
    pub threshold: Option<f64>,
    /// The budget, in words.
    pub budget: String,
    /// Every run.
    pub runs: Vec<ControlRun>,
    /// The figures it is drawn in.
    pub figures: Vec<String>,
    /// What the table should say beside it.
    pub note: Option<String>,
}

/// Runs `$body` with `$env` bound to the native environment named `$name`.
macro_rules! on_env {
    ($name:expr, |$env:ident| $body:expr) => {
        match $name {
            "CartPole-v1" => {
                let $env = ene_classic::CartPole::new();
                $body
            }
            "Acrobot-v1" => {
                let $env = ene_classic::Acrobot::new();
                $body
            }
            "MountainCarContinuous-v0" => {
                let $env = ene_classic::MountainCarContinuous::new();
                $body
            }
            "Pendulum-v1" => {
                let $env = ene_classic::Pendulum::new();
                $body
            }
            other => Err(format!("no native environment {other}")),
        }
    };
}

/// Trains `policy` for `task` from `seed` with observation normalisation,
/// judging "solved" on the held-out seeds each generation.
pub fn run(task: &Task, policy: PolicyKind, seed: u64) -> Result<ControlRun, ReproduceError> {
    trained(task, policy, seed).map_err(|reason| ReproduceError::Run {
        what: format!("{} ({}) from seed {seed}", task.env, policy.name()),
        reason,
    })
}

fn trained(task: &Task, policy: PolicyKind, seed: u64) -> Result<ControlRun, String> {
    let params = ControlParams::builder()
        .population(task.population)
        .generations(task.generations)
        .episodes(task.episodes)
        .seed(seed)
        .target_return(task.threshold)
        .held_out(HELD_OUT)
        .normalize_observations(true)
        .build()
        .map_err(|e| e.to_string())?;
    on_env!(task.env, |env| train(env, policy, &params))
}

/// The start states of the held-out episodes of `env` (so that the
/// reference can be judged on the very same episodes).
pub fn held_out_states(env: &str) -> Result<Vec<Vec<f64>>, ReproduceError> {
    start_states(env).map_err(|reason| ReproduceError::Run {
        what: format!("{env}'s held-out start states"),
        reason,
    })
}

fn start_states(env: &str) -> Result<Vec<Vec<f64>>, String> {
    on_env!(env, |env| {
        let mut env = env;
        let mut obs = vec![0.0f32; env.observation_dim()];
        HELD_OUT
            .map(|seed| {
                env.reset(seed, &mut obs).map_err(|e| e.to_string())?;
                Ok(env.state())
            })
            .collect()
    })
}

fn train<E: Environment + Clone + Sync>(
    env: E,
    policy: PolicyKind,
    params: &ControlParams,
) -> Result<ControlRun, String> {
    type Outcome = (Vec<GenerationRecord>, Vec<f64>, Option<usize>, Vec<u64>);
    let (history, held_out, solved, steps): Outcome = match policy {
        PolicyKind::Plan => train_control(&env, params, &mut Silent)
            .map(|r| (r.history, r.held_out_returns, r.solved_at, r.env_steps)),
        PolicyKind::Mlp => {
            train_control_mlp(&env, &[16], Some(Activation::Tanh), params, &mut Silent)
                .map(|r| (r.history, r.held_out_returns, r.solved_at, r.env_steps))
        }
    }
    .map_err(|e| e.to_string())?;
    let curve: Vec<Point> = history
        .iter()
        .zip(&held_out)
        .zip(&steps)
        .map(|((h, &r), &n)| Point {
            seconds: h.elapsed_seconds,
            env_steps: n,
            held_out: r,
        })
        .collect();
    Ok(ControlRun {
        seed: params.seed(),
        generations: history.len(),
        seconds: history.last().map_or(0.0, |h| h.elapsed_seconds),
        solved_generation: solved,
        solved_seconds: solved.map(|g| history[g].elapsed_seconds),
        best_held_out: held_out.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        test_return: None,
        env_steps: steps.last().copied(),
        curve,
    })
}

/// Every task with both genome kinds over `seeds` seeds, and the figure.
/// `quick` caps every budget at 50 generations (Pendulum's PLAN runs,
/// which never solve, would otherwise take minutes).
pub fn experiments(
    seeds: u64,
    quick: bool,
    out: &Path,
) -> Result<Vec<ControlEntry>, ReproduceError> {
    section(seeds, quick, out).map_err(|reason| ReproduceError::Run {
        what: "the control section".into(),
        reason,
    })
}

fn section(seeds: u64, quick: bool, out: &Path) -> Result<Vec<ControlEntry>, String> {
    let figure = "control-returns.png";
    let mut entries = Vec::new();
    let mut panels = Vec::new();
    for task in &TASKS {
        let task = &Task {
            generations: if quick {
                task.generations.min(50)
            } else {
                task.generations
            },
            ..*task
        };
        let mut panel = LinePanel {
            caption: task.env.into(),
            x_label: "seconds".into(),
            series: Vec::new(),
            reference: Some(("solved".into(), task.threshold)),
            bands: Vec::new(),
        };
        for (colour, policy) in [PolicyKind::Plan, PolicyKind::Mlp].into_iter().enumerate() {
            let id = format!("control-{}-{}", short(task.env), policy.name());
            eprintln!("[reproduce-paper] {id}: {seeds} seeds");
            let runs = (0..seeds)
                .map(|seed| trained(task, policy, seed))
                .collect::<Result<Vec<_>, _>>()?;
            panel.series.extend(runs.iter().map(|r| Series {
                name: policy.describe().into(),
                points: r.curve.iter().map(|p| (p.seconds, p.held_out)).collect(),
                colour,
            }));
            let unsolved = runs
                .iter()
                .filter(|r| r.solved_generation.is_none())
                .count();
            entries.push(ControlEntry {
                id,
                environment: task.env.into(),
                method: policy.describe().into(),
                threshold: Some(task.threshold),
                budget: format!(
                    "pop {} × {} episodes, ≤ {} generations",
                    task.population, task.episodes, task.generations
                ),
                note: (unsolved > 0)
                    .then(|| format!("{unsolved} of {seeds} runs not solved within the budget")),
                runs,
                figures: vec![figure.into()],
            });
        }
        panels.push(panel);
    }
    eprintln!("[reproduce-paper] figure: control returns against seconds");
    line_panels(
        "ENE on native control tasks: held-out return of each generation's best genome",
        &panels,
        2,
        &out.join(figure),
    )
    .map_err(|e| e.to_string())?;
    Ok(entries)
}

/// `CartPole-v1` → `cartpole`.
fn short(env: &str) -> String {
    env.split('-')
        .next()
        .unwrap_or(env)
        .to_lowercase()
        .replace("continuous", "")
}
