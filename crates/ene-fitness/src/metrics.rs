//! Accuracy and cross-entropy losses.

use crate::error::FitnessError;
use crate::scores::{Scored, check_finite};

/// Probabilities are clipped to [ε, 1 − ε] before the logarithm, as in the
/// reference, so a confident mistake costs a large but finite loss.
pub const PROBA_CLIP: f64 = 1e-7;

/// Share of samples whose argmax equals the target class.
pub fn accuracy(scored: &Scored<'_>) -> f64 {
    let hits = scored
        .predicted()
        .zip(scored.targets())
        .filter(|(p, t)| p == *t)
        .count();
    hits as f64 / scored.len() as f64
}

/// Categorical cross-entropy: mean over samples of `−ln(clip(p_target))`,
/// which is `−Σ y·ln(clip(p))` for one-hot `y`.
pub fn categorical_crossentropy(proba: &Scored<'_>) -> f64 {
    let total: f64 = proba
        .rows()
        .zip(proba.targets())
        .map(|(row, &t)| -clip(f64::from(row[t])).ln())
        .sum();
    total / proba.len() as f64
}

/// [`accuracy`] and [`categorical_crossentropy`] in one pass over the
/// scores (what ENE computes for every genome of every generation).
///
/// ```
/// use ene_fitness::{accuracy, accuracy_and_crossentropy, categorical_crossentropy, Scored};
/// let s = Scored::new(&[0, 1], &[0.9, 0.1, 0.6, 0.4], 2)?;
/// assert_eq!(accuracy_and_crossentropy(&s), (accuracy(&s), categorical_crossentropy(&s)));
/// # Ok::<(), ene_fitness::FitnessError>(())
/// ```
pub fn accuracy_and_crossentropy(proba: &Scored<'_>) -> (f64, f64) {
    let (mut hits, mut total) = (0usize, 0.0f64);
    for (row, &t) in proba.rows().zip(proba.targets()) {
        hits += usize::from(plan_activations::argmax(row) == t);
        total -= clip(f64::from(row[t])).ln();
    }
    let n = proba.len() as f64;
    (hits as f64 / n, total / n)
}

/// Binary cross-entropy of element-wise targets in {0, 1} (or soft targets
/// in [0, 1]) against predictions, both `rows × cols` row-major: the mean
/// over rows of the mean over columns of
/// `−(y·ln p + (1 − y)·ln(1 − p))`, with `p` clipped.
pub fn binary_crossentropy(
    y_true: &[f32],
    y_pred: &[f32],
    cols: usize,
) -> Result<f64, FitnessError> {
    if y_true.is_empty() || cols == 0 {
        return Err(FitnessError::Empty);
    }
    if y_pred.len() != y_true.len() {
        return Err(FitnessError::ShapeMismatch {
            what: "y_pred",
            expected: y_true.len(),
            found: y_pred.len(),
        });
    }
    if !y_true.len().is_multiple_of(cols) {
        return Err(FitnessError::ShapeMismatch {
            what: "y_true",
            expected: (y_true.len() / cols + 1) * cols,
            found: y_true.len(),
        });
    }
    check_finite("y_true", y_true)?;
    check_finite("y_pred", y_pred)?;
    let total: f64 = y_true
        .iter()
        .zip(y_pred)
        .map(|(&y, &p)| {
            let (y, p) = (f64::from(y), clip(f64::from(p)));
            -(y * p.ln() + (1.0 - y) * (1.0 - p).ln())
        })
        .sum();
    // Equal-sized rows: the mean of row means is the overall mean.
    Ok(total / y_true.len() as f64)
}

fn clip(p: f64) -> f64 {
    p.clamp(PROBA_CLIP, 1.0 - PROBA_CLIP)
}
