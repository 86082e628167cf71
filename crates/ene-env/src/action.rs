//! What an environment accepts, and an action checked against it.

use crate::error::EnvError;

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

impl<'a> Action<'a> {
    /// The index of a discrete action of a space of `n`: an error for a
    /// continuous action or an index of `n` or more (`env` names the task
    /// in the error).
    ///
    /// ```
    /// use ene_env::Action;
    /// assert_eq!(Action::Discrete(1).discrete("CartPole-v1", 2), Ok(1));
    /// assert!(Action::Discrete(7).discrete("CartPole-v1", 2).is_err());
    /// assert!(Action::Continuous(&[1.0]).discrete("CartPole-v1", 2).is_err());
    /// ```
    pub fn discrete(self, env: &'static str, n: usize) -> Result<usize, EnvError> {
        match self {
            Action::Discrete(a) if a < n => Ok(a),
            Action::Discrete(found) => Err(EnvError::DiscreteAction { env, n, found }),
            Action::Continuous(_) => Err(EnvError::ActionKind {
                env,
                expected: "discrete",
                found: "continuous",
            }),
        }
    }

    /// The values of a continuous action of `dim` values: an error for a
    /// discrete action or another length (`env` names the task in the
    /// error).
    ///
    /// ```
    /// use ene_env::Action;
    /// assert_eq!(Action::Continuous(&[0.5]).continuous("Pendulum-v1", 1), Ok(&[0.5f32][..]));
    /// assert!(Action::Continuous(&[]).continuous("Pendulum-v1", 1).is_err());
    /// assert!(Action::Discrete(0).continuous("Pendulum-v1", 1).is_err());
    /// ```
    pub fn continuous(self, env: &'static str, dim: usize) -> Result<&'a [f32], EnvError> {
        match self {
            Action::Continuous(a) if a.len() == dim => Ok(a),
            Action::Continuous(a) => Err(EnvError::ActionLength {
                env,
                expected: dim,
                found: a.len(),
            }),
            Action::Discrete(_) => Err(EnvError::ActionKind {
                env,
                expected: "continuous",
                found: "discrete",
            }),
        }
    }
}
