//! Policies from genomes (SPEC §6).

use ene_evolve::PlanGenome;
use plan_activations::Potentiation;
use plan_core::Matrix;

use crate::env::{Action, ActionSpace};

/// A PLAN policy: `W · A(obs)`, then argmax for discrete actions, or
/// `tanh` scaled to the action bounds for continuous ones. Its buffers are
/// allocated once, so acting allocates nothing.
#[derive(Debug, Clone)]
pub struct PlanPolicy {
    weights: Matrix,
    potentiation: Potentiation,
    space: ActionSpace,
    potentiated: Vec<f32>,
    out: Vec<f32>,
}

impl PlanPolicy {
    /// The policy of `genome` (outputs × observation features) for `space`.
    pub fn new(genome: &PlanGenome, space: ActionSpace) -> Self {
        let weights = genome.weights().clone();
        let (outputs, features) = (weights.rows(), weights.cols());
        Self {
            weights,
            potentiation: genome.potentiation(),
            space,
            potentiated: vec![0.0; features],
            out: vec![0.0; outputs],
        }
    }

    /// The action for observation `obs`.
    pub fn act(&mut self, obs: &[f32]) -> Action<'_> {
        if self
            .potentiation
            .transform(obs, obs.len().max(1), &mut self.potentiated)
            .is_err()
        {
            self.potentiated.iter_mut().for_each(|v| *v = 0.0);
        }
        for (o, row) in self.out.iter_mut().zip(self.weights.iter_rows()) {
            *o = row.iter().zip(&self.potentiated).map(|(w, a)| w * a).sum();
        }
        match &self.space {
            ActionSpace::Discrete(_) => {
                let best = (1..self.out.len())
                    .fold(0, |b, i| if self.out[i] > self.out[b] { i } else { b });
                Action::Discrete(best)
            }
            ActionSpace::Continuous { low, high } => {
                for ((o, lo), hi) in self.out.iter_mut().zip(low).zip(high) {
                    *o = lo + (o.tanh() + 1.0) * 0.5 * (hi - lo);
                }
                Action::Continuous(&self.out)
            }
        }
    }
}
