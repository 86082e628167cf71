//! The native control tasks for Python: one environment stepped from
//! Python (what `plan_ene.envs` wraps in gymnasium's API), a whole
//! population's rollouts in Rust threads, and the Rust API's own training
//! loop to compare an ask/tell loop with.

use ene_classic::{Acrobot, CartPole, MountainCarContinuous, Pendulum};
use ene_control::{ControlParams, episode_seeds, rollout, train_control};
use ene_env::{Action, ActionSpace, Environment, Step};
use ene_train::Silent;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;

use crate::error::{PlanError, to_py};
use crate::population::{Genomes, Population};

/// The tasks, by gymnasium id.
pub(crate) const ENV_IDS: [&str; 4] = [
    "CartPole-v1",
    "Acrobot-v1",
    "MountainCarContinuous-v0",
    "Pendulum-v1",
];

fn unknown(id: &str) -> PyErr {
    PlanError::new_err(format!(
        "unknown environment `{id}`; native ones: {}",
        ENV_IDS.join(", ")
    ))
}

/// Runs `$body` with `$env` bound to a new task of gymnasium id `$id`.
macro_rules! with_env {
    ($id:expr, $env:ident => $body:expr) => {
        match $id {
            "CartPole-v1" => {
                let $env = CartPole::new();
                $body
            }
            "Acrobot-v1" => {
                let $env = Acrobot::new();
                $body
            }
            "MountainCarContinuous-v0" => {
                let $env = MountainCarContinuous::new();
                $body
            }
            "Pendulum-v1" => {
                let $env = Pendulum::new();
                $body
            }
            other => Err(unknown(other)),
        }
    };
}

/// `file`'s return on each episode of its task from `seeds`, natively:
/// what a Python loop acting with it should get.
pub(crate) fn policy_returns(file: &ene_control::PolicyFile, seeds: &[u64]) -> PyResult<Vec<f64>> {
    with_env!(file.task.name.as_str(), env => {
        let episodes = file.episodes(&env, seeds).map_err(to_py)?;
        Ok(episodes.iter().map(|e| e.total_return).collect())
    })
}

/// A new native task of gymnasium id `id`.
pub(crate) fn new_env(id: &str) -> PyResult<Box<dyn Environment + Sync>> {
    with_env!(id, env => Ok(Box::new(env)))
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
    let seeds = episode_seeds(seed, generation, episodes);
    let returns = with_env!(env_id, env => py.detach(|| match &population.genomes {
        Genomes::Plan(g) => rollout(&env, g, &seeds).map_err(to_py),
        Genomes::Mlp(g) => rollout(&env, g, &seeds).map_err(to_py),
        Genomes::Flat(_) => Err(PlanError::new_err(
            "flat genomes are no policies: roll out PLAN or MLP genomes",
        )),
    }))?;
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
    with_env!(env_id, env => {
        let result = py.detach(|| train_control(&env, &params, &mut Silent)).map_err(to_py)?;
        Ok(result.history.iter().map(|r| r.best_fitness).collect())
    })
}
