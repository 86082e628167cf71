//! `ene bench` and `ene start-states`: throughput, and the held-out
//! episodes' start states.

use ene_control::ControlParams;
use ene_env::Environment;

use super::pretty;
use crate::cli::{BenchCommand, StartStatesCommand};
use crate::error::CliError;
use crate::run_dir::write;
use crate::throughput::{seconds_per_generation, steps_per_second};
use crate::train_args::held_out_range;
use ene_tasks::WithEnv;

/// `ene bench`: the number it measures.
pub fn bench(cmd: &BenchCommand, threads: usize) -> Result<f64, CliError> {
    match cmd {
        BenchCommand::Steps {
            env,
            seconds,
            policy,
        } => {
            struct Steps(f64, usize, crate::throughput::BenchPolicy);
            impl WithEnv for Steps {
                type Output = Result<f64, CliError>;
                fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
                    Ok(steps_per_second(&env, self.0, self.1, self.2)?)
                }
            }
            env.with_env(Steps(*seconds, threads, *policy))?
        }
        BenchCommand::Generation {
            env,
            generations,
            population,
            episodes,
            normalize,
            action_map,
        } => {
            let params = ControlParams::builder()
                .population(*population)
                .episodes(*episodes)
                .generations(*generations)
                .normalize_observations(normalize.unwrap_or(false))
                .action_map(action_map.map())
                .build()?;
            struct Generation(ControlParams);
            impl WithEnv for Generation {
                type Output = Result<f64, CliError>;
                fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
                    Ok(seconds_per_generation(&env, &self.0)?)
                }
            }
            env.with_env(Generation(params))?
        }
    }
}

/// `ene start-states`: the held-out episodes' start states.
pub fn start_states(cmd: &StartStatesCommand) -> Result<(), CliError> {
    struct States(u64);
    impl WithEnv for States {
        type Output = Result<Vec<Vec<f64>>, CliError>;
        fn run<E: Environment + Clone + Sync + 'static>(self, mut env: E) -> Self::Output {
            let mut obs = vec![0.0f32; env.observation_dim()];
            held_out_range(self.0)
                .map(|seed| {
                    env.reset(seed, &mut obs)?;
                    Ok(env.state())
                })
                .collect()
        }
    }
    let states = cmd.env.with_env(States(cmd.held_out))??;
    write(&cmd.out, &pretty(&states)?)
}
