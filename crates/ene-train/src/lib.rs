//! # ene-train
//!
//! Training with ENE: PLAN models in every mode of the paper, and MLPs,
//! on a checked [`plan_core::Dataset`].
//!
//! - [`PlanGenome`] (one classes × features matrix and a potentiation)
//!   and [`MlpGenome`] (a matrix per layer, an activation per hidden layer)
//!   are `ene-evolve` genomes that know the model they stand for.
//! - [`train_plan`] trains a PLAN model in a [`Mode`] (cumulative,
//!   activations, weights, weights-fit-start) and [`train_mlp`] an MLP,
//!   from [`TrainParams`] built by [`TrainParams::plan`] or
//!   [`TrainParams::mlp`] (shared options, plus [`PlanOptions`] or
//!   [`MlpOptions`]), telling an [`Observer`] about each generation and
//!   returning the model with its history ([`Trained`]).
//! - Underneath, one generation loop serves both (`run.rs`), with a memo
//!   of the scores of genomes the evolver passed on unchanged (`memo.rs`).
//!   PLAN scoring is tuned for speed: every pool activation's transform of
//!   the data computed once per run (`transforms.rs`), the cumulative fit's
//!   class sums likewise (`class_sums.rs`), and each genome's logits from a
//!   small kernel on the transforms kept in a panel layout (`panels.rs`),
//!   block of samples by block (`plan_scoring.rs`). The loss is
//!   `ene-fitness`'s cross-entropy straight from logits. docs/TRAINING.md
//!   explains the modes, the overfitting guards and what was measured.
//!
//! ```
//! use ene_train::{train_plan, Mode, Silent, TrainParams};
//! use plan_core::{train_test_split, Classifier};
//!
//! let data = plan_fixtures::Fixture::Wine.load()?;
//! let (train, test) = train_test_split(&data, 0.3, 1, true)?;
//! let params = TrainParams::plan().mode(Mode::WeightsFitStart).generations(20).seed(1).build()?;
//! let mut best = Vec::new();
//! let trained = train_plan(&train, &params, &mut |r: &ene_fitness::GenerationRecord| {
//!     best.push(r.best_fitness)
//! })?;
//! // Generation 0 is the cumulative fit of every pool activation; the best
//! // genome is kept, so the best fitness never falls.
//! assert!(best.windows(2).all(|w| w[1] >= w[0]));
//! let hits = trained.model.predict_indices(test.x())?.iter().zip(test.targets()).filter(|(p, t)| p == t).count();
//! assert!(hits as f64 / test.n_samples() as f64 > 0.85, "{hits} of {}", test.n_samples());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod class_sums;
mod error;
mod genome_score;
mod history;
mod memo;
mod mlp;
mod mlp_genome;
mod panels;
mod params;
mod plan;
mod plan_genome;
mod plan_scoring;
mod prepared;
mod run;
mod sparse;
mod transforms;

pub use ene_fitness::GenerationRecord;
pub use error::TrainError;
pub use genome_score::{GenomeScore, score_plan_genome};
pub use history::{Observer, Silent, StopReason, Trained};
pub use mlp::train_mlp;
pub use mlp_genome::MlpGenome;
pub use params::{
    FIT_START_POPULATION, MlpOptions, Mode, PlanOptions, TrainParams, TrainParamsBuilder,
};
pub use plan::train_plan;
pub use plan_genome::PlanGenome;
pub use sparse::train_plan_sparse;

/// The training guide's example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../../../docs/TRAINING.md")]
struct TrainingGuideExample;
