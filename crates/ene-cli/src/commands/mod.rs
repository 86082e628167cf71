//! What each subcommand does, as library functions: `main` parses, calls
//! one of these and prints what it returns.

mod bench;
mod evaluate;
mod info;
mod play;
mod train;

use std::path::Path;

use ene_control::PolicyFile;
use serde::Serialize;

use crate::error::CliError;
use crate::train_args::MapKind;
use ene_tasks::TaskId;

pub use bench::{bench, start_states};
pub use evaluate::{Evaluation, evaluate};
pub use info::{EnvInfo, Inspection, describe, envs, inspect};
pub use play::{Played, play};
pub use train::{TrainOutcome, resume, train};

/// The task a policy file was trained for.
pub(crate) fn task_of(file: &PolicyFile, path: &Path) -> Result<TaskId, CliError> {
    TaskId::from_env_name(&file.task.name).ok_or_else(|| CliError::UnknownTask {
        path: path.into(),
        task: file.task.name.clone(),
    })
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
