//! # plan-text
//!
//! Text for PLAN: documents become sparse TF-IDF rows, equal to
//! scikit-learn's `TfidfVectorizer` (same words, vocabulary and values),
//! optionally reduced to the `k` features of the largest chi-squared
//! statistic (the paper's "selected feature count"), and PLAN fits and
//! predicts on them in O(non-zeros) ([`plan_core::PlanParams::fit_sparse`]).
//!
//! ```
//! use plan_core::{Classes, Label, PlanModel};
//! use plan_text::{Chi2Selection, TfidfParams};
//!
//! let docs = [
//!     "the striker scored a late goal",
//!     "a goal in the final minute",
//!     "the senate passed the budget vote",
//!     "voters backed the budget",
//! ];
//! let targets = [0, 0, 1, 1];
//! let (vectorizer, x) = TfidfParams::default().fit_transform(&docs)?;
//! let selection = Chi2Selection::fit(&x, &targets, 2, 6)?;
//! let x = selection.transform(&x)?;
//!
//! let classes = Classes::new(vec![Label::from("sport"), Label::from("politics")])?;
//! let model = PlanModel::params().fit_sparse(&x, &targets, classes)?;
//! let new = selection.transform(&vectorizer.transform(&["what a goal", "a budget vote"])?)?;
//! assert_eq!(model.predict_indices_sparse(&new)?, [0, 1]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod classifier;
mod corpus;
mod error;
mod select;
mod tokenize;
mod vectorizer;

pub use classifier::TextClassifier;
pub use corpus::Corpus;
pub use error::TextError;
pub use select::{Chi2Selection, chi2};
pub use tokenize::tokenize;
pub use vectorizer::{DocFrequency, TfidfParams, TfidfVectorizer};
