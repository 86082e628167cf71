//! # ene-mujoco
//!
//! gymnasium's MuJoCo tasks, natively: [`HalfCheetah`] (HalfCheetah-v5, and
//! the paper's variant), [`Pusher`] (Pusher-v5) and [`Humanoid`]
//! (Humanoid-v5) as [`ene_env::Environment`]s, so the ENE control
//! trainer evolves PLAN and MLP policies for them with no Python in the
//! loop.
//!
//! - The physics is MuJoCo 3.17.0 through the `mujoco-rs` crate; the rest
//!   (observations, reward terms, reset noise, termination, truncation at
//!   1000 / 100 / 1000 steps) is gymnasium 1.4.0's, replayed against
//!   gymnasium step by step in the tests: observations bit-identical,
//!   rewards to 1e−12. Start states come from our generator, not numpy's,
//!   so they match gymnasium's in distribution, not in numbers.
//! - MuJoCo's shared library and gymnasium's model files are not shipped:
//!   `cargo xtask setup-mujoco` takes them from the `mujoco==3.17.0` and
//!   `gymnasium==1.4.0` wheels of the Python package registry (hashes
//!   checked) into `target/mujoco/` ([`setup_dir`]).
//! - Everything that touches MuJoCo sits behind this crate's `mujoco`
//!   feature, so the workspace builds without the library;
//!   `cargo xtask test-mujoco` runs the setup and these tests with it.
//! - A task value holds the model behind an `Arc` and its own `MjData`:
//!   the trainer's per-genome copies share the model and run in parallel.
//!
//! ```
//! # #[cfg(feature = "mujoco")]
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use ene_env::{Action, Environment};
//! use ene_mujoco::HalfCheetah;
//!
//! let mut env = HalfCheetah::new()?; // needs `cargo xtask setup-mujoco`
//! let mut obs = vec![0.0f32; env.observation_dim()];
//! env.reset(7, &mut obs)?;
//! let mut total = 0.0;
//! for _ in 0..env.max_steps() {
//!     let step = env.step(Action::Continuous(&[0.5, -0.5, 0.0, 0.5, -0.5, 0.0]), &mut obs)?;
//!     total += step.reward;
//!     if step.truncated {
//!         break;
//!     }
//! }
//! assert!(total.is_finite());
//! # Ok(())
//! # }
//! # #[cfg(not(feature = "mujoco"))]
//! # fn main() {}
//! ```

mod assets;
mod error;
pub mod numpy;

#[cfg(feature = "mujoco")]
mod drawing;
#[cfg(feature = "mujoco")]
mod half_cheetah;
#[cfg(feature = "mujoco")]
mod humanoid;
#[cfg(feature = "mujoco")]
mod pusher;
#[cfg(feature = "mujoco")]
mod sim;
#[cfg(feature = "mujoco")]
mod task;

pub use assets::{DIR_VARIABLE, library_present, model_file, setup_dir};
pub use error::MujocoError;
#[cfg(feature = "mujoco")]
pub use half_cheetah::{CheetahVariant, HalfCheetah};
#[cfg(feature = "mujoco")]
pub use humanoid::Humanoid;
#[cfg(feature = "mujoco")]
pub use pusher::Pusher;
