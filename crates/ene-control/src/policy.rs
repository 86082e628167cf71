//! Policies from genomes (SPEC §6): a genome computes raw outputs from an
//! observation; [`Actor`] turns them into an action of the task's space.

use ene_evolve::Genome;

use crate::action_map::ActionMap;
use crate::env::{Action, ActionSpace};
use crate::features::ObsFeatures;
use crate::normalize::ObsNormalizer;

/// Raw outputs of a policy for one observation, from buffers allocated
/// once, so acting allocates nothing.
pub trait Policy: Send {
    /// The outputs (one per discrete action, or one per continuous action
    /// value) for `obs`.
    fn outputs(&mut self, obs: &[f32]) -> &mut [f32];
}

/// A genome that can act: ENE trains any genome that implements this.
pub trait PolicyGenome: Genome {
    /// The policy the genome stands for.
    type Policy: Policy;
    /// Builds the policy (allocating its buffers).
    fn policy(&self) -> Self::Policy;
    /// Values per observation the policy reads.
    fn inputs(&self) -> usize;
    /// Values the policy outputs.
    fn outputs(&self) -> usize;
}

/// A policy acting in an action space: the observation goes through the
/// optional normaliser, then becomes the policy's inputs
/// ([`ObsFeatures`]); the outputs become an action: argmax for discrete
/// actions, the [`ActionMap`] (default `tanh` scaled to the bounds) for
/// continuous ones.
#[derive(Debug, Clone)]
pub struct Actor<P> {
    policy: P,
    space: ActionSpace,
    normalizer: Option<ObsNormalizer>,
    features: ObsFeatures,
    action_map: ActionMap,
    normalized: Vec<f32>,
    inputs: Vec<f32>,
}

impl<P: Policy> Actor<P> {
    /// `policy` acting in `space`, reading observations through
    /// `normalizer` if there is one, as `features`.
    pub fn new(
        policy: P,
        space: ActionSpace,
        normalizer: Option<ObsNormalizer>,
        features: ObsFeatures,
    ) -> Self {
        Self {
            policy,
            space,
            normalizer,
            features,
            action_map: ActionMap::Tanh,
            normalized: Vec::new(),
            inputs: Vec::new(),
        }
    }

    /// The same actor mapping continuous outputs with `map`.
    pub fn with_action_map(mut self, map: ActionMap) -> Self {
        self.action_map = map;
        self
    }

    /// The action for observation `obs`.
    pub fn act(&mut self, obs: &[f32]) -> Action<'_> {
        let obs = match &self.normalizer {
            Some(n) => {
                self.normalized.resize(obs.len(), 0.0);
                n.apply(obs, &mut self.normalized);
                &self.normalized[..]
            }
            None => obs,
        };
        let out = match self.features {
            ObsFeatures::Raw => self.policy.outputs(obs),
            features => {
                features.expand(obs, &mut self.inputs);
                self.policy.outputs(&self.inputs)
            }
        };
        match &self.space {
            ActionSpace::Discrete(_) => Action::Discrete(plan_activations::argmax(out)),
            ActionSpace::Continuous { low, high } => {
                self.action_map.apply(out, low, high);
                Action::Continuous(out)
            }
        }
    }
}
