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
//! - [`PlanPolicy`]: a PLAN genome as a policy, `W·A(obs)`, argmax for
//!   discrete actions, `tanh` scaled to the bounds for continuous ones.
//! - [`train_control`]: the ENE evolver (ask/tell) on mean episode returns,
//!   every genome of a generation on the same episode seeds, rollouts in
//!   parallel, the same history and observer as classification.
//!
//! ```
//! use ene_control::envs::CartPole;
//! use ene_control::{evaluate, train_control, ControlParams};
//!
//! let params = ControlParams { population: 20, generations: 30, seed: 0, target_return: Some(500.0), ..ControlParams::default() };
//! let result = train_control(&CartPole::new(), &params, &mut ene_evolve::Silent)?;
//! let held_out: Vec<u64> = (1000..1010).collect();
//! assert!(evaluate(&CartPole::new(), &result.best, &held_out) >= 475.0); // solved
//! # Ok::<(), ene_evolve::EvolveError>(())
//! ```
//!
//! What is not here yet: an MLP policy and running observation
//! normalisation. Measured so far: PLAN genomes solve CartPole-v1, Acrobot-v1
//! and MountainCarContinuous-v0 in seconds, but not Pendulum-v1. Its swing-up
//! needs a torque that depends on products of observations, which a sum of
//! per-feature activations cannot express.

mod env;
pub mod envs;
mod policy;
mod trainer;

pub use env::{Action, ActionSpace, Environment, Step};
pub use policy::PlanPolicy;
pub use trainer::{ControlParams, ControlResult, episode_return, evaluate, train_control};
