//! A controller as plain JSON, for a script that acts as ours does in
//! another simulator (`benches/peers/score_lunarlander.py` scores one in
//! gymnasium): the schema is defined here once, written by `ene train
//! --export` and read by the cross-checks.

use ene_control::{ActionMap, ControlError, ObsNormalizer, SavedPolicy};
use ene_env::Environment;
use plan_core::Matrix;
use serde::{Deserialize, Serialize};

/// A weight matrix, row-major.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Layer {
    /// Rows (outputs).
    pub rows: usize,
    /// Columns (inputs).
    pub cols: usize,
    /// `rows × cols` weights, row after row.
    pub weights: Vec<f32>,
}

/// The observation normaliser: `clip((obs − mean) / std, ±clip)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalizer {
    /// Per observation value.
    pub mean: Vec<f32>,
    /// Per observation value.
    pub std: Vec<f32>,
    /// The bound of a normalised value.
    pub clip: f32,
}

/// An exported controller: everything a script needs to act as ours
/// does, and our returns on the held-out seeds, to compare with.
///
/// A PLAN policy is one layer `W · Σ_a a(x)` (the potentiation's
/// activations summed on the input); an MLP applies `activations[l]`
/// after layer `l` and leaves the last layer linear. Outputs become the
/// action by `action_map`: `tanh` (then scaled to the bounds) or
/// `max_abs`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControllerExport {
    /// The task's gymnasium name.
    pub env: String,
    /// `plan` or `mlp`.
    pub policy: String,
    /// The weight matrices, input side first.
    pub layers: Vec<Layer>,
    /// Activation names (PLAN: the potentiation; MLP: one a hidden layer).
    pub activations: Vec<String>,
    /// The frozen normaliser, if the controller normalises.
    pub normalizer: Option<Normalizer>,
    /// `tanh` or `max_abs`.
    pub action_map: String,
    /// The held-out episodes' seeds…
    pub held_out_seeds: Vec<u64>,
    /// …and our return on each.
    pub held_out_returns: Vec<f64>,
}

/// What a saved policy is made of, whatever its kind.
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

impl ControllerExport {
    /// The export of `policy`, with its returns on `env` from `seeds`.
    pub fn new<E: Environment + Clone>(
        policy: &SavedPolicy,
        env: &E,
        seeds: Vec<u64>,
    ) -> Result<Self, ControlError> {
        let episodes = match policy {
            SavedPolicy::Plan(c) => c.episodes(env, &seeds)?,
            SavedPolicy::Mlp(c) => c.episodes(env, &seeds)?,
        };
        let held_out_returns = episodes.iter().map(|e| e.total_return).collect();
        let parts = PolicyParts::of(policy);
        Ok(ControllerExport {
            env: env.name().into(),
            policy: parts.kind.into(),
            layers: parts.layers.into_iter().map(layer).collect(),
            activations: parts.activations,
            normalizer: parts.normalizer.map(|n| Normalizer {
                mean: n.mean().to_vec(),
                std: n.std().to_vec(),
                clip: ObsNormalizer::CLIP,
            }),
            action_map: match parts.action_map {
                ActionMap::Tanh => "tanh",
                ActionMap::MaxAbs => "max_abs",
            }
            .into(),
            held_out_seeds: seeds,
            held_out_returns,
        })
    }
}

fn layer(m: &Matrix) -> Layer {
    Layer {
        rows: m.rows(),
        cols: m.cols(),
        weights: m.as_slice().to_vec(),
    }
}
