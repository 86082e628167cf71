//! A labelled data set: features, class indices and the class labels.

use crate::error::CoreError;
use crate::labels::{Classes, Label};
use crate::matrix::Matrix;

/// Features (samples × features), each sample's class index, and the class
/// labels the indices stand for. Construction checks that the data is
/// non-empty, finite and consistent, so models can trust it.
///
/// ```
/// use plan_core::{Dataset, Matrix};
/// let x = Matrix::from_rows(&[[1.0, 2.0], [3.0, 4.0], [5.0, 6.0]])?;
/// let data = Dataset::new(x, ["cat", "dog", "cat"])?;
/// assert_eq!(data.n_classes(), 2);
/// assert_eq!(data.targets(), &[0, 1, 0]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    x: Matrix,
    targets: Vec<usize>,
    classes: Classes,
    feature_names: Option<Vec<String>>,
}

impl Dataset {
    /// A data set from features and one label per sample.
    pub fn new<L: Into<Label>>(
        x: Matrix,
        labels: impl IntoIterator<Item = L>,
    ) -> Result<Self, CoreError> {
        let (classes, targets) = Classes::encode(labels.into_iter().map(Into::into));
        Self::from_indices(x, targets, classes)
    }

    /// A data set from features, class indices and the classes they index.
    pub fn from_indices(
        x: Matrix,
        targets: Vec<usize>,
        classes: Classes,
    ) -> Result<Self, CoreError> {
        check_labelled((x.rows(), x.cols()), &targets, &classes)?;
        x.check_finite()?;
        Ok(Self {
            x,
            targets,
            classes,
            feature_names: None,
        })
    }

    /// Names the features; an error when the count differs from the columns.
    pub fn with_feature_names(mut self, names: Vec<String>) -> Result<Self, CoreError> {
        if names.len() != self.x.cols() {
            return Err(CoreError::ShapeMismatch {
                what: "feature names",
                expected: self.x.cols(),
                found: names.len(),
            });
        }
        self.feature_names = Some(names);
        Ok(self)
    }

    /// The features.
    pub fn x(&self) -> &Matrix {
        &self.x
    }

    /// Each sample's class index.
    pub fn targets(&self) -> &[usize] {
        &self.targets
    }

    /// The classes the indices stand for.
    pub fn classes(&self) -> &Classes {
        &self.classes
    }

    /// Feature names, when given.
    pub fn feature_names(&self) -> Option<&[String]> {
        self.feature_names.as_deref()
    }

    /// Number of samples.
    pub fn n_samples(&self) -> usize {
        self.x.rows()
    }

    /// Number of features.
    pub fn n_features(&self) -> usize {
        self.x.cols()
    }

    /// Number of classes (of the encoding, whether or not all occur here).
    pub fn n_classes(&self) -> usize {
        self.classes.len()
    }

    /// Samples per class, by class index.
    pub fn class_counts(&self) -> Vec<usize> {
        class_counts(&self.targets, self.n_classes())
    }

    /// The samples at `indices`, in that order, keeping the class encoding
    /// and feature names, so train and test parts stay comparable.
    pub fn subset(&self, indices: &[usize]) -> Result<Self, CoreError> {
        let x = self.x.select_rows(indices)?;
        let targets = indices.iter().map(|&i| self.targets[i]).collect();
        let mut out = Self::from_indices(x, targets, self.classes.clone())?;
        out.feature_names.clone_from(&self.feature_names);
        Ok(out)
    }
}

/// Checks the shape (rows, columns) of a labelled data set: samples and features, one
/// class index below `classes.len()` per sample (the values' finiteness is
/// the caller's to check, in one pass of its own or block by block).
pub(crate) fn check_labelled(
    (rows, cols): (usize, usize),
    targets: &[usize],
    classes: &Classes,
) -> Result<(), CoreError> {
    if rows == 0 {
        return Err(CoreError::Empty("no samples"));
    }
    if cols == 0 {
        return Err(CoreError::Empty("no features"));
    }
    if targets.len() != rows {
        return Err(CoreError::ShapeMismatch {
            what: "labels per sample",
            expected: rows,
            found: targets.len(),
        });
    }
    if let Some(&bad) = targets.iter().find(|&&t| t >= classes.len()) {
        return Err(CoreError::ShapeMismatch {
            what: "class index below the number of classes",
            expected: classes.len(),
            found: bad,
        });
    }
    Ok(())
}

/// Samples per class of `targets` (each below `n_classes`).
pub(crate) fn class_counts(targets: &[usize], n_classes: usize) -> Vec<usize> {
    let mut counts = vec![0; n_classes];
    for &t in targets {
        counts[t] += 1;
    }
    counts
}
