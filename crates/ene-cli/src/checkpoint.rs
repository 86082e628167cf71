//! A run directory's checkpoint: every run of the command so far, the
//! last perhaps unfinished, in the project's checked frame (plan-io's
//! `frame`: magic `ENECHKPT`, version, length, CRC-32), written
//! atomically. With the command's flags (`command.json`) it is all `ene
//! resume` needs to continue as if the run had never stopped: a run's
//! state ([`RunState`]) keeps the fitness it told each generation, which
//! a fresh search is told again, without a rollout.

use std::path::Path;

use ene_control::{
    ControlError, Controller, ObsStats, PolicyFile, PolicyGenome, PolicyTraining, RunLog, RunState,
    SavedPolicy,
};
use ene_env::Environment;
use ene_fitness::GenerationRecord;
use ene_train::{MlpGenome, PlanGenome};
use plan_io::frame::{decode_body, encode_body, frame, unframe};
use serde::{Deserialize, Serialize};

use crate::error::CliError;
use crate::train::Trained;

/// The first bytes of a checkpoint.
pub const CHECKPOINT_MAGIC: [u8; 8] = *b"ENECHKPT";
/// The checkpoint version this build writes and the newest it reads.
pub const CHECKPOINT_VERSION: u16 = 1;

/// A policy genome a run directory can keep: its controllers convert to
/// and from a [`SavedPolicy`].
pub trait Kept: PolicyGenome + Sized + 'static {
    /// `controller` as a saved policy.
    fn save(controller: Controller<Self>) -> SavedPolicy;
    /// The controller of `policy`, if it is of this kind.
    fn take(policy: SavedPolicy) -> Option<Controller<Self>>;
}

impl Kept for PlanGenome {
    fn save(controller: Controller<Self>) -> SavedPolicy {
        SavedPolicy::Plan(controller)
    }
    fn take(policy: SavedPolicy) -> Option<Controller<Self>> {
        match policy {
            SavedPolicy::Plan(c) => Some(c),
            SavedPolicy::Mlp(_) => None,
        }
    }
}

impl Kept for MlpGenome {
    fn save(controller: Controller<Self>) -> SavedPolicy {
        SavedPolicy::Mlp(controller)
    }
    fn take(policy: SavedPolicy) -> Option<Controller<Self>> {
        match policy {
            SavedPolicy::Mlp(c) => Some(c),
            SavedPolicy::Plan(_) => None,
        }
    }
}

/// One run as a checkpoint keeps it: its [`RunState`], the best
/// controller as a policy file's bytes, and its test return once done.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedRun {
    /// The run's seed.
    pub seed: u64,
    generation: usize,
    stats: ObsStats,
    best: Option<(Vec<u8>, f64, f64)>,
    history: Vec<GenerationRecord>,
    held_out_returns: Vec<f64>,
    env_steps: Vec<u64>,
    solved_at: Option<usize>,
    told: Vec<Vec<f64>>,
    summaries: Vec<Vec<(String, f64)>>,
    /// Whether the run has met a stop.
    pub finished: bool,
    seconds: f64,
    test_return: Option<f64>,
}

impl SavedRun {
    /// The run of `seed` on `env` as `state` and `seconds` leave it (its
    /// test return, once it has one).
    pub fn of<G: Kept, E: Environment>(
        seed: u64,
        state: &RunState<G>,
        seconds: f64,
        test_return: Option<f64>,
        env: &E,
    ) -> Result<Self, CliError> {
        let best = match &state.best {
            Some((c, training, judged)) => {
                let policy = G::save(c.clone());
                let file = PolicyFile::new(policy, env, PolicyTraining::default())?;
                Some((file.to_bytes()?, *training, *judged))
            }
            None => None,
        };
        Ok(Self {
            seed,
            generation: state.generation,
            stats: state.stats.clone(),
            best,
            history: state.history.clone(),
            held_out_returns: state.held_out_returns.clone(),
            env_steps: state.env_steps.clone(),
            solved_at: state.solved_at,
            told: state.told.clone(),
            summaries: state.summaries.clone(),
            finished: state.finished,
            seconds,
            test_return,
        })
    }

    /// The run's state, for [`ene_control::ControlRun::resume`]; `path`
    /// names the checkpoint in errors.
    pub fn state<G: Kept>(&self, path: &Path) -> Result<RunState<G>, CliError> {
        let best = match &self.best {
            Some((bytes, training, judged)) => {
                let file = PolicyFile::from_bytes(bytes, path)?;
                let controller = G::take(file.policy).ok_or_else(|| CliError::Invalid {
                    name: "checkpoint",
                    reason: format!(
                        "{} holds a policy of another kind than the run's",
                        path.display()
                    ),
                })?;
                Some((controller, *training, *judged))
            }
            None => None,
        };
        Ok(RunState {
            generation: self.generation,
            stats: self.stats.clone(),
            best,
            history: self.history.clone(),
            held_out_returns: self.held_out_returns.clone(),
            env_steps: self.env_steps.clone(),
            solved_at: self.solved_at,
            told: self.told.clone(),
            summaries: self.summaries.clone(),
            finished: self.finished,
            seconds_before: self.seconds,
        })
    }

    /// The finished run as [`Trained`].
    pub fn trained<G: Kept>(&self, path: &Path) -> Result<Trained, CliError> {
        let result = self
            .state::<G>(path)?
            .into_result()
            .map_err(|e: ControlError| CliError::Invalid {
                name: "checkpoint",
                reason: format!("{}: {e}", path.display()),
            })?;
        let mut log = RunLog::new(self.seed, &result);
        log.test_return = self.test_return;
        Ok(Trained {
            log,
            best_return: result.best_return,
            policy: G::save(result.best),
        })
    }
}

/// Every run of a command so far, in seed order.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The runs; all but the last are finished.
    pub runs: Vec<SavedRun>,
}

impl Checkpoint {
    /// Writes the checkpoint to `path` atomically.
    pub fn save(&self, path: &Path) -> Result<(), CliError> {
        let body = encode_body(self).map_err(|reason| CliError::Invalid {
            name: "checkpoint",
            reason,
        })?;
        let bytes = frame(CHECKPOINT_MAGIC, CHECKPOINT_VERSION, 0, &body);
        crate::run_dir::write(path, &bytes)
    }

    /// Reads and checks the checkpoint at `path`.
    pub fn load(path: &Path) -> Result<Self, CliError> {
        let bytes = std::fs::read(path).map_err(CliError::io(path))?;
        let damaged = |reason: String| CliError::Invalid {
            name: "checkpoint",
            reason: format!("{}: {reason}", path.display()),
        };
        let f = unframe(&bytes, CHECKPOINT_MAGIC, CHECKPOINT_VERSION)
            .map_err(|e| damaged(e.to_string()))?;
        let checkpoint: Checkpoint = decode_body(f.body).map_err(damaged)?;
        let unfinished = checkpoint.runs.iter().rev().skip(1).any(|r| !r.finished);
        if unfinished {
            return Err(damaged("a run before the last is unfinished".into()));
        }
        Ok(checkpoint)
    }
}
