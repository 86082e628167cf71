//! TF-IDF features, equal to scikit-learn's `TfidfVectorizer`.

use plan_core::SparseMatrix;
use rayon::prelude::*;
use rustc_hash::FxHashMap;
use serde::{Deserialize, Serialize};

use crate::error::TextError;
use crate::tokenize::Tokens;

/// A document-frequency bound: a number of documents, or a share of them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum DocFrequency {
    /// At least (for `min_df`) or at most (`max_df`) this many documents.
    Count(usize),
    /// This share of the documents, in [0, 1].
    Share(f64),
}

impl DocFrequency {
    /// The bound as a number of documents of a corpus of `n_docs`.
    fn documents(self, n_docs: usize) -> f64 {
        match self {
            DocFrequency::Count(n) => n as f64,
            DocFrequency::Share(s) => s * n_docs as f64,
        }
    }

    fn check(self, name: &'static str) -> Result<(), TextError> {
        match self {
            DocFrequency::Share(s) if !(0.0..=1.0).contains(&s) => Err(TextError::InvalidOption {
                name,
                reason: format!("a share of the documents is in [0, 1], not {s}"),
            }),
            _ => Ok(()),
        }
    }
}

/// Checked options of a [`TfidfVectorizer`], scikit-learn's defaults
/// unless set: lower-casing on, words only (`ngram_range` (1, 1)), every
/// term kept (`min_df` 1 document, `max_df` all of them, no
/// `max_features`), raw term counts (`sublinear_tf` off). The idf is always
/// smoothed and rows always have unit L2 norm, as by default there.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TfidfParams {
    lowercase: bool,
    ngram_range: (usize, usize),
    min_df: DocFrequency,
    max_df: DocFrequency,
    max_features: Option<usize>,
    sublinear_tf: bool,
}

impl Default for TfidfParams {
    fn default() -> Self {
        Self {
            lowercase: true,
            ngram_range: (1, 1),
            min_df: DocFrequency::Count(1),
            max_df: DocFrequency::Share(1.0),
            max_features: None,
            sublinear_tf: false,
        }
    }
}

impl TfidfParams {
    /// Whether documents are lower-cased before tokenising.
    pub fn lowercase(mut self, on: bool) -> Self {
        self.lowercase = on;
        self
    }

    /// The n-grams to count, `(min_n, max_n)`: `(1, 2)` counts words and
    /// pairs of neighbouring words.
    pub fn ngram_range(mut self, min_n: usize, max_n: usize) -> Self {
        self.ngram_range = (min_n, max_n);
        self
    }

    plan_core::setters! {
        /// Drops terms in fewer documents than this.
        min_df: DocFrequency => min_df;

        /// Drops terms in more documents than this.
        max_df: DocFrequency => max_df;

        /// Keeps only the terms of the largest counts over the corpus.
        max_features: Option<usize> => max_features;

        /// Uses `1 + ln(count)` instead of the count.
        sublinear_tf: bool => sublinear_tf;
    }

    /// Whether documents are lower-cased.
    pub fn is_lowercase(&self) -> bool {
        self.lowercase
    }

    /// The n-grams counted, `(min_n, max_n)`.
    pub fn ngrams(&self) -> (usize, usize) {
        self.ngram_range
    }

    /// The lower document-frequency bound.
    pub fn min_df_bound(&self) -> DocFrequency {
        self.min_df
    }

    /// The upper document-frequency bound.
    pub fn max_df_bound(&self) -> DocFrequency {
        self.max_df
    }

    /// The most terms kept, if limited.
    pub fn feature_limit(&self) -> Option<usize> {
        self.max_features
    }

    /// Whether counts are replaced by `1 + ln(count)`.
    pub fn is_sublinear(&self) -> bool {
        self.sublinear_tf
    }

    fn check(&self) -> Result<(), TextError> {
        let (lo, hi) = self.ngram_range;
        if lo == 0 || lo > hi {
            return Err(TextError::InvalidOption {
                name: "ngram_range",
                reason: format!("({lo}, {hi}) must have 1 ≤ min_n ≤ max_n"),
            });
        }
        self.min_df.check("min_df")?;
        self.max_df.check("max_df")?;
        if self.max_features == Some(0) {
            return Err(TextError::InvalidOption {
                name: "max_features",
                reason: "keeping 0 terms leaves nothing to learn from".into(),
            });
        }
        Ok(())
    }

    /// Learns the vocabulary and idf of `docs`.
    pub fn fit<S: AsRef<str> + Sync>(&self, docs: &[S]) -> Result<TfidfVectorizer, TextError> {
        Ok(self.fit_transform(docs)?.0)
    }

    /// Learns the vocabulary and idf of `docs` and returns their TF-IDF
    /// matrix (documents × terms) with it, in one pass over the text.
    pub fn fit_transform<S: AsRef<str> + Sync>(
        &self,
        docs: &[S],
    ) -> Result<(TfidfVectorizer, SparseMatrix), TextError> {
        self.check()?;
        // Documents are tokenised in parallel, and each chunk of them numbers
        // its own terms (in the order they first appear) and counts them per
        // document; one serial pass over each chunk's distinct terms, chunk
        // by chunk, then numbers every term in the order of its first
        // appearance in the corpus, and the documents are renumbered.
        let tokenized: Vec<Tokens> = docs
            .par_iter()
            .map(|doc| Tokens::new(doc.as_ref(), self.lowercase, self.ngram_range))
            .collect();
        let chunks: Vec<Numbered> = tokenized.par_chunks(CHUNK_DOCS).map(number_terms).collect();
        let mut numbers = TermNumbers::default();
        let global: Vec<Vec<u32>> = chunks
            .iter()
            .map(|chunk| chunk.terms.iter().map(|&term| numbers.of(term)).collect())
            .collect();
        let terms = numbers.terms;
        let counted: Vec<Vec<(u32, u32)>> = chunks
            .into_par_iter()
            .zip(global.par_iter())
            .flat_map_iter(|(chunk, global)| {
                chunk.docs.into_iter().map(move |doc| {
                    doc.into_iter()
                        .map(|(j, n)| (global[j as usize], n))
                        .collect()
                })
            })
            .collect();
        if terms.is_empty() {
            return Err(TextError::EmptyVocabulary(
                "empty vocabulary: the documents hold no words of two or more letters or digits",
            ));
        }
        let mut df = vec![0usize; terms.len()];
        let mut total = vec![0u64; terms.len()];
        for doc in &counted {
            for &(j, n) in doc {
                df[j as usize] += 1;
                total[j as usize] += u64::from(n);
            }
        }
        let keep = self.kept_terms(&terms, &df, &total, docs.len())?;
        // The vocabulary in sorted order, as scikit-learn numbers it.
        let mut vocabulary: Vec<(&str, usize)> = keep.iter().map(|&j| (terms[j], j)).collect();
        vocabulary.sort_unstable();
        let mut column = vec![u32::MAX; terms.len()];
        for (c, &(_, j)) in vocabulary.iter().enumerate() {
            column[j] = c as u32;
        }
        let n = docs.len() as f64;
        let vectorizer = TfidfVectorizer {
            params: self.clone(),
            vocabulary: vocabulary.iter().map(|&(t, _)| t.to_owned()).collect(),
            idf: vocabulary
                .iter()
                .map(|&(_, j)| ((1.0 + n) / (1.0 + df[j] as f64)).ln() + 1.0)
                .collect(),
        };
        let rows: Vec<Vec<(u32, u32)>> = counted
            .into_par_iter()
            .map(|doc| {
                let mut row: Vec<(u32, u32)> = doc
                    .into_iter()
                    .filter_map(|(j, n)| {
                        let c = column[j as usize];
                        (c != u32::MAX).then_some((c, n))
                    })
                    .collect();
                row.sort_unstable_by_key(|&(c, _)| c);
                row
            })
            .collect();
        let matrix = vectorizer.matrix(rows)?;
        Ok((vectorizer, matrix))
    }

    /// The numbers of the terms kept by the document-frequency bounds and
    /// `max_features`, as scikit-learn's `_limit_features` keeps them
    /// (ties in corpus count broken by the sorted vocabulary's order).
    fn kept_terms(
        &self,
        terms: &[&str],
        df: &[usize],
        total: &[u64],
        n_docs: usize,
    ) -> Result<Vec<usize>, TextError> {
        let high = self.max_df.documents(n_docs);
        let low = self.min_df.documents(n_docs);
        if high < low {
            return Err(TextError::InvalidOption {
                name: "max_df",
                reason: format!("it allows at most {high} documents, fewer than min_df's {low}"),
            });
        }
        let mut keep: Vec<usize> = (0..terms.len())
            .filter(|&j| (df[j] as f64) <= high && (df[j] as f64) >= low)
            .collect();
        if let Some(limit) = self.max_features
            && keep.len() > limit
        {
            keep.sort_by(|&a, &b| total[b].cmp(&total[a]).then(terms[a].cmp(terms[b])));
            keep.truncate(limit);
        }
        if keep.is_empty() {
            return Err(TextError::EmptyVocabulary(
                "after pruning, no terms remain: try a lower min_df or a higher max_df",
            ));
        }
        Ok(keep)
    }
}

/// A fitted TF-IDF vectoriser: the sorted vocabulary and each term's
/// smoothed idf, `ln((1 + n) / (1 + df)) + 1`. A document becomes its
/// terms' counts (or `1 + ln(count)`) times their idf, scaled to unit L2
/// norm; terms outside the vocabulary are ignored.
///
/// ```
/// use plan_text::TfidfParams;
/// let docs = ["the cat sat", "the dog sat", "the dog barked"];
/// let (vectorizer, x) = TfidfParams::default().fit_transform(&docs)?;
/// assert_eq!(vectorizer.vocabulary(), ["barked", "cat", "dog", "sat", "the"]);
/// // "the" is in every document: the smallest idf, 1.
/// assert_eq!(vectorizer.idf()[4], 1.0);
/// assert_eq!((x.rows(), x.cols(), x.nnz()), (3, 5, 9));
/// assert_eq!(vectorizer.transform(&["a cat, a dog"])?.row(0).unwrap().0, [1, 2]);
/// # Ok::<(), plan_text::TextError>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TfidfVectorizer {
    params: TfidfParams,
    vocabulary: Vec<String>,
    idf: Vec<f64>,
}

impl TfidfVectorizer {
    /// A fitted vectoriser from its parts (a saved one), checked: valid
    /// options, a non-empty vocabulary of distinct terms in sorted order,
    /// and one finite idf of at least 1 (as smoothing makes it) per term.
    pub fn from_parts(
        params: TfidfParams,
        vocabulary: Vec<String>,
        idf: Vec<f64>,
    ) -> Result<Self, TextError> {
        params.check()?;
        let bad = |reason: String| TextError::InvalidOption {
            name: "vocabulary",
            reason,
        };
        if vocabulary.is_empty() {
            return Err(bad("it is empty".into()));
        }
        if idf.len() != vocabulary.len() {
            return Err(bad(format!(
                "{} terms but {} idf values",
                vocabulary.len(),
                idf.len()
            )));
        }
        if let Some(w) = vocabulary.windows(2).find(|w| w[0] >= w[1]) {
            return Err(bad(format!(
                "terms are not distinct and sorted: {:?} before {:?}",
                w[0], w[1]
            )));
        }
        if let Some(v) = idf.iter().find(|v| !(v.is_finite() && **v >= 1.0)) {
            return Err(bad(format!(
                "an idf of {v}; smoothed idf is finite and at least 1"
            )));
        }
        Ok(Self {
            params,
            vocabulary,
            idf,
        })
    }

    /// The terms, in column order (sorted).
    pub fn vocabulary(&self) -> &[String] {
        &self.vocabulary
    }

    /// Each term's idf, in column order.
    pub fn idf(&self) -> &[f64] {
        &self.idf
    }

    /// The options it was fitted with.
    pub fn params(&self) -> &TfidfParams {
        &self.params
    }

    /// The TF-IDF matrix of `docs` (documents × vocabulary).
    pub fn transform<S: AsRef<str> + Sync>(&self, docs: &[S]) -> Result<SparseMatrix, TextError> {
        let index: FxHashMap<&str, u32> = self
            .vocabulary
            .iter()
            .enumerate()
            .map(|(j, t)| (t.as_str(), j as u32))
            .collect();
        let (lowercase, ngrams) = (self.params.lowercase, self.params.ngram_range);
        let rows: Vec<Vec<(u32, u32)>> = docs
            .par_iter()
            .map(|doc| {
                let tokens = Tokens::new(doc.as_ref(), lowercase, ngrams);
                let mut ids: Vec<u32> = tokens
                    .terms()
                    .filter_map(|term| index.get(term).copied())
                    .collect();
                count_runs(&mut ids)
            })
            .collect();
        self.matrix(rows)
    }

    /// The matrix of documents given as (column, count) rows in column
    /// order: counts (or `1 + ln(count)`) times the idf, rows scaled to
    /// unit L2 norm (a row of no known term stays empty).
    fn matrix(&self, rows: Vec<Vec<(u32, u32)>>) -> Result<SparseMatrix, TextError> {
        let n_rows = rows.len();
        let weighted: Vec<Vec<(u32, f32)>> = rows
            .into_par_iter()
            .map(|row| {
                let row: Vec<(u32, f64)> = row
                    .into_iter()
                    .map(|(j, n)| {
                        let tf = if self.params.sublinear_tf {
                            f64::from(n).ln() + 1.0
                        } else {
                            f64::from(n)
                        };
                        (j, tf * self.idf[j as usize])
                    })
                    .collect();
                let norm = row.iter().map(|(_, v)| v * v).sum::<f64>().sqrt();
                let inv = if norm > 0.0 { 1.0 / norm } else { 0.0 };
                row.into_iter()
                    .map(|(j, v)| (j, (v * inv) as f32))
                    .collect()
            })
            .collect();
        let nnz = weighted.iter().map(Vec::len).sum();
        let mut indptr = Vec::with_capacity(n_rows + 1);
        indptr.push(0);
        let (mut indices, mut values) = (Vec::with_capacity(nnz), Vec::with_capacity(nnz));
        for row in weighted {
            for (j, v) in row {
                indices.push(j);
                values.push(v);
            }
            indptr.push(indices.len());
        }
        Ok(SparseMatrix::from_csr(
            n_rows,
            self.vocabulary.len(),
            indptr,
            indices,
            values,
        )?)
    }
}

/// Documents a chunk of [`TfidfParams::fit_transform`]'s numbers at once.
const CHUNK_DOCS: usize = 256;

/// Terms numbered in the order they are first seen.
#[derive(Default)]
struct TermNumbers<'a> {
    number: FxHashMap<&'a str, u32>,
    /// The terms, by number.
    terms: Vec<&'a str>,
}

impl<'a> TermNumbers<'a> {
    /// `term`'s number, the next one if it is new.
    fn of(&mut self, term: &'a str) -> u32 {
        *self.number.entry(term).or_insert_with(|| {
            self.terms.push(term);
            (self.terms.len() - 1) as u32
        })
    }
}

/// A chunk of documents with its terms numbered locally.
struct Numbered<'a> {
    /// The chunk's distinct terms, in the order they first appear.
    terms: Vec<&'a str>,
    /// Each document's (local term number, count), by increasing number.
    docs: Vec<Vec<(u32, u32)>>,
}

fn number_terms<'a>(chunk: &'a [Tokens<'_>]) -> Numbered<'a> {
    let mut numbers = TermNumbers::default();
    let mut docs = Vec::with_capacity(chunk.len());
    let mut ids = Vec::new();
    for doc in chunk {
        ids.clear();
        ids.extend(doc.terms().map(|term| numbers.of(term)));
        docs.push(count_runs(&mut ids));
    }
    Numbered {
        terms: numbers.terms,
        docs,
    }
}

/// Sorts term numbers and returns each distinct one with its count, in
/// increasing order.
fn count_runs(ids: &mut [u32]) -> Vec<(u32, u32)> {
    ids.sort_unstable();
    let mut out: Vec<(u32, u32)> = Vec::new();
    for &id in ids.iter() {
        match out.last_mut() {
            Some((last, n)) if *last == id => *n += 1,
            _ => out.push((id, 1)),
        }
    }
    out
}
