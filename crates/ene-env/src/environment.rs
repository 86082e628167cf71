//! The environment interface: reset with a seed, step with an action.

use crate::action::{Action, ActionSpace};
use crate::error::EnvError;
use crate::scene::Scene;

/// The outcome of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// Reward of the step.
    pub reward: f64,
    /// The task ended (success or failure).
    pub terminated: bool,
    /// The step limit was reached.
    pub truncated: bool,
}

/// A control task. Observations are written into a caller buffer of
/// exactly [`Environment::observation_dim`] values: a step allocates
/// nothing. Every method that takes a buffer, a state or an action checks
/// it and returns an [`EnvError`] before changing anything when it does
/// not fit.
pub trait Environment: Send {
    /// The task's gymnasium name, e.g. `CartPole-v1`.
    fn name(&self) -> &'static str;
    /// Values per observation.
    fn observation_dim(&self) -> usize;
    /// The actions accepted.
    fn action_space(&self) -> ActionSpace;
    /// Steps per episode before truncation (gymnasium's `TimeLimit`).
    fn max_steps(&self) -> usize;
    /// Starts an episode from a random state drawn by `seed` and writes the
    /// first observation.
    fn reset(&mut self, seed: u64, obs: &mut [f32]) -> Result<(), EnvError>;
    /// Starts an episode from a given internal state (gymnasium's
    /// `env.unwrapped.state`) and writes the first observation.
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError>;
    /// The internal state (gymnasium's `env.unwrapped.state`): what
    /// [`Environment::reset_to`] takes.
    fn state(&self) -> Vec<f64>;
    /// Applies `action`, writes the next observation.
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError>;
    /// What the task looks like now, for pictures of an episode; `None`
    /// for a task that cannot draw itself.
    fn scene(&self) -> Option<Scene> {
        None
    }
}
