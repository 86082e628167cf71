//! Errors of this crate.

use ene_env::EnvError;
use ene_evolve::EvolveError;
use ene_train::TrainError;
use thiserror::Error;

use crate::policy_file::TaskMismatch;

/// Bad control-training parameters or genomes that do not fit the task.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ControlError {
    /// A parameter outside its range.
    #[error("invalid parameter {name}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// A genome's inputs or outputs differ from the task's.
    #[error("the policy has {found} {what}, but {task} needs {expected}")]
    ShapeMismatch {
        /// `inputs` or `outputs`.
        what: &'static str,
        /// The task.
        task: &'static str,
        /// What the task needs.
        expected: usize,
        /// What the genome has.
        found: usize,
    },
    /// An observation of another length than the policy reads.
    #[error("the policy reads {expected} observation values, but was given {found}")]
    ObservationLength {
        /// What the policy reads (before its features are computed).
        expected: usize,
        /// The observation's length.
        found: usize,
    },
    /// A policy computation failed (an activation refused its input).
    #[error("the policy could not act: {0}")]
    Policy(String),
    /// A saved policy asked to act in a task it does not fit.
    #[error(transparent)]
    WrongTask(#[from] TaskMismatch),
    /// The environment refused a buffer, an action or a state.
    #[error(transparent)]
    Env(#[from] EnvError),
    /// An error of the evolver (odd population, non-finite return, …).
    #[error(transparent)]
    Evolve(#[from] EvolveError),
    /// An error building a genome (an MLP of zero units, say).
    #[error(transparent)]
    Train(#[from] TrainError),
}
