//! `ene evaluate`: a policy's returns on fresh episodes.

use ene_control::PolicyFile;
use ene_env::Environment;
use plan_experiments::stats::MeanCi;
use rayon::prelude::*;
use serde::Serialize;

use super::task_of;
use crate::cli::EvaluateCommand;
use crate::error::CliError;
use ene_tasks::WithEnv;

/// A policy's returns on fresh episodes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// The task.
    pub env: String,
    /// Episodes played.
    pub episodes: usize,
    /// The first episode's seed (then +1 each).
    pub first_seed: u64,
    /// The mean return, its spread and the mean's 95 % interval.
    pub returns: MeanCi,
    /// The lowest and highest return.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// The mean episode length in steps.
    pub mean_length: f64,
    /// Every episode's return, in seed order.
    pub each: Vec<f64>,
}

/// `ene evaluate`: the policy's episodes from `cmd.seed` on, in parallel
/// (the same numbers on any thread count).
pub fn evaluate(cmd: &EvaluateCommand) -> Result<Evaluation, CliError> {
    let file = PolicyFile::load(&cmd.policy)?;
    let task = task_of(&file, &cmd.policy)?;
    let seeds: Vec<u64> = (cmd.seed..cmd.seed.saturating_add(cmd.episodes)).collect();
    task.with_env(EvaluateWork { file: &file, seeds })?
}

struct EvaluateWork<'a> {
    file: &'a PolicyFile,
    seeds: Vec<u64>,
}

impl WithEnv for EvaluateWork<'_> {
    type Output = Result<Evaluation, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        self.file.check_task(&env)?;
        let episodes = self
            .seeds
            .par_iter()
            .map(|&s| Ok(self.file.episodes(&env, &[s])?[0]))
            .collect::<Result<Vec<_>, CliError>>()?;
        let each: Vec<f64> = episodes.iter().map(|e| e.total_return).collect();
        let returns = MeanCi::of(&each).ok_or(CliError::Invalid {
            name: "--episodes",
            reason: "give at least 1".into(),
        })?;
        let steps: u64 = episodes.iter().map(|e| e.steps).sum();
        Ok(Evaluation {
            env: env.name().into(),
            episodes: each.len(),
            first_seed: self.seeds[0],
            returns,
            min: each.iter().copied().fold(f64::INFINITY, f64::min),
            max: each.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            mean_length: steps as f64 / each.len() as f64,
            each,
        })
    }
}
