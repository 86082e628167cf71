//! Errors of this crate.

use std::path::PathBuf;

use thiserror::Error;

/// What can go wrong loading a MuJoCo task.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MujocoError {
    /// The setup directory (MuJoCo's library and gymnasium's model files)
    /// is missing or incomplete.
    #[error(
        "{} not found: run `cargo xtask setup-mujoco` (it fetches MuJoCo 3.17.0 and gymnasium 1.4.0's model files into target/mujoco/), or point ENE_MUJOCO_DIR at such a directory",
        path.display()
    )]
    Missing {
        /// The file that was looked for.
        path: PathBuf,
    },
    /// MuJoCo refused the model file.
    #[error("MuJoCo could not load {}: {reason}", path.display())]
    Load {
        /// The model file.
        path: PathBuf,
        /// MuJoCo's message.
        reason: String,
    },
    /// The model file is not the task's: its sizes differ from
    /// gymnasium's model.
    #[error("{} is not the task's model: it has {what} = {found}, the task needs {expected}", path.display())]
    WrongModel {
        /// The model file.
        path: PathBuf,
        /// `nq`, `nv`, `nu` or `nbody`.
        what: &'static str,
        /// gymnasium's model's.
        expected: usize,
        /// The file's.
        found: usize,
    },
    /// The model file lacks a body the task reads.
    #[error("{} has no body named {name:?}", path.display())]
    MissingBody {
        /// The model file.
        path: PathBuf,
        /// The body.
        name: &'static str,
    },
}
