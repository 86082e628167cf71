//! # ene-control
//!
//! ENE for control tasks: policies from genomes and the trainer that
//! evolves them, over any [`ene_env::Environment`] (the classic tasks of
//! `ene-classic`, MuJoCo's of `ene-mujoco`, LunarLander of `ene-box2d`),
//! written natively so that a policy step costs nanoseconds instead of a
//! Python round trip.
//!
//! - Policies: a [`PolicyGenome`] computes raw outputs —
//!   [`PlanPolicy`] `W·A(obs)`, [`MlpPolicy`] the MLP's output layer — and
//!   an [`Actor`] maps them to actions: argmax for discrete actions, `tanh`
//!   scaled to the bounds for continuous ones (or the reference's max-abs
//!   normalisation, [`ActionMap`]), after an optional running
//!   [`ObsNormalizer`] and the chosen [`ObsFeatures`] (the observation, or
//!   it and its pairwise products).
//! - [`train_control`] (PLAN), [`train_control_mlp`] and the general
//!   [`train_population`] (and [`train_search`], for any
//!   [`ene_evolve::Search`] strategy): the ENE evolver (ask/tell) on mean episode
//!   returns, every genome of a generation on the same episode seeds,
//!   rollouts in parallel, the same history and observer as
//!   classification, and optional held-out seeds on which "solved" is
//!   judged, from [`ControlParams`] built and checked by
//!   [`ControlParams::builder`].
//! - [`PolicyFile`]: a trained controller with its normaliser, the task it
//!   was trained for and how, saved atomically in a checked, versioned
//!   file; loading a damaged or foreign file is an error, and a policy
//!   refuses a task it does not fit.
//!
//! ```
//! use ene_classic::CartPole;
//! use ene_control::{train_control, ControlParams};
//!
//! let params = ControlParams::builder()
//!     .population(20)
//!     .generations(30)
//!     .target_return(475.0)      // CartPole-v1's threshold…
//!     .held_out(1000..1010)      // …over 10 unseen episodes
//!     .build()?;
//! let result = train_control(&CartPole::new(), &params, &mut ene_train::Silent)?;
//! // The best controller is the one judged best on the held-out episodes,
//! // and the run is solved at the first generation that reached 475.
//! let best = result.best_held_out().expect("held-out seeds were given");
//! assert_eq!(result.best.evaluate(&CartPole::new(), params.held_out())?, best);
//! assert_eq!(result.solved_at, result.held_out_returns.iter().position(|&r| r >= 475.0));
//! # Ok::<(), ene_control::ControlError>(())
//! ```
//!
//! What a PLAN policy cannot do: Pendulum-v1's swing-up needs a torque
//! that pushes with the motion at the bottom and against it at the top, a
//! product of observations that a sum of per-feature activations cannot
//! express (docs/CONTROL.md has the measurements). An MLP policy solves
//! it; quadratic features bring PLAN closer (≈ −256 against the −200
//! threshold) but not there.

mod action_map;
mod controller;
mod error;
mod features;
mod mlp_policy;
mod normalize;
mod plan_policy;
mod policy;
mod policy_file;
mod run_log;
mod saved_actor;
mod trainer;

pub use action_map::ActionMap;
pub use controller::{Controller, Episode, episode_return};
pub use error::ControlError;
pub use features::ObsFeatures;
pub use mlp_policy::MlpPolicy;
pub use normalize::{ObsNormalizer, ObsStats};
pub use plan_policy::PlanPolicy;
pub use policy::{Actor, Policy, PolicyGenome};
pub use policy_file::{
    POLICY_FORMAT_VERSION, POLICY_MAGIC, PolicyFile, PolicyFileError, PolicyTraining, SavedPolicy,
    TaskMismatch, TaskSpec,
};
pub use run_log::{CurvePoint, RunLog, TrainLog};
pub use saved_actor::SavedActor;
/// The control guide's example, compiled as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/CONTROL.md")]
struct ControlGuideExample;

pub use trainer::{
    ControlParams, ControlParamsBuilder, ControlResult, ControlRun, RunState, episode_seeds,
    mlp_population, plan_population, rollout, train_control, train_control_mlp, train_population,
    train_search,
};
