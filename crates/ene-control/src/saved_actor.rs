//! A saved policy acting, whatever its kind: what `ene play` steps an
//! episode with and what Python's `Policy.act` calls.

use ene_env::{Action, ActionSpace};

use crate::error::ControlError;
use crate::mlp_policy::MlpPolicy;
use crate::plan_policy::PlanPolicy;
use crate::policy::Actor;
use crate::policy_file::SavedPolicy;

/// The actor of a [`SavedPolicy`] of either kind.
pub enum SavedActor {
    /// A PLAN policy's.
    Plan(Actor<PlanPolicy>),
    /// An MLP policy's.
    Mlp(Actor<MlpPolicy>),
}

impl SavedActor {
    /// `policy` acting in the action space `space`, with its normaliser,
    /// features and action map.
    pub fn new(policy: &SavedPolicy, space: ActionSpace) -> Self {
        match policy {
            SavedPolicy::Plan(c) => SavedActor::Plan(c.actor_in(space)),
            SavedPolicy::Mlp(c) => SavedActor::Mlp(c.actor_in(space)),
        }
    }

    /// The action for `obs`: an error when `obs` is not of the length the
    /// policy reads.
    pub fn act(&mut self, obs: &[f32]) -> Result<Action<'_>, ControlError> {
        match self {
            SavedActor::Plan(a) => a.act(obs),
            SavedActor::Mlp(a) => a.act(obs),
        }
    }
}
