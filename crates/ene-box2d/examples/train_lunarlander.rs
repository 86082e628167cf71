//! ENE on LunarLanderContinuous-v3, from the command line; `cargo xtask
//! reproduce-paper` runs its LunarLander rows through it.
//!
//! ```sh
//! cargo xtask setup-box2d
//! cargo xtask cargo-box2d run --release -p ene-box2d --features box2d --example train_lunarlander -- \
//!     --population 300 --episodes 3 --generations 100 --held-out 100 --test 100 \
//!     --normalize false --weight-mutate-threshold 4 --target 200
//! ```
//!
//! Prints each generation's best training return as it goes (stderr),
//! then each run's best held-out return and its test on fresh episodes;
//! `--json FILE` writes every run's curve (`ene_control::TrainLog`), and
//! `--export FILE` the last run's best controller (genome, normaliser,
//! features, action map) as JSON, which `benches/peers/
//! score_lunarlander.py` scores in gymnasium.

use std::path::PathBuf;

use clap::{Parser, ValueEnum};
use ene_box2d::LunarLander;
use ene_control::cli::{TaskDefaults, TrainArgs, Trained, write_json};
use ene_control::{
    ActionMap, ControlError, Controller, ObsNormalizer, PolicyGenome, episode_return,
};
use ene_env::Environment;
use plan_core::Matrix;
use serde::Serialize;

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Task {
    /// LunarLanderContinuous-v3.
    Lunarlander,
}

#[derive(Parser)]
#[command(about = "ENE on LunarLanderContinuous-v3 (Box2D)")]
struct Args {
    #[arg(long, value_enum, default_value = "lunarlander")]
    task: Task,
    #[command(flatten)]
    train: TrainArgs,
    /// Where the last run's best controller goes, as JSON.
    #[arg(long)]
    export: Option<PathBuf>,
}

/// A weight matrix, row-major.
#[derive(Serialize)]
struct Layer {
    rows: usize,
    cols: usize,
    weights: Vec<f32>,
}

/// The observation normaliser: `clip((obs − mean) / std, ±5)`.
#[derive(Serialize)]
struct Normalizer {
    mean: Vec<f32>,
    std: Vec<f32>,
    clip: f32,
}

/// An exported controller: everything a script needs to act as ours
/// does, and our returns on the held-out seeds, to compare with.
///
/// A PLAN policy is one layer `W · Σ_a a(x)` (the potentiation's
/// activations summed on the input); an MLP applies `activations[l]`
/// after layer `l` and leaves the last layer linear. Outputs become the
/// action by `action_map`: `tanh` (then scaled to [−1, 1]) or `max_abs`.
#[derive(Serialize)]
struct Export {
    env: &'static str,
    policy: &'static str,
    layers: Vec<Layer>,
    activations: Vec<&'static str>,
    normalizer: Option<Normalizer>,
    action_map: &'static str,
    held_out_seeds: Vec<u64>,
    held_out_returns: Vec<f64>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let env = LunarLander::new();
    let trained = args.train.train_all(&env, TaskDefaults::default())?;
    if let Some(path) = &args.train.json {
        let runs = trained.iter().map(|t| t.log().clone()).collect();
        write_json(path, &args.train.log("lunarlander", env.name(), runs))?;
    }
    if let (Some(path), Some(trained)) = (&args.export, trained.last()) {
        let seeds: Vec<u64> = args.train.held_out_seeds().collect();
        let export = match trained {
            Trained::Plan(_, c) => {
                let w = c.genome.weights();
                let names = c
                    .genome
                    .potentiation()
                    .activations()
                    .iter()
                    .map(|a| a.name())
                    .collect();
                export(&env, c, "plan", vec![layer(w)], names, seeds)?
            }
            Trained::Mlp(_, c) => {
                let layers = c.genome.layers().iter().map(layer).collect();
                let names = c.genome.activations().iter().map(|a| a.name()).collect();
                export(&env, c, "mlp", layers, names, seeds)?
            }
        };
        write_json(path, &export)?;
    }
    Ok(())
}

fn layer(m: &Matrix) -> Layer {
    Layer {
        rows: m.rows(),
        cols: m.cols(),
        weights: m.as_slice().to_vec(),
    }
}

fn export<G: PolicyGenome>(
    env: &LunarLander,
    controller: &Controller<G>,
    policy: &'static str,
    layers: Vec<Layer>,
    activations: Vec<&'static str>,
    seeds: Vec<u64>,
) -> Result<Export, ControlError> {
    let mut actor = controller.actor(env);
    let mut episode = env.clone();
    let mut obs = [0.0f32; 8];
    let held_out_returns = seeds
        .iter()
        .map(|&s| episode_return(&mut episode, &mut actor, s, &mut obs, None))
        .collect::<Result<_, _>>()?;
    Ok(Export {
        env: env.name(),
        policy,
        layers,
        activations,
        normalizer: controller.normalizer.as_ref().map(|n| Normalizer {
            mean: n.mean().to_vec(),
            std: n.std().to_vec(),
            clip: ObsNormalizer::CLIP,
        }),
        action_map: match controller.action_map {
            ActionMap::Tanh => "tanh",
            ActionMap::MaxAbs => "max_abs",
        },
        held_out_seeds: seeds,
        held_out_returns,
    })
}
