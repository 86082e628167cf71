//! The PLAN model: fit by the cumulative rule, predict, update, reverse.

use plan_activations::Potentiation;

use crate::classifier::Classifier;
use crate::dataset::{Dataset, check_labelled, class_counts};
use crate::error::CoreError;
use crate::input::InputTransform;
use crate::labels::{Classes, Label};
use crate::matrix::{Matrix, MatrixRef};
use crate::products::{self, Output};
use crate::scaler::StandardScaler;
use crate::sparse::SparseMatrix;
use crate::sparse_products;

/// Checked hyper-parameters of a cumulative PLAN fit. Built by
/// [`PlanModel::params`] (or [`PlanParams::builder`]), as every parameter
/// set of the workspace is: an unchecked builder with documented defaults,
/// whose `build()` checks and returns this type.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanParams {
    potentiation: Potentiation,
    standardize: bool,
    auto_normalize: bool,
}

/// Unchecked hyper-parameters of a cumulative PLAN fit. Defaults: the
/// linear potentiation, standard scaling on, per-sample normalisation off.
/// [`PlanParamsBuilder::build`] checks them; [`PlanParamsBuilder::fit`]
/// checks and fits in one call.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanParamsBuilder {
    params: PlanParams,
}

impl Default for PlanParamsBuilder {
    fn default() -> Self {
        Self {
            params: PlanParams {
                potentiation: Potentiation::linear(),
                standardize: true,
                auto_normalize: false,
            },
        }
    }
}

impl PlanParamsBuilder {
    crate::setters! {
        /// The potentiation `A` applied to every (scaled) sample.
        potentiation: Potentiation => params.potentiation;

        /// Whether to fit a [`StandardScaler`] on the training data and apply it
        /// before the potentiation (default true).
        standardize: bool => params.standardize;

        /// Whether to divide each sample's `A(x)` by its max-abs (default false).
        /// The reference divides by the max-abs of the whole batch, which makes
        /// a prediction depend on the other samples; we do it per sample.
        auto_normalize: bool => params.auto_normalize;
    }

    /// Checks and returns the parameters. Every value a setter takes is
    /// valid by its type (a [`Potentiation`] is never empty), so this fails
    /// on nothing today; it is the one door all the same, so that a later
    /// option with a range is checked where the others are.
    pub fn build(self) -> Result<PlanParams, CoreError> {
        Ok(self.params)
    }

    /// [`PlanParamsBuilder::build`], then [`PlanParams::fit`].
    pub fn fit(&self, data: &Dataset) -> Result<PlanModel, CoreError> {
        self.clone().build()?.fit(data)
    }

    /// [`PlanParamsBuilder::build`], then [`PlanParams::fit_sparse`].
    pub fn fit_sparse(
        &self,
        x: &SparseMatrix,
        targets: &[usize],
        classes: Classes,
    ) -> Result<PlanModel, CoreError> {
        self.clone().build()?.fit_sparse(x, targets, classes)
    }
}

impl PlanParams {
    /// A builder from the defaults (the same as [`PlanModel::params`]).
    pub fn builder() -> PlanParamsBuilder {
        PlanParamsBuilder::default()
    }

    /// The potentiation.
    pub fn potentiation(&self) -> &Potentiation {
        &self.potentiation
    }

    /// Whether a standard scaler is fitted.
    pub fn standardize(&self) -> bool {
        self.standardize
    }

    /// Whether each sample's `A(x)` is divided by its max-abs.
    pub fn auto_normalize(&self) -> bool {
        self.auto_normalize
    }

    /// Fits by the cumulative rule: `W_raw = Yᵀ · A(X)`, `W = W_raw / max|W_raw|`.
    pub fn fit(&self, data: &Dataset) -> Result<PlanModel, CoreError> {
        // A data set was checked when it was made.
        let mut model = self.fit_checked(
            data.x().view(),
            data.targets(),
            data.classes().clone(),
            false,
        )?;
        model.feature_names = data.feature_names().map(<[String]>::to_vec);
        Ok(model)
    }

    /// [`PlanParams::fit`] on samples read in place (`x`), each sample's
    /// class index in `targets`, and the `classes` those index: what a
    /// binding over someone else's buffer calls. Checked as a [`Dataset`]
    /// is (shapes, indices, finite values).
    pub fn fit_view(
        &self,
        x: MatrixRef<'_>,
        targets: &[usize],
        classes: Classes,
    ) -> Result<PlanModel, CoreError> {
        check_labelled((x.rows(), x.cols()), targets, &classes)?;
        self.fit_checked(x, targets, classes, true)
    }

    /// [`PlanParams::fit`] on sparse samples (e.g. TF-IDF features), each
    /// sample's class index in `targets`, and the `classes` those index, in
    /// O(non-zeros + classes × features): no dense copy of `x` is made.
    /// The scaler's centring and any element-wise potentiation become a
    /// per-column constant for the entries not stored (so the model equals
    /// the dense fit of the same values, up to rounding); a potentiation
    /// that mixes a sample's features (`sglu`) is refused.
    ///
    /// ```
    /// use plan_core::{Classes, Label, PlanModel, SparseMatrix};
    /// // Word counts of four documents over the words "goal", "vote", "team".
    /// let x = SparseMatrix::from_csr(
    ///     4, 3, vec![0, 2, 3, 4, 6],
    ///     vec![0, 2, 1, 1, 0, 2], vec![2.0, 1.0, 3.0, 1.0, 1.0, 1.0],
    /// )?;
    /// let classes = Classes::new(vec![Label::from("sport"), Label::from("politics")])?;
    /// let model = PlanModel::params().fit_sparse(&x, &[0, 1, 1, 0], classes)?;
    /// assert_eq!(model.predict_indices_sparse(&x)?, [0, 1, 1, 0]);
    /// # Ok::<(), plan_core::CoreError>(())
    /// ```
    pub fn fit_sparse(
        &self,
        x: &SparseMatrix,
        targets: &[usize],
        classes: Classes,
    ) -> Result<PlanModel, CoreError> {
        check_labelled((x.rows(), x.cols()), targets, &classes)?;
        let n_classes = classes.len();
        let scaler = || StandardScaler::fit_sparse(x);
        self.fit_with(targets, classes, x.cols(), scaler, |raw, input| {
            sparse_products::add_class_sums(raw, input, x, targets, n_classes)
        })
    }

    /// The fit of checked shapes; the values are checked block by block
    /// when `check_finite`.
    fn fit_checked(
        &self,
        x: MatrixRef<'_>,
        targets: &[usize],
        classes: Classes,
        check_finite: bool,
    ) -> Result<PlanModel, CoreError> {
        let n_classes = classes.len();
        let scaler = || StandardScaler::fit_view(x);
        self.fit_with(targets, classes, x.cols(), scaler, |raw, input| {
            products::add_class_sums(raw, input, x, targets, n_classes, check_finite)
        })
    }

    /// The model whose raw sums `add_sums` writes (into zeros) through the
    /// input transform of this fit (with the scaler `fit_scaler` makes, if
    /// this fit standardises), after checking that the targets hold two
    /// classes or more.
    fn fit_with(
        &self,
        targets: &[usize],
        classes: Classes,
        n_features: usize,
        fit_scaler: impl FnOnce() -> Result<StandardScaler, CoreError>,
        add_sums: impl FnOnce(&mut [f32], &InputTransform) -> Result<(), CoreError>,
    ) -> Result<PlanModel, CoreError> {
        let present = class_counts(targets, classes.len())
            .iter()
            .filter(|&&n| n > 0)
            .count();
        if present < 2 {
            let only = targets.first().and_then(|&t| classes.label(t)).cloned();
            return Err(CoreError::SingleClass(only.unwrap_or(Label::Int(0))));
        }
        let scaler = self.standardize.then(fit_scaler).transpose()?;
        let input = InputTransform::new(self.potentiation.clone(), scaler, self.auto_normalize);
        let mut raw = Matrix::zeros(classes.len(), n_features)?;
        add_sums(raw.as_mut_slice(), &input)?;
        let mut model = PlanModel {
            input,
            weights: Matrix::zeros(raw.rows(), raw.cols())?,
            raw: Some(raw),
            classes,
            feature_names: None,
        };
        model.renormalize();
        Ok(model)
    }
}

/// A trained PLAN classifier: one weight row per class, one weight per input
/// feature, so `W[c][j]` says how much feature `j` (after potentiation)
/// speaks for class `c`.
///
/// ```
/// use plan_core::{Classifier, Dataset, Matrix, PlanModel, Label};
/// let x = Matrix::from_rows(&[[0.0, 1.0], [0.1, 0.9], [1.0, 0.0], [0.9, 0.2]])?;
/// let data = Dataset::new(x.clone(), ["b", "b", "a", "a"])?;
/// let model = PlanModel::params().fit(&data)?;
/// assert_eq!(model.predict(&x)?, ["b", "b", "a", "a"].map(Label::from));
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanModel {
    input: InputTransform,
    weights: Matrix,
    raw: Option<Matrix>,
    classes: Classes,
    feature_names: Option<Vec<String>>,
}

impl PlanModel {
    /// A builder of the fit's hyper-parameters from the defaults, to
    /// adjust and [`PlanParamsBuilder::fit`].
    pub fn params() -> PlanParamsBuilder {
        PlanParamsBuilder::default()
    }

    /// A cumulative model that has seen no data yet: zero raw sums for
    /// `classes` × `n_features`, ready for [`PlanModel::update`] chunk by
    /// chunk (a fit of data larger than memory). The scaler, if any, must
    /// already be known (e.g. from a streaming first pass).
    pub fn empty(
        input: InputTransform,
        classes: Classes,
        n_features: usize,
    ) -> Result<Self, CoreError> {
        if n_features == 0 {
            return Err(CoreError::Empty("no features"));
        }
        if classes.len() < 2 {
            let only = classes.labels().first().cloned().unwrap_or(Label::Int(0));
            return Err(CoreError::SingleClass(only));
        }
        input.check_features(n_features)?;
        let zeros = Matrix::zeros(classes.len(), n_features)?;
        Ok(Self {
            input,
            weights: zeros.clone(),
            raw: Some(zeros),
            classes,
            feature_names: None,
        })
    }

    /// A model from given weights (`n_classes × n_features`), e.g. an evolved
    /// genome or an imported matrix. It has no raw sums, so it cannot be
    /// [updated](PlanModel::update).
    pub fn from_weights(
        weights: Matrix,
        input: InputTransform,
        classes: Classes,
    ) -> Result<Self, CoreError> {
        if weights.rows() != classes.len() {
            return Err(CoreError::ShapeMismatch {
                what: "weight rows (one per class)",
                expected: classes.len(),
                found: weights.rows(),
            });
        }
        if weights.cols() == 0 {
            return Err(CoreError::Empty("no features"));
        }
        weights.check_finite()?;
        input.check_features(weights.cols())?;
        Ok(Self {
            input,
            weights,
            raw: None,
            classes,
            feature_names: None,
        })
    }

    /// A model from all its parts, as a model file holds them: the weights,
    /// the raw class sums they were normalised from (if the model is
    /// cumulative), the input transform and the classes. Checked as
    /// [`PlanModel::from_weights`] is, and the raw sums must have the
    /// weights' shape, be finite, and normalise to exactly these weights.
    pub fn from_parts(
        weights: Matrix,
        raw: Option<Matrix>,
        input: InputTransform,
        classes: Classes,
    ) -> Result<Self, CoreError> {
        let mut model = Self::from_weights(weights, input, classes)?;
        let Some(raw) = raw else {
            return Ok(model);
        };
        if (raw.rows(), raw.cols()) != (model.weights.rows(), model.weights.cols()) {
            return Err(CoreError::ShapeMismatch {
                what: "raw sums (the weights' shape)",
                expected: model.weights.len(),
                found: raw.len(),
            });
        }
        raw.check_finite()?;
        let given = model.weights.clone();
        model.raw = Some(raw);
        model.renormalize();
        if model.weights != given {
            return Err(CoreError::InvalidParameter {
                name: "weights",
                reason: "they are not the raw sums divided by their largest magnitude".into(),
            });
        }
        Ok(model)
    }

    /// Names the input features (for reports and explanations); an error
    /// when the count differs from the model's features.
    pub fn with_feature_names(mut self, names: Vec<String>) -> Result<Self, CoreError> {
        self.check_features(names.len())?;
        self.feature_names = Some(names);
        Ok(self)
    }

    /// Adds `data` to the raw class sums and renormalises. Because the raw
    /// sums are kept, `fit(A)` then `update(B)` equals `fit(A ∪ B)` (with the
    /// scaler of `A`: it is fitted once and then kept), bit for bit when `A`
    /// is a whole number of [`InputTransform::block_rows`] rows: the sums
    /// are added block by block in the same order. Labels of `data` must
    /// be classes of the model.
    pub fn update(&mut self, data: &Dataset) -> Result<(), CoreError> {
        let map: Vec<usize> = data
            .classes()
            .labels()
            .iter()
            .map(|l| self.classes.index_of(l))
            .collect::<Result<_, _>>()?;
        let targets: Vec<usize> = data.targets().iter().map(|&t| map[t]).collect();
        self.check_features(data.n_features())?;
        // A data set was checked when it was made.
        self.update_checked(data.x().view(), &targets, false)
    }

    /// [`PlanModel::update`] with samples read in place and each sample's
    /// index among the model's classes; checked as a [`Dataset`] is.
    pub fn update_view(&mut self, x: MatrixRef<'_>, targets: &[usize]) -> Result<(), CoreError> {
        self.check_features(x.cols())?;
        check_labelled((x.rows(), x.cols()), targets, &self.classes)?;
        self.update_checked(x, targets, true)
    }

    /// [`PlanModel::update`] with sparse samples and each sample's index
    /// among the model's classes, in O(non-zeros) as
    /// [`PlanParams::fit_sparse`] is.
    pub fn update_sparse(&mut self, x: &SparseMatrix, targets: &[usize]) -> Result<(), CoreError> {
        self.check_features(x.cols())?;
        check_labelled((x.rows(), x.cols()), targets, &self.classes)?;
        self.add_to_sums(|raw, input, k| sparse_products::add_class_sums(raw, input, x, targets, k))
    }

    fn update_checked(
        &mut self,
        x: MatrixRef<'_>,
        targets: &[usize],
        check_finite: bool,
    ) -> Result<(), CoreError> {
        self.add_to_sums(|raw, input, k| {
            products::add_class_sums(raw, input, x, targets, k, check_finite)
        })
    }

    /// Adds samples to the raw class sums with `add` (given the sums, the
    /// input transform and the number of classes), then renormalises; an
    /// error for a model that keeps no raw sums.
    fn add_to_sums(
        &mut self,
        add: impl FnOnce(&mut [f32], &InputTransform, usize) -> Result<(), CoreError>,
    ) -> Result<(), CoreError> {
        let raw = self.raw.as_mut().ok_or(CoreError::NotCumulative)?;
        add(raw.as_mut_slice(), &self.input, self.classes.len())?;
        self.renormalize();
        Ok(())
    }

    /// `W = W_raw / max|W_raw|`, or zeros when every raw sum is 0.
    fn renormalize(&mut self) {
        if let Some(raw) = &self.raw {
            let m = raw.max_abs();
            let inv = if m > 0.0 { 1.0 / m } else { 0.0 };
            for (w, r) in self.weights.as_mut_slice().iter_mut().zip(raw.as_slice()) {
                *w = r * inv;
            }
        }
    }

    /// Class scores `A(x) · Wᵀ`, one row per sample (no bias term).
    pub fn logits(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        self.logits_view(x.view())
    }

    /// [`PlanModel::logits`] of samples read in place.
    pub fn logits_view(&self, x: MatrixRef<'_>) -> Result<Matrix, CoreError> {
        self.check_features(x.cols())?;
        products::scores(&self.input, x, &self.weights, Output::Logits)
    }

    /// [`Classifier::predict_proba`] of samples read in place.
    pub fn predict_proba_view(&self, x: MatrixRef<'_>) -> Result<Matrix, CoreError> {
        self.check_features(x.cols())?;
        products::scores(&self.input, x, &self.weights, Output::Probabilities)
    }

    /// [`PlanModel::logits`] of sparse samples, in O(non-zeros × classes).
    pub fn logits_sparse(&self, x: &SparseMatrix) -> Result<Matrix, CoreError> {
        self.check_features(x.cols())?;
        sparse_products::scores(&self.input, x, &self.weights, Output::Logits)
    }

    /// [`Classifier::predict_proba`] of sparse samples.
    pub fn predict_proba_sparse(&self, x: &SparseMatrix) -> Result<Matrix, CoreError> {
        self.check_features(x.cols())?;
        sparse_products::scores(&self.input, x, &self.weights, Output::Probabilities)
    }

    /// [`Classifier::predict_indices`] of sparse samples (argmax of the
    /// logits, the first on ties).
    pub fn predict_indices_sparse(&self, x: &SparseMatrix) -> Result<Vec<usize>, CoreError> {
        Ok(self
            .logits_sparse(x)?
            .iter_rows()
            .map(plan_activations::argmax)
            .collect())
    }

    /// "What does this output look like": `x̂ = p · W` for an output vector
    /// `p` (one value per class), mapped back through the scaler to the
    /// data's units. For a one-hot `p` it is that class's weight row.
    pub fn reverse_predict(&self, p: &[f32]) -> Result<Vec<f32>, CoreError> {
        if p.len() != self.n_classes() {
            return Err(CoreError::ShapeMismatch {
                what: "output vector (one value per class)",
                expected: self.n_classes(),
                found: p.len(),
            });
        }
        let mut x = vec![0.0f32; self.n_features()];
        for (&pc, row) in p.iter().zip(self.weights.iter_rows()) {
            for (xi, &w) in x.iter_mut().zip(row) {
                *xi += pc * w;
            }
        }
        if let Some(s) = self.input.scaler() {
            s.inverse_transform_row(&mut x);
        }
        Ok(x)
    }

    /// [`PlanModel::reverse_predict`] of the one-hot vector of `label`.
    pub fn reverse_class(&self, label: &Label) -> Result<Vec<f32>, CoreError> {
        let mut p = vec![0.0; self.n_classes()];
        p[self.classes.index_of(label)?] = 1.0;
        self.reverse_predict(&p)
    }

    /// The normalised weights, `n_classes × n_features`.
    pub fn weights(&self) -> &Matrix {
        &self.weights
    }

    /// The raw class sums `Yᵀ · A(X)`, for a cumulative fit.
    pub fn raw_weights(&self) -> Option<&Matrix> {
        self.raw.as_ref()
    }

    /// The input side: potentiation, scaler, normalisation.
    pub fn input(&self) -> &InputTransform {
        &self.input
    }

    /// The potentiation.
    pub fn potentiation(&self) -> &Potentiation {
        self.input.potentiation()
    }

    /// Names of the input features, when the training data had them.
    pub fn feature_names(&self) -> Option<&[String]> {
        self.feature_names.as_deref()
    }

    /// Number of classes.
    pub fn n_classes(&self) -> usize {
        self.classes.len()
    }

    /// Number of input features.
    pub fn n_features(&self) -> usize {
        self.weights.cols()
    }

    fn check_features(&self, found: usize) -> Result<(), CoreError> {
        if found != self.n_features() {
            return Err(CoreError::ShapeMismatch {
                what: "features per sample",
                expected: self.n_features(),
                found,
            });
        }
        Ok(())
    }
}

impl Classifier for PlanModel {
    fn predict_proba(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        self.predict_proba_view(x.view())
    }

    fn classes(&self) -> &Classes {
        &self.classes
    }
}
