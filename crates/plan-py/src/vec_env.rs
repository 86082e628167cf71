//! Many native environments stepped at once (what `plan_ene.make_vec`
//! wraps as a gymnasium `VectorEnv`): one call steps every
//! sub-environment in Rust threads without the GIL, observations written
//! into one array, with gymnasium 1.x's next-step autoreset (a
//! sub-environment whose episode ended is reset by the next call, which
//! gives its first observation, reward 0 and neither flag).

use ene_env::{Action, ActionSpace, Environment, Step};
use numpy::ndarray::Array2;
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
};
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::envs::{new_env, space_tuple};
use crate::error::{PlanError, to_py};

/// The batch of one step: observations (`num_envs × dim`), rewards,
/// terminations, truncations.
type Batch<'py> = (
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// `num_envs` copies of a native task.
#[pyclass(module = "plan_ene._plan_ene")]
pub(crate) struct VecEnv {
    envs: Vec<Box<dyn Environment + Sync>>,
    space: ActionSpace,
    dim: usize,
    /// Row `i` is sub-environment `i`'s latest observation.
    obs: Vec<f32>,
    pool: rayon::ThreadPool,
}

#[pymethods]
impl VecEnv {
    /// `num_envs` sub-environments of the task `id`, stepped on `threads`
    /// threads (0: one per core).
    #[new]
    #[pyo3(signature = (id, num_envs, threads=0))]
    fn new(id: &str, num_envs: usize, threads: usize) -> PyResult<Self> {
        if num_envs == 0 {
            return Err(PlanError::new_err("num_envs must be at least 1"));
        }
        let envs = (0..num_envs)
            .map(|_| new_env(id))
            .collect::<PyResult<Vec<_>>>()?;
        let (space, dim) = (envs[0].action_space(), envs[0].observation_dim());
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| PlanError::new_err(format!("cannot start {threads} threads: {e}")))?;
        Ok(Self {
            envs,
            space,
            dim,
            obs: vec![0.0; num_envs * dim],
            pool,
        })
    }

    /// Sub-environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.envs.len()
    }

    /// Values per observation of one sub-environment.
    #[getter]
    fn observation_dim(&self) -> usize {
        self.dim
    }

    /// `("discrete", n, None)` or `("box", low, high)` of one
    /// sub-environment.
    #[getter]
    fn action_space(&self, py: Python<'_>) -> PyResult<(&'static str, Py<PyAny>, Py<PyAny>)> {
        space_tuple(py, &self.space)
    }

    /// Starts an episode in every sub-environment, `i` from `seeds[i]`;
    /// the first observations.
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seeds: PyReadonlyArray1<'py, u64>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let seeds = seeds.as_slice()?;
        self.check_len("seeds", seeds.len())?;
        let (envs, obs, dim, pool) = (&mut self.envs, &mut self.obs, self.dim, &self.pool);
        py.detach(|| {
            pool.install(|| {
                envs.par_iter_mut()
                    .zip(obs.par_chunks_mut(dim))
                    .zip(seeds)
                    .try_for_each(|((env, o), &seed)| env.reset(seed, o))
            })
        })
        .map_err(to_py)?;
        self.observations(py)
    }

    /// Steps every sub-environment with its row of `actions` (ints for a
    /// discrete task, `num_envs × dim` float32 for a continuous one), or,
    /// where `autoreset[i]`, resets it from `seeds[i]` instead.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
        autoreset: PyReadonlyArray1<'py, bool>,
        seeds: PyReadonlyArray1<'py, u64>,
    ) -> PyResult<Batch<'py>> {
        let (autoreset, seeds) = (autoreset.as_slice()?, seeds.as_slice()?);
        self.check_len("autoreset", autoreset.len())?;
        self.check_len("seeds", seeds.len())?;
        let n = self.envs.len();
        let actions = Actions::read(actions, &self.space, n)?;
        let (envs, obs, dim, pool) = (&mut self.envs, &mut self.obs, self.dim, &self.pool);
        let steps: Vec<Step> = py
            .detach(|| {
                pool.install(|| {
                    envs.par_iter_mut()
                        .zip(obs.par_chunks_mut(dim))
                        .enumerate()
                        .map(|(i, (env, o))| {
                            if autoreset[i] {
                                env.reset(seeds[i], o)?;
                                return Ok(Step {
                                    reward: 0.0,
                                    terminated: false,
                                    truncated: false,
                                });
                            }
                            env.step(actions.of(i), o)
                        })
                        .collect::<Result<Vec<_>, _>>()
                })
            })
            .map_err(to_py)?;
        Ok((
            self.observations(py)?,
            steps
                .iter()
                .map(|s| s.reward)
                .collect::<Vec<_>>()
                .into_pyarray(py),
            steps
                .iter()
                .map(|s| s.terminated)
                .collect::<Vec<_>>()
                .into_pyarray(py),
            steps
                .iter()
                .map(|s| s.truncated)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        ))
    }
}

impl VecEnv {
    fn check_len(&self, what: &str, len: usize) -> PyResult<()> {
        if len == self.envs.len() {
            Ok(())
        } else {
            Err(PlanError::new_err(format!(
                "{what} has {len} values for {} sub-environments",
                self.envs.len()
            )))
        }
    }

    fn observations<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let rows = Array2::from_shape_vec((self.envs.len(), self.dim), self.obs.clone())
            .map_err(|e| PlanError::new_err(e.to_string()))?;
        Ok(rows.into_pyarray(py))
    }
}

/// A step's actions, checked against the task's space.
enum Actions {
    Discrete(Vec<usize>),
    Continuous { values: Vec<f32>, width: usize },
}

impl Actions {
    fn read(actions: &Bound<'_, PyAny>, space: &ActionSpace, n: usize) -> PyResult<Self> {
        let wrong_len =
            |got: usize| PlanError::new_err(format!("{got} actions for {n} sub-environments"));
        match space {
            &ActionSpace::Discrete(k) => {
                let a: PyReadonlyArray1<'_, i64> = actions.extract().map_err(|_| {
                    PlanError::new_err("a discrete task takes a 1-D int64 array of actions")
                })?;
                let a = a.as_slice()?;
                if a.len() != n {
                    return Err(wrong_len(a.len()));
                }
                let actions = a
                    .iter()
                    .map(|&v| {
                        usize::try_from(v).ok().filter(|&v| v < k).ok_or_else(|| {
                            PlanError::new_err(format!("action {v} is not in 0..{k}"))
                        })
                    })
                    .collect::<PyResult<Vec<_>>>()?;
                Ok(Actions::Discrete(actions))
            }
            ActionSpace::Continuous { low, .. } => {
                let a: PyReadonlyArray2<'_, f32> = actions.extract().map_err(|_| {
                    PlanError::new_err("a continuous task takes a 2-D float32 array of actions")
                })?;
                let (rows, width) = (a.shape()[0], a.shape()[1]);
                if rows != n {
                    return Err(wrong_len(rows));
                }
                if width != low.len() {
                    return Err(PlanError::new_err(format!(
                        "actions of {width} values for a task of {}",
                        low.len()
                    )));
                }
                let values = a.as_array().iter().copied().collect::<Vec<f32>>();
                if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                    return Err(PlanError::new_err(format!("non-finite action value {v}")));
                }
                Ok(Actions::Continuous { values, width })
            }
        }
    }

    fn of(&self, i: usize) -> Action<'_> {
        match self {
            Actions::Discrete(a) => Action::Discrete(a[i]),
            Actions::Continuous { values, width } => {
                Action::Continuous(&values[i * width..(i + 1) * width])
            }
        }
    }
}
