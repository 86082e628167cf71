//! The command line: what each subcommand of `ene` takes.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};
use serde::{Deserialize, Serialize};

use crate::throughput::BenchPolicy;
use crate::train_args::{MapKind, TEST_START, TrainArgs};
use ene_tasks::TaskId;

/// `ene`: reinforcement learning with ENE on gymnasium's tasks, natively.
#[derive(Debug, Parser)]
#[command(name = "ene", version, about, long_about = None)]
pub struct Cli {
    /// Worker threads (default: every core). Results do not depend on it.
    #[arg(long, global = true)]
    pub threads: Option<usize>,
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Train a policy (`--out DIR` keeps it, with its log and curve).
    Train(Box<TrainCommand>),
    /// Continue a run directory's training where it stopped (killed,
    /// crashed, or out of time), as if it had never stopped.
    Resume(ResumeCommand),
    /// A saved policy's returns on fresh episodes.
    Evaluate(EvaluateCommand),
    /// Play one episode of a saved policy and draw it: an animated GIF
    /// and/or a filmstrip PNG.
    Play(PlayCommand),
    /// Every task, its spaces, and whether this build has its engine.
    Envs(EnvsCommand),
    /// What a policy file holds.
    Inspect(InspectCommand),
    /// Throughput: steps per second, or seconds per ENE generation.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// The start states (qpos ++ qvel) of held-out episodes, as JSON, so
    /// that another trainer can be judged on the same episodes (MuJoCo).
    #[command(hide = true)]
    StartStates(StartStatesCommand),
}

/// `ene train`.
#[derive(Debug, Clone, Args, Serialize, Deserialize)]
pub struct TrainCommand {
    /// The task (gymnasium's id, e.g. CartPole-v1, HalfCheetah-v5).
    #[arg(long, value_enum, ignore_case = true)]
    pub env: TaskId,
    /// The run's flags.
    #[command(flatten)]
    pub train: TrainArgs,
    /// The run directory: the best policy (policy.enepolicy), every
    /// generation (log.jsonl), the runs (train.json) and their curve
    /// (curve.png).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// With `--out`: a checkpoint every this many generations…
    #[arg(long, default_value_t = 10)]
    pub checkpoint_every: usize,
    /// …or after this many seconds, whichever comes first.
    #[arg(long, default_value_t = 60.0)]
    pub checkpoint_seconds: f64,
    /// No progress on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `ene resume`.
#[derive(Debug, Args)]
pub struct ResumeCommand {
    /// The run directory (`ene train --out DIR`).
    pub dir: PathBuf,
    /// No progress on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `ene evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateCommand {
    /// The policy file.
    pub policy: PathBuf,
    /// Episodes to play.
    #[arg(long, default_value_t = 100)]
    pub episodes: u64,
    /// The first episode's seed (then +1 each); by default the test
    /// seeds, which no training run plays or judges on.
    #[arg(long, default_value_t = TEST_START)]
    pub seed: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `ene play`.
#[derive(Debug, Args)]
pub struct PlayCommand {
    /// The policy file.
    pub policy: PathBuf,
    /// The animated GIF to write.
    #[arg(long)]
    pub gif: Option<PathBuf>,
    /// The filmstrip to write: eight frames of the episode in one PNG.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// The episode's seed; by default the first test seed, which no
    /// training run plays or judges on.
    #[arg(long, default_value_t = TEST_START)]
    pub seed: u64,
    /// Draw every this many steps (default: about 150 frames for an
    /// episode of the task's full length).
    #[arg(long)]
    pub every: Option<usize>,
    /// Milliseconds per GIF frame.
    #[arg(long, default_value_t = 40)]
    pub frame_ms: u32,
    /// Pixels per frame, across.
    #[arg(long, default_value_t = 480)]
    pub width: u32,
}

/// `ene envs`.
#[derive(Debug, Args)]
pub struct EnvsCommand {
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `ene inspect`.
#[derive(Debug, Args)]
pub struct InspectCommand {
    /// The policy file.
    pub policy: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `ene bench`.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Steps per second of one environment per thread under a fixed
    /// policy (episodes reset as they end); prints one number.
    Steps {
        /// The task.
        #[arg(long, value_enum, ignore_case = true)]
        env: TaskId,
        /// How long to step.
        #[arg(long, default_value_t = 2.0)]
        seconds: f64,
        /// The policy.
        #[arg(long, value_enum, default_value = "fixed")]
        policy: BenchPolicy,
    },
    /// Seconds per ENE generation of PLAN genomes (all threads); prints
    /// one number.
    Generation {
        /// The task.
        #[arg(long, value_enum, ignore_case = true)]
        env: TaskId,
        /// Generations to time.
        #[arg(long, default_value_t = 3)]
        generations: usize,
        /// Genomes per generation.
        #[arg(long, default_value_t = 50)]
        population: usize,
        /// Episodes per genome.
        #[arg(long, default_value_t = 1)]
        episodes: usize,
        /// Normalise observations (default false: the trainer's default).
        #[arg(long)]
        normalize: Option<bool>,
        /// How outputs become actions.
        #[arg(long, value_enum, default_value = "tanh")]
        action_map: MapKind,
    },
}

/// `ene start-states`.
#[derive(Debug, Args)]
pub struct StartStatesCommand {
    /// The task.
    #[arg(long, value_enum, ignore_case = true)]
    pub env: TaskId,
    /// Held-out episodes (their seeds are the trainer's held-out seeds).
    #[arg(long, default_value_t = 10)]
    pub held_out: u64,
    /// The JSON file to write.
    #[arg(long)]
    pub out: PathBuf,
}
