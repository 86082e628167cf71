//! Errors of this crate: what `ene` prints as its one error line.

use std::path::PathBuf;

use ene_control::{ControlError, PolicyFileError, TaskMismatch};
use ene_env::EnvError;
use thiserror::Error;

/// Why a command could not do its work.
#[derive(Debug, Error)]
pub enum CliError {
    /// Training, a rollout or a policy failed.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// The environment refused a buffer, an action or a state.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// A policy file could not be written, read or used.
    #[error(transparent)]
    Policy(#[from] PolicyFileError),
    /// A policy asked to act in a task it does not fit.
    #[error(transparent)]
    WrongTask(#[from] TaskMismatch),
    /// The task's engine is not in this build of `ene`.
    #[error("{task} runs on {engine}, which this `ene` was built without: {how}")]
    EngineMissing {
        /// The task.
        task: &'static str,
        /// Its engine.
        engine: &'static str,
        /// How to get an `ene` with it.
        how: &'static str,
    },
    /// MuJoCo could not start (no setup, a missing model file).
    #[error(transparent)]
    Mujoco(#[from] ene_mujoco::MujocoError),
    /// A policy file names a task `ene` does not know.
    #[error("{path} was trained for {task}, which `ene` does not know")]
    UnknownTask {
        /// The policy file.
        path: PathBuf,
        /// The task it names.
        task: String,
    },
    /// A file or folder could not be written or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What failed.
        source: std::io::Error,
    },
    /// A value out of its range.
    #[error("invalid {name}: {reason}")]
    Invalid {
        /// The flag or value.
        name: &'static str,
        /// Why.
        reason: String,
    },
}

impl CliError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> CliError {
        let path = path.into();
        move |source| CliError::Io { path, source }
    }
}

/// How to get an `ene` with the engine a task lacks.
const HOW_TO_GET_ENGINES: &str = "install the `ene` that has it with `cargo xtask install-ene` (it fetches MuJoCo and cmake with pip, and builds Box2D with the C++ compiler)";

impl From<ene_tasks::TaskError> for CliError {
    fn from(e: ene_tasks::TaskError) -> Self {
        match e {
            ene_tasks::TaskError::EngineMissing { task, engine } => CliError::EngineMissing {
                task,
                engine,
                how: HOW_TO_GET_ENGINES,
            },
            ene_tasks::TaskError::Mujoco(e) => CliError::Mujoco(e),
        }
    }
}
