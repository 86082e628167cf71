//! # ene-env
//!
//! The contract between a control task and whatever acts in it, and
//! nothing else: no policy, no evolver, no linear algebra. Classic control
//! (`ene-classic`), MuJoCo (`ene-mujoco`) and Box2D (`ene-box2d`) tasks
//! implement [`Environment`]; trainers and tools above them (`ene-control`)
//! drive it.
//!
//! - [`Environment`]: reset with a seed (or to a given state), step with an
//!   [`Action`]; observations are written into a caller buffer, so a step
//!   allocates nothing.
//! - The contract is checked, not assumed: an observation buffer of the
//!   wrong length, an action of the wrong kind, a discrete action out of
//!   range, a continuous action of the wrong length or a start state of the
//!   wrong length is an [`EnvError`], never a panic, a truncation or a
//!   silent zero. Implementations check with [`check_observation`],
//!   [`check_state`], [`Action::discrete`] and [`Action::continuous`].
//!
//! ```
//! use ene_env::{check_observation, Action, ActionSpace, EnvError, Environment, Step};
//!
//! /// A coin to be pushed to x = 3, one unit a step.
//! #[derive(Clone, Default)]
//! struct Walk { x: f64 }
//!
//! impl Environment for Walk {
//!     fn name(&self) -> &'static str { "Walk-v0" }
//!     fn observation_dim(&self) -> usize { 1 }
//!     fn action_space(&self) -> ActionSpace { ActionSpace::Discrete(2) }
//!     fn max_steps(&self) -> usize { 10 }
//!     fn reset(&mut self, _seed: u64, obs: &mut [f32]) -> Result<(), EnvError> {
//!         self.reset_to(&[0.0], obs)
//!     }
//!     fn reset_to(&mut self, state: &[f64], obs: &mut [f32]) -> Result<(), EnvError> {
//!         ene_env::check_state(self.name(), state, 1)?;
//!         check_observation(self.name(), obs, 1)?;
//!         self.x = state[0];
//!         obs[0] = self.x as f32;
//!         Ok(())
//!     }
//!     fn state(&self) -> Vec<f64> { vec![self.x] }
//!     fn step(&mut self, action: Action<'_>, obs: &mut [f32]) -> Result<Step, EnvError> {
//!         check_observation(self.name(), obs, 1)?;
//!         self.x += if action.discrete(self.name(), 2)? == 1 { 1.0 } else { -1.0 };
//!         obs[0] = self.x as f32;
//!         Ok(Step { reward: 1.0, terminated: self.x >= 3.0, truncated: false })
//!     }
//! }
//!
//! let mut env = Walk::default();
//! let mut obs = [0.0f32];
//! env.reset(0, &mut obs)?;
//! assert!(!env.step(Action::Discrete(1), &mut obs)?.terminated);
//! // The contract, checked: a third action, a torque, a short buffer.
//! assert!(env.step(Action::Discrete(2), &mut obs).is_err());
//! assert!(env.step(Action::Continuous(&[0.5]), &mut obs).is_err());
//! assert!(env.step(Action::Discrete(1), &mut []).is_err());
//! # Ok::<(), EnvError>(())
//! ```

mod action;
mod check;
mod environment;
mod error;
mod scene;

pub use action::{Action, ActionSpace};
pub use check::{check_observation, check_state};
pub use environment::{Environment, Step};
pub use error::EnvError;
pub use scene::{Rgb, Scene, Shape};
