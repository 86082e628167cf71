//! The MLP genome: one matrix per layer and one activation per hidden layer.

use ene_evolve::{ActivationGenes, Chromosomes, Genome};
use plan_activations::Activation;
use plan_core::{Classes, Matrix, MlpModel, StandardScaler};
use rand::Rng;
use serde::Serialize;

use crate::error::TrainError;

/// An MLP as ENE sees it: its layers' weight matrices (units × inputs) and
/// one activation per hidden layer, which mutation may change but never
/// add or delete.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MlpGenome {
    chromosomes: Chromosomes,
}

impl MlpGenome {
    /// A genome of the given layers (`units × inputs` each, input side
    /// first) and one activation per hidden layer; an error when the
    /// layers do not chain or the activations do not match.
    ///
    /// ```
    /// use ene_train::MlpGenome;
    /// use plan_activations::Activation;
    /// use plan_core::Matrix;
    /// let layers = vec![Matrix::zeros(5, 3)?, Matrix::zeros(2, 5)?];
    /// assert!(MlpGenome::new(layers.clone(), vec![Activation::Tanh]).is_ok());
    /// assert!(MlpGenome::new(layers.clone(), vec![]).is_err());
    /// assert!(MlpGenome::new(vec![Matrix::zeros(5, 3)?, Matrix::zeros(2, 4)?], vec![Activation::Tanh]).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(layers: Vec<Matrix>, activations: Vec<Activation>) -> Result<Self, TrainError> {
        if let Some(w) = layers.windows(2).find(|w| w[1].cols() != w[0].rows()) {
            return Err(TrainError::InvalidParameter {
                name: "layers",
                reason: format!(
                    "a layer of {} inputs follows one of {} units",
                    w[1].cols(),
                    w[0].rows()
                ),
            });
        }
        if activations.len() + 1 != layers.len() {
            return Err(TrainError::InvalidParameter {
                name: "activations",
                reason: format!(
                    "{} given for {} hidden layers",
                    activations.len(),
                    layers.len().saturating_sub(1)
                ),
            });
        }
        Ok(Self {
            chromosomes: Chromosomes::new(layers, ActivationGenes::PerLayer(activations))?,
        })
    }

    /// Random weights from U(−1, 1) for layers of `sizes` (features, hidden
    /// units…, classes) and, for each hidden layer, the given activation or
    /// a random pool activation.
    pub fn random(
        sizes: &[usize],
        activations: Option<&[Activation]>,
        rng: &mut impl Rng,
    ) -> Result<Self, TrainError> {
        if sizes.len() < 2 || sizes.contains(&0) {
            return Err(TrainError::InvalidParameter {
                name: "sizes",
                reason: format!("need features and classes, all positive; found {sizes:?}"),
            });
        }
        let hidden = sizes.len() - 2;
        let activations = match activations {
            Some(a) if a.len() == hidden => a.to_vec(),
            Some(a) => {
                return Err(TrainError::InvalidParameter {
                    name: "activations",
                    reason: format!("{} given for {hidden} hidden layers", a.len()),
                });
            }
            None => (0..hidden)
                .map(|_| ene_evolve::random_activation(rng))
                .collect(),
        };
        let matrices = sizes
            .windows(2)
            .map(|w| {
                let data = (0..w[0] * w[1])
                    .map(|_| ene_evolve::random_weight(rng))
                    .collect();
                Matrix::new(w[1], w[0], data)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            chromosomes: Chromosomes::new(matrices, ActivationGenes::PerLayer(activations))?,
        })
    }

    /// The genome of an MLP model.
    pub fn from_model(model: &MlpModel) -> Result<Self, TrainError> {
        Ok(Self {
            chromosomes: Chromosomes::new(
                model.layers().to_vec(),
                ActivationGenes::PerLayer(model.activations().to_vec()),
            )?,
        })
    }

    /// The MLP model this genome stands for, with the given input scaler and
    /// classes.
    pub fn to_model(
        &self,
        scaler: Option<StandardScaler>,
        classes: Classes,
    ) -> Result<MlpModel, TrainError> {
        Ok(MlpModel::new(
            self.layers().to_vec(),
            self.activations().to_vec(),
            scaler,
            classes,
        )?)
    }

    /// The layers' weights, input layer first.
    pub fn layers(&self) -> &[Matrix] {
        self.chromosomes.matrices()
    }

    /// The activation of each hidden layer.
    pub fn activations(&self) -> &[Activation] {
        self.chromosomes.activations().as_slice()
    }
}

impl Genome for MlpGenome {
    fn chromosomes(&self) -> &Chromosomes {
        &self.chromosomes
    }

    fn chromosomes_mut(&mut self) -> &mut Chromosomes {
        &mut self.chromosomes
    }
}
