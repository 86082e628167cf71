//! The paper's "selected feature count": the `k` features of the largest
//! chi-squared statistic, as scikit-learn's `SelectKBest(chi2, k)`.

use plan_core::SparseMatrix;
use serde::{Deserialize, Serialize};

use crate::error::TextError;

/// Each feature's chi-squared statistic against the classes (`targets`,
/// each below `n_classes`), as scikit-learn's `chi2`: the observed class
/// sums of the feature against those expected from the classes' shares,
/// `Σ_k (O_k − E_k)² / E_k`. A feature that is 0 everywhere has no
/// expected value and scores NaN, as there. Features must be non-negative
/// (counts, frequencies, TF-IDF).
///
/// ```
/// use plan_core::SparseMatrix;
/// // Feature 0 is only in class 0's documents, feature 1 in both alike.
/// let x = SparseMatrix::from_csr(4, 2, vec![0, 2, 4, 5, 6], vec![0, 1, 0, 1, 1, 1], vec![1.0; 6])?;
/// let scores = plan_text::chi2(&x, &[0, 0, 1, 1], 2)?;
/// assert_eq!(scores, [2.0, 0.0]);
/// # Ok::<(), plan_text::TextError>(())
/// ```
pub fn chi2(x: &SparseMatrix, targets: &[usize], n_classes: usize) -> Result<Vec<f64>, TextError> {
    if targets.len() != x.rows() {
        return Err(TextError::Core(plan_core::CoreError::ShapeMismatch {
            what: "labels per sample",
            expected: x.rows(),
            found: targets.len(),
        }));
    }
    if let Some(&bad) = targets.iter().find(|&&t| t >= n_classes) {
        return Err(TextError::Core(plan_core::CoreError::ShapeMismatch {
            what: "class index below the number of classes",
            expected: n_classes,
            found: bad,
        }));
    }
    let f = x.cols();
    let mut observed = vec![0.0f64; n_classes * f];
    let mut class_size = vec![0usize; n_classes];
    for (row, ((idx, vals), &k)) in x.iter_rows().zip(targets).enumerate() {
        class_size[k] += 1;
        for (&j, &v) in idx.iter().zip(vals) {
            if v < 0.0 {
                return Err(TextError::Negative {
                    row,
                    col: j as usize,
                    value: v,
                });
            }
            observed[k * f + j as usize] += f64::from(v);
        }
    }
    let mut feature_count = vec![0.0f64; f];
    for row in observed.chunks_exact(f) {
        for (c, o) in feature_count.iter_mut().zip(row) {
            *c += o;
        }
    }
    let n = x.rows() as f64;
    let mut scores = vec![0.0f64; f];
    for (row, &size) in observed.chunks_exact(f).zip(&class_size) {
        let share = size as f64 / n;
        for ((s, &o), &count) in scores.iter_mut().zip(row).zip(&feature_count) {
            let expected = share * count;
            *s += (o - expected) * (o - expected) / expected;
        }
    }
    Ok(scores)
}

/// The `k` features of the largest chi-squared statistic, kept in column
/// order; fitted once on training data and applied to any matrix of the
/// same features.
///
/// ```
/// use plan_core::SparseMatrix;
/// use plan_text::Chi2Selection;
/// let x = SparseMatrix::from_csr(4, 3, vec![0, 2, 4, 5, 6], vec![0, 1, 0, 1, 1, 2], vec![1.0; 6])?;
/// let selection = Chi2Selection::fit(&x, &[0, 0, 1, 1], 2, 1)?;
/// assert_eq!(selection.kept(), [0]);
/// assert_eq!(selection.transform(&x)?.cols(), 1);
/// # Ok::<(), plan_text::TextError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Chi2Selection {
    n_features: usize,
    kept: Vec<usize>,
}

impl Chi2Selection {
    /// Keeps the `k` (1 ≤ k ≤ features) best of [`chi2`]'s scores. As
    /// scikit-learn's `SelectKBest` does, a NaN score counts as the lowest,
    /// and among equal scores the later features are kept.
    pub fn fit(
        x: &SparseMatrix,
        targets: &[usize],
        n_classes: usize,
        k: usize,
    ) -> Result<Self, TextError> {
        if k == 0 || k > x.cols() {
            return Err(TextError::InvalidOption {
                name: "k",
                reason: format!("{k} features cannot be selected of {}", x.cols()),
            });
        }
        let scores = chi2(x, targets, n_classes)?;
        let clean = |s: f64| if s.is_nan() { f64::MIN } else { s };
        let mut order: Vec<usize> = (0..scores.len()).collect();
        // Ascending and stable: equal scores in column order, and the last
        // `k` are kept.
        order.sort_by(|&a, &b| clean(scores[a]).total_cmp(&clean(scores[b])));
        let mut kept = order.split_off(order.len() - k);
        kept.sort_unstable();
        Ok(Self {
            n_features: x.cols(),
            kept,
        })
    }

    /// A selection from its parts (a saved one), checked: at least one
    /// kept column, strictly increasing and below `n_features`.
    pub fn from_parts(n_features: usize, kept: Vec<usize>) -> Result<Self, TextError> {
        let bad = |reason: String| TextError::InvalidOption {
            name: "kept",
            reason,
        };
        if kept.is_empty() {
            return Err(bad("no features are kept".into()));
        }
        if kept.windows(2).any(|w| w[0] >= w[1]) {
            return Err(bad("the kept columns are not strictly increasing".into()));
        }
        if let Some(&last) = kept.last()
            && last >= n_features
        {
            return Err(bad(format!("column {last} of {n_features} features")));
        }
        Ok(Self { n_features, kept })
    }

    /// The number of features it selects from.
    pub fn n_features(&self) -> usize {
        self.n_features
    }

    /// The kept features' columns, increasing.
    pub fn kept(&self) -> &[usize] {
        &self.kept
    }

    /// The kept columns of `x`, renumbered from 0.
    pub fn transform(&self, x: &SparseMatrix) -> Result<SparseMatrix, TextError> {
        if x.cols() != self.n_features {
            return Err(TextError::FeatureCount {
                expected: self.n_features,
                found: x.cols(),
            });
        }
        Ok(x.select_columns(&self.kept)?)
    }
}
