//! What every classifier of this crate offers, written once.

use crate::error::CoreError;
use crate::labels::{Classes, Label};
use crate::matrix::Matrix;

/// A trained classifier: probabilities per class, from which the predicted
/// class indices and labels follow.
pub trait Classifier {
    /// One probability row per sample (softmax of the class scores).
    fn predict_proba(&self, x: &Matrix) -> Result<Matrix, CoreError>;

    /// The classes, in output order.
    fn classes(&self) -> &Classes;

    /// The predicted class index of each sample (argmax, the first on ties).
    fn predict_indices(&self, x: &Matrix) -> Result<Vec<usize>, CoreError> {
        Ok(self
            .predict_proba(x)?
            .iter_rows()
            .map(plan_activations::argmax)
            .collect())
    }

    /// The predicted label of each sample.
    fn predict(&self, x: &Matrix) -> Result<Vec<Label>, CoreError> {
        let classes = self.classes();
        Ok(self
            .predict_indices(x)?
            .into_iter()
            .filter_map(|i| classes.label(i).cloned())
            .collect())
    }
}
