//! The PLAN policy: `W · A(obs)`.

use ene_train::PlanGenome;
use plan_activations::Potentiation;
use plan_core::Matrix;

use crate::error::ControlError;
use crate::policy::{Policy, PolicyGenome, check_inputs};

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
    fn inputs(&self) -> usize {
        self.potentiated.len()
    }

    fn outputs(&mut self, obs: &[f32]) -> Result<&mut [f32], ControlError> {
        check_inputs(obs, self.potentiated.len())?;
        self.potentiation
            .transform(obs, obs.len().max(1), &mut self.potentiated)
            .map_err(|e| ControlError::Policy(e.to_string()))?;
        for (o, row) in self.out.iter_mut().zip(self.weights.iter_rows()) {
            *o = row.iter().zip(&self.potentiated).map(|(w, a)| w * a).sum();
        }
        Ok(&mut self.out)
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
