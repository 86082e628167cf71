//! The native tasks (MuJoCo, Box2D): their runs go through `ene train`,
//! built with the task's engine by whoever can set the engine up (the
//! xtask), behind [`NativeTrainer`].

use ene_cli::Engine;
use ene_control::TrainLog;

use crate::error::CompareError;
use crate::run::{HELD_OUT, Point, Run};
use crate::seeds::Seeds;
use crate::strategy::Strategy;
use crate::task::{Kind, Task};

/// Runs `ene train` with a native engine.
pub trait NativeTrainer {
    /// Runs `ene train` with `args` on a build with `engine` and returns
    /// its log (`--json`); `Ok(Err(why))` when that engine cannot be had
    /// here, which skips the task.
    fn train(
        &mut self,
        engine: Engine,
        args: &[String],
    ) -> Result<Result<TrainLog, String>, CompareError>;
}

/// No native engine: every native task is skipped, saying so.
pub struct NoNatives;

impl NativeTrainer for NoNatives {
    fn train(
        &mut self,
        engine: Engine,
        _: &[String],
    ) -> Result<Result<TrainLog, String>, CompareError> {
        Ok(Err(format!("{engine:?} is not set up for this comparison")))
    }
}

/// `ene train`'s arguments for `strategy`'s runs on a native `task` on
/// `seeds` (up to the task's cap; without `--json`); `None` for an
/// in-process task or a strategy `ene train` cannot run.
pub fn train_args(task: &Task, strategy: Strategy, seeds: Seeds) -> Option<(Engine, Vec<String>)> {
    let Kind::Native {
        task: id,
        population,
        episodes,
        steps,
        extra,
        ..
    } = task.kind
    else {
        return None;
    };
    let mut args: Vec<String> = ["train", "--env", id.name(), "--policy", "plan"]
        .map(str::to_owned)
        .into();
    args.extend(strategy.train_flags()?);
    let seeds = task.seeds(seeds);
    let pairs = [
        ("--seeds", seeds.count().to_string()),
        ("--seed", seeds.first().to_string()),
        ("--population", population.to_string()),
        ("--episodes", episodes.to_string()),
        ("--held-out", HELD_OUT.to_string()),
        ("--steps", steps.to_string()),
    ];
    for (flag, value) in pairs {
        args.push(flag.into());
        args.push(value);
    }
    args.extend(extra.iter().map(|s| (*s).to_owned()));
    Some((id.engine(), args))
}

/// The runs of a native task's log: each generation's held-out return
/// against the steps spent.
pub fn runs_of(log: &TrainLog, threshold: Option<f64>) -> Vec<Run> {
    log.runs
        .iter()
        .map(|r| {
            let curve = r
                .curve
                .iter()
                .map(|p| Point {
                    evaluations: 0,
                    env_steps: Some(p.env_steps),
                    score: p.held_out,
                })
                .collect();
            Run::of(r.seed, curve, threshold, r.seconds)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::task::TASKS;

    #[test]
    fn a_native_task_runs_its_strategy_at_its_budget_and_an_in_process_one_does_not() {
        let seeds = Seeds::new(100, 20).unwrap();
        let pusher = TASKS.iter().find(|t| t.id == "pusher").unwrap();
        let (engine, args) = train_args(pusher, Strategy::Cmaes, seeds).unwrap();
        assert_eq!(engine, Engine::Mujoco);
        let joined = args.join(" ");
        assert!(joined.starts_with("train --env Pusher-v5 --policy plan --strategy cmaes"));
        assert!(joined.contains("--seeds 20 --seed 100 "), "{joined}");
        assert!(joined.contains("--steps 750000"), "{joined}");
        // HalfCheetah runs its first 5 of them.
        let cheetah = TASKS.iter().find(|t| t.id == "halfcheetah").unwrap();
        let (_, args) = train_args(cheetah, Strategy::Ene, seeds).unwrap();
        assert!(args.join(" ").contains("--seeds 5 --seed 100 "), "{args:?}");
        let cartpole = TASKS.iter().find(|t| t.id == "cartpole").unwrap();
        assert!(train_args(cartpole, Strategy::Cmaes, seeds).is_none());
        let ablation = Strategy::all(false)
            .into_iter()
            .find(|s| s.train_flags().is_none())
            .unwrap();
        assert!(train_args(pusher, ablation, seeds).is_none());
        // The default with one switch flipped runs as `--strategy ene`
        // with its flag.
        let flags = |s: Strategy| s.train_flags().unwrap().join(" ");
        assert_eq!(
            flags(Strategy::EneUnmirrored),
            "--strategy ene --mirrored false"
        );
        assert_eq!(flags(Strategy::EnePairwise), "--strategy ene --pairwise");
        assert_eq!(flags(Strategy::Ene), "--strategy ene");
    }

    /// Every ENE strategy that runs natively is, through `ene train`'s
    /// flags, the evolver it is in process.
    #[test]
    fn the_flags_of_a_strategy_make_its_evolver() {
        use clap::Parser;
        #[derive(Parser)]
        struct Flags {
            #[command(flatten)]
            train: ene_cli::TrainArgs,
        }
        let mut checked = 0;
        for s in Strategy::all(false) {
            let (Some(flags), Ok(ours)) = (s.train_flags(), s.evolver_params()) else {
                continue;
            };
            let parsed = Flags::parse_from(std::iter::once("train".to_owned()).chain(flags));
            let params = parsed.train.params(0, Default::default()).unwrap();
            assert_eq!(params.evolver(), &ours, "{}", s.id());
            checked += 1;
        }
        assert!(checked >= 6, "{checked} strategies checked");
    }
}
