//! A trained controller, and rolling out episodes.

use serde::Serialize;

use crate::action_map::ActionMap;
use ene_env::{ActionSpace, Environment};

use crate::error::ControlError;
use crate::features::ObsFeatures;
use crate::normalize::{ObsNormalizer, ObsStats};
use crate::policy::{Actor, Policy, PolicyGenome};

/// What training produces: a policy genome, the observation normaliser it
/// was scored with (`None` when training did not normalise), the features
/// it reads and how its outputs become continuous actions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Controller<G> {
    /// The policy genome.
    pub genome: G,
    /// The frozen observation normaliser the genome expects.
    pub normalizer: Option<ObsNormalizer>,
    /// The inputs the genome reads.
    pub features: ObsFeatures,
    /// How outputs become continuous actions.
    pub action_map: ActionMap,
}

impl<G: PolicyGenome> Controller<G> {
    /// A controller that reads raw observations.
    pub fn new(genome: G) -> Self {
        Self {
            genome,
            normalizer: None,
            features: ObsFeatures::Raw,
            action_map: ActionMap::Tanh,
        }
    }

    /// The controller acting in `env`'s action space.
    pub fn actor<E: Environment>(&self, env: &E) -> Actor<G::Policy> {
        self.actor_in(env.action_space())
    }

    /// The controller acting in the action space `space`.
    pub fn actor_in(&self, space: ActionSpace) -> Actor<G::Policy> {
        Actor::new(
            self.genome.policy(),
            space,
            self.normalizer.clone(),
            self.features,
        )
        .with_action_map(self.action_map)
    }

    /// Its mean return over episodes of `env` started from `seeds`: an
    /// error when it does not fit `env` (its inputs are not `env`'s
    /// observation, its outputs not `env`'s actions).
    pub fn evaluate<E: Environment + Clone>(
        &self,
        env: &E,
        seeds: &[u64],
    ) -> Result<f64, ControlError> {
        Ok(mean_return(env, &mut self.actor(env), seeds, None)?.0)
    }

    /// Each episode of (a copy of) `env` started from `seeds`: its return
    /// and its length; an error when the controller does not fit `env`.
    pub fn episodes<E: Environment + Clone>(
        &self,
        env: &E,
        seeds: &[u64],
    ) -> Result<Vec<Episode>, ControlError> {
        let mut actor = self.actor(env);
        let mut env = env.clone();
        let mut obs = vec![0.0f32; env.observation_dim()];
        seeds
            .iter()
            .map(|&s| {
                let (total_return, steps) = episode(&mut env, &mut actor, s, &mut obs, None)?;
                Ok(Episode {
                    total_return,
                    steps,
                })
            })
            .collect()
    }
}

/// What one episode gave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// The sum of its rewards.
    pub total_return: f64,
    /// Its steps (at most the task's limit).
    pub steps: u64,
}

/// The mean return of `actor` over episodes of (a copy of) `env` started
/// from `seeds`, and the steps they took, counting what it saw into
/// `stats` if given.
pub(crate) fn mean_return<E: Environment + Clone, P: Policy>(
    env: &E,
    actor: &mut Actor<P>,
    seeds: &[u64],
    mut stats: Option<&mut ObsStats>,
) -> Result<(f64, u64), ControlError> {
    let mut env = env.clone();
    let mut obs = vec![0.0f32; env.observation_dim()];
    let (mut total, mut steps) = (0.0, 0);
    for &s in seeds {
        let (r, n) = episode(&mut env, actor, s, &mut obs, stats.as_deref_mut())?;
        total += r;
        steps += n;
    }
    Ok((total / seeds.len().max(1) as f64, steps))
}

/// The return of one episode of `actor` in `env` from `seed`; if `stats`
/// is given, every observation the actor saw is counted into it. An error
/// when `obs` is not `env`'s observation buffer or the actor does not fit
/// `env`.
pub fn episode_return<E: Environment, P: Policy>(
    env: &mut E,
    actor: &mut Actor<P>,
    seed: u64,
    obs: &mut [f32],
    stats: Option<&mut ObsStats>,
) -> Result<f64, ControlError> {
    Ok(episode(env, actor, seed, obs, stats)?.0)
}

/// [`episode_return`] and the steps the episode took.
fn episode<E: Environment, P: Policy>(
    env: &mut E,
    actor: &mut Actor<P>,
    seed: u64,
    obs: &mut [f32],
    mut stats: Option<&mut ObsStats>,
) -> Result<(f64, u64), ControlError> {
    env.reset(seed, obs)?;
    let (mut total, mut steps) = (0.0, 0);
    while steps < env.max_steps() as u64 {
        if let Some(s) = stats.as_deref_mut() {
            s.push(obs);
        }
        let step = env.step(actor.act(obs)?, obs)?;
        total += step.reward;
        steps += 1;
        if step.terminated || step.truncated {
            break;
        }
    }
    Ok((total, steps))
}
