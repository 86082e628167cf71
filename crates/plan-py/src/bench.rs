//! The baseline of the binding's overhead benchmark
//! (`benches/peers/python_overhead.py`): the Rust API itself, timed inside
//! this module on a data set it holds, so that a PLANClassifier call and
//! the Rust call it wraps run in the same process, one after the other.

use std::hint::black_box;
use std::time::Instant;

use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use plan_core::{Classes, Classifier, Dataset, Label, PlanModel, PlanParams};
use pyo3::prelude::*;

use crate::arrays::view;
use crate::error::to_py;
use crate::train_options::potentiation;

/// A data set and a fitted model, to time `PlanParams::fit` and
/// `PlanModel::predict` (the Rust API) on.
#[pyclass(module = "plan_ene._plan_ene", frozen)]
pub(crate) struct RustApiBench {
    data: Dataset,
    params: PlanParams,
    model: PlanModel,
}

#[pymethods]
impl RustApiBench {
    /// `x` and class indices `targets` (`0..n_classes`), fitted with
    /// `activations`, no scaler (as the criterion benchmark).
    #[new]
    fn new(
        x: PyReadonlyArray2<'_, f32>,
        targets: PyReadonlyArray1<'_, i64>,
        n_classes: i64,
        activations: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let classes = Classes::new((0..n_classes).map(Label::Int).collect()).map_err(to_py)?;
        let targets = targets
            .as_slice()?
            .iter()
            .map(|&t| usize::try_from(t).unwrap_or(usize::MAX))
            .collect();
        let data = Dataset::from_indices(view(&x)?.to_matrix(), targets, classes).map_err(to_py)?;
        let params = PlanModel::params()
            .potentiation(potentiation(activations)?)
            .standardize(false)
            .build()
            .map_err(to_py)?;
        let model = params.fit(&data).map_err(to_py)?;
        Ok(Self {
            data,
            params,
            model,
        })
    }

    /// Seconds of one `PlanParams::fit` of the data set.
    fn fit(&self, py: Python<'_>) -> PyResult<f64> {
        py.detach(|| {
            let t = Instant::now();
            black_box(self.params.fit(black_box(&self.data)))?;
            Ok(t.elapsed().as_secs_f64())
        })
        .map_err(|e: plan_core::CoreError| to_py(e))
    }

    /// Seconds of one `Classifier::predict` of the data set's samples.
    fn predict(&self, py: Python<'_>) -> PyResult<f64> {
        py.detach(|| {
            let t = Instant::now();
            black_box(self.model.predict(black_box(self.data.x())))?;
            Ok(t.elapsed().as_secs_f64())
        })
        .map_err(|e: plan_core::CoreError| to_py(e))
    }
}
