//! `ene envs` and `ene inspect`: what is here, and what a policy file
//! holds.

use std::path::Path;

use ene_control::{PolicyFile, PolicyTraining};
use ene_env::{ActionSpace, Environment};
use serde::Serialize;

use crate::error::CliError;
use crate::policy_parts::PolicyParts;
use ene_tasks::{TaskId, WithEnv};

/// One task of `ene envs`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnvInfo {
    /// Its id.
    pub id: &'static str,
    /// Its engine.
    pub engine: &'static str,
    /// Whether this build has the engine.
    pub built_in: bool,
    /// Values per observation, when the engine is here to say.
    pub observation_dim: Option<usize>,
    /// Its actions, when the engine is here to say.
    pub actions: Option<String>,
    /// Why it cannot run here, if it cannot.
    pub unavailable: Option<String>,
}

/// `ene envs`: every task.
pub fn envs() -> Vec<EnvInfo> {
    struct Spaces;
    impl WithEnv for Spaces {
        type Output = (usize, ActionSpace);
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            (env.observation_dim(), env.action_space())
        }
    }
    TaskId::ALL
        .iter()
        .map(|&task| {
            let spaces = task.with_env(Spaces).map_err(CliError::from);
            EnvInfo {
                id: task.name(),
                engine: task.engine().name(),
                built_in: task.engine().built_in(),
                observation_dim: spaces.as_ref().ok().map(|s| s.0),
                actions: spaces.as_ref().ok().map(|s| describe(&s.1)),
                unavailable: spaces.err().map(|e| e.to_string()),
            }
        })
        .collect()
}

/// An action space in words.
pub fn describe(space: &ActionSpace) -> String {
    match space {
        ActionSpace::Discrete(n) => format!("Discrete({n})"),
        ActionSpace::Continuous { low, high } => {
            let same = |v: &[f32]| v.iter().all(|x| *x == v[0]);
            if !low.is_empty() && same(low) && same(high) {
                format!("Box({}, {}, ({},))", low[0], high[0], low.len())
            } else {
                format!("Box({low:?}, {high:?})")
            }
        }
    }
}

/// What `ene inspect` shows of a policy file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Inspection {
    /// The task it was trained for.
    pub env: String,
    /// Values per observation.
    pub observation_dim: usize,
    /// Its actions.
    pub actions: String,
    /// `plan` or `mlp`.
    pub policy: &'static str,
    /// Each layer's outputs × inputs.
    pub layers: Vec<(usize, usize)>,
    /// Activation names (PLAN: the potentiation; MLP: one a hidden layer).
    pub activations: Vec<String>,
    /// Whether it normalises observations (with statistics it keeps).
    pub normalizes: bool,
    /// How outputs become actions.
    pub action_map: String,
    /// How it was trained.
    pub training: PolicyTraining,
}

/// `ene inspect`: a policy file's contents.
pub fn inspect(path: &Path) -> Result<Inspection, CliError> {
    let file = PolicyFile::load(path)?;
    let parts = PolicyParts::of(&file.policy);
    Ok(Inspection {
        env: file.task.name.clone(),
        observation_dim: file.task.observation_dim,
        actions: describe(&file.task.action_space),
        policy: parts.kind,
        layers: parts.layers.iter().map(|m| (m.rows(), m.cols())).collect(),
        activations: parts.activations,
        normalizes: parts.normalizer.is_some(),
        action_map: match parts.action_map {
            ene_control::ActionMap::Tanh => "tanh",
            ene_control::ActionMap::MaxAbs => "max-abs",
        }
        .into(),
        training: file.training.clone(),
    })
}
