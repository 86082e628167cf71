//! The tasks by gymnasium's ids, and a fresh environment of one for any
//! work.

use std::path::Path;

use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_control::ActionMap;
use ene_env::Environment;
use serde::{Deserialize, Serialize};

use crate::engine::Engine;
use crate::error::TaskError;

/// A task, by its gymnasium id (with the `clap` feature, a value on a
/// command line: its [`TaskId::name`], or its [`TaskId::alias`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TaskId {
    /// CartPole-v1 (discrete).
    CartPole,
    /// Acrobot-v1 (discrete).
    Acrobot,
    /// MountainCarContinuous-v0.
    MountainCar,
    /// Pendulum-v1.
    Pendulum,
    /// HalfCheetah-v5 (MuJoCo).
    HalfCheetah,
    /// The paper's HalfCheetah: timestep 0.003 s; by default the
    /// reference's max-abs actions on raw observations and no activation
    /// additions (MuJoCo).
    HalfCheetahPaper,
    /// Pusher-v5 (MuJoCo).
    Pusher,
    /// Humanoid-v5 (MuJoCo).
    Humanoid,
    /// LunarLanderContinuous-v3 (Box2D).
    LunarLander,
}

#[cfg(feature = "clap")]
impl clap::ValueEnum for TaskId {
    fn value_variants<'a>() -> &'a [Self] {
        &TaskId::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()).alias(self.alias()))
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

    /// Its short lower-case name, which the command line takes too.
    pub fn alias(self) -> &'static str {
        match self {
            TaskId::CartPole => "cartpole",
            TaskId::Acrobot => "acrobot",
            TaskId::MountainCar => "mountaincar",
            TaskId::Pendulum => "pendulum",
            TaskId::HalfCheetah => "halfcheetah",
            TaskId::HalfCheetahPaper => "halfcheetah-paper",
            TaskId::Pusher => "pusher",
            TaskId::Humanoid => "humanoid",
            TaskId::LunarLander => "lunarlander",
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

    /// Runs `work` on a fresh environment of this task, MuJoCo's model
    /// files from its setup ([`ene_mujoco::setup_dir`]); an error when
    /// this build lacks the task's engine or the engine cannot start
    /// (MuJoCo without its setup).
    pub fn with_env<W: WithEnv>(self, work: W) -> Result<W::Output, TaskError> {
        self.with_env_in(&ene_mujoco::setup_dir(), work)
    }

    /// [`TaskId::with_env`], MuJoCo's model files from `mujoco_dir`'s
    /// `assets/` (gymnasium's own `envs/mujoco` folder is one such).
    pub fn with_env_in<W: WithEnv>(
        self,
        mujoco_dir: &Path,
        work: W,
    ) -> Result<W::Output, TaskError> {
        match self {
            TaskId::CartPole => Ok(work.run(CartPole::new())),
            TaskId::Acrobot => Ok(work.run(Acrobot::new())),
            TaskId::MountainCar => Ok(work.run(MountainCarContinuous::new())),
            TaskId::Pendulum => Ok(work.run(Pendulum::new())),
            TaskId::HalfCheetah | TaskId::HalfCheetahPaper | TaskId::Pusher | TaskId::Humanoid => {
                self.with_mujoco(mujoco_dir, work)
            }
            TaskId::LunarLander => self.with_box2d(work),
        }
    }

    #[cfg(feature = "mujoco")]
    fn with_mujoco<W: WithEnv>(self, dir: &Path, work: W) -> Result<W::Output, TaskError> {
        use ene_mujoco::{CheetahVariant, HalfCheetah, Humanoid, Pusher};
        Ok(match self {
            TaskId::HalfCheetahPaper => work.run(HalfCheetah::load(dir, CheetahVariant::Paper)?),
            TaskId::Pusher => work.run(Pusher::load(dir)?),
            TaskId::Humanoid => work.run(Humanoid::load(dir)?),
            _ => work.run(HalfCheetah::load(dir, CheetahVariant::V5)?),
        })
    }

    #[cfg(not(feature = "mujoco"))]
    fn with_mujoco<W: WithEnv>(self, _: &Path, _: W) -> Result<W::Output, TaskError> {
        Err(self.missing())
    }

    #[cfg(feature = "box2d")]
    fn with_box2d<W: WithEnv>(self, work: W) -> Result<W::Output, TaskError> {
        Ok(work.run(ene_box2d::LunarLander::new()))
    }

    #[cfg(not(feature = "box2d"))]
    fn with_box2d<W: WithEnv>(self, _: W) -> Result<W::Output, TaskError> {
        Err(self.missing())
    }

    /// The error for a task whose engine this build lacks.
    #[cfg(not(all(feature = "mujoco", feature = "box2d")))]
    fn missing(self) -> TaskError {
        TaskError::EngineMissing {
            task: self.name(),
            engine: self.engine().name(),
        }
    }

    /// The task whose gymnasium id is `name` (any case), if there is one.
    pub fn from_env_name(name: &str) -> Option<TaskId> {
        TaskId::ALL
            .into_iter()
            .find(|task| task.name().eq_ignore_ascii_case(name))
    }
}
