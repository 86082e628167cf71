//! # plan-py
//!
//! The Python package `plan_ene` (this crate is its native module,
//! `plan_ene._plan_ene`, built by maturin from `pyproject.toml`):
//!
//! - `PLANClassifier`, a scikit-learn estimator written in Python over
//!   `model::Model`: fit in every training mode, the exact `partial_fit`,
//!   probabilities, and the CLI's model files;
//! - `Evolver`, ENE's ask/tell over numpy (`evolver::Evolver`) for PLAN,
//!   MLP and flat genomes, whose populations (`population::Population`)
//!   show their weights as `(population, rows, cols)` arrays;
//! - `plan_ene.envs`, the native control tasks with gymnasium's API
//!   (`envs::Env`) and a whole population's rollouts in Rust threads;
//!   `plan_ene.make_vec`, many of them stepped at once in Rust threads
//!   (`vec_env::VecEnv`);
//! - `Policy`, a policy file of the `ene` command (`policy::Policy`).
//!
//! Inputs of float32 in C order are read in place, and every computation
//! runs with the GIL released. Its tests are in Python (`tests/`, pytest;
//! `cargo xtask test-python` builds the wheel into a venv and runs them),
//! since a Rust test binary of a module would need a shared libpython.
//!
//! ```text
//! >>> from plan_ene import PLANClassifier
//! >>> from sklearn.datasets import load_iris
//! >>> X, y = load_iris(return_X_y=True)
//! >>> PLANClassifier(mode="cumulative", activations="linear+tanh").fit(X, y).score(X, y) > 0.9
//! True
//! ```

use pyo3::prelude::*;

mod arrays;
mod bench;
mod envs;
mod error;
mod evolver;
mod evolver_options;
mod labels;
mod model;
mod policy;
mod population;
mod scoring;
mod train_options;
mod vec_env;

/// The native module.
#[pymodule]
fn _plan_ene(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("PlanError", m.py().get_type::<error::PlanError>())?;
    m.add("ENV_IDS", envs::env_ids())?;
    m.add("TASKS", envs::tasks())?;
    m.add("EVOLVER_KEYS", evolver_options::KEYS.to_vec())?;
    m.add_class::<model::Model>()?;
    m.add_class::<evolver::Evolver>()?;
    m.add_class::<population::Population>()?;
    m.add_class::<envs::Env>()?;
    m.add_class::<vec_env::VecEnv>()?;
    m.add_class::<policy::Policy>()?;
    m.add_class::<bench::RustApiBench>()?;
    m.add_function(wrap_pyfunction!(train_options::train_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(envs::rollout_returns, m)?)?;
    m.add_function(wrap_pyfunction!(envs::generation_seeds, m)?)?;
    m.add_function(wrap_pyfunction!(envs::train_control_history, m)?)?;
    m.add_function(wrap_pyfunction!(envs::set_mujoco_dir, m)?)?;
    m.add_function(wrap_pyfunction!(scoring::plan_fitness, m)?)?;
    Ok(())
}
