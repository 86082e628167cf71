//! The paper's experiments as a library: what `cargo xtask
//! reproduce-paper` runs and reports, section by section.
//!
//! - [`classification`]: every training method (PLAN in each of the
//!   paper's modes, ENE + MLP, logistic regression and a random forest as
//!   scikit-learn's defaults) on the paper's heart-disease splits, the
//!   shipped fixtures and the 2-D sets, with the figures.
//! - [`control`]: ENE with PLAN and MLP policies on the classic control
//!   tasks, in-process.
//! - [`native`]: the MuJoCo ([`mujoco::EXPERIMENTS`]) and Box2D
//!   ([`box2d::EXPERIMENTS`]) rows, run through the `ene` binary built
//!   with their engine (which only the caller can build), each with its
//!   filmstrip.
//! - [`text`]: PLAN on TF-IDF features beside scikit-learn's models (20
//!   Newsgroups, Reuters R8, the IMDB sentences' cross-validation), and
//!   plan-text's agreement with scikit-learn's vectoriser.
//! - [`against_reference`]: bench-peers' control cases against the
//!   reference's ENE, and their quality at equal generations.
//! - [`report`]: the report's rows, its tables, its files and the checks
//!   CI makes of them.
//!
//! ```
//! use plan_reproduce::control::{self, PolicyKind, TASKS};
//!
//! // CartPole with a PLAN policy, as the report's control row runs it.
//! let task = &TASKS[0];
//! let run = control::run(task, PolicyKind::Plan, 0)?;
//! assert_eq!(run.generations, run.curve.len());
//! // Solved at the first generation whose held-out return reaches the
//! // threshold, if any (the run stops there).
//! let first = run.curve.iter().position(|p| p.held_out >= task.threshold);
//! assert_eq!(run.solved_generation, first);
//! # Ok::<(), plan_reproduce::ReproduceError>(())
//! ```

pub mod against_reference;
mod baselines;
pub mod box2d;
pub mod classification;
pub mod control;
mod error;
mod figures;
pub mod mujoco;
pub mod native;
pub mod report;
pub mod text;
mod toy_data;

pub use baselines::{logistic_regression, random_forest};
pub use error::ReproduceError;
