//! # ene-control
//!
//! ENE for control tasks, with the environments written natively in Rust
//! so that a policy step costs nanoseconds instead of a Python round trip.
//!
//! - [`Environment`]: reset with a seed (or to a given state), step with an
//!   [`Action`], observations written into a caller buffer (no allocation
//!   per step), termination and truncation as gymnasium reports them.
//! - [`envs`]: CartPole-v1, Acrobot-v1, MountainCarContinuous-v0 and
//!   Pendulum-v1, with gymnasium's dynamics, rewards, limits and episode
//!   lengths, replayed against gymnasium's own trajectories in the tests.

mod env;
pub mod envs;

pub use env::{Action, ActionSpace, Environment, Step};
