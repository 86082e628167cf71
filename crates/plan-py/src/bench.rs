//! The baseline of the binding's overhead benchmark
//! (`benches/peers/python_overhead.py`): the Rust API itself, timed inside
//! this module on the very numpy buffer the estimator reads (the same
//! memory, pages and cache state), so that the difference is the binding's
//! own cost.

use std::hint::black_box;
use std::time::Instant;

use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use plan_core::{Classes, CoreError, Label, PlanModel, PlanParams};
use pyo3::prelude::*;

use crate::arrays::view;
use crate::error::to_py;
use crate::train_options::potentiation;

/// Class indices and fit parameters, to time `PlanParams::fit_view` and
/// `PlanModel::predict_proba_view` with the argmax (the Rust API) on.
#[pyclass(module = "plan_ene._plan_ene", frozen)]
pub(crate) struct RustApiBench {
    targets: Vec<usize>,
    classes: Classes,
    params: PlanParams,
    model: PlanModel,
}

#[pymethods]
impl RustApiBench {
    /// Class indices `targets` (`0..n_classes`) of the samples `x`, fitted
    /// with `activations`, no scaler (as the criterion benchmark).
    #[new]
    fn new(
        x: PyReadonlyArray2<'_, f32>,
        targets: PyReadonlyArray1<'_, i64>,
        n_classes: i64,
        activations: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let classes = Classes::new((0..n_classes).map(Label::Int).collect()).map_err(to_py)?;
        let targets: Vec<usize> = targets
            .as_slice()?
            .iter()
            .map(|&t| usize::try_from(t).unwrap_or(usize::MAX))
            .collect();
        let params = PlanModel::params()
            .potentiation(potentiation(activations)?)
            .standardize(false)
            .build()
            .map_err(to_py)?;
        let model = params
            .fit_view(view(&x)?, &targets, classes.clone())
            .map_err(to_py)?;
        Ok(Self {
            targets,
            classes,
            params,
            model,
        })
    }

    /// Seconds of one `PlanParams::fit_view` of `x`.
    fn fit(&self, py: Python<'_>, x: PyReadonlyArray2<'_, f32>) -> PyResult<f64> {
        let x = view(&x)?;
        py.detach(|| {
            let t = Instant::now();
            black_box(self.params.fit_view(x, &self.targets, self.classes.clone()))?;
            Ok(t.elapsed().as_secs_f64())
        })
        .map_err(|e: CoreError| to_py(e))
    }

    /// Seconds of one `predict_proba_view` of `x` and its argmax per row
    /// (what `PLANClassifier.predict` returns, as class indices).
    fn predict(&self, py: Python<'_>, x: PyReadonlyArray2<'_, f32>) -> PyResult<f64> {
        let x = view(&x)?;
        py.detach(|| {
            let t = Instant::now();
            let p = self.model.predict_proba_view(x)?;
            let labels: Vec<usize> = p.iter_rows().map(plan_activations::argmax).collect();
            black_box(labels);
            Ok(t.elapsed().as_secs_f64())
        })
        .map_err(|e: CoreError| to_py(e))
    }
}
