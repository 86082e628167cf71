//! Policies from genomes: a genome computes raw outputs from an
//! observation; [`Actor`] turns them into an action of the task's space.

use ene_evolve::Genome;

use crate::action_map::ActionMap;
use ene_env::{Action, ActionSpace};

use crate::error::ControlError;
use crate::features::ObsFeatures;
use crate::normalize::ObsNormalizer;

/// Raw outputs of a policy for one observation, from buffers allocated
/// once, so acting allocates nothing.
pub trait Policy: Send {
    /// Values the policy reads.
    fn inputs(&self) -> usize;
    /// The outputs (one per discrete action, or one per continuous action
    /// value) for `obs`: an error when `obs` does not hold
    /// [`Policy::inputs`] values.
    fn outputs(&mut self, obs: &[f32]) -> Result<&mut [f32], ControlError>;
}

/// `Ok` when `obs` holds the `inputs` values a policy reads.
pub(crate) fn check_inputs(obs: &[f32], inputs: usize) -> Result<(), ControlError> {
    if obs.len() == inputs {
        Ok(())
    } else {
        Err(ControlError::ObservationLength {
            expected: inputs,
            found: obs.len(),
        })
    }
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

    /// The action for observation `obs`: an error when `obs` is not the
    /// observation the policy was built for (its features would not be the
    /// policy's inputs) or the normaliser's.
    pub fn act(&mut self, obs: &[f32]) -> Result<Action<'_>, ControlError> {
        let inputs = self.policy.inputs();
        if self.features.dim(obs.len()) != inputs
            || self
                .normalizer
                .as_ref()
                .is_some_and(|n| n.mean().len() != obs.len())
        {
            return Err(ControlError::ObservationLength {
                expected: self.features.observation_dim(inputs).unwrap_or(inputs),
                found: obs.len(),
            });
        }
        let obs = match &self.normalizer {
            Some(n) => {
                self.normalized.resize(obs.len(), 0.0);
                n.apply(obs, &mut self.normalized);
                &self.normalized[..]
            }
            None => obs,
        };
        let out = match self.features {
            ObsFeatures::Raw => self.policy.outputs(obs)?,
            features => {
                features.expand(obs, &mut self.inputs);
                self.policy.outputs(&self.inputs)?
            }
        };
        Ok(match &self.space {
            ActionSpace::Discrete(_) => Action::Discrete(plan_activations::argmax(out)),
            ActionSpace::Continuous { low, high } => {
                self.action_map.apply(out, low, high);
                Action::Continuous(out)
            }
        })
    }
}
