//! # plan-activations
//!
//! The activation pool of PLAN and *activation potentiation*.
//!
//! PLAN has no hidden layer. Instead, each input passes through a sum of
//! activation functions, `A(x) = Σₖ actₖ(x)`, every one applied to the
//! original input. The result keeps the input's dimension, so each weight of
//! the model still belongs to one input feature and the model stays as
//! readable as logistic regression. This crate holds:
//!
//! - [`Activation`]: the 25 activations of the pool, named by the reference
//!   implementation's strings (`"sin_plus"`, `"bent_identity"`, …);
//! - [`Potentiation`]: a non-empty list of activations (repeats allowed) that
//!   transforms a row-major batch into a caller-provided buffer, block by
//!   block, with no allocation;
//! - [`softmax_rows`] / [`softmax_class_major`] and [`argmax`], which turn
//!   scores into probabilities and predictions, and [`fastmath`], the
//!   vectorisable `exp` and `ln` that the training loss of `ene-fitness`
//!   shares with them.
//!
//! `sglu` (`softmax(x)·x`) takes its softmax over the features of *one*
//! sample. The reference takes it over the whole batch, so there one
//! sample's prediction depends on the others; we do not copy that.
//!
//! ```
//! use plan_activations::{Activation, Potentiation};
//!
//! let pot: Potentiation = "tanh+sigmoid+relu".parse()?;
//! // Two samples of three features, row-major.
//! let x = [0.0, 1.0, -1.0, 2.0, -2.0, 0.5];
//! let mut a = [0.0; 6];
//! pot.transform(&x, 3, &mut a)?;
//! // tanh(0) + sigmoid(0) + relu(0) = 0.5
//! assert!((a[0] - 0.5).abs() < 1e-6);
//! assert_eq!(pot.to_string(), "tanh+sigmoid+relu");
//!
//! // Unknown names are errors that list the valid ones.
//! let err = "tahn".parse::<Activation>().unwrap_err();
//! assert!(err.to_string().contains("bent_identity"));
//! # Ok::<(), plan_activations::ActivationError>(())
//! ```

mod activation;
mod batch;
mod error;
pub mod fastmath;
mod potentiation;

pub use activation::Activation;
pub use batch::{all_finite, argmax, softmax_class_major, softmax_rows};
pub use error::ActivationError;
pub use potentiation::Potentiation;
