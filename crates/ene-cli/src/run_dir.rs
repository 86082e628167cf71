//! A run directory: what `ene train --out DIR` leaves for a user.
//!
//! - `policy.ene`: the best controller of the runs (by held-out return),
//!   a [`PolicyFile`] with the task and how it was trained;
//! - `log.jsonl`: one JSON object a generation of every run ([`LogLine`]);
//! - `train.json`: the runs' [`TrainLog`] (the setup and every curve);
//! - `curve.png`: each run's held-out return against environment steps.
//!
//! Every file is written atomically.

use std::path::{Path, PathBuf};

use ene_control::{PolicyFile, PolicyTraining, TrainLog};
use ene_env::Environment;
use plan_plot::{LinePanel, Series, line_panels};
use serde::{Deserialize, Serialize};

use crate::error::CliError;
use crate::train::Trained;

/// One generation of one run, as `log.jsonl` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogLine {
    /// The run's seed.
    pub seed: u64,
    /// 0-based generation.
    pub generation: usize,
    /// Environment steps of the scoring rollouts so far.
    pub env_steps: u64,
    /// Seconds since the run started.
    pub seconds: f64,
    /// The generation's best training return.
    pub best_training: f64,
    /// The held-out return of the generation's answer.
    pub held_out: f64,
}

/// The files of a run directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunDir {
    dir: PathBuf,
}

impl RunDir {
    /// The run directory `dir`, created if missing.
    pub fn create(dir: &Path) -> Result<Self, CliError> {
        std::fs::create_dir_all(dir).map_err(CliError::io(dir))?;
        Ok(Self { dir: dir.into() })
    }

    /// Its best policy's file.
    pub fn policy(&self) -> PathBuf {
        self.dir.join("policy.ene")
    }

    /// Its generation log.
    pub fn log(&self) -> PathBuf {
        self.dir.join("log.jsonl")
    }

    /// Its runs' curves.
    pub fn train_log(&self) -> PathBuf {
        self.dir.join("train.json")
    }

    /// Its figure.
    pub fn curve(&self) -> PathBuf {
        self.dir.join("curve.png")
    }

    /// Writes every file of `runs` on `env` (trained with `strategy`,
    /// logged as `log`), `best` the policy kept.
    pub fn write<E: Environment>(
        &self,
        env: &E,
        strategy: &str,
        best: &Trained,
        runs: &[Trained],
        log: &TrainLog,
    ) -> Result<(), CliError> {
        let training = PolicyTraining {
            strategy: strategy.into(),
            seed: best.log.seed,
            generations: best.log.curve.len(),
            env_steps: best.log.curve.last().map_or(0, |p| p.env_steps),
            best_return: best.best_return,
            held_out_return: (log.held_out > 0).then_some(best.log.best_held_out),
        };
        PolicyFile::new(best.policy.clone(), env, training)?.save(&self.policy())?;
        let mut lines = String::new();
        for run in runs {
            for (generation, p) in run.log.curve.iter().enumerate() {
                let line = LogLine {
                    seed: run.log.seed,
                    generation,
                    env_steps: p.env_steps,
                    seconds: p.seconds,
                    best_training: p.best_training,
                    held_out: p.held_out,
                };
                lines += &json(&line)?;
                lines.push('\n');
            }
        }
        write(&self.log(), lines.as_bytes())?;
        let pretty = serde_json::to_vec_pretty(log).map_err(|e| CliError::Invalid {
            name: "log",
            reason: e.to_string(),
        })?;
        write(&self.train_log(), &pretty)?;
        self.draw(env.name(), log)
    }

    /// Draws each run's held-out curve.
    fn draw(&self, env: &str, log: &TrainLog) -> Result<(), CliError> {
        let series = log
            .runs
            .iter()
            .enumerate()
            .map(|(i, r)| Series {
                name: format!("seed {}", r.seed),
                points: r
                    .curve
                    .iter()
                    .map(|p| (p.env_steps as f64 / 1e6, p.held_out))
                    .collect(),
                colour: i,
            })
            .collect();
        let panel = LinePanel {
            caption: format!("{env}, {} policy", log.policy),
            x_label: "environment steps (millions)".into(),
            series,
            reference: log.target.map(|t| ("target".into(), t)),
            bands: Vec::new(),
        };
        let title = format!(
            "Held-out return ({} episodes) of each generation's answer",
            log.held_out
        );
        line_panels(&title, &[panel], 1, &self.curve()).map_err(|e| CliError::Invalid {
            name: "figure",
            reason: e.to_string(),
        })
    }
}

fn json(value: &impl Serialize) -> Result<String, CliError> {
    serde_json::to_string(value).map_err(|e| CliError::Invalid {
        name: "log",
        reason: e.to_string(),
    })
}

/// Writes `bytes` to `path` atomically.
pub fn write(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    plan_io::write_atomic(path, bytes).map_err(CliError::io(path))
}
