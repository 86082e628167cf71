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
        if let Some((sample, &index)) = targets.iter().enumerate().find(|&(_, &t)| t >= n_classes) {
            return Err(FitnessError::ClassOutOfRange {
                sample,
                index,
                n_classes,
            });
        }
        // A non-short-circuit OR vectorises; the position is searched only
        // when there is something to find.
        if scores.iter().fold(false, |bad, v| bad | !v.is_finite()) {
            let position = scores.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(FitnessError::NonFinite {
                what: "scores",
                position,
                value: f64::from(scores[position]),
            });
        }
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
        self.rows().map(argmax)
    }
}

/// Index of the largest value, the first one on ties.
pub fn argmax(row: &[f32]) -> usize {
    let mut best = 0;
    for (i, &v) in row.iter().enumerate().skip(1) {
        if v > row[best] {
            best = i;
        }
    }
    best
}
