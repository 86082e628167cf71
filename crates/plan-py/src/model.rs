//! `Model`: a PLAN model with its model file's metadata, what the Python
//! estimator holds. Fitting, updating and predicting read float32 arrays
//! in place and run with the GIL released (`py.detach`).

use std::borrow::Cow;
use std::path::{Path, PathBuf};

use ene_fitness::GenerationRecord;
use ene_train::{Mode, Silent, train_plan, train_plan_sparse};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1};
use plan_core::{Classes, Classifier, Dataset, InputTransform, PlanModel};
use plan_io::{ModelFile, Preprocessing, SavedModel, TrainingMetadata};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use crate::arrays::{Rows, to_numpy, with_rows};
use crate::error::{PlanError, to_py};
use crate::labels::{encode_ints, labels_of, reindex, to_py_label};
use crate::train_options::train_params;

/// A fitted PLAN model (weights, raw sums when cumulative, potentiation,
/// scaler, classes) and how it was trained.
#[pyclass(module = "plan_ene._plan_ene", frozen)]
pub(crate) struct Model {
    file: ModelFile,
    history: Vec<GenerationRecord>,
}

impl Model {
    fn plan(&self) -> &PlanModel {
        match &self.file.model {
            SavedModel::Plan(m) => m,
            // `of_file` lets only PLAN models in.
            SavedModel::Mlp(_) => unreachable!("a Model holds a PLAN model"),
        }
    }

    fn of_file(file: ModelFile) -> PyResult<Self> {
        match file.model {
            SavedModel::Plan(_) => Ok(Self {
                file,
                history: Vec::new(),
            }),
            SavedModel::Mlp(_) => Err(PlanError::new_err(
                "this model file holds an MLP; PLANClassifier loads PLAN models",
            )),
        }
    }

    /// A model trained here on arrays: its feature names, the CSV columns
    /// the CLI reads for it, how it was trained.
    fn trained(
        model: PlanModel,
        feature_names: Option<Vec<String>>,
        metadata: TrainingMetadata,
        history: Vec<GenerationRecord>,
    ) -> PyResult<Self> {
        let model = match feature_names {
            Some(names) => model.with_feature_names(names).map_err(to_py)?,
            None => model,
        };
        let columns = numeric_columns(&model)?;
        let mut file = ModelFile::new(SavedModel::Plan(model));
        file.preprocessing = Some(columns);
        file.metadata = metadata;
        Ok(Self { file, history })
    }

    fn with_plan(&self, model: PlanModel) -> Self {
        let mut file = self.file.clone();
        file.model = SavedModel::Plan(model);
        Self {
            file,
            history: self.history.clone(),
        }
    }
}

/// How the CLI reads a CSV for a model trained on arrays: one numeric
/// column per feature, named by the feature names (else `x0`, `x1`, …, as
/// scikit-learn names unnamed columns), nothing imputed.
fn numeric_columns(model: &PlanModel) -> PyResult<Preprocessing> {
    let names: Vec<String> = match model.feature_names() {
        Some(n) => n.to_vec(),
        None => (0..model.n_features()).map(|j| format!("x{j}")).collect(),
    };
    let target = ["target", "label", "y"]
        .into_iter()
        .find(|t| !names.iter().any(|n| n == t))
        .unwrap_or("_target");
    Preprocessing::numeric(&names, target).map_err(PlanError::new_err)
}

/// The classes and each sample's index among them: from `targets`
/// indexing `labels`, or (`labels` absent) from `targets` as the integer
/// labels themselves.
fn classes_of<'a>(
    labels: Option<&[Bound<'_, PyAny>]>,
    targets: &'a PyReadonlyArray1<'_, i64>,
) -> PyResult<(Classes, Cow<'a, [usize]>)> {
    let Some(labels) = labels else {
        return encode_ints(targets.as_slice()?);
    };
    let labels = labels_of(labels)?;
    let classes = Classes::new(labels.clone()).map_err(to_py)?;
    let targets = reindex(&labels, targets.as_slice()?, &classes)?;
    Ok((classes, Cow::Owned(targets)))
}

#[pymethods]
impl Model {
    /// Trains a model on `x` (float32, C order, read in place) and the
    /// samples' indices `targets` into `labels` (or, with `labels=None`,
    /// their integer labels), with the training `options` (see
    /// `train_defaults`) and `evolver` parameters.
    #[staticmethod]
    #[pyo3(signature = (x, targets, labels, options, evolver=None, feature_names=None))]
    fn fit(
        py: Python<'_>,
        x: &Bound<'_, PyAny>,
        targets: PyReadonlyArray1<'_, i64>,
        labels: Option<Vec<Bound<'_, PyAny>>>,
        options: &Bound<'_, PyDict>,
        evolver: Option<&Bound<'_, PyDict>>,
        feature_names: Option<Vec<String>>,
    ) -> PyResult<Self> {
        let (classes, targets) = classes_of(labels.as_deref(), &targets)?;
        let params = train_params(options, evolver)?;
        let mode = params.mode();
        let (model, history) = with_rows(py, x, |x| -> Result<_, String> {
            if mode == Mode::Cumulative {
                // The cumulative fit of ene-train's cumulative mode, on the
                // caller's buffer (dense) or the CSR arrays: no dense copy.
                let params = PlanModel::params()
                    .potentiation(params.options().potentiation().clone())
                    .standardize(params.standardize())
                    .build();
                let model = match x {
                    Rows::Dense(x) => params.and_then(|p| p.fit_view(x, &targets, classes)),
                    Rows::Sparse(x) => params.and_then(|p| p.fit_sparse(x, &targets, classes)),
                }
                .map_err(|e| e.to_string())?;
                return Ok((model, Vec::new()));
            }
            let trained = match x {
                Rows::Dense(x) => {
                    let data = Dataset::from_indices(x.to_matrix(), targets.into_owned(), classes)
                        .map_err(|e| e.to_string())?;
                    train_plan(&data, &params, &mut Silent)
                }
                // ENE on the CSR arrays, in O(non-zeros) a genome.
                Rows::Sparse(x) => train_plan_sparse(x, &targets, classes, &params, &mut Silent),
            }
            .map_err(|e| e.to_string())?;
            Ok((trained.model, trained.history))
        })?;
        let metadata = TrainingMetadata::of_run(mode.name(), params.seed(), &history);
        Self::trained(model, feature_names, metadata, history)
    }

    /// A cumulative model of `labels` for `x.shape[1]` features that has
    /// seen no data, its scaler fitted on `x` when `standardize` (the
    /// first call of `partial_fit`).
    #[staticmethod]
    #[pyo3(signature = (x, labels, activations, standardize, feature_names=None))]
    fn empty(
        py: Python<'_>,
        x: &Bound<'_, PyAny>,
        labels: Vec<Bound<'_, PyAny>>,
        activations: &Bound<'_, PyAny>,
        standardize: bool,
        feature_names: Option<Vec<String>>,
    ) -> PyResult<Self> {
        let classes = Classes::new(labels_of(&labels)?).map_err(to_py)?;
        let potentiation = crate::train_options::potentiation(activations)?;
        let model = with_rows(py, x, |x| {
            let scaler = standardize.then(|| x.scaler()).transpose()?;
            let input = InputTransform::new(potentiation, scaler, false);
            PlanModel::empty(input, classes, x.cols())
        })?;
        let metadata = TrainingMetadata {
            mode: Some(Mode::Cumulative.name().into()),
            ..TrainingMetadata::default()
        };
        Self::trained(model, feature_names, metadata, Vec::new())
    }

    /// The model after the exact update with `x` and its labels
    /// (`labels[targets[i]]`, each one of the model's classes).
    fn partial_fit(
        &self,
        py: Python<'_>,
        x: &Bound<'_, PyAny>,
        targets: PyReadonlyArray1<'_, i64>,
        labels: Vec<Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let labels = labels_of(&labels)?;
        let targets = reindex(&labels, targets.as_slice()?, self.plan().classes())?;
        let mut model = self.plan().clone();
        with_rows(py, x, |x| x.update(&mut model, &targets))?;
        Ok(self.with_plan(model))
    }

    /// Class probabilities, one row per sample, columns in `classes` order.
    fn predict_proba<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let p = with_rows(py, x, |x| x.proba(self.plan()))?;
        to_numpy(py, p)
    }

    /// The most probable class of each sample, as its index into
    /// `classes` (the first on ties, as numpy's argmax).
    fn predict_indices<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let indices = with_rows(py, x, |x| {
            let p = x.proba(self.plan())?;
            Ok::<_, plan_core::CoreError>(
                p.iter_rows()
                    .map(|row| plan_activations::argmax(row) as i64)
                    .collect::<Vec<i64>>(),
            )
        })?;
        Ok(indices.into_pyarray(py))
    }

    /// Class scores `A(x) · Wᵀ` before the softmax.
    fn logits<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let s = with_rows(py, x, |x| x.logits(self.plan()))?;
        to_numpy(py, s)
    }

    /// Writes the model file (checksummed, atomic), the CLI's format.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.detach(|| self.file.save(&path)).map_err(to_py)
    }

    /// Reads a model file written here or by the CLI; a damaged file or
    /// an MLP model is an error.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        Self::of_file(py.detach(|| ModelFile::load(&path)).map_err(to_py)?)
    }

    /// The model file's bytes (what pickling stores).
    fn to_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        Ok(PyBytes::new(py, &self.file.to_bytes().map_err(to_py)?))
    }

    /// Pickling: the model file's bytes.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
        let from_bytes = py.get_type::<Model>().getattr("from_bytes")?;
        Ok((from_bytes, (self.to_bytes(py)?,)))
    }

    /// A model from a model file's bytes.
    #[staticmethod]
    fn from_bytes(bytes: &[u8]) -> PyResult<Self> {
        Self::of_file(ModelFile::from_bytes(bytes, Path::new("<bytes>")).map_err(to_py)?)
    }

    /// The class labels, in the order of the probability columns.
    #[getter]
    fn classes<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.plan()
            .classes()
            .labels()
            .iter()
            .map(|l| to_py_label(py, l))
            .collect()
    }

    /// Input features per sample.
    #[getter]
    fn n_features(&self) -> usize {
        self.plan().n_features()
    }

    /// The features' names, when the training data had them.
    #[getter]
    fn feature_names(&self) -> Option<Vec<String>> {
        self.plan().feature_names().map(<[String]>::to_vec)
    }

    /// The normalised weights, `n_classes × n_features`.
    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        to_numpy(py, self.plan().weights().clone())
    }

    /// The potentiation, e.g. `"linear+tanh"`.
    #[getter]
    fn potentiation(&self) -> String {
        self.plan().potentiation().to_string()
    }

    /// The training mode recorded in the file, if any.
    #[getter]
    fn mode(&self) -> Option<String> {
        self.file.metadata.mode.clone()
    }

    /// One dict per generation of training (generation, best and mean
    /// fitness, accuracy, loss, potentiation length, seconds).
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.history
            .iter()
            .map(|r| {
                let d = PyDict::new(py);
                d.set_item("generation", r.generation)?;
                d.set_item("best_fitness", r.best_fitness)?;
                d.set_item("mean_fitness", r.mean_fitness)?;
                d.set_item("accuracy", r.accuracy)?;
                d.set_item("loss", r.loss)?;
                d.set_item("potentiation_len", r.potentiation_len)?;
                d.set_item("elapsed_seconds", r.elapsed_seconds)?;
                Ok(d)
            })
            .collect()
    }
}
