//! # ene-baselines
//!
//! The strategies a user would pick instead of ENE, behind the same
//! ask/tell interface, [`ene_evolve::Search`], so switching is one line:
//!
//! - [`CmaEs`]: CMA-ES as Hansen's tutorial states it (weighted
//!   recombination, cumulative step-size adaptation, rank-one and rank-μ
//!   covariance updates), tested on the sphere, Rosenbrock and Rastrigin
//!   functions against the known behaviour;
//! - [`Ars`]: Augmented Random Search (Mania et al. 2018), V1 and V1-t
//!   (the best b of N directions); V2's state normalisation is the
//!   policy's (ene-control's observation normaliser).
//!
//! Why not the registry's `cmaes` crate (0.2.2): it calls the objective
//! itself (`CMAES::run` / `next` with a closure), where the trainers here
//! own the evaluation (parallel rollouts, a running observation normaliser,
//! held-out judging) and need ask/tell; and it brings nalgebra and, by
//! default, plotters and FreeType. Hansen's tutorial is short enough to
//! follow exactly, with faer (the workspace's dense algebra) for the
//! eigendecomposition.
//!
//! Both search the flattened weights of a genome
//! ([`ene_evolve::Chromosomes::flat_weights`]) and leave its activation
//! genes as the starting genome has them: for PLAN, a fixed potentiation.
//! Randomness is a ChaCha stream per (seed, generation, sample): the same
//! seed gives the same run on any number of threads.
//!
//! ```
//! use ene_baselines::{Ars, ArsParams, CmaEs, CmaEsParams};
//! use ene_evolve::{ActivationGenes, AskTell, Chromosomes, EvolverParams, Search};
//! use plan_core::Matrix;
//!
//! let start = Chromosomes::new(vec![Matrix::zeros(1, 4)?], ActivationGenes::PerLayer(vec![]))?;
//! // Maximise −‖x − 0.3‖², with whichever strategy.
//! let fitness = |g: &Chromosomes| -> f64 {
//!     -g.flat_weights().iter().map(|&w| f64::from((w - 0.3).powi(2))).sum::<f64>()
//! };
//! let strategies: Vec<Box<dyn Search<Chromosomes>>> = vec![
//!     Box::new(CmaEs::new(start.clone(), CmaEsParams::builder().population(8).build()?)?),
//!     Box::new(Ars::new(start.clone(), ArsParams::builder().directions(4).step_size(0.05).build()?)?),
//!     Box::new(AskTell::new(vec![start; 8], EvolverParams::default(), 0)?),
//! ];
//! for mut s in strategies {
//!     while s.evaluations() < 800 {
//!         let f: Vec<f64> = s.ask().iter().map(fitness).collect();
//!         s.tell(&f)?;
//!     }
//!     let answer = s.recommend().ok_or("told at least once")?;
//!     assert!(fitness(&answer) > -0.05, "{}: {}", s.name(), fitness(&answer));
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod ars;
mod cmaes;
mod error;
mod fitness;
mod stream;

pub use ars::{Ars, ArsParams, ArsParamsBuilder};
pub use cmaes::{CmaEs, CmaEsParams, CmaEsParamsBuilder};
pub use error::BaselineError;

/// The strategy guide's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/ENE.md")]
struct StrategyGuideExample;
