//! The PLAN genome: one classes × features matrix and a potentiation.

use ene_evolve::{Chromosomes, Genome};
use plan_activations::Potentiation;
use plan_core::{Classes, Dataset, InputTransform, Matrix, PlanModel, StandardScaler};
use rand::Rng;
use serde::Serialize;

use crate::error::TrainError;

/// A PLAN model as ENE sees it: the weight matrix (classes × features) and
/// the potentiation, whose activations may be added, deleted and changed.
///
/// A genome lives in the model's input space after scaling: build it from
/// scaled data, and give the scaler back when turning it into a model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanGenome {
    chromosomes: Chromosomes,
}

impl PlanGenome {
    /// A genome of the given weights and potentiation.
    pub fn new(weights: Matrix, potentiation: &Potentiation) -> Self {
        Self {
            chromosomes: Chromosomes::potentiated(weights, potentiation),
        }
    }

    /// Random weights from U(−1, 1) and one random pool activation; an
    /// error when `n_classes × n_features` overflows.
    pub fn random(
        n_classes: usize,
        n_features: usize,
        rng: &mut impl Rng,
    ) -> Result<Self, TrainError> {
        let mut weights = Matrix::zeros(n_classes, n_features)?;
        for w in weights.as_mut_slice() {
            *w = ene_evolve::random_weight(rng);
        }
        Ok(Self::new(
            weights,
            &Potentiation::single(ene_evolve::random_activation(rng)),
        ))
    }

    /// The cumulative fit of `data` with `potentiation` ("fit start"). The
    /// data should be as the genome will see it (already scaled): no scaler
    /// is fitted here.
    pub fn fit_start(data: &Dataset, potentiation: &Potentiation) -> Result<Self, TrainError> {
        let model = PlanModel::params()
            .potentiation(potentiation.clone())
            .standardize(false)
            .fit(data)?;
        Ok(Self::from_model(&model))
    }

    /// The genome of a PLAN model (its weights and potentiation).
    pub fn from_model(model: &PlanModel) -> Self {
        Self::new(model.weights().clone(), model.potentiation())
    }

    /// The PLAN model this genome stands for, with the given input scaler
    /// and classes.
    pub fn to_model(
        &self,
        scaler: Option<StandardScaler>,
        classes: Classes,
    ) -> Result<PlanModel, TrainError> {
        let input = InputTransform::new(self.potentiation(), scaler, false);
        Ok(PlanModel::from_weights(
            self.weights().clone(),
            input,
            classes,
        )?)
    }

    /// The weights, classes × features.
    pub fn weights(&self) -> &Matrix {
        &self.chromosomes.matrices()[0]
    }

    /// The potentiation.
    pub fn potentiation(&self) -> Potentiation {
        // Never empty: construction and the operators keep one activation.
        Potentiation::new(self.chromosomes.activations().as_slice().iter().copied())
            .unwrap_or_else(|_| Potentiation::linear())
    }
}

impl Genome for PlanGenome {
    fn chromosomes(&self) -> &Chromosomes {
        &self.chromosomes
    }

    fn chromosomes_mut(&mut self) -> &mut Chromosomes {
        &mut self.chromosomes
    }
}
