//! A JSON summary of a PLAN model, for people and other tools.

use plan_core::{Classifier, PlanModel};
use serde::Serialize;

/// One feature's weight for a class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeatureWeight {
    /// Feature name (`f0`, `f1`, … when the model has none).
    pub feature: String,
    /// The signed weight.
    pub weight: f32,
}

/// The summary: shape, potentiation, labels, feature names and, per class,
/// the `top` features of largest absolute weight.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Classes.
    pub n_classes: usize,
    /// Features.
    pub n_features: usize,
    /// The potentiation, e.g. `tanh+linear`.
    pub potentiation: String,
    /// Class labels as the user gave them.
    pub labels: Vec<String>,
    /// Feature names.
    pub features: Vec<String>,
    /// Per class (in label order), its top features, largest |weight| first.
    pub top_features: Vec<Vec<FeatureWeight>>,
}

/// The summary of `model` with `top` features per class.
pub fn summary(model: &PlanModel, top: usize) -> Summary {
    let features: Vec<String> = model
        .feature_names()
        .map(<[String]>::to_vec)
        .unwrap_or_else(|| (0..model.n_features()).map(|i| format!("f{i}")).collect());
    let top_features = model
        .weights()
        .iter_rows()
        .map(|row| {
            let mut order: Vec<usize> = (0..row.len()).collect();
            order.sort_by(|&a, &b| row[b].abs().total_cmp(&row[a].abs()).then(a.cmp(&b)));
            order
                .into_iter()
                .take(top)
                .map(|j| FeatureWeight {
                    feature: features[j].clone(),
                    weight: row[j],
                })
                .collect()
        })
        .collect();
    Summary {
        n_classes: model.n_classes(),
        n_features: model.n_features(),
        potentiation: model.potentiation().to_string(),
        labels: model
            .classes()
            .labels()
            .iter()
            .map(ToString::to_string)
            .collect(),
        features,
        top_features,
    }
}

/// The summary as pretty JSON.
pub fn summary_json(model: &PlanModel, top: usize) -> String {
    serde_json::to_string_pretty(&summary(model, top))
        .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}
