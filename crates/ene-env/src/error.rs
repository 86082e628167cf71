//! Errors of the environment contract.

use thiserror::Error;

/// A buffer, action or state that does not fit the task.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum EnvError {
    /// The observation buffer has another length than the observation.
    #[error("{env} writes {expected} observation values, but the buffer holds {found}")]
    ObservationLength {
        /// The task.
        env: &'static str,
        /// Its observation's length.
        expected: usize,
        /// The buffer's.
        found: usize,
    },
    /// A discrete action for a continuous task, or the other way round.
    #[error("{env} takes {expected} actions, but was given a {found} one")]
    ActionKind {
        /// The task.
        env: &'static str,
        /// `discrete` or `continuous`.
        expected: &'static str,
        /// What was given.
        found: &'static str,
    },
    /// A discrete action outside `0..n`.
    #[error("{env} has {n} actions (0 to {}), but was given action {found}", n.saturating_sub(1))]
    DiscreteAction {
        /// The task.
        env: &'static str,
        /// Its number of actions.
        n: usize,
        /// The action given.
        found: usize,
    },
    /// A continuous action with another number of values.
    #[error("{env} takes actions of length {expected}, but was given one of length {found}")]
    ActionLength {
        /// The task.
        env: &'static str,
        /// Its action's length.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A start state with another number of values.
    #[error("{env}'s state has {expected} values, but was given {found}")]
    StateLength {
        /// The task.
        env: &'static str,
        /// Its state's length.
        expected: usize,
        /// The length given.
        found: usize,
    },
}
