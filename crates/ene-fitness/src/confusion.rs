//! Confusion matrix and per-class precision, recall and F1.

use serde::Serialize;

use crate::scores::Scored;

/// Counts of (true class, predicted class) pairs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ConfusionMatrix {
    n_classes: usize,
    /// Row-major: `counts[true · n_classes + predicted]`.
    counts: Vec<usize>,
}

/// Precision, recall and F1 of one class, and how many samples it has.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassReport {
    /// Of the samples predicted as this class, the share that are.
    pub precision: f64,
    /// Of the samples of this class, the share predicted as it.
    pub recall: f64,
    /// Harmonic mean of precision and recall (0 when both are 0).
    pub f1: f64,
    /// Samples whose true class is this one.
    pub support: usize,
}

impl ConfusionMatrix {
    /// Counts the argmax predictions of `scored` against its targets.
    pub fn from_scores(scored: &Scored<'_>) -> Self {
        let n = scored.n_classes();
        let mut counts = vec![0; n * n];
        for (p, &t) in scored.predicted().zip(scored.targets()) {
            counts[t * n + p] += 1;
        }
        Self {
            n_classes: n,
            counts,
        }
    }

    /// Number of classes.
    pub fn n_classes(&self) -> usize {
        self.n_classes
    }

    /// Samples of class `actual` predicted as `predicted`; `None` when
    /// either is not a class index (below [`ConfusionMatrix::n_classes`]),
    /// rather than another cell's count.
    pub fn count(&self, actual: usize, predicted: usize) -> Option<usize> {
        (actual < self.n_classes && predicted < self.n_classes)
            .then(|| self.cell(actual, predicted))
    }

    /// The count of a pair known to be in range.
    fn cell(&self, actual: usize, predicted: usize) -> usize {
        self.counts[actual * self.n_classes + predicted]
    }

    /// The rows (true classes) of counts.
    pub fn rows(&self) -> std::slice::ChunksExact<'_, usize> {
        self.counts.chunks_exact(self.n_classes)
    }

    /// Precision, recall and F1 for every class. A class never predicted has
    /// precision 0; a class with no samples has recall 0 (as scikit-learn's
    /// `zero_division=0`).
    pub fn per_class(&self) -> Vec<ClassReport> {
        (0..self.n_classes)
            .map(|c| {
                let tp = self.cell(c, c) as f64;
                let predicted: usize = (0..self.n_classes).map(|a| self.cell(a, c)).sum();
                let support: usize = (0..self.n_classes).map(|p| self.cell(c, p)).sum();
                let precision = ratio(tp, predicted as f64);
                let recall = ratio(tp, support as f64);
                ClassReport {
                    precision,
                    recall,
                    f1: ratio(2.0 * precision * recall, precision + recall),
                    support,
                }
            })
            .collect()
    }
}

fn ratio(num: f64, den: f64) -> f64 {
    if den > 0.0 { num / den } else { 0.0 }
}
