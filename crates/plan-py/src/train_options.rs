//! The estimator's constructor parameters, as a dict, to ene-train's
//! checked `TrainParams` (and back: the Rust defaults the Python
//! signature must repeat, which a test compares).

use ene_train::{Mode, PlanOptions, TrainParams};
use plan_activations::Potentiation;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::{PlanError, to_py};
use crate::evolver_options::evolver_params;

/// The keys of a dict of training options: every option of `TrainParams`
/// for PLAN (the seed under scikit-learn's name, `random_state`).
const KEYS: [&str; 14] = [
    "mode",
    "activations",
    "population",
    "generations",
    "batch_fraction",
    "acc_impact",
    "loss_impact",
    "target_accuracy",
    "target_loss",
    "early_stop",
    "random_state",
    "standardize",
    "validation_fraction",
    "length_penalty",
];

/// Checked training parameters from `options` (absent keys: the Rust
/// defaults) and the evolver's from `evolver`.
pub(crate) fn train_params(
    options: &Bound<'_, PyDict>,
    evolver: Option<&Bound<'_, PyDict>>,
) -> PyResult<TrainParams<PlanOptions>> {
    let mut b = TrainParams::plan().evolver(evolver_params(evolver)?);
    let (mut acc, mut loss) = {
        let wals = TrainParams::plan().build().map_err(to_py)?.wals();
        (wals.acc_impact(), wals.loss_impact())
    };
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        if !KEYS.contains(&key.as_str()) {
            return Err(PlanError::new_err(format!(
                "unknown training option `{key}`; valid: {}",
                KEYS.join(", ")
            )));
        }
        if value.is_none() {
            // None is "not set": the option keeps its default (off).
            continue;
        }
        b = match key.as_str() {
            "mode" => b.mode(value.extract::<String>()?.parse::<Mode>().map_err(to_py)?),
            "activations" => b.potentiation(potentiation(&value)?),
            "population" => b.population(value.extract()?),
            "generations" => b.generations(value.extract()?),
            "batch_fraction" => b.batch_fraction(value.extract()?),
            "acc_impact" => {
                acc = value.extract()?;
                b
            }
            "loss_impact" => {
                loss = value.extract()?;
                b
            }
            "target_accuracy" => b.target_accuracy(value.extract()?),
            "target_loss" => b.target_loss(value.extract()?),
            "early_stop" => b.early_stop(value.extract()?),
            "random_state" => b.seed(value.extract()?),
            "standardize" => b.standardize(value.extract()?),
            "validation_fraction" => b.validation_fraction(value.extract()?),
            "length_penalty" => b.length_penalty(value.extract()?),
            _ => unreachable!("every key of KEYS has its arm"),
        };
    }
    b.impacts(acc, loss).build().map_err(to_py)
}

/// A potentiation from `"linear+tanh"` or a sequence of names.
pub(crate) fn potentiation(value: &Bound<'_, PyAny>) -> PyResult<Potentiation> {
    let text = match value.extract::<String>() {
        Ok(s) => s,
        Err(_) => value.extract::<Vec<String>>()?.join("+"),
    };
    text.parse().map_err(to_py)
}

/// The Rust defaults of every training option, keyed as [`train_params`]
/// reads them (`None` where an option is off).
#[pyfunction]
pub(crate) fn train_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let p = TrainParams::plan().build().map_err(to_py)?;
    let d = PyDict::new(py);
    d.set_item("mode", p.mode().name())?;
    d.set_item("activations", p.options().potentiation().to_string())?;
    d.set_item("population", p.population())?;
    d.set_item("generations", p.generations())?;
    d.set_item("batch_fraction", p.batch_fraction())?;
    d.set_item("acc_impact", p.wals().acc_impact())?;
    d.set_item("loss_impact", p.wals().loss_impact())?;
    d.set_item("target_accuracy", p.target_accuracy())?;
    d.set_item("target_loss", p.target_loss())?;
    d.set_item("early_stop", p.early_stop())?;
    d.set_item("random_state", p.seed())?;
    d.set_item("standardize", p.standardize())?;
    d.set_item("validation_fraction", p.validation_fraction())?;
    d.set_item("length_penalty", p.options().length_penalty())?;
    Ok(d)
}
