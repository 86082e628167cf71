//! ENE on a MuJoCo task, from the command line; `cargo xtask
//! reproduce-paper` runs its MuJoCo rows through it.
//!
//! ```sh
//! cargo xtask setup-mujoco
//! cargo run --release -p ene-mujoco --features mujoco --example train -- \
//!     --task halfcheetah --policy plan --seeds 3 --generations 100
//! ```
//!
//! Prints each generation's best held-out return as it goes (stderr) and,
//! with `--json FILE`, writes every run's curve: seconds, environment
//! steps and held-out return of each generation's best genome.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::{Parser, ValueEnum};
use ene_control::{
    ActionMap, ControlParams, ControlResult, Environment, PolicyGenome, train_control,
    train_control_mlp,
};
use ene_evolve::{EvolverParams, Strategy};
use ene_mujoco::{HalfCheetah, Humanoid, Pusher};
use ene_train::GenerationRecord;
use plan_activations::Activation;
use serde::Serialize;

#[derive(Debug, Clone, Copy, ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
enum Task {
    /// HalfCheetah-v5.
    Halfcheetah,
    /// The paper's HalfCheetah: timestep 0.003 s, the reference's max-abs
    /// action normalisation, raw observations, no activation additions.
    HalfcheetahPaper,
    /// Pusher-v5.
    Pusher,
    /// Humanoid-v5.
    Humanoid,
}

#[derive(Debug, Clone, Copy, ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
enum Policy {
    /// PLAN: no hidden layer.
    Plan,
    /// An MLP with `--hidden` tanh units per hidden layer.
    Mlp,
}

#[derive(Parser)]
#[command(about = "ENE on a MuJoCo task (run `cargo xtask setup-mujoco` first)")]
struct Args {
    #[arg(long, value_enum)]
    task: Task,
    #[arg(long, value_enum, default_value = "plan")]
    policy: Policy,
    /// Hidden units per layer of the MLP policy.
    #[arg(long, value_delimiter = ',', default_value = "16")]
    hidden: Vec<usize>,
    /// Runs, with seeds 0, 1, …
    #[arg(long, default_value_t = 1)]
    seeds: u64,
    /// The first seed.
    #[arg(long, default_value_t = 0)]
    first_seed: u64,
    #[arg(long, default_value_t = 50)]
    population: usize,
    #[arg(long, default_value_t = 100)]
    generations: usize,
    /// Episodes per genome per generation.
    #[arg(long, default_value_t = 1)]
    episodes: usize,
    /// Held-out episodes on which each generation's best is judged.
    #[arg(long, default_value_t = 10)]
    held_out: u64,
    /// Stop a run when its held-out return reaches this.
    #[arg(long)]
    target: Option<f64>,
    /// Stop a run after the generation that ends past this many seconds.
    #[arg(long)]
    seconds: Option<f64>,
    /// How outputs become actions (default: max-abs for the paper's
    /// HalfCheetah, tanh otherwise).
    #[arg(long, value_enum)]
    action_map: Option<Map>,
    /// Normalise observations with running statistics (default: off for
    /// the paper's HalfCheetah, on otherwise).
    #[arg(long)]
    normalize: Option<bool>,
    /// The evolver's selection preset.
    #[arg(long, value_enum, default_value = "more-selective")]
    strategy: Selection,
    /// The evolver's weight mutations: threshold / normalised fitness
    /// elements per mutant.
    #[arg(long, default_value_t = 16.0)]
    weight_mutate_threshold: f64,
    /// The evolver's probability of mutating activations.
    #[arg(long, default_value_t = 0.5)]
    activation_mutate_prob: f64,
    /// The evolver's probabilities of appending an activation, in mutation
    /// and in crossover (default 0.5; 0 for the paper's HalfCheetah, whose
    /// script turns both off).
    #[arg(long)]
    activation_add_prob: Option<f64>,
    /// Where the runs' curves go, as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Instead of training, write the start states (qpos ++ qvel) of the
    /// held-out episodes here, as JSON (so that another trainer can be
    /// judged on the same episodes).
    #[arg(long)]
    held_out_states: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Map {
    Tanh,
    MaxAbs,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Selection {
    #[value(name = "normal-selective")]
    Normal,
    #[value(name = "less-selective")]
    Less,
    #[value(name = "more-selective")]
    More,
}

/// One generation of a run.
#[derive(Serialize)]
struct Point {
    seconds: f64,
    env_steps: u64,
    held_out: f64,
    best_training: f64,
}

#[derive(Serialize)]
struct Run {
    seed: u64,
    seconds: f64,
    solved_generation: Option<usize>,
    best_held_out: f64,
    curve: Vec<Point>,
}

#[derive(Serialize)]
struct Output {
    task: Task,
    env: &'static str,
    policy: Policy,
    hidden: Vec<usize>,
    population: usize,
    generations: usize,
    episodes: usize,
    held_out: u64,
    target: Option<f64>,
    runs: Vec<Run>,
}

/// Held-out seeds, far from the training seeds.
const HELD_OUT_START: u64 = 1_000_000;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    if let Some(path) = &args.held_out_states {
        let seeds = HELD_OUT_START..HELD_OUT_START + args.held_out;
        let states = match args.task {
            Task::Halfcheetah => start_states(HalfCheetah::new()?, seeds),
            Task::HalfcheetahPaper => start_states(HalfCheetah::paper()?, seeds),
            Task::Pusher => start_states(Pusher::new()?, seeds),
            Task::Humanoid => start_states(Humanoid::new()?, seeds),
        };
        return write_json(path, &states);
    }
    let mut runs = Vec::new();
    let mut env_name = "";
    for seed in args.first_seed..args.first_seed + args.seeds {
        let mut builder = ControlParams::builder()
            .population(args.population)
            .generations(args.generations)
            .episodes(args.episodes)
            .seed(seed)
            .held_out(HELD_OUT_START..HELD_OUT_START + args.held_out);
        if let Some(t) = args.target {
            builder = builder.target_return(t);
        }
        if let Some(s) = args.seconds {
            builder = builder.time_limit(std::time::Duration::from_secs_f64(s));
        }
        // The paper's script: raw observations, max-abs actions.
        let paper = matches!(args.task, Task::HalfcheetahPaper);
        let map = match args.action_map {
            Some(Map::MaxAbs) => ActionMap::MaxAbs,
            Some(Map::Tanh) => ActionMap::Tanh,
            None if paper => ActionMap::MaxAbs,
            None => ActionMap::Tanh,
        };
        let strategy = match args.strategy {
            Selection::Normal => Strategy::NormalSelective,
            Selection::Less => Strategy::LessSelective,
            Selection::More => Strategy::MoreSelective,
        };
        let add = args
            .activation_add_prob
            .unwrap_or(if paper { 0.0 } else { 0.5 });
        let evolver = EvolverParams::builder()
            .strategy(strategy)
            .weight_mutate_threshold(args.weight_mutate_threshold)
            .activation_mutate_prob(args.activation_mutate_prob)
            .activation_add_prob(add)
            .activation_selection_add_prob(add)
            .build()?;
        let params = builder
            .action_map(map)
            .normalize_observations(args.normalize.unwrap_or(!paper))
            .evolver(evolver)
            .build()?;
        let run = match args.task {
            Task::Halfcheetah => train(&HalfCheetah::new()?, &args, &params, &mut env_name)?,
            Task::HalfcheetahPaper => train(&HalfCheetah::paper()?, &args, &params, &mut env_name)?,
            Task::Pusher => train(&Pusher::new()?, &args, &params, &mut env_name)?,
            Task::Humanoid => train(&Humanoid::new()?, &args, &params, &mut env_name)?,
        };
        eprintln!(
            "seed {seed}: best held-out return {:.1} in {:.0} s{}",
            run.best_held_out,
            run.seconds,
            run.solved_generation
                .map(|g| format!(", target reached at generation {g}"))
                .unwrap_or_default()
        );
        runs.push(run);
    }
    if let Some(path) = &args.json {
        let out = Output {
            task: args.task,
            env: env_name,
            policy: args.policy,
            hidden: args.hidden.clone(),
            population: args.population,
            generations: args.generations,
            episodes: args.episodes,
            held_out: args.held_out,
            target: args.target,
            runs,
        };
        write_json(path, &out)?;
    }
    Ok(())
}

/// Writes `value` to `path` through a temporary file.
fn write_json(path: &Path, value: &impl Serialize) -> Result<(), Box<dyn std::error::Error>> {
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, serde_json::to_vec_pretty(value)?)?;
    std::fs::rename(&tmp, path)?;
    Ok(())
}

/// The start states of the episodes of `seeds`.
fn start_states<E: Environment>(mut env: E, seeds: std::ops::Range<u64>) -> Vec<Vec<f64>> {
    let mut obs = vec![0.0f32; env.observation_dim()];
    seeds
        .map(|seed| {
            env.reset(seed, &mut obs);
            env.state()
        })
        .collect()
}

fn train<E: Environment + Clone + Sync>(
    env: &E,
    args: &Args,
    params: &ControlParams,
    env_name: &mut &'static str,
) -> Result<Run, Box<dyn std::error::Error>> {
    *env_name = env.name();
    let start = Instant::now();
    let mut progress = |r: &GenerationRecord| {
        eprintln!(
            "  generation {:>3}: best training return {:>9.1} ({:.0} s)",
            r.generation,
            r.best_fitness,
            start.elapsed().as_secs_f64()
        );
    };
    Ok(match args.policy {
        Policy::Plan => summarise(params, train_control(env, params, &mut progress)?),
        Policy::Mlp => summarise(
            params,
            train_control_mlp(
                env,
                &args.hidden,
                Some(Activation::Tanh),
                params,
                &mut progress,
            )?,
        ),
    })
}

fn summarise<G: PolicyGenome>(params: &ControlParams, result: ControlResult<G>) -> Run {
    let curve: Vec<Point> = result
        .history
        .iter()
        .zip(&result.held_out_returns)
        .zip(&result.env_steps)
        .map(|((h, &held_out), &env_steps)| Point {
            seconds: h.elapsed_seconds,
            env_steps,
            held_out,
            best_training: h.best_fitness,
        })
        .collect();
    Run {
        seed: params.seed(),
        seconds: curve.last().map_or(0.0, |p| p.seconds),
        solved_generation: result.solved_at,
        best_held_out: result
            .held_out_returns
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max),
        curve,
    }
}
