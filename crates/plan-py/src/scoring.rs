//! ENE's fitness of PLAN genomes on a data set (WALS of accuracy and
//! cross-entropy, as the trainers score them), for an evaluator that owns
//! the loop (`plan_ene.distributed`'s data-set evaluators).

use ene_fitness::WalsWeights;
use ene_train::score_plan_genome;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use plan_core::{Classes, Label};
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
    // ene-train's one scoring of a PLAN genome: an overflowing genome
    // scores 0, as in the trainers, instead of failing the whole batch.
    let fitness = py
        .detach(|| {
            genomes
                .par_iter()
                .map(|g| {
                    score_plan_genome(g, x, &targets, &classes)
                        .map(|s| s.fitness(weights))
                        .map_err(|e| e.to_string())
                })
                .collect::<Result<Vec<f64>, String>>()
        })
        .map_err(PlanError::new_err)?;
    Ok(fitness.into_pyarray(py))
}
