//! `ene play`: one episode of a policy, drawn.

use ene_control::{PolicyFile, SavedActor};
use ene_env::Environment;
use serde::Serialize;

use super::task_of;
use crate::cli::PlayCommand;
use crate::error::CliError;
use ene_tasks::WithEnv;

/// What `ene play` drew.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Played {
    /// The task.
    pub env: String,
    /// The episode's seed.
    pub seed: u64,
    /// Its return.
    pub total_return: f64,
    /// Its steps.
    pub steps: usize,
    /// Frames drawn.
    pub frames: usize,
}

/// `ene play`: one episode of the policy, drawn as the command asks.
pub fn play(cmd: &PlayCommand) -> Result<Played, CliError> {
    if cmd.gif.is_none() && cmd.png.is_none() {
        return Err(CliError::Invalid {
            name: "ene play",
            reason: "say what to draw: --gif FILE, --png FILE or both".into(),
        });
    }
    if cmd.every == Some(0) {
        return Err(CliError::Invalid {
            name: "--every",
            reason: "give at least 1 step".into(),
        });
    }
    let file = PolicyFile::load(&cmd.policy)?;
    let task = task_of(&file, &cmd.policy)?;
    task.with_env(PlayWork { file: &file, cmd })?
}

struct PlayWork<'a> {
    file: &'a PolicyFile,
    cmd: &'a PlayCommand,
}

impl WithEnv for PlayWork<'_> {
    type Output = Result<Played, CliError>;

    fn run<E: Environment + Clone + Sync + 'static>(self, mut env: E) -> Self::Output {
        self.file.check_task(&env)?;
        let cmd = self.cmd;
        let every = cmd.every.unwrap_or(env.max_steps().div_ceil(150).max(1));
        let mut obs = vec![0.0f32; env.observation_dim()];
        env.reset(cmd.seed, &mut obs)?;
        let scene = |env: &E| {
            env.scene().ok_or(CliError::Invalid {
                name: "ene play",
                reason: format!("{} cannot draw itself yet", env.name()),
            })
        };
        let mut frames = vec![(0, scene(&env)?)];
        let (mut total_return, mut steps) = (0.0, 0);
        let mut actor = SavedActor::new(&self.file.policy, env.action_space());
        while steps < env.max_steps() {
            let action = actor.act(&obs)?;
            let step = env.step(action, &mut obs)?;
            total_return += step.reward;
            steps += 1;
            let done = step.terminated || step.truncated;
            if steps % every == 0 || done {
                frames.push((steps, scene(&env)?));
            }
            if done {
                break;
            }
        }
        if let Some(path) = &cmd.gif {
            let scenes: Vec<_> = frames.iter().map(|(_, s)| s.clone()).collect();
            plan_plot::scene_gif(&scenes, path, cmd.width, cmd.frame_ms).map_err(plot)?;
        }
        if let Some(path) = &cmd.png {
            // Eight frames evenly from the first to the last.
            let (n, k) = (frames.len(), frames.len().min(8));
            let picked: Vec<(String, ene_env::Scene)> = (0..k)
                .map(|i| if k > 1 { i * (n - 1) / (k - 1) } else { 0 })
                .map(|i| (format!("step {}", frames[i].0), frames[i].1.clone()))
                .collect();
            plan_plot::scene_strip(&picked, path, 4, cmd.width / 2).map_err(plot)?;
        }
        Ok(Played {
            env: env.name().into(),
            seed: cmd.seed,
            total_return,
            steps,
            frames: frames.len(),
        })
    }
}

fn plot(e: plan_plot::PlotError) -> CliError {
    CliError::Invalid {
        name: "picture",
        reason: e.to_string(),
    }
}
