//! `ene train` and `ene resume`: the runs, kept in a run directory if
//! asked, resumed from its checkpoint.

use std::path::Path;

use ene_control::TrainLog;
use ene_env::Environment;
use serde::Serialize;

use super::pretty;
use crate::checkpoint::Checkpoint;
use crate::cli::TrainCommand;
use crate::error::CliError;
use crate::run_dir::{RunDir, write};
use crate::train::{Keeping, Verbosity, best_run};
use ene_tasks::WithEnv;

/// What `ene train` (or `ene resume`) did.
#[derive(Debug, Clone)]
pub struct TrainOutcome {
    /// Every run: setup and curves.
    pub log: TrainLog,
    /// The seed of the best run (by held-out return).
    pub best_seed: u64,
    /// Its best held-out return.
    pub best_held_out: f64,
}

/// The version of `command.json` this build writes and reads.
const COMMAND_VERSION: u32 = 1;

/// `command.json`: the flags of the command a run directory holds.
#[derive(Debug, Serialize, serde::Deserialize)]
struct SavedCommand {
    version: u32,
    command: TrainCommand,
}

/// `ene train`: every run, then the run directory (kept as the runs go),
/// the JSON log, as the command asks.
pub fn train(cmd: &TrainCommand) -> Result<TrainOutcome, CliError> {
    check(cmd)?;
    let dir = match &cmd.out {
        Some(out) => {
            let dir = RunDir::create(out)?;
            // The checkpoint first: a directory with command.json can
            // always be resumed, one without can be trained into again.
            Checkpoint::default().save(&dir.checkpoint())?;
            let saved = SavedCommand {
                version: COMMAND_VERSION,
                command: cmd.clone(),
            };
            write(&dir.command(), &pretty(&saved)?)?;
            Some(dir)
        }
        None => None,
    };
    cmd.env.with_env(TrainWork {
        cmd,
        dir: dir.as_ref(),
        checkpoint: Checkpoint::default(),
    })?
}

/// `ene resume DIR`: the run directory's command, continued from its
/// checkpoint; the runs it had finished are read back, not run again.
pub fn resume(dir: &Path, quiet: bool) -> Result<TrainOutcome, CliError> {
    let run = RunDir::open(dir)?;
    let bytes = std::fs::read(run.command()).map_err(CliError::io(run.command()))?;
    let saved: SavedCommand = serde_json::from_slice(&bytes).map_err(|e| CliError::Invalid {
        name: "run directory",
        reason: format!("{}: {e}", run.command().display()),
    })?;
    if saved.version != COMMAND_VERSION {
        return Err(CliError::Invalid {
            name: "run directory",
            reason: format!(
                "{} is of version {}; this `ene` reads version {COMMAND_VERSION}",
                run.command().display(),
                saved.version
            ),
        });
    }
    let mut cmd = saved.command;
    cmd.out = Some(dir.to_owned());
    cmd.quiet = quiet;
    check(&cmd)?;
    let checkpoint = Checkpoint::load(&run.checkpoint())?;
    cmd.env.with_env(TrainWork {
        cmd: &cmd,
        dir: Some(&run),
        checkpoint,
    })?
}

/// What a training command refuses before it starts.
fn check(cmd: &TrainCommand) -> Result<(), CliError> {
    if cmd.out.is_some() && cmd.train.held_out == 0 {
        return Err(CliError::Invalid {
            name: "--held-out",
            reason: "a run directory keeps the best policy by held-out return: give at least 1"
                .into(),
        });
    }
    if cmd.train.seeds == 0 {
        return Err(CliError::Invalid {
            name: "--seeds",
            reason: "give at least 1".into(),
        });
    }
    if cmd.checkpoint_every == 0 {
        return Err(CliError::Invalid {
            name: "--checkpoint-every",
            reason: "give at least 1 generation".into(),
        });
    }
    if cmd.checkpoint_seconds.is_nan() || cmd.checkpoint_seconds < 0.0 {
        return Err(CliError::Invalid {
            name: "--checkpoint-seconds",
            reason: format!("{} is not a number of seconds", cmd.checkpoint_seconds),
        });
    }
    Ok(())
}

struct TrainWork<'a> {
    cmd: &'a TrainCommand,
    dir: Option<&'a RunDir>,
    checkpoint: Checkpoint,
}

impl WithEnv for TrainWork<'_> {
    type Output = Result<TrainOutcome, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
        let cmd = self.cmd;
        let verbosity = if cmd.quiet {
            Verbosity::Quiet
        } else {
            Verbosity::Progress
        };
        let mut keeping = self.dir.map(|dir| {
            Keeping::new(
                dir,
                self.checkpoint,
                cmd.checkpoint_every,
                cmd.checkpoint_seconds,
            )
        });
        let task = cmd.env.name();
        let defaults = cmd.env.defaults();
        let runs = cmd
            .train
            .train_kept(&env, defaults, verbosity, task, keeping.as_mut())?;
        let log = cmd.train.log(
            task,
            env.name(),
            runs.iter().map(|t| t.log.clone()).collect(),
        );
        let best = best_run(&runs).ok_or(CliError::Invalid {
            name: "--seeds",
            reason: "give at least 1".into(),
        })?;
        if let Some(path) = &cmd.train.json {
            write(path, &pretty(&log)?)?;
        }
        Ok(TrainOutcome {
            best_seed: best.log.seed,
            best_held_out: best.log.best_held_out,
            log,
        })
    }
}
