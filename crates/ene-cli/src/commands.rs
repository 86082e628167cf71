//! What each subcommand does, as library functions: `main` parses, calls
//! one of these and prints what it returns.

use std::path::Path;

use ene_control::{ControlParams, PolicyFile, PolicyTraining, SavedPolicy, TrainLog};
use ene_env::{ActionSpace, Environment};
use plan_experiments::stats::MeanCi;
use rayon::prelude::*;
use serde::Serialize;

use crate::checkpoint::Checkpoint;
use crate::cli::{BenchCommand, EvaluateCommand, PlayCommand, StartStatesCommand, TrainCommand};
use crate::error::CliError;
use crate::export::{ControllerExport, PolicyParts};
use crate::run_dir::{RunDir, write};
use crate::task::{TaskId, WithEnv};
use crate::throughput::{seconds_per_generation, steps_per_second};
use crate::train::{Keeping, Verbosity, best_run};
use crate::train_args::{MapKind, held_out_range};

/// What `ene train` (or `ene resume`) did.
#[derive(Debug, Clone)]
pub struct TrainOutcome {
    /// Every run: setup and curves.
    pub log: TrainLog,
    /// The seed of the best run (by held-out return).
    pub best_seed: u64,
    /// Its best held-out return.
    pub best_held_out: f64,
}

/// The version of `command.json` this build writes and reads.
const COMMAND_VERSION: u32 = 1;

/// `command.json`: the flags of the command a run directory holds.
#[derive(Debug, Serialize, serde::Deserialize)]
struct SavedCommand {
    version: u32,
    command: TrainCommand,
}

/// `ene train`: every run, then the run directory (kept as the runs go),
/// the JSON log and the export, as the command asks.
pub fn train(cmd: &TrainCommand) -> Result<TrainOutcome, CliError> {
    check(cmd)?;
    let dir = match &cmd.out {
        Some(out) => {
            let dir = RunDir::create(out)?;
            // The checkpoint first: a directory with command.json can
            // always be resumed, one without can be trained into again.
            Checkpoint::default().save(&dir.checkpoint())?;
            let saved = SavedCommand {
                version: COMMAND_VERSION,
                command: cmd.clone(),
            };
            write(&dir.command(), &pretty(&saved)?)?;
            Some(dir)
        }
        None => None,
    };
    cmd.env.with_env(TrainWork {
        cmd,
        dir: dir.as_ref(),
        checkpoint: Checkpoint::default(),
    })?
}

/// `ene resume DIR`: the run directory's command, continued from its
/// checkpoint; the runs it had finished are read back, not run again.
pub fn resume(dir: &Path, quiet: bool) -> Result<TrainOutcome, CliError> {
    let run = RunDir::open(dir)?;
    let bytes = std::fs::read(run.command()).map_err(CliError::io(run.command()))?;
    let saved: SavedCommand = serde_json::from_slice(&bytes).map_err(|e| CliError::Invalid {
        name: "run directory",
        reason: format!("{}: {e}", run.command().display()),
    })?;
    if saved.version != COMMAND_VERSION {
        return Err(CliError::Invalid {
            name: "run directory",
            reason: format!(
                "{} is of version {}; this `ene` reads version {COMMAND_VERSION}",
                run.command().display(),
                saved.version
            ),
        });
    }
    let mut cmd = saved.command;
    cmd.out = Some(dir.to_owned());
    cmd.quiet = quiet;
    check(&cmd)?;
    let checkpoint = Checkpoint::load(&run.checkpoint())?;
    cmd.env.with_env(TrainWork {
        cmd: &cmd,
        dir: Some(&run),
        checkpoint,
    })?
}

/// What a training command refuses before it starts.
fn check(cmd: &TrainCommand) -> Result<(), CliError> {
    if cmd.out.is_some() && cmd.train.held_out == 0 {
        return Err(CliError::Invalid {
            name: "--held-out",
            reason: "a run directory keeps the best policy by held-out return: give at least 1"
                .into(),
        });
    }
    if cmd.train.seeds == 0 {
        return Err(CliError::Invalid {
            name: "--seeds",
            reason: "give at least 1".into(),
        });
    }
    if cmd.checkpoint_every == 0 {
        return Err(CliError::Invalid {
            name: "--checkpoint-every",
            reason: "give at least 1 generation".into(),
        });
    }
    if cmd.checkpoint_seconds.is_nan() || cmd.checkpoint_seconds < 0.0 {
        return Err(CliError::Invalid {
            name: "--checkpoint-seconds",
            reason: format!("{} is not a number of seconds", cmd.checkpoint_seconds),
        });
    }
    Ok(())
}

struct TrainWork<'a> {
    cmd: &'a TrainCommand,
    dir: Option<&'a RunDir>,
    checkpoint: Checkpoint,
}

impl WithEnv for TrainWork<'_> {
    type Output = Result<TrainOutcome, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        let cmd = self.cmd;
        let verbosity = if cmd.quiet {
            Verbosity::Quiet
        } else {
            Verbosity::Progress
        };
        let mut keeping = self.dir.map(|dir| {
            Keeping::new(
                dir,
                self.checkpoint,
                cmd.checkpoint_every,
                cmd.checkpoint_seconds,
            )
        });
        let task = cmd.env.name();
        let defaults = cmd.env.defaults();
        let runs = cmd
            .train
            .train_kept(&env, defaults, verbosity, task, keeping.as_mut())?;
        let log = cmd.train.log(
            task,
            env.name(),
            runs.iter().map(|t| t.log.clone()).collect(),
        );
        let best = best_run(&runs).ok_or(CliError::Invalid {
            name: "--seeds",
            reason: "give at least 1".into(),
        })?;
        if let Some(path) = &cmd.train.json {
            write(path, &pretty(&log)?)?;
        }
        if let (Some(path), Some(last)) = (&cmd.export, runs.last()) {
            let seeds = cmd.train.held_out_seeds().collect();
            let export = ControllerExport::new(&last.policy, &env, seeds)?;
            write(path, &pretty(&export)?)?;
        }
        Ok(TrainOutcome {
            best_seed: best.log.seed,
            best_held_out: best.log.best_held_out,
            log,
        })
    }
}

/// A policy's returns on fresh episodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The task.
    pub env: String,
    /// Episodes played.
    pub episodes: usize,
    /// The first episode's seed (then +1 each).
    pub first_seed: u64,
    /// The mean return, its spread and the mean's 95 % interval.
    pub returns: MeanCi,
    /// The lowest and highest return.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// The mean episode length in steps.
    pub mean_length: f64,
    /// Every episode's return, in seed order.
    pub each: Vec<f64>,
}

/// `ene evaluate`: the policy's episodes from `cmd.seed` on, in parallel
/// (the same numbers on any thread count).
pub fn evaluate(cmd: &EvaluateCommand) -> Result<Evaluation, CliError> {
    let file = PolicyFile::load(&cmd.policy)?;
    let task = task_of(&file, &cmd.policy)?;
    let seeds: Vec<u64> = (cmd.seed..cmd.seed.saturating_add(cmd.episodes)).collect();
    task.with_env(EvaluateWork { file: &file, seeds })?
}

struct EvaluateWork<'a> {
    file: &'a PolicyFile,
    seeds: Vec<u64>,
}

impl WithEnv for EvaluateWork<'_> {
    type Output = Result<Evaluation, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        self.file.check_task(&env)?;
        let episodes = self
            .seeds
            .par_iter()
            .map(|&s| Ok(self.file.episodes(&env, &[s])?[0]))
            .collect::<Result<Vec<_>, CliError>>()?;
        let each: Vec<f64> = episodes.iter().map(|e| e.total_return).collect();
        let returns = MeanCi::of(&each).ok_or(CliError::Invalid {
            name: "--episodes",
            reason: "give at least 1".into(),
        })?;
        let steps: u64 = episodes.iter().map(|e| e.steps).sum();
        Ok(Evaluation {
            env: env.name().into(),
            episodes: each.len(),
            first_seed: self.seeds[0],
            returns,
            min: each.iter().copied().fold(f64::INFINITY, f64::min),
            max: each.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            mean_length: steps as f64 / each.len() as f64,
            each,
        })
    }
}

/// What `ene play` drew.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Played {
    /// The task.
    pub env: String,
    /// The episode's seed.
    pub seed: u64,
    /// Its return.
    pub total_return: f64,
    /// Its steps.
    pub steps: usize,
    /// Frames drawn.
    pub frames: usize,
}

/// `ene play`: one episode of the policy, drawn as the command asks.
pub fn play(cmd: &PlayCommand) -> Result<Played, CliError> {
    if cmd.gif.is_none() && cmd.png.is_none() {
        return Err(CliError::Invalid {
            name: "ene play",
            reason: "say what to draw: --gif FILE, --png FILE or both".into(),
        });
    }
    if cmd.every == Some(0) {
        return Err(CliError::Invalid {
            name: "--every",
            reason: "give at least 1 step".into(),
        });
    }
    let file = PolicyFile::load(&cmd.policy)?;
    let task = task_of(&file, &cmd.policy)?;
    task.with_env(PlayWork { file: &file, cmd })?
}

struct PlayWork<'a> {
    file: &'a PolicyFile,
    cmd: &'a PlayCommand,
}

impl WithEnv for PlayWork<'_> {
    type Output = Result<Played, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, mut env: E) -> Self::Output {
        self.file.check_task(&env)?;
        let cmd = self.cmd;
        let every = cmd.every.unwrap_or(env.max_steps().div_ceil(150).max(1));
        let mut obs = vec![0.0f32; env.observation_dim()];
        env.reset(cmd.seed, &mut obs)?;
        let scene = |env: &E| {
            env.scene().ok_or(CliError::Invalid {
                name: "ene play",
                reason: format!("{} cannot draw itself yet", env.name()),
            })
        };
        let mut frames = vec![(0, scene(&env)?)];
        let (mut total_return, mut steps) = (0.0, 0);
        let mut act = Acting::new(&self.file.policy, &env);
        while steps < env.max_steps() {
            let step = act.step(&mut env, &mut obs)?;
            total_return += step.reward;
            steps += 1;
            let done = step.terminated || step.truncated;
            if steps % every == 0 || done {
                frames.push((steps, scene(&env)?));
            }
            if done {
                break;
            }
        }
        if let Some(path) = &cmd.gif {
            let scenes: Vec<_> = frames.iter().map(|(_, s)| s.clone()).collect();
            plan_plot::scene_gif(&scenes, path, cmd.width, cmd.frame_ms).map_err(plot)?;
        }
        if let Some(path) = &cmd.png {
            // Eight frames evenly from the first to the last.
            let (n, k) = (frames.len(), frames.len().min(8));
            let picked: Vec<(String, ene_env::Scene)> = (0..k)
                .map(|i| if k > 1 { i * (n - 1) / (k - 1) } else { 0 })
                .map(|i| (format!("step {}", frames[i].0), frames[i].1.clone()))
                .collect();
            plan_plot::scene_strip(&picked, path, 4, cmd.width / 2).map_err(plot)?;
        }
        Ok(Played {
            env: env.name().into(),
            seed: cmd.seed,
            total_return,
            steps,
            frames: frames.len(),
        })
    }
}

fn plot(e: plan_plot::PlotError) -> CliError {
    CliError::Invalid {
        name: "picture",
        reason: e.to_string(),
    }
}

/// A saved policy acting, whatever its kind.
enum Acting {
    Plan(ene_control::Actor<ene_control::PlanPolicy>),
    Mlp(ene_control::Actor<ene_control::MlpPolicy>),
}

impl Acting {
    fn new<E: Environment>(policy: &SavedPolicy, env: &E) -> Self {
        match policy {
            SavedPolicy::Plan(c) => Acting::Plan(c.actor(env)),
            SavedPolicy::Mlp(c) => Acting::Mlp(c.actor(env)),
        }
    }

    /// One step of `env` with the action for `obs`.
    fn step<E: Environment>(
        &mut self,
        env: &mut E,
        obs: &mut [f32],
    ) -> Result<ene_env::Step, CliError> {
        let step = match self {
            Acting::Plan(a) => {
                let action = a.act(obs)?;
                env.step(action, obs)
            }
            Acting::Mlp(a) => {
                let action = a.act(obs)?;
                env.step(action, obs)
            }
        };
        Ok(step?)
    }
}

/// The task a policy file was trained for.
fn task_of(file: &PolicyFile, path: &Path) -> Result<TaskId, CliError> {
    TaskId::from_env_name(&file.task.name).ok_or_else(|| CliError::UnknownTask {
        path: path.into(),
        task: file.task.name.clone(),
    })
}

/// One task of `ene envs`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvInfo {
    /// Its id.
    pub id: &'static str,
    /// Its engine.
    pub engine: &'static str,
    /// Whether this build has the engine.
    pub built_in: bool,
    /// Values per observation, when the engine is here to say.
    pub observation_dim: Option<usize>,
    /// Its actions, when the engine is here to say.
    pub actions: Option<String>,
    /// Why it cannot run here, if it cannot.
    pub unavailable: Option<String>,
}

/// `ene envs`: every task.
pub fn envs() -> Vec<EnvInfo> {
    struct Spaces;
    impl WithEnv for Spaces {
        type Output = (usize, ActionSpace);
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            (env.observation_dim(), env.action_space())
        }
    }
    TaskId::ALL
        .iter()
        .map(|&task| {
            let spaces = task.with_env(Spaces);
            EnvInfo {
                id: task.name(),
                engine: task.engine().name(),
                built_in: task.engine().built_in(),
                observation_dim: spaces.as_ref().ok().map(|s| s.0),
                actions: spaces.as_ref().ok().map(|s| describe(&s.1)),
                unavailable: spaces.err().map(|e| e.to_string()),
            }
        })
        .collect()
}

/// An action space in words.
pub fn describe(space: &ActionSpace) -> String {
    match space {
        ActionSpace::Discrete(n) => format!("Discrete({n})"),
        ActionSpace::Continuous { low, high } => {
            let same = |v: &[f32]| v.iter().all(|x| *x == v[0]);
            if !low.is_empty() && same(low) && same(high) {
                format!("Box({}, {}, ({},))", low[0], high[0], low.len())
            } else {
                format!("Box({low:?}, {high:?})")
            }
        }
    }
}

/// What `ene inspect` shows of a policy file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Inspection {
    /// The task it was trained for.
    pub env: String,
    /// Values per observation.
    pub observation_dim: usize,
    /// Its actions.
    pub actions: String,
    /// `plan` or `mlp`.
    pub policy: &'static str,
    /// Each layer's outputs × inputs.
    pub layers: Vec<(usize, usize)>,
    /// Activation names (PLAN: the potentiation; MLP: one a hidden layer).
    pub activations: Vec<String>,
    /// Whether it normalises observations (with statistics it keeps).
    pub normalizes: bool,
    /// How outputs become actions.
    pub action_map: String,
    /// How it was trained.
    pub training: PolicyTraining,
}

/// `ene inspect`: a policy file's contents.
pub fn inspect(path: &Path) -> Result<Inspection, CliError> {
    let file = PolicyFile::load(path)?;
    let parts = PolicyParts::of(&file.policy);
    Ok(Inspection {
        env: file.task.name.clone(),
        observation_dim: file.task.observation_dim,
        actions: describe(&file.task.action_space),
        policy: parts.kind,
        layers: parts.layers.iter().map(|m| (m.rows(), m.cols())).collect(),
        activations: parts.activations,
        normalizes: parts.normalizer.is_some(),
        action_map: match parts.action_map {
            ene_control::ActionMap::Tanh => "tanh",
            ene_control::ActionMap::MaxAbs => "max-abs",
        }
        .into(),
        training: file.training.clone(),
    })
}

/// `ene bench`: the number it measures.
pub fn bench(cmd: &BenchCommand, threads: usize) -> Result<f64, CliError> {
    match cmd {
        BenchCommand::Steps {
            env,
            seconds,
            policy,
        } => {
            struct Steps(f64, usize, crate::throughput::BenchPolicy);
            impl WithEnv for Steps {
                type Output = Result<f64, CliError>;
                fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
                    Ok(steps_per_second(&env, self.0, self.1, self.2)?)
                }
            }
            env.with_env(Steps(*seconds, threads, *policy))?
        }
        BenchCommand::Generation {
            env,
            generations,
            population,
            episodes,
            normalize,
            action_map,
        } => {
            let params = ControlParams::builder()
                .population(*population)
                .episodes(*episodes)
                .generations(*generations)
                .normalize_observations(normalize.unwrap_or(false))
                .action_map(action_map.map())
                .build()?;
            struct Generation(ControlParams);
            impl WithEnv for Generation {
                type Output = Result<f64, CliError>;
                fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
                    Ok(seconds_per_generation(&env, &self.0)?)
                }
            }
            env.with_env(Generation(params))?
        }
    }
}

/// `ene start-states`: the held-out episodes' start states.
pub fn start_states(cmd: &StartStatesCommand) -> Result<(), CliError> {
    struct States(u64);
    impl WithEnv for States {
        type Output = Result<Vec<Vec<f64>>, CliError>;
        fn run<E: Environment + Clone + Sync + 'static>(self, mut env: E) -> Self::Output {
            let mut obs = vec![0.0f32; env.observation_dim()];
            held_out_range(self.0)
                .map(|seed| {
                    env.reset(seed, &mut obs)?;
                    Ok(env.state())
                })
                .collect()
        }
    }
    let states = cmd.env.with_env(States(cmd.held_out))??;
    write(&cmd.out, &pretty(&states)?)
}

/// `value` as pretty JSON.
pub fn pretty(value: &impl Serialize) -> Result<Vec<u8>, CliError> {
    serde_json::to_vec_pretty(value).map_err(|e| CliError::Invalid {
        name: "JSON",
        reason: e.to_string(),
    })
}

impl MapKind {
    /// The action map it names.
    pub fn map(self) -> ene_control::ActionMap {
        match self {
            MapKind::Tanh => ene_control::ActionMap::Tanh,
            MapKind::MaxAbs => ene_control::ActionMap::MaxAbs,
        }
    }
}
