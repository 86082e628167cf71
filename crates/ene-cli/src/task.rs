//! The tasks `ene` knows, by gymnasium's names, and the engine each needs.

use clap::ValueEnum;
use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_control::ActionMap;
use ene_env::Environment;
use serde::{Deserialize, Serialize};

use crate::error::CliError;

/// A task: its gymnasium id is its name on the command line (any case;
/// the short lower-case names are aliases).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize, Deserialize)]
pub enum TaskId {
    /// CartPole-v1 (discrete).
    #[value(name = "CartPole-v1", alias = "cartpole")]
    CartPole,
    /// Acrobot-v1 (discrete).
    #[value(name = "Acrobot-v1", alias = "acrobot")]
    Acrobot,
    /// MountainCarContinuous-v0.
    #[value(name = "MountainCarContinuous-v0", alias = "mountaincar")]
    MountainCar,
    /// Pendulum-v1.
    #[value(name = "Pendulum-v1", alias = "pendulum")]
    Pendulum,
    /// HalfCheetah-v5 (MuJoCo).
    #[value(name = "HalfCheetah-v5", alias = "halfcheetah")]
    HalfCheetah,
    /// The paper's HalfCheetah: timestep 0.003 s; by default the
    /// reference's max-abs actions on raw observations and no activation
    /// additions (MuJoCo).
    #[value(name = "HalfCheetah-paper", alias = "halfcheetah-paper")]
    HalfCheetahPaper,
    /// Pusher-v5 (MuJoCo).
    #[value(name = "Pusher-v5", alias = "pusher")]
    Pusher,
    /// Humanoid-v5 (MuJoCo).
    #[value(name = "Humanoid-v5", alias = "humanoid")]
    Humanoid,
    /// LunarLanderContinuous-v3 (Box2D).
    #[value(name = "LunarLanderContinuous-v3", alias = "lunarlander")]
    LunarLander,
}

/// The physics a task runs on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// Written here in Rust: always available.
    Classic,
    /// MuJoCo 3.17.0, linked (the `mujoco` feature).
    Mujoco,
    /// Box2D, built in (the `box2d` feature).
    Box2d,
}

impl Engine {
    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Classic => "classic control",
            Engine::Mujoco => "MuJoCo",
            Engine::Box2d => "Box2D",
        }
    }

    /// Whether this build of `ene` has it.
    pub fn built_in(self) -> bool {
        match self {
            Engine::Classic => true,
            Engine::Mujoco => cfg!(feature = "mujoco"),
            Engine::Box2d => cfg!(feature = "box2d"),
        }
    }

    /// How to get an `ene` that has it.
    pub fn how_to_get(self) -> &'static str {
        match self {
            Engine::Classic => "",
            Engine::Mujoco | Engine::Box2d => {
                "install the `ene` that has it with `cargo xtask install-ene` (it fetches MuJoCo and cmake with pip, and builds Box2D with the C++ compiler)"
            }
        }
    }
}

/// A task's settings where the flags say nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TaskDefaults {
    /// The action map.
    pub action_map: ActionMap,
    /// Whether observations are normalised.
    pub normalize: bool,
    /// The probability of appending an activation (mutation and
    /// crossover).
    pub activation_add_prob: f64,
}

impl Default for TaskDefaults {
    fn default() -> Self {
        Self {
            action_map: ActionMap::Tanh,
            normalize: true,
            activation_add_prob: 0.5,
        }
    }
}

/// Work to do on a task's environment, whatever its type: what
/// [`TaskId::with_env`] hands the environment to.
pub trait WithEnv {
    /// What the work gives.
    type Output;
    /// Does the work on `env`.
    fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output;
}

impl TaskId {
    /// Every task, in `ene envs`' order.
    pub const ALL: [TaskId; 9] = [
        TaskId::CartPole,
        TaskId::Acrobot,
        TaskId::MountainCar,
        TaskId::Pendulum,
        TaskId::HalfCheetah,
        TaskId::HalfCheetahPaper,
        TaskId::Pusher,
        TaskId::Humanoid,
        TaskId::LunarLander,
    ];

    /// Its name on the command line (gymnasium's id).
    pub fn name(self) -> &'static str {
        match self {
            TaskId::CartPole => "CartPole-v1",
            TaskId::Acrobot => "Acrobot-v1",
            TaskId::MountainCar => "MountainCarContinuous-v0",
            TaskId::Pendulum => "Pendulum-v1",
            TaskId::HalfCheetah => "HalfCheetah-v5",
            TaskId::HalfCheetahPaper => "HalfCheetah-paper",
            TaskId::Pusher => "Pusher-v5",
            TaskId::Humanoid => "Humanoid-v5",
            TaskId::LunarLander => "LunarLanderContinuous-v3",
        }
    }

    /// The engine it runs on.
    pub fn engine(self) -> Engine {
        match self {
            TaskId::CartPole | TaskId::Acrobot | TaskId::MountainCar | TaskId::Pendulum => {
                Engine::Classic
            }
            TaskId::HalfCheetah | TaskId::HalfCheetahPaper | TaskId::Pusher | TaskId::Humanoid => {
                Engine::Mujoco
            }
            TaskId::LunarLander => Engine::Box2d,
        }
    }

    /// Its settings where the flags say nothing: the paper's HalfCheetah
    /// as the reference's script runs it, every other task normalised
    /// with `tanh` actions.
    pub fn defaults(self) -> TaskDefaults {
        match self {
            TaskId::HalfCheetahPaper => TaskDefaults {
                action_map: ActionMap::MaxAbs,
                normalize: false,
                activation_add_prob: 0.0,
            },
            _ => TaskDefaults::default(),
        }
    }

    /// Runs `work` on a fresh environment of this task; an error when this
    /// build lacks its engine or the engine cannot start (MuJoCo without
    /// its setup).
    pub fn with_env<W: WithEnv>(self, work: W) -> Result<W::Output, CliError> {
        match self {
            TaskId::CartPole => Ok(work.run(CartPole::new())),
            TaskId::Acrobot => Ok(work.run(Acrobot::new())),
            TaskId::MountainCar => Ok(work.run(MountainCarContinuous::new())),
            TaskId::Pendulum => Ok(work.run(Pendulum::new())),
            TaskId::HalfCheetah | TaskId::HalfCheetahPaper | TaskId::Pusher | TaskId::Humanoid => {
                self.with_mujoco(work)
            }
            TaskId::LunarLander => self.with_box2d(work),
        }
    }

    #[cfg(feature = "mujoco")]
    fn with_mujoco<W: WithEnv>(self, work: W) -> Result<W::Output, CliError> {
        use ene_mujoco::{HalfCheetah, Humanoid, Pusher};
        Ok(match self {
            TaskId::HalfCheetahPaper => work.run(HalfCheetah::paper()?),
            TaskId::Pusher => work.run(Pusher::new()?),
            TaskId::Humanoid => work.run(Humanoid::new()?),
            _ => work.run(HalfCheetah::new()?),
        })
    }

    #[cfg(not(feature = "mujoco"))]
    fn with_mujoco<W: WithEnv>(self, _: W) -> Result<W::Output, CliError> {
        Err(self.missing())
    }

    #[cfg(feature = "box2d")]
    fn with_box2d<W: WithEnv>(self, work: W) -> Result<W::Output, CliError> {
        Ok(work.run(ene_box2d::LunarLander::new()))
    }

    #[cfg(not(feature = "box2d"))]
    fn with_box2d<W: WithEnv>(self, _: W) -> Result<W::Output, CliError> {
        Err(self.missing())
    }

    /// The error for a task whose engine this build lacks.
    #[cfg(not(all(feature = "mujoco", feature = "box2d")))]
    fn missing(self) -> CliError {
        let engine = self.engine();
        CliError::EngineMissing {
            task: self.name(),
            engine: engine.name(),
            how: engine.how_to_get(),
        }
    }

    /// The task whose gymnasium name is `name` (as a policy file records
    /// it), if `ene` knows it.
    pub fn from_env_name(name: &str) -> Option<TaskId> {
        TaskId::from_str(name, true).ok()
    }
}
