//! What a saved policy is made of, whatever its kind: what `ene inspect`
//! describes.

use ene_control::{ActionMap, ObsNormalizer, SavedPolicy};
use plan_core::Matrix;

/// A saved policy's parts.
pub(crate) struct PolicyParts<'a> {
    /// `plan` or `mlp`.
    pub(crate) kind: &'static str,
    /// The weight matrices, input side first.
    pub(crate) layers: Vec<&'a Matrix>,
    /// Activation names (PLAN: the potentiation; MLP: one a hidden layer).
    pub(crate) activations: Vec<String>,
    pub(crate) normalizer: Option<&'a ObsNormalizer>,
    pub(crate) action_map: ActionMap,
}

impl<'a> PolicyParts<'a> {
    pub(crate) fn of(policy: &'a SavedPolicy) -> Self {
        let names =
            |a: &[plan_activations::Activation]| a.iter().map(|a| a.name().to_owned()).collect();
        match policy {
            SavedPolicy::Plan(c) => PolicyParts {
                kind: "plan",
                layers: vec![c.genome.weights()],
                activations: names(c.genome.potentiation().activations()),
                normalizer: c.normalizer.as_ref(),
                action_map: c.action_map,
            },
            SavedPolicy::Mlp(c) => PolicyParts {
                kind: "mlp",
                layers: c.genome.layers().iter().collect(),
                activations: names(c.genome.activations()),
                normalizer: c.normalizer.as_ref(),
                action_map: c.action_map,
            },
        }
    }
}
