//! The MLP policy: the MLP's output layer, computed one observation at a
//! time.

use ene_train::MlpGenome;
use plan_activations::Activation;
use plan_core::Matrix;

use crate::error::ControlError;
use crate::policy::{Policy, PolicyGenome, check_inputs};

/// An MLP genome as a policy: each layer `act(W · h)`, the output layer
/// left linear.
#[derive(Debug, Clone)]
pub struct MlpPolicy {
    inputs: usize,
    layers: Vec<Matrix>,
    activations: Vec<Activation>,
    // Two buffers, swapped layer by layer.
    a: Vec<f32>,
    b: Vec<f32>,
}

impl MlpPolicy {
    /// The policy of `genome`.
    pub fn new(genome: &MlpGenome) -> Self {
        let widest = genome
            .layers()
            .iter()
            .map(|l| l.rows().max(l.cols()))
            .max()
            .unwrap_or(0);
        Self {
            inputs: genome.layers().first().map_or(0, Matrix::cols),
            layers: genome.layers().to_vec(),
            activations: genome.activations().to_vec(),
            a: vec![0.0; widest],
            b: vec![0.0; widest],
        }
    }
}

impl Policy for MlpPolicy {
    fn inputs(&self) -> usize {
        self.inputs
    }

    fn outputs(&mut self, obs: &[f32]) -> Result<&mut [f32], ControlError> {
        check_inputs(obs, self.inputs)?;
        let mut width = obs.len();
        self.a[..width].copy_from_slice(&obs[..width]);
        for (l, layer) in self.layers.iter().enumerate() {
            let units = layer.rows();
            for (o, row) in self.b.iter_mut().zip(layer.iter_rows()) {
                *o = row.iter().zip(&self.a[..width]).map(|(w, x)| w * x).sum();
            }
            if let Some(&act) = self.activations.get(l) {
                let (z, h) = (&self.b[..units], &mut self.a[..units]);
                act.apply(z, units.max(1), h)
                    .map_err(|e| ControlError::Policy(e.to_string()))?;
            } else {
                std::mem::swap(&mut self.a, &mut self.b);
            }
            width = units;
        }
        Ok(&mut self.a[..width])
    }
}

impl PolicyGenome for MlpGenome {
    type Policy = MlpPolicy;
    fn policy(&self) -> MlpPolicy {
        MlpPolicy::new(self)
    }
    fn inputs(&self) -> usize {
        self.layers().first().map_or(0, Matrix::cols)
    }
    fn outputs(&self) -> usize {
        self.layers().last().map_or(0, Matrix::rows)
    }
}
