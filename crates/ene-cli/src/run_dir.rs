//! A run directory: what `ene train --out DIR` leaves for a user.
//!
//! - `policy.enepolicy`: the best controller of the runs so far (by held-out
//!   return), a [`PolicyFile`] with the task and how it was trained;
//! - `log.jsonl`: one JSON object a generation of every run ([`LogLine`]),
//!   the same bytes on any machine and after any resume;
//! - `times.jsonl`: the wall-clock seconds of each of those generations;
//! - `train.json`: the runs' [`TrainLog`] (the setup and every curve);
//! - `curve.png`: each run's held-out return against environment steps;
//! - `command.json`: the command's flags, and `checkpoint.ene`: every run
//!   so far ([`crate::checkpoint::Checkpoint`]), which `ene resume`
//!   continues from.
//!
//! Every file is written atomically, and all but `command.json` are
//! rewritten at each checkpoint, so a run killed at any moment leaves a
//! directory that is whole.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use ene_control::{PolicyFile, PolicyTraining, TrainLog};
use ene_env::Environment;
use plan_plot::{LinePanel, Series, line_panels};
use serde::{Deserialize, Serialize};

use crate::error::CliError;
use crate::train::{Trained, best_run};

/// One generation of one run, as `log.jsonl` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogLine {
    /// The run's seed.
    pub seed: u64,
    /// 0-based generation.
    pub generation: usize,
    /// Environment steps of the scoring rollouts so far.
    pub env_steps: u64,
    /// The generation's best training return.
    pub best_training: f64,
    /// The held-out return of the generation's answer.
    pub held_out: f64,
    /// The strategy's state after the generation, by name (ENE's `step`
    /// factor when it adapts its steps, CMA-ES's `sigma`, ARS's
    /// `theta_norm`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub state: BTreeMap<String, f64>,
}

/// When a generation of `log.jsonl` ended, as `times.jsonl` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeLine {
    /// The run's seed.
    pub seed: u64,
    /// 0-based generation.
    pub generation: usize,
    /// Seconds since the run started (across resumes).
    pub seconds: f64,
}

/// The files of a run directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunDir {
    dir: PathBuf,
}

impl RunDir {
    /// A new run directory `dir` (created if missing): an error, with
    /// nothing changed, if it holds a run already.
    pub fn create(dir: &Path) -> Result<Self, CliError> {
        let run = Self { dir: dir.into() };
        if run.command().exists() {
            return Err(CliError::Invalid {
                name: "--out",
                reason: format!(
                    "{} holds a run already: `ene resume {}` continues it",
                    dir.display(),
                    dir.display()
                ),
            });
        }
        std::fs::create_dir_all(dir).map_err(CliError::io(dir))?;
        Ok(run)
    }

    /// The run directory `dir`, which must hold a run.
    pub fn open(dir: &Path) -> Result<Self, CliError> {
        let run = Self { dir: dir.into() };
        if !run.command().is_file() || !run.checkpoint().is_file() {
            return Err(CliError::Invalid {
                name: "run directory",
                reason: format!(
                    "{} is not one (no command.json and checkpoint.ene in it)",
                    dir.display()
                ),
            });
        }
        Ok(run)
    }

    /// Its folder.
    pub fn path(&self) -> &Path {
        &self.dir
    }

    /// Its command's flags.
    pub fn command(&self) -> PathBuf {
        self.dir.join("command.json")
    }

    /// Its checkpoint.
    pub fn checkpoint(&self) -> PathBuf {
        self.dir.join("checkpoint.ene")
    }

    /// Its generations' wall-clock times.
    pub fn times(&self) -> PathBuf {
        self.dir.join("times.jsonl")
    }

    /// Its best policy's file.
    pub fn policy(&self) -> PathBuf {
        self.dir.join("policy.enepolicy")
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

    /// Writes the files of `runs` on `env` (trained with `strategy`,
    /// logged as `log`), the best of them the policy kept; the curve too
    /// if `draw`.
    pub fn write<E: Environment>(
        &self,
        env: &E,
        strategy: &str,
        runs: &[Trained],
        log: &TrainLog,
        draw: bool,
    ) -> Result<(), CliError> {
        let best = best_run(runs).ok_or(CliError::Invalid {
            name: "--seeds",
            reason: "no run to write".into(),
        })?;
        let training = PolicyTraining {
            strategy: strategy.into(),
            seed: best.log.seed,
            generations: best.log.curve.len(),
            env_steps: best.log.curve.last().map_or(0, |p| p.env_steps),
            best_return: best.best_return,
            held_out_return: (log.held_out > 0).then_some(best.log.best_held_out),
        };
        PolicyFile::new(best.policy.clone(), env, training)?.save(&self.policy())?;
        let (mut lines, mut times) = (String::new(), String::new());
        for run in runs {
            for (generation, p) in run.log.curve.iter().enumerate() {
                let seed = run.log.seed;
                let line = LogLine {
                    seed,
                    generation,
                    env_steps: p.env_steps,
                    best_training: p.best_training,
                    held_out: p.held_out,
                    state: p.state.iter().cloned().collect(),
                };
                lines += &json(&line)?;
                lines.push('\n');
                let time = TimeLine {
                    seed,
                    generation,
                    seconds: p.seconds,
                };
                times += &json(&time)?;
                times.push('\n');
            }
        }
        write(&self.log(), lines.as_bytes())?;
        write(&self.times(), times.as_bytes())?;
        let pretty = serde_json::to_vec_pretty(log).map_err(|e| CliError::Invalid {
            name: "log",
            reason: e.to_string(),
        })?;
        write(&self.train_log(), &pretty)?;
        if draw {
            self.draw(env.name(), log)?;
        }
        Ok(())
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
