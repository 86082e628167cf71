//! The environment interface: reset with a seed, step with an action.

/// What an environment accepts as actions.
#[derive(Debug, Clone, PartialEq)]
pub enum ActionSpace {
    /// One of `n` actions, `0..n`.
    Discrete(usize),
    /// A vector of continuous values, each within `[low, high]`.
    Continuous {
        /// Lower bounds.
        low: Vec<f32>,
        /// Upper bounds.
        high: Vec<f32>,
    },
}

impl ActionSpace {
    /// Values a policy outputs: the number of discrete actions, or the
    /// dimension of a continuous action.
    pub fn outputs(&self) -> usize {
        match self {
            ActionSpace::Discrete(n) => *n,
            ActionSpace::Continuous { low, .. } => low.len(),
        }
    }
}

/// An action.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Action<'a> {
    /// A discrete action index.
    Discrete(usize),
    /// Continuous values (clipped to the bounds by the environment, as in
    /// gymnasium).
    Continuous(&'a [f32]),
}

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
/// [`Environment::observation_dim`] values: a step allocates nothing.
pub trait Environment: Send {
    /// The task's gymnasium name, e.g. `CartPole-v1`.
    fn name(&self) -> &'static str;
    /// Values per observation.
    fn observation_dim(&self) -> usize;
    /// The actions accepted.
    fn action_space(&self) -> ActionSpace;
    /// Steps per episode before truncation (gymnasium's `TimeLimit`).
    fn max_steps(&self) -> usize;
    /// Starts an episode from a random state drawn by `seed` (from the same
    /// distribution as gymnasium, though not the same numbers: numpy's
    /// generator is not ours) and writes the first observation.
    fn reset(&mut self, seed: u64, obs: &mut [f32]);
    /// Starts an episode from a given internal state (gymnasium's
    /// `env.unwrapped.state`) and writes the first observation.
    fn reset_to(&mut self, state: &[f64], obs: &mut [f32]);
    /// The internal state (gymnasium's `env.unwrapped.state`): what
    /// [`Environment::reset_to`] takes.
    fn state(&self) -> Vec<f64>;
    /// Applies `action`, writes the next observation.
    fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Step;
}

/// A uniform draw in `[low, high)` from `rng`.
pub(crate) fn uniform(rng: &mut impl rand::Rng, low: f64, high: f64) -> f64 {
    low + (high - low) * rng.random::<f64>()
}
