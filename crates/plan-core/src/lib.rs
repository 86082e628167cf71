//! # plan-core
//!
//! PLAN, the Potentiation Learning Artificial Neural Network: a classifier
//! with no hidden layer and no gradient.
//!
//! Every sample is scaled, passed through a *potentiation* (a sum of
//! activations that keeps its dimension, see [`plan_activations`]), and added
//! to the weight row of its class:
//!
//! - fit: `W_raw = Yᵀ · A(X)`, `W = W_raw / max|W_raw|`; no iteration and no
//!   random start, so the same data always gives the same model;
//! - predict: `softmax(A(x) · Wᵀ)`, no bias term;
//! - reverse predict: `p · W` mapped back to the data's units shows what a
//!   class "looks like";
//! - update: the raw sums are kept, so learning from new data is exact.
//!
//! The crate also holds the data preparation the paper's experiments use:
//! a checked [`Dataset`] with the user's own class [`Label`]s, a seeded
//! (optionally stratified) [`train_test_split`], the class [`balance`]r and
//! the [`StandardScaler`]. It also holds the [`MlpModel`] (dense layers, an
//! activation per hidden layer, softmax output) that ENE can evolve instead
//! of PLAN; both implement [`Classifier`]. The products run in cache-sized
//! blocks of samples, in parallel, with a result independent of the number
//! of threads: the dense ones on faer, the cumulative rule's one-hot
//! product as row additions ([`gemm`]). faer is not part of this crate's
//! API.
//!
//! ```
//! use plan_activations::Potentiation;
//! use plan_core::{balance, train_test_split, Classifier, Dataset, Matrix, PlanModel};
//!
//! // Two noisy clusters.
//! let rows: Vec<[f32; 2]> = (0..40)
//!     .map(|i| {
//!         let c = (i % 2) as f32;
//!         [c * 3.0 + (i as f32 * 0.37).sin(), -c * 2.0 + (i as f32 * 0.71).cos()]
//!     })
//!     .collect();
//! let labels: Vec<i64> = (0..40).map(|i| i % 2).collect();
//! let data = Dataset::new(Matrix::from_rows(&rows)?, labels)?;
//! let (train, test) = train_test_split(&balance(&data, 7)?, 0.25, 42, true)?;
//!
//! let model = PlanModel::params()
//!     .potentiation("linear+tanh".parse()?)
//!     .fit(&train)?;
//! let predicted = model.predict_indices(test.x())?;
//! let hits = predicted.iter().zip(test.targets()).filter(|(p, t)| p == t).count();
//! assert_eq!(hits, test.n_samples());
//! // What class 1 looks like, in the data's units.
//! let prototype = model.reverse_class(&1.into())?;
//! assert!(prototype[0] > 0.0 && prototype[1] < 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod classifier;
mod dataset;
mod error;
pub mod gemm;
mod input;
mod labels;
mod matrix;
mod mlp;
mod plan;
mod products;
mod scaler;
mod setters;
mod sparse;
mod sparse_products;
mod split;

pub use classifier::Classifier;
pub use dataset::Dataset;
pub use error::CoreError;
pub use input::InputTransform;
pub use labels::{Classes, Label};
pub use matrix::{Matrix, MatrixRef};
pub use mlp::MlpModel;
pub use plan::{PlanModel, PlanParams, PlanParamsBuilder};
pub use plan_activations;
pub use scaler::StandardScaler;
pub use sparse::SparseMatrix;
pub use split::{balance, split_indices, split_targets, stratified_folds, train_test_split};
