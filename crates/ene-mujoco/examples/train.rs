//! ENE on a MuJoCo task, from the command line; `cargo xtask
//! reproduce-paper` runs its MuJoCo rows through it.
//!
//! ```sh
//! cargo xtask setup-mujoco
//! cargo run --release -p ene-mujoco --features mujoco --example train -- \
//!     --task halfcheetah --policy plan --seeds 3 --generations 100
//! ```
//!
//! Prints each generation's best training return as it goes (stderr) and,
//! with `--json FILE`, writes every run's curve: seconds, environment
//! steps and held-out return of each generation's best genome
//! (`ene_control::TrainLog`).

use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use ene_control::cli::{TaskDefaults, TrainArgs, Trained, write_json};
use ene_control::{ActionMap, ControlError};
use ene_env::Environment;
use ene_mujoco::{HalfCheetah, Humanoid, Pusher};

#[derive(Debug, Clone, Copy, ValueEnum)]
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

#[derive(Parser)]
#[command(about = "ENE on a MuJoCo task (run `cargo xtask setup-mujoco` first)")]
struct Args {
    #[arg(long, value_enum)]
    task: Task,
    #[command(flatten)]
    train: TrainArgs,
    /// Instead of training, write the start states (qpos ++ qvel) of the
    /// held-out episodes here, as JSON (so that another trainer can be
    /// judged on the same episodes).
    #[arg(long)]
    held_out_states: Option<PathBuf>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let seeds = args.train.held_out_seeds();
    if let Some(path) = &args.held_out_states {
        let states = match args.task {
            Task::Halfcheetah => start_states(HalfCheetah::new()?, seeds)?,
            Task::HalfcheetahPaper => start_states(HalfCheetah::paper()?, seeds)?,
            Task::Pusher => start_states(Pusher::new()?, seeds)?,
            Task::Humanoid => start_states(Humanoid::new()?, seeds)?,
        };
        return Ok(write_json(path, &states)?);
    }
    // The paper's script: raw observations, max-abs actions, no additions.
    let defaults = match args.task {
        Task::HalfcheetahPaper => TaskDefaults {
            action_map: ActionMap::MaxAbs,
            normalize: false,
            activation_add_prob: 0.0,
        },
        _ => TaskDefaults::default(),
    };
    let (trained, env_name) = match args.task {
        Task::Halfcheetah => train(HalfCheetah::new()?, &args.train, defaults)?,
        Task::HalfcheetahPaper => train(HalfCheetah::paper()?, &args.train, defaults)?,
        Task::Pusher => train(Pusher::new()?, &args.train, defaults)?,
        Task::Humanoid => train(Humanoid::new()?, &args.train, defaults)?,
    };
    if let Some(path) = &args.train.json {
        let runs = trained.iter().map(|t| t.log().clone()).collect();
        let name = Task::to_possible_value(&args.task).map(|v| v.get_name().to_owned());
        write_json(
            path,
            &args.train.log(&name.unwrap_or_default(), env_name, runs),
        )?;
    }
    Ok(())
}

/// Every run on `env`, and the environment's name.
fn train<E: Environment + Clone + Sync>(
    env: E,
    args: &TrainArgs,
    defaults: TaskDefaults,
) -> Result<(Vec<Trained>, &'static str), ControlError> {
    Ok((args.train_all(&env, defaults)?, env.name()))
}

/// The start states of the episodes of `seeds`.
fn start_states<E: Environment>(
    mut env: E,
    seeds: std::ops::Range<u64>,
) -> Result<Vec<Vec<f64>>, ene_env::EnvError> {
    let mut obs = vec![0.0f32; env.observation_dim()];
    seeds
        .map(|seed| {
            env.reset(seed, &mut obs)?;
            Ok(env.state())
        })
        .collect()
}
