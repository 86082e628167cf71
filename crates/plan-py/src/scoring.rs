//! ENE's fitness of PLAN genomes on a data set (WALS of accuracy and
//! cross-entropy, as the trainers score them), for an evaluator that owns
//! the loop (`plan_ene.distributed`'s data-set evaluators).

use ene_fitness::{Scored, WalsWeights, accuracy, categorical_crossentropy, wals};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use plan_core::{Classes, InputTransform, Label, PlanModel};
use pyo3::prelude::*;
use rayon::prelude::*;

use crate::arrays::view;
use crate::error::{PlanError, to_py};
use crate::population::{Genomes, Population};

/// The fitness of every PLAN genome of `population` on samples `x`
/// (float32, C order, as the genomes see them: no scaler) with class
/// indices `targets` (`0..n_classes`): WALS of accuracy and cross-entropy
/// with the given impacts, the genomes in parallel.
#[pyfunction]
#[pyo3(signature = (population, x, targets, n_classes, acc_impact=0.9, loss_impact=0.1))]
pub(crate) fn plan_fitness<'py>(
    py: Python<'py>,
    population: &Population,
    x: PyReadonlyArray2<'py, f32>,
    targets: PyReadonlyArray1<'py, i64>,
    n_classes: i64,
    acc_impact: f64,
    loss_impact: f64,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let Genomes::Plan(genomes) = &population.genomes else {
        return Err(PlanError::new_err("plan_fitness scores PLAN genomes"));
    };
    let weights = WalsWeights::new(acc_impact, loss_impact).map_err(to_py)?;
    let classes = Classes::new((0..n_classes).map(Label::Int).collect()).map_err(to_py)?;
    let targets: Vec<usize> = targets
        .as_slice()?
        .iter()
        .map(|&t| usize::try_from(t).ok().filter(|&t| t < classes.len()))
        .collect::<Option<_>>()
        .ok_or_else(|| {
            PlanError::new_err(format!("targets must be class indices below {n_classes}"))
        })?;
    let x = view(&x)?;
    if targets.len() != x.rows() {
        return Err(PlanError::new_err(format!(
            "{} targets for {} samples",
            targets.len(),
            x.rows()
        )));
    }
    let fitness = py
        .detach(|| {
            genomes
                .par_iter()
                .map(|g| {
                    let input = InputTransform::new(g.potentiation(), None, false);
                    let model =
                        PlanModel::from_weights(g.weights().clone(), input, classes.clone())
                            .map_err(|e| e.to_string())?;
                    let proba = model.predict_proba_view(x).map_err(|e| e.to_string())?;
                    let scored = Scored::new(&targets, proba.as_slice(), classes.len())
                        .map_err(|e| e.to_string())?;
                    Ok(wals(
                        accuracy(&scored),
                        categorical_crossentropy(&scored),
                        weights,
                    ))
                })
                .collect::<Result<Vec<f64>, String>>()
        })
        .map_err(PlanError::new_err)?;
    Ok(fitness.into_pyarray(py))
}
