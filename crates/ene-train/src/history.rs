//! Who is told about each generation, why a run stopped, and what it
//! returns.

use ene_fitness::GenerationRecord;
use serde::{Deserialize, Serialize};

/// Called once per generation with its record: draw a progress bar, log,
/// or collect. The library itself prints nothing.
///
/// `Send`, because the generations are driven from a thread of rayon's
/// pool (see `run.rs`): the observer is called there, one
/// generation after another, never from two threads at once.
pub trait Observer: Send {
    /// A generation has been scored.
    fn on_generation(&mut self, record: &GenerationRecord);
}

impl<F: FnMut(&GenerationRecord) + Send> Observer for F {
    fn on_generation(&mut self, record: &GenerationRecord) {
        self(record)
    }
}

/// An observer that does nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct Silent;

impl Observer for Silent {
    fn on_generation(&mut self, _: &GenerationRecord) {}
}

/// Why a run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StopReason {
    /// The generation limit.
    Generations,
    /// The target accuracy was reached.
    TargetAccuracy,
    /// The target loss was reached.
    TargetLoss,
    /// Early stop: the best accuracy did not improve.
    NoImprovement,
    /// The plain cumulative fit has no generations to run.
    CumulativeFit,
}

/// A trained model, its per-generation history, and why the run stopped.
#[derive(Debug, Clone)]
pub struct Trained<M> {
    /// The model of the best genome found.
    pub model: M,
    /// One record per generation run.
    pub history: Vec<GenerationRecord>,
    /// Why the run stopped.
    pub stop: StopReason,
}
