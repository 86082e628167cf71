//! compare-strategies as a library: how good ENE's search is per
//! evaluation, against the paper's ENE, the reference's operator
//! semantics, ablations of our deviations, CMA-ES and ARS, all at equal
//! budgets (docs/ENE.md reads the result).
//!
//! - [`Strategy`]: every strategy as a boxed `ene_evolve::Search`, so one
//!   loop drives them all; ENE's default is [`Strategy::Ene`], the one
//!   the others are rank-tested against.
//! - [`Task`] and [`TASKS`]: classic control (in-process, an equal budget
//!   of environment steps), classification (an equal budget of genome
//!   evaluations, scored on the test split) and the native tasks, which
//!   run through `ene train` behind a [`NativeTrainer`].
//! - [`run`]: one strategy on one in-process task from one seed;
//!   [`compare`]: every task and strategy asked for, into a [`Report`]
//!   with the curve figures, written as `report.md` and `report.json`.
//! - [`Seeds`]: the seeds every strategy of a task runs on, from a first
//!   seed (a first seed no earlier comparison reached gives a fresh
//!   sample).
//! - [`Cells`]: each finished task and strategy kept on disk, stamped with
//!   a fingerprint of the code that ran it, so a comparison of hours that
//!   is stopped and started again goes on where it was, with the same
//!   results.
//!
//! ```
//! use ene_compare::{CompareOptions, NoNatives, compare};
//!
//! let options = CompareOptions {
//!     quick: true,
//!     only: Some("iris".into()),
//!     strategies: vec!["cmaes".into()],
//!     ..CompareOptions::default()
//! };
//! let out = std::env::temp_dir().join(format!("ene-compare-{}", std::process::id()));
//! let report = compare(&options, &mut NoNatives, &out, &mut |_| {})?;
//! let iris = &report.tasks[0];
//! // ENE's default always runs, first, as the one the others are tested against.
//! let ids: Vec<&str> = iris.strategies.iter().map(|s| s.id.as_str()).collect();
//! assert_eq!(ids, ["ene", "cmaes"]);
//! assert!(iris.strategies.iter().all(|s| s.runs.len() == 3));
//! assert!(iris.strategies[1].p_vs_ene.is_some());
//! report.write(&out)?;
//! assert!(out.join("report.md").is_file() && out.join("compare-iris.png").is_file());
//! # std::fs::remove_dir_all(&out)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod cell;
mod error;
mod native;
mod report;
mod run;
mod seeds;
mod strategy;
mod task;

pub use cell::Cells;
pub use error::CompareError;
pub use native::{NativeTrainer, NoNatives, runs_of, train_args};
pub use report::{CompareOptions, Report, StrategyResult, TaskResult, compare};
pub use run::{HELD_OUT, Point, Run, run};
pub use seeds::Seeds;
pub use strategy::{Deviation, Strategy};
pub use task::{Data, Kind, Policy, TASKS, Task};
