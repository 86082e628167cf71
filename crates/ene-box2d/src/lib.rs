//! # ene-box2d
//!
//! gymnasium's LunarLanderContinuous natively: [`LunarLander`]
//! (gymnasium 1.4.0's `LunarLander-v3` with `continuous=True`) as an
//! [`ene_env::Environment`], so the ENE control trainer evolves PLAN
//! and MLP policies for it with no Python in the loop.
//!
//! - The physics is Box2D 2.3, built from the `wrapped2d` crate's bundled
//!   sources; the game (terrain, engines, reward, contacts, termination)
//!   is gymnasium's, replayed against it step by step in the tests.
//! - A seed gives gymnasium's own episode: the random draws come from
//!   numpy's `PCG64(SeedSequence(seed))` ([`NumpyRandom`], bit for bit),
//!   so the terrain and the start are identical, and a policy scores the
//!   same episodes here as in gymnasium.
//! - Everything that touches Box2D sits behind this crate's `box2d`
//!   feature (building Box2D needs cmake), so the workspace builds without
//!   it; `cargo xtask test-box2d` provides cmake and runs these tests with
//!   the feature on.
//!
//! ```
//! # #[cfg(feature = "box2d")]
//! # fn main() -> Result<(), ene_env::EnvError> {
//! use ene_box2d::LunarLander;
//! use ene_env::{Action, Environment};
//!
//! let mut env = LunarLander::new();
//! let mut obs = [0.0f32; 8];
//! env.reset(7, &mut obs)?;
//! let mut total = 0.0;
//! for _ in 0..env.max_steps() {
//!     // Main engine at 75 %, no side engine: it flies off or crashes.
//!     let step = env.step(Action::Continuous(&[0.5, 0.0]), &mut obs)?;
//!     total += step.reward;
//!     if step.terminated || step.truncated {
//!         break;
//!     }
//! }
//! assert!(total.is_finite());
//! # Ok(())
//! # }
//! # #[cfg(not(feature = "box2d"))]
//! # fn main() {}
//! ```

mod numpy_random;
pub mod terrain;

#[cfg(feature = "box2d")]
mod drawing;
#[cfg(feature = "box2d")]
mod lunar_lander;
#[cfg(feature = "box2d")]
mod world;

#[cfg(feature = "box2d")]
pub use lunar_lander::LunarLander;
pub use numpy_random::NumpyRandom;
