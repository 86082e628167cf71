//! A policy file in Python: load what `ene train` kept and act with it in
//! any loop, gymnasium's included, as the Rust side acts.

use ene_control::{PolicyFile, SavedActor};
use ene_env::Action;
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::IntoPyObjectExt;
use pyo3::prelude::*;

use crate::error::to_py;

/// A trained controller from a policy file (`Policy.load(path)`): its
/// observation normaliser, features and action map as trained.
#[pyclass(module = "plan_ene._plan_ene")]
pub(crate) struct Policy {
    file: PolicyFile,
    actor: SavedActor,
}

#[pymethods]
impl Policy {
    /// Loads and checks the policy file at `path`: a damaged, foreign or
    /// newer file raises `PlanError`.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        let file = PolicyFile::load(&path).map_err(to_py)?;
        let actor = SavedActor::new(&file.policy, file.task.action_space.clone());
        Ok(Self { file, actor })
    }

    /// The gymnasium id of the task it was trained for.
    #[getter]
    fn env_id(&self) -> &str {
        &self.file.task.name
    }

    /// Values per observation it reads.
    #[getter]
    fn observation_dim(&self) -> usize {
        self.file.task.observation_dim
    }

    /// The strategy it was trained with.
    #[getter]
    fn strategy(&self) -> &str {
        &self.file.training.strategy
    }

    /// Its return on each episode of its task from `seeds`, played in
    /// Rust (the wheel's native tasks: the classic four).
    fn returns(&self, seeds: Vec<u64>) -> PyResult<Vec<f64>> {
        crate::envs::policy_returns(&self.file, &seeds)
    }

    /// The action for one observation (a float32 array): an int for a
    /// discrete task, a float32 array within the bounds for a continuous
    /// one.
    fn act<'py>(
        &mut self,
        py: Python<'py>,
        obs: PyReadonlyArray1<'py, f32>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let obs = obs.as_slice()?;
        to_python(py, self.actor.act(obs).map_err(to_py)?)
    }
}

fn to_python<'py>(py: Python<'py>, action: Action<'_>) -> PyResult<Bound<'py, PyAny>> {
    match action {
        Action::Discrete(i) => i.into_bound_py_any(py),
        Action::Continuous(a) => Ok(a.to_vec().into_pyarray(py).into_any()),
    }
}
