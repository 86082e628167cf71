//! The data as the genomes see it, shared by every trainer: the scaler
//! (when on) fitted on the training data, the scaled data, and its fit and
//! score parts (the score part is a held-out validation fraction when one
//! is asked for).

use plan_activations::Potentiation;
use plan_core::{
    CoreError, Dataset, InputTransform, Matrix, PlanModel, StandardScaler, train_test_split,
};

use crate::error::TrainError;
use crate::params::TrainParams;

pub(crate) struct Prepared {
    pub(crate) scaler: Option<StandardScaler>,
    pub(crate) fit: Dataset,
    pub(crate) score: Dataset,
    source: Dataset,
}

impl Prepared {
    /// Checks that `data` has two classes, scales it and splits it.
    pub(crate) fn new<K>(data: &Dataset, params: &TrainParams<K>) -> Result<Self, TrainError> {
        if data.class_counts().iter().filter(|&&n| n > 0).count() < 2 {
            return Err(CoreError::SingleClass(data.classes().labels()[0].clone()).into());
        }
        let scaler = params
            .standardize
            .then(|| StandardScaler::fit(data.x()))
            .transpose()?;
        let scaled = match &scaler {
            Some(s) => Dataset::from_indices(
                s.transform(data.x())?,
                data.targets().to_vec(),
                data.classes().clone(),
            )?,
            None => data.clone(),
        };
        let (fit, score) = match params.validation_fraction {
            Some(v) => train_test_split(&scaled, v, params.seed, true)?,
            None => (scaled.clone(), scaled),
        };
        Ok(Self {
            scaler,
            fit,
            score,
            source: data.clone(),
        })
    }

    /// The PLAN model of trained weights, with the scaler, classes and names.
    pub(crate) fn plan_model(
        &self,
        weights: Matrix,
        potentiation: Potentiation,
    ) -> Result<PlanModel, TrainError> {
        let input = InputTransform::new(potentiation, self.scaler.clone(), false);
        let model = PlanModel::from_weights(weights, input, self.source.classes().clone())?;
        Ok(match self.source.feature_names() {
            Some(names) => model.with_feature_names(names.to_vec())?,
            None => model,
        })
    }
}
