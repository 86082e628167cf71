//! Policy files: a trained controller with the task it was trained for and
//! how, in the project's checked frame (plan-io's `frame`: magic
//! `ENEPOLCY`, version, kind 0 PLAN or 1 MLP, length, CRC-32), written
//! atomically.
//!
//! The body of version 1 is [`BodyV1`], this module's own types (so that a
//! change of the library's types never changes what old files mean),
//! converted through checking constructors: a file that decodes but does
//! not describe a usable controller (weights of the wrong count, an unknown
//! activation, a normaliser of another length) is an error, never a
//! policy.

use std::path::{Path, PathBuf};

use ene_env::{ActionSpace, Environment};
use ene_train::{MlpGenome, PlanGenome};
use plan_activations::{Activation, Potentiation};
use plan_core::Matrix;
use plan_io::frame::{FrameError, decode_body, encode_body, frame, unframe};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::action_map::ActionMap;
use crate::controller::{Controller, Episode};
use crate::error::ControlError;
use crate::features::ObsFeatures;
use crate::normalize::ObsNormalizer;
use crate::policy::PolicyGenome;

/// The first bytes of every policy file.
pub const POLICY_MAGIC: [u8; 8] = *b"ENEPOLCY";
/// The format version this library writes and the newest it reads.
pub const POLICY_FORMAT_VERSION: u16 = 1;

/// A trained controller of either policy kind.
#[derive(Debug, Clone, PartialEq)]
pub enum SavedPolicy {
    /// A PLAN policy, `W·A(obs)`.
    Plan(Controller<PlanGenome>),
    /// An MLP policy.
    Mlp(Controller<MlpGenome>),
}

impl SavedPolicy {
    fn kind(&self) -> u8 {
        match self {
            SavedPolicy::Plan(_) => 0,
            SavedPolicy::Mlp(_) => 1,
        }
    }

    /// Values the policy reads (after its features), and outputs.
    fn shape(&self) -> (usize, usize) {
        match self {
            SavedPolicy::Plan(c) => (c.genome.inputs(), c.genome.outputs()),
            SavedPolicy::Mlp(c) => (c.genome.inputs(), c.genome.outputs()),
        }
    }

    fn features(&self) -> ObsFeatures {
        match self {
            SavedPolicy::Plan(c) => c.features,
            SavedPolicy::Mlp(c) => c.features,
        }
    }

    fn normalizer(&self) -> Option<&ObsNormalizer> {
        match self {
            SavedPolicy::Plan(c) => c.normalizer.as_ref(),
            SavedPolicy::Mlp(c) => c.normalizer.as_ref(),
        }
    }
}

/// How a policy was trained.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct PolicyTraining {
    /// The strategy (`ene`, `ene-reference`, `cmaes`, `ars`, …).
    pub strategy: String,
    /// The run's seed.
    pub seed: u64,
    /// Generations run.
    pub generations: usize,
    /// Environment steps spent.
    pub env_steps: u64,
    /// The best training return.
    pub best_return: f64,
    /// The held-out return it was judged on, when there were held-out
    /// episodes.
    pub held_out_return: Option<f64>,
}

/// The task a policy was trained for: what it must fit to act.
#[derive(Debug, Clone, PartialEq)]
pub struct TaskSpec {
    /// The task's gymnasium name.
    pub name: String,
    /// Values per observation.
    pub observation_dim: usize,
    /// Its actions.
    pub action_space: ActionSpace,
}

impl TaskSpec {
    /// The spec of `env`.
    pub fn of<E: Environment>(env: &E) -> Self {
        Self {
            name: env.name().into(),
            observation_dim: env.observation_dim(),
            action_space: env.action_space(),
        }
    }
}

/// Everything a policy file holds.
#[derive(Debug, Clone, PartialEq)]
pub struct PolicyFile {
    /// The controller.
    pub policy: SavedPolicy,
    /// The task it was trained for.
    pub task: TaskSpec,
    /// How it was trained.
    pub training: PolicyTraining,
}

/// Why a policy file could not be written, read or used. Loading never
/// panics and never returns a policy when any of these applies.
#[derive(Debug, Error)]
pub enum PolicyFileError {
    /// The file could not be opened, read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file does not start with the policy-file magic bytes.
    #[error("{0}: not an ENE policy file (wrong magic bytes)")]
    NotAPolicy(PathBuf),
    /// The file was written by a newer version of this library.
    #[error(
        "{path}: written by a newer version: policy format {found}; this is ene-control {}, which reads formats up to {supported}",
        env!("CARGO_PKG_VERSION")
    )]
    NewerVersion {
        /// The file.
        path: PathBuf,
        /// The file's version.
        found: u16,
        /// The newest version this library reads.
        supported: u16,
    },
    /// Empty, truncated, padded, corrupted or undecodable.
    #[error("{path}: damaged: {reason}")]
    Damaged {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// It decodes, but does not describe a usable controller.
    #[error("{path}: invalid policy: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The policy and the task it names disagree (a controller saved for
    /// a task it does not fit).
    #[error("cannot save the policy: {0}")]
    Encode(String),
}

/// A policy asked to act in a task it does not fit.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("the policy was trained for {trained} and does not fit {task}: {reason}")]
pub struct TaskMismatch {
    /// The task it was trained for.
    pub trained: String,
    /// The task given.
    pub task: String,
    /// What differs.
    pub reason: String,
}

impl PolicyFile {
    /// A file of `policy`, trained for `env` as `training` says: an error
    /// when the policy does not fit `env`.
    pub fn new<E: Environment>(
        policy: SavedPolicy,
        env: &E,
        training: PolicyTraining,
    ) -> Result<Self, PolicyFileError> {
        let task = TaskSpec::of(env);
        fits(&policy, &task).map_err(PolicyFileError::Encode)?;
        Ok(Self {
            policy,
            task,
            training,
        })
    }

    /// `Ok` when `env` is a task this policy can act in: the task it was
    /// trained for, with the same observation and actions.
    pub fn check_task<E: Environment>(&self, env: &E) -> Result<(), TaskMismatch> {
        let given = TaskSpec::of(env);
        let reason = if given.name != self.task.name {
            Some("another task".to_owned())
        } else if given.observation_dim != self.task.observation_dim {
            Some(format!(
                "{} observation values, the policy reads {}",
                given.observation_dim, self.task.observation_dim
            ))
        } else if given.action_space != self.task.action_space {
            Some(format!(
                "its actions are {:?}, the policy's {:?}",
                given.action_space, self.task.action_space
            ))
        } else {
            None
        };
        match reason {
            Some(reason) => Err(TaskMismatch {
                trained: self.task.name.clone(),
                task: given.name,
                reason,
            }),
            None => Ok(()),
        }
    }

    /// The policy's mean return over episodes of `env` from `seeds`, after
    /// [`PolicyFile::check_task`].
    pub fn evaluate<E: Environment + Clone>(
        &self,
        env: &E,
        seeds: &[u64],
    ) -> Result<f64, ControlError> {
        self.check_task(env)?;
        match &self.policy {
            SavedPolicy::Plan(c) => c.evaluate(env, seeds),
            SavedPolicy::Mlp(c) => c.evaluate(env, seeds),
        }
    }

    /// Each episode of `env` from `seeds` (its return and length), after
    /// [`PolicyFile::check_task`].
    pub fn episodes<E: Environment + Clone>(
        &self,
        env: &E,
        seeds: &[u64],
    ) -> Result<Vec<Episode>, ControlError> {
        self.check_task(env)?;
        match &self.policy {
            SavedPolicy::Plan(c) => c.episodes(env, seeds),
            SavedPolicy::Mlp(c) => c.episodes(env, seeds),
        }
    }

    /// The file's bytes.
    pub fn to_bytes(&self) -> Result<Vec<u8>, PolicyFileError> {
        let body = encode_body(&BodyV1::of(self)).map_err(PolicyFileError::Encode)?;
        Ok(frame(
            POLICY_MAGIC,
            POLICY_FORMAT_VERSION,
            self.policy.kind(),
            &body,
        ))
    }

    /// Reads a file's bytes; `path` names the file in errors.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Self, PolicyFileError> {
        let damaged = |reason: String| PolicyFileError::Damaged {
            path: path.to_owned(),
            reason,
        };
        let f = unframe(bytes, POLICY_MAGIC, POLICY_FORMAT_VERSION).map_err(|e| match e {
            FrameError::WrongMagic => PolicyFileError::NotAPolicy(path.to_owned()),
            FrameError::NewerVersion { found, supported } => PolicyFileError::NewerVersion {
                path: path.to_owned(),
                found,
                supported,
            },
            other => damaged(other.to_string()),
        })?;
        let invalid = |reason: String| PolicyFileError::Invalid {
            path: path.to_owned(),
            reason,
        };
        // Version 1 is the only version so far.
        let body: BodyV1 = decode_body(f.body).map_err(damaged)?;
        let file = body.into_file().map_err(invalid)?;
        if file.policy.kind() != f.kind {
            return Err(invalid(format!(
                "header says kind {}, body holds kind {}",
                f.kind,
                file.policy.kind()
            )));
        }
        Ok(file)
    }

    /// Saves atomically: a crash during the write leaves the previous file
    /// (if any) intact, never a partial one.
    pub fn save(&self, path: &Path) -> Result<(), PolicyFileError> {
        let bytes = self.to_bytes()?;
        plan_io::write_atomic(path, &bytes).map_err(|source| PolicyFileError::Io {
            path: path.to_owned(),
            source,
        })
    }

    /// Loads and checks a policy file.
    pub fn load(path: &Path) -> Result<Self, PolicyFileError> {
        let bytes = std::fs::read(path).map_err(|source| PolicyFileError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::from_bytes(&bytes, path)
    }
}

/// `Ok` when `policy` reads `task`'s observation (through its features and
/// normaliser) and outputs its actions.
fn fits(policy: &SavedPolicy, task: &TaskSpec) -> Result<(), String> {
    let (inputs, outputs) = policy.shape();
    let expected = policy.features().dim(task.observation_dim);
    if inputs != expected {
        return Err(format!(
            "the policy reads {inputs} inputs, {} gives {expected}",
            task.name
        ));
    }
    if outputs != task.action_space.outputs() {
        return Err(format!(
            "the policy outputs {outputs} values, {} takes {}",
            task.name,
            task.action_space.outputs()
        ));
    }
    if let Some(n) = policy.normalizer()
        && n.mean().len() != task.observation_dim
    {
        return Err(format!(
            "the normaliser is for {} values, {} observes {}",
            n.mean().len(),
            task.name,
            task.observation_dim
        ));
    }
    Ok(())
}

/// The body of format version 1. Its types are this format's own: never
/// change them; a new version gets new ones.
#[derive(Debug, Serialize, Deserialize)]
struct BodyV1 {
    task: String,
    observation_dim: u64,
    actions: ActionsV1,
    policy: PolicyV1,
    normalizer: Option<(Vec<f32>, Vec<f32>)>,
    features: String,
    action_map: String,
    training: TrainingV1,
}

#[derive(Debug, Serialize, Deserialize)]
enum ActionsV1 {
    Discrete(u64),
    Continuous { low: Vec<f32>, high: Vec<f32> },
}

#[derive(Debug, Serialize, Deserialize)]
struct LayerV1 {
    rows: u64,
    cols: u64,
    weights: Vec<f32>,
}

#[derive(Debug, Serialize, Deserialize)]
enum PolicyV1 {
    Plan {
        weights: LayerV1,
        activations: Vec<String>,
    },
    Mlp {
        layers: Vec<LayerV1>,
        activations: Vec<String>,
    },
}

#[derive(Debug, Serialize, Deserialize)]
struct TrainingV1 {
    strategy: String,
    seed: u64,
    generations: u64,
    env_steps: u64,
    best_return: f64,
    held_out_return: Option<f64>,
    crate_version: String,
}

fn layer(m: &Matrix) -> LayerV1 {
    LayerV1 {
        rows: m.rows() as u64,
        cols: m.cols() as u64,
        weights: m.as_slice().to_vec(),
    }
}

fn matrix(l: LayerV1) -> Result<Matrix, String> {
    let dim = |v: u64| usize::try_from(v).map_err(|_| format!("a dimension of {v}"));
    Matrix::new(dim(l.rows)?, dim(l.cols)?, l.weights).map_err(|e| e.to_string())
}

fn activations(names: &[String]) -> Result<Vec<Activation>, String> {
    names
        .iter()
        .map(|n| n.parse::<Activation>().map_err(|e| e.to_string()))
        .collect()
}

impl BodyV1 {
    fn of(file: &PolicyFile) -> Self {
        let names = |a: &[Activation]| a.iter().map(|a| a.name().to_owned()).collect();
        let (policy, normalizer, features, action_map) = match &file.policy {
            SavedPolicy::Plan(c) => (
                PolicyV1::Plan {
                    weights: layer(c.genome.weights()),
                    activations: names(c.genome.potentiation().activations()),
                },
                c.normalizer.as_ref(),
                c.features,
                c.action_map,
            ),
            SavedPolicy::Mlp(c) => (
                PolicyV1::Mlp {
                    layers: c.genome.layers().iter().map(layer).collect(),
                    activations: names(c.genome.activations()),
                },
                c.normalizer.as_ref(),
                c.features,
                c.action_map,
            ),
        };
        let t = &file.training;
        Self {
            task: file.task.name.clone(),
            observation_dim: file.task.observation_dim as u64,
            actions: match &file.task.action_space {
                ActionSpace::Discrete(n) => ActionsV1::Discrete(*n as u64),
                ActionSpace::Continuous { low, high } => ActionsV1::Continuous {
                    low: low.clone(),
                    high: high.clone(),
                },
            },
            policy,
            normalizer: normalizer.map(|n| (n.mean().to_vec(), n.std().to_vec())),
            features: match features {
                ObsFeatures::Raw => "raw",
                ObsFeatures::Quadratic => "quadratic",
            }
            .into(),
            action_map: match action_map {
                ActionMap::Tanh => "tanh",
                ActionMap::MaxAbs => "max_abs",
            }
            .into(),
            training: TrainingV1 {
                strategy: t.strategy.clone(),
                seed: t.seed,
                generations: t.generations as u64,
                env_steps: t.env_steps,
                best_return: t.best_return,
                held_out_return: t.held_out_return,
                crate_version: env!("CARGO_PKG_VERSION").into(),
            },
        }
    }

    fn into_file(self) -> Result<PolicyFile, String> {
        let features = match self.features.as_str() {
            "raw" => ObsFeatures::Raw,
            "quadratic" => ObsFeatures::Quadratic,
            other => return Err(format!("unknown features `{other}`")),
        };
        let action_map = match self.action_map.as_str() {
            "tanh" => ActionMap::Tanh,
            "max_abs" => ActionMap::MaxAbs,
            other => return Err(format!("unknown action map `{other}`")),
        };
        let normalizer = self
            .normalizer
            .map(|(mean, std)| ObsNormalizer::new(mean, std).map_err(|e| e.to_string()))
            .transpose()?;
        let action_space = match self.actions {
            ActionsV1::Discrete(n) => ActionSpace::Discrete(
                usize::try_from(n)
                    .ok()
                    .filter(|&n| n > 0)
                    .ok_or_else(|| format!("{n} discrete actions"))?,
            ),
            ActionsV1::Continuous { low, high } => {
                if low.len() != high.len() || low.is_empty() {
                    return Err(format!(
                        "{} lower and {} upper bounds",
                        low.len(),
                        high.len()
                    ));
                }
                if !low.iter().zip(&high).all(|(l, h)| l <= h) {
                    return Err("a lower bound above its upper bound".into());
                }
                ActionSpace::Continuous { low, high }
            }
        };
        let controller = |genome| Controller {
            genome,
            normalizer: normalizer.clone(),
            features,
            action_map,
        };
        let policy = match self.policy {
            PolicyV1::Plan {
                weights,
                activations: names,
            } => {
                let potentiation =
                    Potentiation::new(activations(&names)?).map_err(|e| e.to_string())?;
                let weights = matrix(weights)?;
                weights.check_finite().map_err(|e| e.to_string())?;
                SavedPolicy::Plan(controller(PlanGenome::new(weights, &potentiation)))
            }
            PolicyV1::Mlp {
                layers,
                activations: names,
            } => {
                let layers = layers
                    .into_iter()
                    .map(matrix)
                    .collect::<Result<Vec<_>, _>>()?;
                for l in &layers {
                    l.check_finite().map_err(|e| e.to_string())?;
                }
                let genome =
                    MlpGenome::new(layers, activations(&names)?).map_err(|e| e.to_string())?;
                SavedPolicy::Mlp(Controller {
                    genome,
                    normalizer,
                    features,
                    action_map,
                })
            }
        };
        let t = self.training;
        let task = TaskSpec {
            name: self.task,
            observation_dim: usize::try_from(self.observation_dim)
                .map_err(|_| format!("an observation of {} values", self.observation_dim))?,
            action_space,
        };
        fits(&policy, &task)?;
        Ok(PolicyFile {
            policy,
            task,
            training: PolicyTraining {
                strategy: t.strategy,
                seed: t.seed,
                generations: usize::try_from(t.generations)
                    .map_err(|_| format!("{} generations", t.generations))?,
                env_steps: t.env_steps,
                best_return: t.best_return,
                held_out_return: t.held_out_return,
            },
        })
    }
}
