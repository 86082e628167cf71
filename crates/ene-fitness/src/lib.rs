//! # ene-fitness
//!
//! How ENE scores a genome: accuracy, cross-entropy losses, and WALS, the
//! weighted accuracy-loss score it maximises (`acc·0.9 + 0.1²/loss` with the
//! default weights), plus the confusion matrix and per-class
//! precision/recall/F1 used to report a trained model.
//!
//! Scores are row-major `samples × classes` slices of `f32` (a model's
//! probabilities), checked once into a [`Scored`] view together with each
//! sample's target class index; every metric then trusts the shapes.
//! Training scores genomes with the same loss straight from class-major
//! logits ([`crossentropy_from_logits`], vectorised, no probabilities
//! formed), and writes one [`GenerationRecord`] per generation.
//!
//! ```
//! use ene_fitness::{accuracy, categorical_crossentropy, wals, ConfusionMatrix, Scored, WalsWeights};
//!
//! let targets = [0, 1, 1];
//! let proba = [0.8, 0.2, /**/ 0.3, 0.7, /**/ 0.6, 0.4];
//! let scored = Scored::new(&targets, &proba, 2)?;
//! let acc = accuracy(&scored);
//! assert!((acc - 2.0 / 3.0).abs() < 1e-12);
//! let loss = categorical_crossentropy(&scored);
//! let fitness = wals(acc, loss, WalsWeights::default());
//! assert!(fitness > 0.0);
//! let cm = ConfusionMatrix::from_scores(&scored);
//! assert_eq!(cm.count(1, 0), Some(1)); // one sample of class 1 taken for class 0
//! assert_eq!(cm.count(2, 0), None);    // there is no class 2
//! # Ok::<(), ene_fitness::FitnessError>(())
//! ```

mod confusion;
mod error;
mod logits;
mod metrics;
mod record;
mod scores;
mod wals;

pub use confusion::{ClassReport, ConfusionMatrix};
pub use error::FitnessError;
pub use logits::crossentropy_from_logits;
pub use metrics::{
    PROBA_CLIP, accuracy, accuracy_and_crossentropy, binary_crossentropy, categorical_crossentropy,
};
pub use record::GenerationRecord;
pub use scores::Scored;
pub use wals::{WalsWeights, wals};
