//! # ene-classic
//!
//! gymnasium's classic control tasks written natively, as
//! [`ene_env::Environment`]s: [`CartPole`] (CartPole-v1), [`Acrobot`]
//! (Acrobot-v1), [`MountainCarContinuous`] (MountainCarContinuous-v0) and
//! [`Pendulum`] (Pendulum-v1), with gymnasium's dynamics, rewards, limits
//! and episode lengths, replayed against gymnasium's own trajectories in
//! the tests. A step costs nanoseconds, not a Python round trip.
//!
//! Start states are drawn by `seed` from the same distribution as
//! gymnasium's, though not the same numbers (numpy's generator is not
//! ours); [`ene_env::Environment::reset_to`] starts from a given state.
//!
//! ```
//! use ene_classic::CartPole;
//! use ene_env::{Action, Environment};
//!
//! let mut env = CartPole::new();
//! let mut obs = [0.0f32; 4];
//! env.reset(7, &mut obs)?;
//! let mut steps = 0;
//! // Push towards the side the pole leans to.
//! while !env.step(Action::Discrete(usize::from(obs[2] > 0.0)), &mut obs)?.terminated {
//!     steps += 1;
//!     if steps == env.max_steps() {
//!         break;
//!     }
//! }
//! assert!(steps > 20);
//! // CartPole has two actions: a third is an error, not a push to the left.
//! assert!(env.step(Action::Discrete(7), &mut obs).is_err());
//! # Ok::<(), ene_env::EnvError>(())
//! ```

mod acrobot;
mod cartpole;
mod mountain_car;
mod pendulum;
mod scenes;

pub use acrobot::Acrobot;
pub use cartpole::CartPole;
pub use mountain_car::MountainCarContinuous;
pub use pendulum::Pendulum;

/// A uniform draw in `[low, high)` from `rng`.
fn uniform(rng: &mut impl rand::Rng, low: f64, high: f64) -> f64 {
    low + (high - low) * rng.random::<f64>()
}
