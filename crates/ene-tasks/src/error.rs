//! Why a task's environment could not be made.

use ene_mujoco::MujocoError;
use thiserror::Error;

/// Why [`crate::TaskId::with_env`] has no environment to hand over.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TaskError {
    /// The task's engine is not in this build.
    #[error("{task} runs on {engine}, which this build was made without")]
    EngineMissing {
        /// The task's gymnasium id.
        task: &'static str,
        /// Its engine's name.
        engine: &'static str,
    },
    /// MuJoCo could not start (no setup, a missing model file).
    #[error(transparent)]
    Mujoco(#[from] MujocoError),
}
