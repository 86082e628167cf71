//! What one generation of a training run scored: the record every trainer
//! writes, the history plots draw and model files keep.

use serde::{Deserialize, Serialize};

/// One generation of a training run. Accuracy and loss are those of the
/// generation's best genome on the scoring data (the batch, or the
/// validation part when one is held out); a control run, which has
/// neither, records 0 for both.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GenerationRecord {
    /// 0-based generation.
    pub generation: usize,
    /// Best fitness of the generation.
    pub best_fitness: f64,
    /// Mean fitness of the generation.
    pub mean_fitness: f64,
    /// Accuracy of the generation's best genome.
    pub accuracy: f64,
    /// Categorical cross-entropy of the generation's best genome.
    pub loss: f64,
    /// Activations in the best genome's potentiation (hidden layers for an
    /// MLP).
    pub potentiation_len: usize,
    /// Seconds since training started.
    pub elapsed_seconds: f64,
}
