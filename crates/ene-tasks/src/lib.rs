//! # ene-tasks
//!
//! Every control task of ENE by its gymnasium id, in one place for every
//! front end (the `ene` command, the Python package, the experiments):
//!
//! - [`TaskId`]: the tasks (`TaskId::ALL`), each with its gymnasium id
//!   ([`TaskId::name`], [`TaskId::from_env_name`]), the [`Engine`] it runs
//!   on and the training settings it starts from ([`TaskDefaults`]).
//! - [`TaskId::with_env`] hands a fresh environment of the task, as its own
//!   type, to any [`WithEnv`] work: generic code (a trainer, a rollout)
//!   runs on it monomorphised, with no dynamic dispatch in the step loop.
//! - The classic tasks are always here; the MuJoCo tasks with the
//!   `mujoco` feature (MuJoCo's library linked), LunarLander with `box2d`
//!   (Box2D built in). Without them the task is still named, and
//!   [`TaskError::EngineMissing`] says which engine it lacks.
//!
//! ```
//! use ene_env::Environment;
//! use ene_tasks::{Engine, TaskId, WithEnv};
//!
//! /// The work: an environment's observation size.
//! struct Dim;
//! impl WithEnv for Dim {
//!     type Output = usize;
//!     fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> usize {
//!         env.observation_dim()
//!     }
//! }
//!
//! let task = TaskId::from_env_name("CartPole-v1").unwrap();
//! assert_eq!(task.engine(), Engine::Classic);
//! assert_eq!(task.with_env(Dim)?, 4);
//! let lander = TaskId::from_env_name("lunarlandercontinuous-v3").unwrap();
//! assert_eq!(lander.with_env(Dim).is_ok(), Engine::Box2d.built_in());
//! # Ok::<(), ene_tasks::TaskError>(())
//! ```

mod engine;
mod error;
mod task;

pub use engine::Engine;
pub use error::TaskError;
pub use task::{TaskDefaults, TaskId, WithEnv};
