//! WALS, the weighted accuracy-loss score that ENE maximises.

use serde::Serialize;

use crate::error::FitnessError;

/// The weights of accuracy and loss in [`wals`]. Defaults: 0.9 and 0.1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WalsWeights {
    acc_impact: f64,
    loss_impact: f64,
}

impl Default for WalsWeights {
    fn default() -> Self {
        Self {
            acc_impact: 0.9,
            loss_impact: 0.1,
        }
    }
}

impl WalsWeights {
    /// Weights for accuracy and loss; each finite and non-negative.
    pub fn new(acc_impact: f64, loss_impact: f64) -> Result<Self, FitnessError> {
        for (what, value) in [("acc_impact", acc_impact), ("loss_impact", loss_impact)] {
            if !value.is_finite() || value < 0.0 {
                return Err(FitnessError::BadImpact { what, value });
            }
        }
        Ok(Self {
            acc_impact,
            loss_impact,
        })
    }

    /// Weight of accuracy.
    pub fn acc_impact(&self) -> f64 {
        self.acc_impact
    }

    /// Weight of loss.
    pub fn loss_impact(&self) -> f64 {
        self.loss_impact
    }
}

/// `acc·acc_impact + (loss_impact'/loss')·loss_impact'`, with
/// `loss' = loss + ε` and `loss_impact' = loss_impact + ε`, ε the `f64`
/// machine epsilon: higher is better, a low loss is rewarded hyperbolically.
///
/// ```
/// use ene_fitness::{wals, WalsWeights};
/// let w = WalsWeights::default();
/// let score = wals(0.9, 0.3, w);
/// assert!((score - (0.81 + 0.1 * 0.1 / 0.3)).abs() < 1e-12);
/// ```
pub fn wals(accuracy: f64, loss: f64, weights: WalsWeights) -> f64 {
    let loss = loss + f64::EPSILON;
    let loss_impact = weights.loss_impact + f64::EPSILON;
    accuracy * weights.acc_impact + (loss_impact / loss) * loss_impact
}
