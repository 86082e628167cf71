//! # ene-cli
//!
//! The `ene` command, and the library it is a thin layer over:
//! reinforcement learning with ENE (or CMA-ES, ARS) on gymnasium's tasks,
//! natively, from one command.
//!
//! - [`TaskId`]: every task by its gymnasium id, the [`Engine`] it runs on
//!   (classic control always; MuJoCo and Box2D with this crate's `mujoco`
//!   and `box2d` features), and [`TaskId::with_env`], which hands a fresh
//!   environment of the task to any [`WithEnv`] work.
//! - [`TrainArgs`]: the flags of `ene train` (policy, budget, strategy,
//!   evolver), turned into `ene_control::ControlParams`; [`Trained`] runs
//!   with progress on stderr ([`Verbosity`]).
//! - [`commands`]: each subcommand's work (`train`, `evaluate`, `envs`,
//!   `inspect`, `bench`, `start-states`) as a function that returns what
//!   the command prints.
//! - [`RunDir`]: what `ene train --out DIR` keeps as the runs go: the best
//!   policy as an `ene_control::PolicyFile`, every generation
//!   (`log.jsonl`), the runs (`train.json`), their curve (`curve.png`), and
//!   a [`Checkpoint`] from which `ene resume` continues exactly
//!   ([`Keeping`], over `ene_control::ControlRun`).
//! - `ene play`: one episode of a policy drawn from its task's
//!   `ene_env::Scene`s, as a GIF or a filmstrip (plan-plot).
//!
//! ```
//! use clap::Parser;
//! use ene_cli::cli::{Cli, Command};
//! use ene_cli::commands;
//!
//! let dir = std::env::temp_dir().join(format!("ene-doc-{}", std::process::id()));
//! let out = dir.to_str().unwrap();
//! let cli = Cli::parse_from([
//!     "ene", "train", "--env", "CartPole-v1", "--population", "20",
//!     "--generations", "30", "--held-out", "5", "--target", "475",
//!     "--out", out, "--quiet",
//! ]);
//! let Command::Train(train) = &cli.command else { unreachable!() };
//! let outcome = commands::train(train)?;
//!
//! // The run directory keeps the best policy: on the held-out episodes
//! // it scores what the run logged.
//! let policy = format!("{out}/policy.enepolicy");
//! let held_out = ene_cli::HELD_OUT_START.to_string();
//! let cli = Cli::parse_from(["ene", "evaluate", &policy, "--episodes", "5", "--seed", &held_out]);
//! let Command::Evaluate(evaluate) = &cli.command else { unreachable!() };
//! let evaluation = commands::evaluate(evaluate)?;
//! assert_eq!(evaluation.episodes, 5);
//! assert!((evaluation.returns.mean - outcome.best_held_out).abs() < 1e-9);
//! # std::fs::remove_dir_all(&dir).ok();
//! # Ok::<(), ene_cli::CliError>(())
//! ```

mod checkpoint;
pub mod cli;
pub mod commands;
mod error;
mod policy_parts;
mod progress;
mod run_dir;
mod throughput;
mod train;
mod train_args;

pub use checkpoint::{CHECKPOINT_MAGIC, CHECKPOINT_VERSION, Checkpoint, Kept, SavedRun};
pub use ene_tasks::{Engine, TaskDefaults, TaskId, WithEnv};
pub use error::CliError;
pub use run_dir::{LogLine, RunDir, TimeLine};
pub use throughput::{BenchPolicy, seconds_per_generation, steps_per_second};
pub use train::{Keeping, Trained, Verbosity, best_run};
pub use train_args::{
    DEFAULT_GENERATIONS, HELD_OUT_START, MapKind, PolicyKind, SearchKind, Selection, TEST_START,
    TrainArgs, held_out_range,
};
