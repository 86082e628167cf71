//! Ours against scikit-learn's dump of one check: the same vocabulary,
//! idf, TF-IDF values (train and test) and chi-squared scores to
//! [`TOLERANCE`], the same `SelectKBest` columns.

use std::fs;
use std::path::Path;

use plan_core::SparseMatrix;
use plan_text::{Chi2Selection, DocFrequency, TfidfParams};

use super::fit::{encode, read_split};
use crate::ReproduceError;

/// The largest difference allowed between a value of ours and
/// scikit-learn's (relative for chi-squared scores, which reach hundreds).
pub const TOLERANCE: f64 = 1e-6;

/// One comparison: a corpus, vectoriser options in both spellings, and
/// the number of features chi-squared keeps.
pub struct Check {
    /// Its name (the dump's folder).
    pub name: &'static str,
    /// The corpus, by its files' prefix.
    pub corpus: &'static str,
    /// scikit-learn's keyword arguments.
    pub sklearn: serde_json::Value,
    /// The same options, ours.
    pub ours: TfidfParams,
    /// The features chi-squared keeps.
    pub k: usize,
}

/// The checks of `cross-check-text`.
pub fn checks() -> Vec<Check> {
    let defaults = TfidfParams::default();
    vec![
        Check {
            name: "20newsgroups",
            corpus: "20newsgroups",
            sklearn: serde_json::json!({}),
            ours: defaults.clone(),
            // The paper's larger selected feature count.
            k: 6084,
        },
        Check {
            name: "20newsgroups-min_df-2",
            corpus: "20newsgroups",
            sklearn: serde_json::json!({"min_df": 2}),
            ours: defaults.clone().min_df(DocFrequency::Count(2)),
            k: 100,
        },
        Check {
            name: "reuters-r8",
            corpus: "reuters-r8",
            sklearn: serde_json::json!({}),
            ours: defaults.clone(),
            k: 100,
        },
        Check {
            name: "reuters-r8-options",
            corpus: "reuters-r8",
            sklearn: serde_json::json!({
                "ngram_range": [1, 2], "sublinear_tf": true, "min_df": 2,
                "max_df": 0.5, "lowercase": false
            }),
            ours: defaults
                .ngram_range(1, 2)
                .sublinear_tf(true)
                .min_df(DocFrequency::Count(2))
                .max_df(DocFrequency::Share(0.5))
                .lowercase(false),
            k: 1000,
        },
    ]
}

/// Ours against scikit-learn's files of one check (its dump in `theirs`);
/// a table row, or the first difference.
pub fn compare(check: &Check, corpora: &Path, theirs: &Path) -> Result<String, ReproduceError> {
    compared(check, corpora, theirs).map_err(ReproduceError::step("plan-text against scikit-learn"))
}

fn compared(check: &Check, corpora: &Path, theirs: &Path) -> Result<String, String> {
    let (train, test) = read_split(corpora, check.corpus)?;
    let (vectorizer, x_train) = check
        .ours
        .fit_transform(&train.texts)
        .map_err(|e| e.to_string())?;
    let x_test = vectorizer
        .transform(&test.texts)
        .map_err(|e| e.to_string())?;
    let name = check.name;
    let vocabulary =
        fs::read_to_string(theirs.join("vocabulary.txt")).map_err(|e| e.to_string())?;
    let vocabulary: Vec<&str> = vocabulary.lines().collect();
    if let Some(j) = (0..vocabulary.len().max(vectorizer.vocabulary().len()))
        .find(|&j| vocabulary.get(j).copied() != vectorizer.vocabulary().get(j).map(String::as_str))
    {
        return Err(format!(
            "{name}: vocabularies differ first at term {j}: scikit-learn's {:?}, ours {:?} ({} against {} terms)",
            vocabulary.get(j),
            vectorizer.vocabulary().get(j),
            vocabulary.len(),
            vectorizer.vocabulary().len()
        ));
    }
    let idf = max_difference(&read_f64(&theirs.join("idf"))?, vectorizer.idf(), false)
        .ok_or_else(|| format!("{name}: the idf differs in length"))?;
    let values = max_csr_difference(name, "train", &x_train, theirs)?
        .max(max_csr_difference(name, "test", &x_test, theirs)?);
    let (classes, targets) = encode(&train.labels);
    let scores = plan_text::chi2(&x_train, &targets, classes.len()).map_err(|e| e.to_string())?;
    let chi2 = max_difference(&read_f64(&theirs.join("chi2"))?, &scores, true)
        .ok_or_else(|| format!("{name}: chi-squared scores differ in length or NaN places"))?;
    let kept: Vec<usize> = read_i64(&theirs.join("kept"))?
        .into_iter()
        .map(|j| j as usize)
        .collect();
    let selection = Chi2Selection::fit(&x_train, &targets, classes.len(), check.k)
        .map_err(|e| e.to_string())?;
    let same_columns = selection.kept() == kept;
    if idf > TOLERANCE || values > TOLERANCE || chi2 > TOLERANCE || !same_columns {
        return Err(format!(
            "{name}: differs from scikit-learn's: idf by {idf:.1e}, values by {values:.1e}, chi² by {chi2:.1e} (relative), kept columns the same: {same_columns}"
        ));
    }
    Ok(format!(
        "| {name} | {} | {} | {idf:.1e} | {values:.1e} | {chi2:.1e} | {} of {}, the same |\n",
        vectorizer.vocabulary().len(),
        x_train.nnz(),
        kept.len(),
        vectorizer.vocabulary().len()
    ))
}

/// The largest difference between two arrays (relative to the larger
/// magnitude and 1 when `relative`), `None` when their lengths or NaN
/// places differ.
fn max_difference(theirs: &[f64], ours: &[f64], relative: bool) -> Option<f64> {
    if theirs.len() != ours.len() {
        return None;
    }
    let mut worst = 0.0f64;
    for (&a, &b) in theirs.iter().zip(ours) {
        if a.is_nan() || b.is_nan() {
            if a.is_nan() != b.is_nan() {
                return None;
            }
            continue;
        }
        let scale = if relative {
            a.abs().max(b.abs()).max(1.0)
        } else {
            1.0
        };
        worst = worst.max((a - b).abs() / scale);
    }
    Some(worst)
}

/// The largest value difference of our matrix and scikit-learn's `part`
/// (train or test), after checking that they store the same places.
fn max_csr_difference(
    name: &str,
    part: &str,
    ours: &SparseMatrix,
    theirs: &Path,
) -> Result<f64, String> {
    let indptr = read_i64(&theirs.join(format!("{part}.indptr")))?;
    let indices = read_i32(&theirs.join(format!("{part}.indices")))?;
    let values = read_f64(&theirs.join(format!("{part}.data")))?;
    let same_places = indptr.len() == ours.indptr().len()
        && indptr
            .iter()
            .zip(ours.indptr())
            .all(|(&a, &b)| a as usize == b)
        && indices.len() == ours.indices().len()
        && indices
            .iter()
            .zip(ours.indices())
            .all(|(&a, &b)| a as u32 == b);
    if !same_places {
        return Err(format!(
            "{name}: the {part} matrix stores other places than scikit-learn's ({} against {} non-zeros)",
            ours.nnz(),
            indices.len()
        ));
    }
    let ours: Vec<f64> = ours.values().iter().map(|&v| f64::from(v)).collect();
    max_difference(&values, &ours, false).ok_or_else(|| format!("{name}: {part} values differ"))
}

fn read_bytes<const N: usize>(path: &Path) -> Result<Vec<[u8; N]>, String> {
    let bytes = fs::read(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
    if bytes.len() % N != 0 {
        return Err(format!(
            "{} is not an array of {N}-byte values",
            path.display()
        ));
    }
    Ok(bytes
        .chunks_exact(N)
        .map(|c| {
            let mut a = [0u8; N];
            a.copy_from_slice(c);
            a
        })
        .collect())
}

fn read_f64(path: &Path) -> Result<Vec<f64>, String> {
    read_le(path, f64::from_le_bytes)
}

fn read_i64(path: &Path) -> Result<Vec<i64>, String> {
    read_le(path, i64::from_le_bytes)
}

fn read_i32(path: &Path) -> Result<Vec<i32>, String> {
    read_le(path, i32::from_le_bytes)
}

/// The little-endian values of `path`, `N` bytes each.
fn read_le<T, const N: usize>(path: &Path, value: fn([u8; N]) -> T) -> Result<Vec<T>, String> {
    Ok(read_bytes::<N>(path)?.into_iter().map(value).collect())
}

#[cfg(test)]
mod tests {
    use super::max_difference;

    #[test]
    fn a_difference_is_absolute_or_relative_and_none_where_the_arrays_do_not_match() {
        assert_eq!(max_difference(&[1.0, 2.0], &[1.0, 2.5], false), Some(0.5));
        assert_eq!(max_difference(&[100.0], &[101.0], true), Some(1.0 / 101.0));
        // Below 1 in magnitude, relative is absolute.
        assert_eq!(
            max_difference(&[0.1], &[0.3], true),
            Some(0.19999999999999998)
        );
        assert_eq!(max_difference(&[1.0], &[1.0, 2.0], false), None);
        assert_eq!(
            max_difference(&[f64::NAN, 1.0], &[f64::NAN, 1.0], false),
            Some(0.0)
        );
        assert_eq!(max_difference(&[f64::NAN], &[1.0], false), None);
        assert_eq!(max_difference(&[], &[], false), Some(0.0));
    }
}
