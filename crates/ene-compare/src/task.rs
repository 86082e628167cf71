//! The tasks of a comparison: control tasks at an equal budget of
//! environment steps, classification at an equal budget of genome
//! evaluations, each judged on data it never trained on (held-out
//! episodes; the test split).

use std::num::NonZeroU64;

use ene_cli::TaskId;
use plan_fixtures::{Fixture, HeartSplit};

use crate::seeds::Seeds;

/// What a policy genome is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Policy {
    /// PLAN: one weight row per action output, no hidden layer.
    Plan,
    /// An MLP with 16 tanh hidden units.
    Mlp,
}

/// The data of a classification task.
#[derive(Debug, Clone, Copy)]
pub enum Data {
    /// A split of the paper's heart-disease data.
    Heart(HeartSplit),
    /// The 80/20 stratified split of seed 0.
    Fixture(Fixture),
}

/// One task and its budget.
#[derive(Debug, Clone, Copy)]
pub enum Kind {
    /// A classic control task, in-process.
    Control {
        /// A classic task (the comparison runs it in-process).
        env: TaskId,
        /// The policy every strategy searches.
        policy: Policy,
        /// gymnasium's solved threshold, over the held-out episodes.
        threshold: f64,
        /// ENE's population (the others have their own sizes).
        population: usize,
        /// Episodes per evaluation.
        episodes: usize,
        /// Environment steps of the search, every strategy.
        steps: u64,
    },
    /// A classification task, in-process.
    Classify {
        /// Its data.
        data: Data,
        /// ENE's population.
        population: usize,
        /// Genome evaluations, every strategy.
        evaluations: u64,
    },
    /// A task whose physics links a native library: run through `ene
    /// train` (a [`NativeTrainer`](crate::NativeTrainer), built with the
    /// engine).
    Native {
        /// `ene train`'s `--env`.
        task: TaskId,
        /// The return it counts as solved at.
        threshold: Option<f64>,
        /// ENE's population.
        population: usize,
        /// Episodes per evaluation.
        episodes: usize,
        /// Environment steps of the search, every strategy.
        steps: u64,
        /// Further arguments of `ene train`.
        extra: &'static [&'static str],
        /// At most this many seeds, if any cap (HalfCheetah's runs take
        /// 4–9 minutes each).
        seed_cap: Option<NonZeroU64>,
    },
}

/// A task of the comparison.
#[derive(Debug, Clone, Copy)]
pub struct Task {
    /// Its id in the report.
    pub id: &'static str,
    /// What it is and its budget.
    pub kind: Kind,
}

/// Every task, with ENE's population and episodes of reproduce-paper's
/// control rows (pop 50 × 3 episodes; Pendulum 100 × 10; Pusher 50 × 3
/// for 50 generations; LunarLander's PLAN setup, 300 × 3, raw
/// observations) and the paper's heart-disease budget (pop 100 × 100
/// generations).
pub const TASKS: [Task; 14] = [
    Task {
        id: "cartpole",
        kind: Kind::Control {
            env: TaskId::CartPole,
            policy: Policy::Plan,
            threshold: 475.0,
            population: 50,
            episodes: 3,
            steps: 1_500_000,
        },
    },
    Task {
        id: "acrobot",
        kind: Kind::Control {
            env: TaskId::Acrobot,
            policy: Policy::Plan,
            threshold: -100.0,
            population: 50,
            episodes: 3,
            steps: 1_500_000,
        },
    },
    Task {
        id: "mountaincar",
        kind: Kind::Control {
            env: TaskId::MountainCar,
            policy: Policy::Plan,
            threshold: 90.0,
            population: 50,
            episodes: 3,
            steps: 3_000_000,
        },
    },
    Task {
        id: "pendulum-mlp",
        kind: Kind::Control {
            env: TaskId::Pendulum,
            policy: Policy::Mlp,
            threshold: -200.0,
            population: 100,
            episodes: 10,
            steps: 20_000_000,
        },
    },
    Task {
        id: "pendulum-plan",
        kind: Kind::Control {
            env: TaskId::Pendulum,
            policy: Policy::Plan,
            threshold: -200.0,
            population: 100,
            episodes: 10,
            steps: 10_000_000,
        },
    },
    Task {
        id: "heart-0.2",
        kind: Kind::Classify {
            data: Data::Heart(HeartSplit::Test20),
            population: 100,
            evaluations: 10_000,
        },
    },
    Task {
        id: "heart-0.9",
        kind: Kind::Classify {
            data: Data::Heart(HeartSplit::Test90),
            population: 100,
            evaluations: 10_000,
        },
    },
    Task {
        id: "iris",
        kind: Kind::Classify {
            data: Data::Fixture(Fixture::Iris),
            population: 50,
            evaluations: 5_000,
        },
    },
    Task {
        id: "wine",
        kind: Kind::Classify {
            data: Data::Fixture(Fixture::Wine),
            population: 50,
            evaluations: 5_000,
        },
    },
    Task {
        id: "breast_cancer",
        kind: Kind::Classify {
            data: Data::Fixture(Fixture::BreastCancer),
            population: 50,
            evaluations: 5_000,
        },
    },
    Task {
        id: "digits",
        kind: Kind::Classify {
            data: Data::Fixture(Fixture::Digits),
            population: 50,
            evaluations: 5_000,
        },
    },
    Task {
        id: "pusher",
        kind: Kind::Native {
            task: TaskId::Pusher,
            threshold: None,
            population: 50,
            episodes: 3,
            steps: 750_000,
            extra: &[],
            seed_cap: None,
        },
    },
    // 5 M steps, the budget of ENE's LunarLander bar (200 on 100
    // held-out episodes within 5 M steps); it was 15 M.
    Task {
        id: "lunarlander-plan",
        kind: Kind::Native {
            task: TaskId::LunarLander,
            threshold: Some(200.0),
            population: 300,
            episodes: 3,
            steps: 5_000_000,
            extra: &["--normalize", "false"],
            seed_cap: None,
        },
    },
    // reproduce-paper's HalfCheetah-v5 row: PLAN, max-abs actions on raw
    // observations, pop 50 × 1 episode; 3000 is random search's bar.
    Task {
        id: "halfcheetah",
        kind: Kind::Native {
            task: TaskId::HalfCheetah,
            threshold: Some(3000.0),
            population: 50,
            episodes: 1,
            steps: 10_000_000,
            extra: &["--action-map", "max-abs", "--normalize", "false"],
            seed_cap: NonZeroU64::new(5),
        },
    },
];

/// The share of each budget `--quick` spends.
const QUICK_SHARE: u64 = 4;

impl Task {
    /// The threshold a control task is solved at.
    pub fn threshold(&self) -> Option<f64> {
        match self.kind {
            Kind::Control { threshold, .. } => Some(threshold),
            Kind::Native { threshold, .. } => threshold,
            Kind::Classify { .. } => None,
        }
    }

    /// The seeds it runs of the `seeds` asked for: the first of them up
    /// to its cap, if it has one.
    pub fn seeds(&self, seeds: Seeds) -> Seeds {
        match self.kind {
            Kind::Native { seed_cap, .. } => seeds.capped(seed_cap),
            _ => seeds,
        }
    }

    /// Whether it is scored on returns (a control task).
    pub fn is_control(&self) -> bool {
        !matches!(self.kind, Kind::Classify { .. })
    }

    /// The budget, for the report.
    pub fn budget(&self) -> String {
        match self.kind {
            Kind::Control {
                steps, episodes, ..
            }
            | Kind::Native {
                steps, episodes, ..
            } => format!("{steps} environment steps ({episodes} episodes an evaluation)"),
            Kind::Classify { evaluations, .. } => format!("{evaluations} evaluations"),
        }
    }

    /// What the score is.
    pub fn measure(&self) -> &'static str {
        match self.kind {
            Kind::Control { .. } | Kind::Native { .. } => "mean return over 10 held-out episodes",
            Kind::Classify { .. } => "test accuracy",
        }
    }

    /// What the x axis of its curve counts.
    pub fn x_label(&self) -> &'static str {
        if self.is_control() {
            "environment steps"
        } else {
            "genome evaluations"
        }
    }

    /// The task on a quarter of its budget: `--quick` checks that every
    /// strategy runs and reports, not how far it gets.
    pub fn quick(mut self) -> Task {
        match &mut self.kind {
            Kind::Control { steps, .. } | Kind::Native { steps, .. } => *steps /= QUICK_SHARE,
            Kind::Classify { evaluations, .. } => *evaluations /= QUICK_SHARE,
        }
        self
    }

    /// The budget on that axis.
    pub fn x_budget(&self) -> f64 {
        match self.kind {
            Kind::Control { steps, .. } | Kind::Native { steps, .. } => steps as f64,
            Kind::Classify { evaluations, .. } => evaluations as f64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quick_keeps_every_task_but_a_quarter_of_its_budget() {
        for task in TASKS {
            let quick = task.quick();
            assert_eq!(quick.id, task.id);
            assert_eq!(quick.x_budget() * 4.0, task.x_budget(), "{}", task.id);
            assert_eq!(quick.threshold(), task.threshold());
        }
    }
}
