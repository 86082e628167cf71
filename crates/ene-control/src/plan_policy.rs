//! The PLAN policy: `W · A(obs)`.

use ene_train::PlanGenome;
use plan_activations::Potentiation;
use plan_core::Matrix;

use crate::policy::{Policy, PolicyGenome};

/// A PLAN genome as a policy: one weight row per output, one column per
/// observation value, the potentiation applied to the observation.
#[derive(Debug, Clone)]
pub struct PlanPolicy {
    weights: Matrix,
    potentiation: Potentiation,
    potentiated: Vec<f32>,
    out: Vec<f32>,
}

impl PlanPolicy {
    /// The policy of `genome`.
    pub fn new(genome: &PlanGenome) -> Self {
        let weights = genome.weights().clone();
        let (outputs, features) = (weights.rows(), weights.cols());
        Self {
            weights,
            potentiation: genome.potentiation(),
            potentiated: vec![0.0; features],
            out: vec![0.0; outputs],
        }
    }
}

impl Policy for PlanPolicy {
    fn outputs(&mut self, obs: &[f32]) -> &mut [f32] {
        // A wrong-length observation is the caller's bug; acting on zeros
        // keeps a rollout running instead of panicking inside a worker.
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
        &mut self.out
    }
}

impl PolicyGenome for PlanGenome {
    type Policy = PlanPolicy;
    fn policy(&self) -> PlanPolicy {
        PlanPolicy::new(self)
    }
    fn inputs(&self) -> usize {
        self.weights().cols()
    }
    fn outputs(&self) -> usize {
        self.weights().rows()
    }
}
