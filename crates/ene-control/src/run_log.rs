//! The record of training runs as `ene train --json` writes it and `cargo
//! xtask reproduce-paper` reads it: one schema, defined once.

use serde::{Deserialize, Serialize};

use crate::policy::PolicyGenome;
use crate::trainer::ControlResult;

/// One generation of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CurvePoint {
    /// Seconds since the run started, at the generation's end.
    pub seconds: f64,
    /// Environment steps of the scoring rollouts so far.
    pub env_steps: u64,
    /// The held-out return of the generation's best genome.
    pub held_out: f64,
    /// The best training return of the generation.
    pub best_training: f64,
    /// The search's state after the generation (its step size, …).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub state: Vec<(String, f64)>,
}

/// One run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunLog {
    /// The run's seed.
    pub seed: u64,
    /// Its length.
    pub seconds: f64,
    /// The generation that reached the target return, if one did.
    pub solved_generation: Option<usize>,
    /// The best held-out return of any generation's best genome.
    pub best_held_out: f64,
    /// The mean return of the run's best controller (the one chosen on
    /// the held-out episodes) on fresh test episodes no choice has seen,
    /// if it was tested.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub test_return: Option<f64>,
    /// Every generation.
    pub curve: Vec<CurvePoint>,
}

impl RunLog {
    /// The log of `result`, the run of `seed`.
    pub fn new<G: PolicyGenome>(seed: u64, result: &ControlResult<G>) -> Self {
        let curve: Vec<CurvePoint> = result
            .history
            .iter()
            .zip(&result.held_out_returns)
            .zip(&result.env_steps)
            .zip(
                result
                    .summaries
                    .iter()
                    .chain(std::iter::repeat(&Vec::new())),
            )
            .map(|(((h, &held_out), &env_steps), state)| CurvePoint {
                seconds: h.elapsed_seconds,
                env_steps,
                held_out,
                best_training: h.best_fitness,
                state: state.clone(),
            })
            .collect();
        Self {
            seed,
            seconds: curve.last().map_or(0.0, |p| p.seconds),
            solved_generation: result.solved_at,
            best_held_out: result.best_held_out().unwrap_or(f64::NEG_INFINITY),
            test_return: None,
            curve,
        }
    }

    /// The best training return of any generation (the paper's measure
    /// in its control figures).
    pub fn best_training(&self) -> f64 {
        self.curve
            .iter()
            .map(|p| p.best_training)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Runs of one setup.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainLog {
    /// The example's task name.
    pub task: String,
    /// The environment's gymnasium name.
    pub env: String,
    /// `plan` or `mlp`.
    pub policy: String,
    /// Hidden units per layer of an MLP policy.
    pub hidden: Vec<usize>,
    /// Genomes per generation.
    pub population: usize,
    /// The generation budget; `None` when the run had none (another
    /// budget bounded it).
    pub generations: Option<usize>,
    /// Episodes per genome per generation.
    pub episodes: usize,
    /// Held-out episodes each generation's best is judged on.
    pub held_out: u64,
    /// Fresh episodes each run's best controller is tested on at the end
    /// (0: none).
    #[serde(default)]
    pub test: u64,
    /// The target return, if any.
    pub target: Option<f64>,
    /// The runs.
    pub runs: Vec<RunLog>,
}
