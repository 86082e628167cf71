//! A multi-layer perceptron: the model ENE evolves when PLAN's single layer
//! is not the point of the experiment.

use plan_activations::Activation;

use crate::classifier::Classifier;
use crate::error::CoreError;
use crate::gemm;
use crate::input::InputTransform;
use crate::labels::Classes;
use crate::matrix::Matrix;
use crate::products::map_row_blocks;
use crate::scaler::StandardScaler;

/// Dense layers without bias (as the reference's MLP), one activation per
/// hidden layer, softmax output.
///
/// Layer `l` is a `units_l × inputs_l` matrix, so the first has the data's
/// features as columns and the last has one row per class, like PLAN's
/// weight matrix.
///
/// ```
/// use plan_activations::Activation;
/// use plan_core::{Classes, Classifier, Label, Matrix, MlpModel};
/// // 2 features → 3 hidden units (relu) → 2 classes.
/// let hidden = Matrix::from_rows(&[[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])?;
/// let output = Matrix::from_rows(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])?;
/// let classes = Classes::new(vec![Label::Int(0), Label::Int(1)])?;
/// let mlp = MlpModel::new(vec![hidden, output], vec![Activation::Relu], None, classes)?;
/// let x = Matrix::from_rows(&[[2.0, 0.0], [0.0, 2.0]])?;
/// assert_eq!(mlp.predict_indices(&x)?, vec![0, 1]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct MlpModel {
    layers: Vec<Matrix>,
    activations: Vec<Activation>,
    scaler: Option<StandardScaler>,
    classes: Classes,
}

impl MlpModel {
    /// A model of the given layers, checked: at least one layer, each
    /// layer's inputs equal to the previous layer's units, one output per
    /// class, one activation per hidden layer, finite weights.
    pub fn new(
        layers: Vec<Matrix>,
        activations: Vec<Activation>,
        scaler: Option<StandardScaler>,
        classes: Classes,
    ) -> Result<Self, CoreError> {
        let last = layers
            .last()
            .ok_or(CoreError::Empty("an MLP needs at least one layer"))?;
        if last.rows() != classes.len() {
            return Err(CoreError::ShapeMismatch {
                what: "output layer units (one per class)",
                expected: classes.len(),
                found: last.rows(),
            });
        }
        if activations.len() + 1 != layers.len() {
            return Err(CoreError::ShapeMismatch {
                what: "activations (one per hidden layer)",
                expected: layers.len() - 1,
                found: activations.len(),
            });
        }
        for pair in layers.windows(2) {
            if pair[1].cols() != pair[0].rows() {
                return Err(CoreError::ShapeMismatch {
                    what: "layer inputs (the previous layer's units)",
                    expected: pair[0].rows(),
                    found: pair[1].cols(),
                });
            }
        }
        if layers[0].cols() == 0 {
            return Err(CoreError::Empty("no features"));
        }
        for layer in &layers {
            layer.check_finite()?;
        }
        let input = InputTransform::new(plan_activations::Potentiation::linear(), scaler, false);
        input.check_features(layers[0].cols())?;
        Ok(Self {
            layers,
            activations,
            scaler: input.scaler().cloned(),
            classes,
        })
    }

    /// The weight matrices, input layer first.
    pub fn layers(&self) -> &[Matrix] {
        &self.layers
    }

    /// The activation of each hidden layer.
    pub fn activations(&self) -> &[Activation] {
        &self.activations
    }

    /// The input scaler, if any.
    pub fn scaler(&self) -> Option<&StandardScaler> {
        self.scaler.as_ref()
    }

    /// Number of input features.
    pub fn n_features(&self) -> usize {
        self.layers[0].cols()
    }

    /// Class scores of the output layer (before softmax).
    pub fn logits(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        self.forward(x, false)
    }

    fn forward(&self, x: &Matrix, softmax: bool) -> Result<Matrix, CoreError> {
        let f = self.n_features();
        if x.cols() != f {
            return Err(CoreError::ShapeMismatch {
                what: "features per sample",
                expected: f,
                found: x.cols(),
            });
        }
        let widest = self
            .layers
            .iter()
            .map(Matrix::rows)
            .max()
            .unwrap_or(0)
            .max(f);
        let c = self.classes.len();
        map_row_blocks(
            x.view(),
            c,
            InputTransform::block_rows(widest),
            || (Vec::new(), Vec::new()),
            |(h, z), raw, out| {
                let rows = raw.len() / f;
                h.clear();
                h.extend_from_slice(raw);
                if let Some(s) = &self.scaler {
                    s.transform_batch(h);
                }
                let mut width = f;
                for (l, layer) in self.layers.iter().enumerate() {
                    let units = layer.rows();
                    let dst: &mut [f32] = if l + 1 == self.layers.len() {
                        &mut out[..]
                    } else {
                        z.resize(rows * units, 0.0);
                        &mut z[..]
                    };
                    gemm::matmul_nt_unchecked(
                        dst,
                        &h[..rows * width],
                        layer.as_slice(),
                        rows,
                        width,
                        units,
                    );
                    if let Some(act) = self.activations.get(l) {
                        h.resize(rows * units, 0.0);
                        act.apply(z, units, h)?;
                        width = units;
                    }
                }
                if softmax {
                    plan_activations::softmax_rows(out, c);
                }
                Ok(())
            },
        )
    }
}

impl Classifier for MlpModel {
    fn predict_proba(&self, x: &Matrix) -> Result<Matrix, CoreError> {
        self.forward(x, true)
    }

    fn classes(&self) -> &Classes {
        &self.classes
    }
}
