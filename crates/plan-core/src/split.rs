//! Seeded train/test split and class balancing.

use rand::SeedableRng;
use rand::seq::SliceRandom;
use rand_chacha::ChaCha8Rng;

use crate::dataset::Dataset;
use crate::error::CoreError;

/// Splits into (train, test) with `test_fraction` of the samples in test,
/// shuffled by `seed`. With `stratify`, each class is split on its own, so
/// both parts keep the class proportions.
///
/// The test part gets `⌈n · test_fraction⌉` samples (per class when
/// stratified), and each part at least one sample.
///
/// ```
/// use plan_core::{train_test_split, Dataset, Matrix};
/// let x = Matrix::new(10, 1, (0..10).map(|v| v as f32).collect())?;
/// let data = Dataset::new(x, [0, 1, 0, 1, 0, 1, 0, 1, 0, 1])?;
/// let (train, test) = train_test_split(&data, 0.2, 42, true)?;
/// assert_eq!((train.n_samples(), test.n_samples()), (8, 2));
/// assert_eq!(test.class_counts(), vec![1, 1]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
pub fn train_test_split(
    data: &Dataset,
    test_fraction: f64,
    seed: u64,
    stratify: bool,
) -> Result<(Dataset, Dataset), CoreError> {
    let (train, test) = split_indices(data, test_fraction, seed, stratify)?;
    Ok((data.subset(&train)?, data.subset(&test)?))
}

/// The sample indices of [`train_test_split`]'s (train, test) parts, for
/// callers that keep their own copy of the data (or compare with another
/// implementation on the same split).
pub fn split_indices(
    data: &Dataset,
    test_fraction: f64,
    seed: u64,
    stratify: bool,
) -> Result<(Vec<usize>, Vec<usize>), CoreError> {
    split_targets(data.targets(), test_fraction, seed, stratify)
}

/// [`split_indices`] of samples known by their class indices only (say
/// documents, before they have features).
pub fn split_targets(
    targets: &[usize],
    test_fraction: f64,
    seed: u64,
    stratify: bool,
) -> Result<(Vec<usize>, Vec<usize>), CoreError> {
    if !(test_fraction > 0.0 && test_fraction < 1.0) {
        return Err(CoreError::InvalidParameter {
            name: "test_fraction",
            reason: format!("must be in (0, 1), found {test_fraction}"),
        });
    }
    if targets.len() < 2 {
        return Err(CoreError::InvalidParameter {
            name: "test_fraction",
            reason: "a split needs at least two samples".into(),
        });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let groups: Vec<Vec<usize>> = if stratify {
        indices_by_class(targets)
    } else {
        vec![(0..targets.len()).collect()]
    };
    let (mut train, mut test) = (Vec::new(), Vec::new());
    for mut group in groups {
        group.shuffle(&mut rng);
        let n_test = ((group.len() as f64 * test_fraction).ceil() as usize).min(group.len());
        test.extend_from_slice(&group[..n_test]);
        train.extend_from_slice(&group[n_test..]);
    }
    // Keep each part non-empty: move one sample if rounding emptied a side.
    if train.is_empty() {
        train.extend(test.pop());
    }
    if test.is_empty() {
        test.extend(train.pop());
    }
    Ok((train, test))
}

/// Down-samples every class to the size of the smallest class present,
/// choosing the samples kept by `seed` and keeping their original order
/// (the reference's `auto_balancer`, used by the paper's heart script).
pub fn balance(data: &Dataset, seed: u64) -> Result<Dataset, CoreError> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let groups: Vec<Vec<usize>> = indices_by_class(data.targets())
        .into_iter()
        .filter(|g| !g.is_empty())
        .collect();
    let smallest = groups.iter().map(Vec::len).min().unwrap_or(0);
    let mut keep = Vec::with_capacity(smallest * groups.len());
    for mut group in groups {
        group.shuffle(&mut rng);
        keep.extend_from_slice(&group[..smallest]);
    }
    keep.sort_unstable();
    data.subset(&keep)
}

/// Sample indices of each class, in sample order.
fn indices_by_class(targets: &[usize]) -> Vec<Vec<usize>> {
    let n_classes = targets.iter().max().map_or(0, |&m| m + 1);
    let mut groups = vec![Vec::new(); n_classes];
    for (i, &t) in targets.iter().enumerate() {
        groups[t].push(i);
    }
    groups
}

/// The fold of each sample for `k`-fold cross-validation, stratified and
/// without randomness: the samples of each class, in order, go to folds
/// `0, 1, …, k − 1` in turn, the turn running on from one class to the
/// next, so every fold gets each class's share (±1) and the folds' sizes
/// differ by one at most. `targets` are class indices.
///
/// ```
/// assert_eq!(plan_core::stratified_folds(&[0, 0, 1, 1, 0, 1], 2)?, [0, 1, 1, 0, 0, 1]);
/// # Ok::<(), plan_core::CoreError>(())
/// ```
pub fn stratified_folds(targets: &[usize], k: usize) -> Result<Vec<usize>, CoreError> {
    if k < 2 || k > targets.len() {
        return Err(CoreError::InvalidParameter {
            name: "folds",
            reason: format!(
                "{k} folds of {} samples: need 2 ≤ folds ≤ samples",
                targets.len()
            ),
        });
    }
    let n_classes = targets.iter().max().map_or(0, |&m| m + 1);
    let mut folds = vec![0; targets.len()];
    let mut turn = 0;
    for class in 0..n_classes {
        for (fold, _) in folds.iter_mut().zip(targets).filter(|(_, t)| **t == class) {
            *fold = turn % k;
            turn += 1;
        }
    }
    Ok(folds)
}
