//! The native control tasks for Python: one environment stepped from
//! Python (what `plan_ene.envs` wraps in gymnasium's API), a whole
//! population's rollouts in Rust threads, and the Rust API's own training
//! loop to compare an ask/tell loop with.

use std::path::PathBuf;
use std::sync::RwLock;

use ene_control::{ControlParams, PolicyFile, episode_seeds, rollout, train_control};
use ene_env::{Action, ActionSpace, Environment, Step};
use ene_tasks::{TaskId, WithEnv};
use ene_train::Silent;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;

use crate::error::{PlanError, to_py};
use crate::population::{Genomes, Population};

/// gymnasium's tasks (not the paper's HalfCheetah variant): each one's id,
/// engine, and whether this build has the engine (the classic tasks
/// always; LunarLander with Box2D built in, as in the wheel; the MuJoCo
/// tasks in the build that links MuJoCo).
pub(crate) fn tasks() -> Vec<(&'static str, &'static str, bool)> {
    TaskId::ALL
        .into_iter()
        .filter(|t| *t != TaskId::HalfCheetahPaper)
        .map(|t| (t.name(), t.engine().name(), t.engine().built_in()))
        .collect()
}

/// The tasks of this build, by gymnasium id.
pub(crate) fn env_ids() -> Vec<&'static str> {
    tasks()
        .into_iter()
        .filter_map(|(id, _, built_in)| built_in.then_some(id))
        .collect()
}

/// Where the MuJoCo tasks read gymnasium's model files (`assets/*.xml`):
/// set from Python (`plan_ene._native`) to the installed gymnasium's
/// `envs/mujoco`; unset, the workspace's setup.
static MUJOCO_DIR: RwLock<Option<PathBuf>> = RwLock::new(None);

/// Reads the MuJoCo tasks' model files from `dir`'s `assets/` from now on.
#[pyfunction]
pub(crate) fn set_mujoco_dir(dir: PathBuf) {
    *MUJOCO_DIR.write().unwrap_or_else(|e| e.into_inner()) = Some(dir);
}

/// Runs `work` on a fresh environment of the task of gymnasium id `id`
/// (a task whose engine this build lacks is ene-tasks' error that says so).
fn with_env<W: WithEnv>(id: &str, work: W) -> PyResult<W::Output> {
    let task = TaskId::from_env_name(id)
        .filter(|t| *t != TaskId::HalfCheetahPaper)
        .ok_or_else(|| {
            PlanError::new_err(format!(
                "unknown environment `{id}`; native ones: {}",
                env_ids().join(", ")
            ))
        })?;
    let dir = MUJOCO_DIR
        .read()
        .unwrap_or_else(|e| e.into_inner())
        .clone()
        .unwrap_or_else(ene_mujoco::setup_dir);
    task.with_env_in(&dir, work).map_err(to_py)
}

/// `file`'s return on each episode of its task from `seeds`, natively:
/// what a Python loop acting with it should get.
pub(crate) fn policy_returns(file: &PolicyFile, seeds: &[u64]) -> PyResult<Vec<f64>> {
    struct Returns<'a>(&'a PolicyFile, &'a [u64]);
    impl WithEnv for Returns<'_> {
        type Output = PyResult<Vec<f64>>;
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            let episodes = self.0.episodes(&env, self.1).map_err(to_py)?;
            Ok(episodes.iter().map(|e| e.total_return).collect())
        }
    }
    with_env(&file.task.name, Returns(file, seeds))?
}

/// A new native task of gymnasium id `id`.
pub(crate) fn new_env(id: &str) -> PyResult<Box<dyn Environment + Sync>> {
    struct Boxed;
    impl WithEnv for Boxed {
        type Output = Box<dyn Environment + Sync>;
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            Box::new(env)
        }
    }
    with_env(id, Boxed)
}

/// A task's actions as Python sees them: `("discrete", n, None)` or
/// `("box", low, high)`.
pub(crate) fn space_tuple(
    py: Python<'_>,
    space: &ActionSpace,
) -> PyResult<(&'static str, Py<PyAny>, Py<PyAny>)> {
    Ok(match space {
        ActionSpace::Discrete(n) => ("discrete", n.into_py_any(py)?, py.None()),
        ActionSpace::Continuous { low, high } => {
            ("box", low.into_py_any(py)?, high.into_py_any(py)?)
        }
    })
}

/// One native environment, stepped from Python.
#[pyclass(module = "plan_ene._plan_ene")]
pub(crate) struct Env {
    env: Box<dyn Environment + Sync>,
    /// The task's actions, read once (`step` checks every action against
    /// them).
    space: ActionSpace,
    obs: Vec<f32>,
}

#[pymethods]
impl Env {
    #[new]
    fn new(id: &str) -> PyResult<Self> {
        let env = new_env(id)?;
        let obs = vec![0.0; env.observation_dim()];
        let space = env.action_space();
        Ok(Self { env, space, obs })
    }

    /// The gymnasium id.
    #[getter]
    fn id(&self) -> &'static str {
        self.env.name()
    }

    /// Values per observation.
    #[getter]
    fn observation_dim(&self) -> usize {
        self.env.observation_dim()
    }

    /// Steps before truncation.
    #[getter]
    fn max_steps(&self) -> usize {
        self.env.max_steps()
    }

    /// `("discrete", n, None)` or `("box", low, high)`.
    #[getter]
    fn action_space(&self, py: Python<'_>) -> PyResult<(&'static str, Py<PyAny>, Py<PyAny>)> {
        space_tuple(py, &self.space)
    }

    /// Starts an episode from `seed`; the first observation.
    fn reset<'py>(&mut self, py: Python<'py>, seed: u64) -> PyResult<Bound<'py, PyArray1<f32>>> {
        self.env.reset(seed, &mut self.obs).map_err(to_py)?;
        Ok(self.obs.clone().into_pyarray(py))
    }

    /// Applies a discrete action (an int) or a continuous one (a float
    /// array); `(observation, reward, terminated, truncated)`.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<(Bound<'py, PyArray1<f32>>, f64, bool, bool)> {
        let step: Step = match &self.space {
            &ActionSpace::Discrete(n) => {
                let a: i64 = action.extract()?;
                let a = usize::try_from(a)
                    .map_err(|_| PlanError::new_err(format!("action {a} is not in 0..{n}")))?;
                self.env.step(Action::Discrete(a), &mut self.obs)
            }
            ActionSpace::Continuous { .. } => {
                let a: PyReadonlyArray1<'_, f32> = action.extract()?;
                let a = a.as_slice()?;
                if let Some(v) = a.iter().find(|v| !v.is_finite()) {
                    return Err(PlanError::new_err(format!("non-finite action value {v}")));
                }
                self.env.step(Action::Continuous(a), &mut self.obs)
            }
        }
        .map_err(to_py)?;
        Ok((
            self.obs.clone().into_pyarray(py),
            step.reward,
            step.terminated,
            step.truncated,
        ))
    }
}

/// The mean return of every genome of `population` (PLAN or MLP) on
/// `env_id` over the episodes of `episode_seeds(seed, generation,
/// episodes)`, the trainers' seeds; in Rust threads, without the GIL.
#[pyfunction]
#[pyo3(signature = (population, env_id, episodes=1, seed=0, generation=0))]
pub(crate) fn rollout_returns<'py>(
    py: Python<'py>,
    population: &Population,
    env_id: &str,
    episodes: usize,
    seed: u64,
    generation: u64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    struct Rollout<'a> {
        population: &'a Genomes,
        seeds: Vec<u64>,
    }
    impl WithEnv for Rollout<'_> {
        type Output = PyResult<Vec<f64>>;
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            match self.population {
                Genomes::Plan(g) => rollout(&env, g, &self.seeds).map_err(to_py),
                Genomes::Mlp(g) => rollout(&env, g, &self.seeds).map_err(to_py),
                Genomes::Flat(_) => Err(PlanError::new_err(
                    "flat genomes are no policies: roll out PLAN or MLP genomes",
                )),
            }
        }
    }
    let work = Rollout {
        population: &population.genomes,
        seeds: episode_seeds(seed, generation, episodes),
    };
    let returns = py.detach(|| with_env(env_id, work))??;
    Ok(returns.into_pyarray(py))
}

/// The episode seeds of a generation of a run (as the trainers play them).
#[pyfunction]
pub(crate) fn generation_seeds(seed: u64, generation: u64, episodes: usize) -> Vec<u64> {
    episode_seeds(seed, generation, episodes)
}

/// The best return of every generation of the Rust API's
/// `train_control` (PLAN policies) on `env_id`: what an ask/tell loop of
/// `Evolver.plan` with the same seed must reproduce.
#[pyfunction]
pub(crate) fn train_control_history(
    py: Python<'_>,
    env_id: &str,
    population: usize,
    generations: usize,
    episodes: usize,
    seed: u64,
) -> PyResult<Vec<f64>> {
    let params = ControlParams::builder()
        .population(population)
        .generations(generations)
        .episodes(episodes)
        .seed(seed)
        .build()
        .map_err(to_py)?;
    struct Train<'a>(&'a ControlParams);
    impl WithEnv for Train<'_> {
        type Output = PyResult<Vec<f64>>;
        fn run<E: Environment + Clone + Sync + 'static>(self, env: E) -> Self::Output {
            let result = train_control(&env, self.0, &mut Silent).map_err(to_py)?;
            Ok(result.history.iter().map(|r| r.best_fitness).collect())
        }
    }
    py.detach(|| with_env(env_id, Train(&params)))?
}
