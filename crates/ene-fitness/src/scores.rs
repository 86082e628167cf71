//! Row-major score matrices (samples × classes) checked against targets.

use crate::error::FitnessError;

/// A `n_samples × n_classes` matrix of scores or probabilities (row-major),
/// with the target class index of each sample, checked once so every metric
/// can trust the shapes.
#[derive(Debug, Clone, Copy)]
pub struct Scored<'a> {
    targets: &'a [usize],
    scores: &'a [f32],
    n_classes: usize,
}

impl<'a> Scored<'a> {
    /// Checks shapes, class indices and finiteness.
    pub fn new(
        targets: &'a [usize],
        scores: &'a [f32],
        n_classes: usize,
    ) -> Result<Self, FitnessError> {
        if targets.is_empty() || n_classes == 0 {
            return Err(FitnessError::Empty);
        }
        let expected = targets.len() * n_classes;
        if scores.len() != expected {
            return Err(FitnessError::ShapeMismatch {
                what: "scores",
                expected,
                found: scores.len(),
            });
        }
        check_targets(targets, n_classes)?;
        check_finite("scores", scores)?;
        Ok(Self {
            targets,
            scores,
            n_classes,
        })
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.targets.len()
    }

    /// Never true: construction refuses empty input.
    pub fn is_empty(&self) -> bool {
        self.targets.is_empty()
    }

    /// Number of classes.
    pub fn n_classes(&self) -> usize {
        self.n_classes
    }

    /// Target class of each sample.
    pub fn targets(&self) -> &'a [usize] {
        self.targets
    }

    /// The score rows, one per sample.
    pub fn rows(&self) -> std::slice::ChunksExact<'a, f32> {
        self.scores.chunks_exact(self.n_classes)
    }

    /// The predicted class of each sample (argmax; the first on ties, as
    /// numpy's `argmax`).
    pub fn predicted(&self) -> impl Iterator<Item = usize> + 'a {
        self.rows().map(plan_activations::argmax)
    }
}

/// An error for the first target that is not a class index below
/// `n_classes`.
pub(crate) fn check_targets(targets: &[usize], n_classes: usize) -> Result<(), FitnessError> {
    match targets.iter().enumerate().find(|&(_, &t)| t >= n_classes) {
        Some((sample, &index)) => Err(FitnessError::ClassOutOfRange {
            sample,
            index,
            n_classes,
        }),
        None => Ok(()),
    }
}

/// An error for the first NaN or infinity of `values` (named `what`). The
/// check is vectorised; the position is searched only when there is
/// something to find.
pub(crate) fn check_finite(what: &'static str, values: &[f32]) -> Result<(), FitnessError> {
    if plan_activations::all_finite(values) {
        return Ok(());
    }
    let position = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
    Err(FitnessError::NonFinite {
        what,
        position,
        value: f64::from(values[position]),
    })
}
